#pragma once

#include "runtime/core/Error.h"
#include "runtime/io/PackageFileSystem.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace kage::io {

/**
 * A game: `projects/NAME/NAME.kproject`. Lists the packages it uses (in order: later packages
 * may use earlier ones), extra package folders, modules to load at start, the start scene, the
 * fixed simulation rate and free-form settings.
 * \code
 * <project name="SilenceOfNight" startScene="SilenceOfNight/scenes/Village.kscene"
 * fixedStepRate="60"> <package name="Base"/> <module name="ReferenceExample"/> <setting
 * name="gravity" value="0 -9.81 0"/>
 * </project>
 * \endcode
 */
struct Project {
    std::string file;   // the .kproject
    std::string folder; // its folder
    std::string name;
    std::string startScene;
    double fixedStepRate = 60.0;
    std::vector<std::string> packages;
    std::vector<std::string> packageFolders; // absolute
    std::vector<std::string> modules;
    std::vector<std::pair<std::string, std::string>> settings;

    /** A file system over the tree's packages/ folder and the project's package folders. */
    PackageFileSystem fileSystem() const;
    std::optional<std::string> setting(const std::string& key) const;
};

/** Resolves a PROJECT argument: a .kproject file, or a folder holding exactly one. */
std::optional<std::string> findProjectFile(const std::string& fileOrFolder,
                                           std::string* error = nullptr);

/** Loads and checks a project manifest (schema, packages exist, start scene resolves). */
std::optional<Project> loadProject(const std::string& file, core::Diagnostics& diagnostics);

/** The nearest `packages/` folder at or above `folder` (the tree's package folder), or "". */
std::string findPackagesFolder(const std::string& folder);

} // namespace kage::io
