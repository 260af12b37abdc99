#pragma once

#include "runtime/core/Error.h"
#include "runtime/io/PackageFileSystem.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace kage::io {

/**
 * A package's manifest, `packages/NAME/package.kpackage`: its name (which must be its folder's)
 * and the packages it depends on. A file of a package may name (as a template, parent or asset)
 * only its own package and the ones it declares; the game's packages and the examples each
 * depend on `Base`, never on each other.
 * \code
 * <package name="SilenceOfNight" version="1">
 *     <dependency name="Base"/>
 * </package>
 * \endcode
 */
struct PackageManifest {
    std::string name; // the package (its folder's name)
    std::string file; // the package.kpackage
    std::vector<std::string> dependencies;
    std::vector<core::SourceLocation> dependencyLocations; // of each <dependency>'s name
};

/**
 * Reads and checks one package's manifest: schema, the name matches the folder, every
 * dependency is a package `files` holds and is not the package itself. A missing manifest is an
 * error at `where` (the <package> that lists it). nullopt when anything is wrong.
 */
std::optional<PackageManifest> loadPackageManifest(const PackageFileSystem& files,
                                                   const std::string& package,
                                                   const core::SourceLocation& where,
                                                   core::Diagnostics& diagnostics);

/** Reports each dependency cycle among `manifests` once, at the <dependency> that closes it. */
void checkDependencyCycles(const std::vector<PackageManifest>& manifests,
                           core::Diagnostics& diagnostics);

/**
 * The manifests of every package `files` holds, checked (as loadPackageManifest, plus cycles),
 * declared in `files` so that its mayUse answers by them: the context of files checked without
 * a project. A package without a manifest is left undeclared.
 */
void declarePackages(PackageFileSystem& files, core::Diagnostics& diagnostics);

/**
 * A game: `projects/NAME/NAME.kproject`. Lists the packages it uses (in order: later packages
 * may use earlier ones), extra package folders, modules to load at start, the start scene, the
 * fixed simulation rate and free-form settings.
 * \code
 * <project name="SilenceOfNight" startScene="SilenceOfNight/scenes/Village.kscene">
 *     <package name="Base"/>
 *     <module name="ReferenceExample"/>
 *     <setting name="gravity" value="0 -9.81 0"/>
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
    core::SourceLocation startSceneWhere;               // the startScene attribute
    std::vector<core::SourceLocation> moduleLocations;  // of each <module>'s name, as `modules`
    std::vector<core::SourceLocation> packageLocations; // of each <package>'s name
    std::vector<PackageManifest> manifests;             // of `packages`, in order

    /** A file system over the tree's packages/ folder and the project's package folders, with
     *  each package's declared dependencies (PackageFileSystem::mayUse). */
    PackageFileSystem fileSystem() const;
    std::optional<std::string> setting(const std::string& key) const;
};

/** Resolves a PROJECT argument: a .kproject file, or a folder holding exactly one. */
std::optional<std::string> findProjectFile(const std::string& fileOrFolder,
                                           std::string* error = nullptr);

/**
 * Loads and checks a project manifest: schema; each <package> exists, is listed once and has a
 * valid manifest whose dependencies the project lists too, with no dependency cycle; the start
 * scene resolves to an existing .kscene file (not a template); the step rate and every number in
 * a setting are finite. Each error is located at the element or attribute at fault.
 */
std::optional<Project> loadProject(const std::string& file, core::Diagnostics& diagnostics);

/** The nearest `packages/` folder at or above `folder` (the tree's package folder), or "". */
std::string findPackagesFolder(const std::string& folder);

} // namespace kage::io
