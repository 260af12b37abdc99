#pragma once

#include "runtime/core/Error.h"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kage::io {

/**
 * Names files by package path, as the thesis's engine did: `Base/meshes/crate.obj` is the file
 * `meshes/crate.obj` of package `Base`. Packages are folders found in an ordered list of roots
 * (the tree's `packages/` plus folders a project adds); the first root holding a package wins.
 *
 * A package path never reaches outside its package: absolute paths, backslashes, empty, `.`
 * and `..` segments are refused before touching the disk, and the resolved file (symbolic
 * links followed) must still lie inside the package folder.
 */
class PackageFileSystem {
public:
    void addRoot(const std::string& folder);
    const std::vector<std::string>& roots() const { return m_roots; }

    /** Folder of a package, or nullopt when no root holds it. */
    std::optional<std::string> packageFolder(std::string_view package) const;
    /** Every package found in the roots, sorted by name. */
    std::vector<std::string> packages() const;

    /** Checks the form of a package path; returns an explanation when it is not valid. */
    static std::optional<std::string> checkPath(std::string_view packagePath);
    /** "Base" of "Base/meshes/a.obj". */
    static std::string packageOf(std::string_view packagePath);

    /**
     * The file a package path names (it need not exist yet). Throws core::Error with `where`
     * when the path is malformed, names an unknown package or escapes its package.
     */
    std::string resolve(std::string_view packagePath, const core::SourceLocation& where = {}) const;
    /** Like resolve, but nullopt with `error` instead of throwing. */
    std::optional<std::string> tryResolve(std::string_view packagePath,
                                          std::string* error = nullptr) const;
    bool exists(std::string_view packagePath) const;

    /** Declares the packages that files of `package` may name besides its own. */
    void declareDependencies(const std::string& package, std::vector<std::string> dependencies);
    /**
     * Whether a file of package `user` may name package `used`: its own package or a declared
     * dependency. A user with no declaration (a file outside every package, `Local` templates,
     * a package without a manifest outside a project) may name any package.
     */
    bool mayUse(std::string_view user, std::string_view used) const;
    /** The package a file belongs to: `path` is a package path or a file inside a root; "" when
     *  neither. */
    std::string packageOfFile(const std::string& path) const;
    /**
     * The error for a file of package `user` naming `packagePath` (a template or an asset) from a
     * package it does not declare, or nullopt when it may.
     */
    std::optional<std::string> checkUse(std::string_view user, std::string_view packagePath) const;

    /** The package path of a file inside one of the packages, or nullopt. */
    std::optional<std::string> packagePathOf(const std::string& file) const;

    /** Package paths of every file under `Package/folder` with one of the extensions (".kscene").
     */
    std::vector<std::string> list(std::string_view packageFolderPath,
                                  const std::vector<std::string>& extensions) const;

private:
    std::vector<std::string> m_roots;
    std::map<std::string, std::vector<std::string>, std::less<>> m_dependencies;
};

} // namespace kage::io
