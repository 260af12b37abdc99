#include "runtime/io/PackageFileSystem.h"

#include "runtime/core/Text.h"

#include <algorithm>
#include <filesystem>

namespace kage::io {

namespace fs = std::filesystem;

void PackageFileSystem::addRoot(const std::string& folder) {
    std::error_code ec;
    fs::path absolute = fs::weakly_canonical(fs::absolute(folder, ec), ec);
    std::string root = absolute.string();
    if (std::find(m_roots.begin(), m_roots.end(), root) == m_roots.end()) m_roots.push_back(root);
}

std::optional<std::string> PackageFileSystem::packageFolder(std::string_view package) const {
    if (package.empty() || package.find('/') != std::string_view::npos || package == "." ||
        package == "..")
        return std::nullopt;
    for (const std::string& root : m_roots) {
        std::error_code ec;
        fs::path folder = fs::path(root) / std::string(package);
        if (fs::is_directory(folder, ec)) return folder.string();
    }
    return std::nullopt;
}

std::vector<std::string> PackageFileSystem::packages() const {
    std::vector<std::string> names;
    for (const std::string& root : m_roots) {
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(root, ec)) {
            if (!entry.is_directory(ec)) continue;
            std::string name = entry.path().filename().string();
            if (name.empty() || name[0] == '.' || name == "CMakeLists.txt") continue;
            if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
        }
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::optional<std::string> PackageFileSystem::checkPath(std::string_view packagePath) {
    if (packagePath.empty()) return "the path is empty";
    if (packagePath.front() == '/')
        return "an absolute path is not a package path (write Package/dir/file)";
    if (packagePath.find('\\') != std::string_view::npos)
        return "use `/` in package paths, not `\\`";
    if (packagePath.find(':') != std::string_view::npos)
        return "a package path has no drive or scheme";
    for (std::string_view segment : core::splitTokens(packagePath, "/")) {
        if (segment == "..") return "`..` would leave the package";
        if (segment == ".") return "`.` segments are not allowed in package paths";
    }
    if (packagePath.find("//") != std::string_view::npos || packagePath.back() == '/')
        return "the path has an empty segment";
    return std::nullopt;
}

std::string PackageFileSystem::packageOf(std::string_view packagePath) {
    return std::string(packagePath.substr(0, packagePath.find('/')));
}

std::optional<std::string> PackageFileSystem::tryResolve(std::string_view packagePath,
                                                         std::string* error) const {
    if (auto problem = checkPath(packagePath)) {
        if (error) *error = "`" + std::string(packagePath) + "`: " + *problem;
        return std::nullopt;
    }
    std::string package = packageOf(packagePath);
    auto folder = packageFolder(package);
    if (!folder) {
        if (error)
            *error = "unknown package `" + package + "` in `" + std::string(packagePath) + "`" +
                     core::didYouMean(package, packages());
        return std::nullopt;
    }
    fs::path file = fs::path(*folder);
    if (packagePath.size() > package.size())
        file /= std::string(packagePath.substr(package.size() + 1));
    std::error_code ec;
    fs::path real = fs::weakly_canonical(file, ec);
    fs::path realFolder = fs::weakly_canonical(*folder, ec);
    auto [end, ignored] =
        std::mismatch(realFolder.begin(), realFolder.end(), real.begin(), real.end());
    if (end != realFolder.end()) {
        if (error)
            *error = "`" + std::string(packagePath) + "` leads outside package `" + package + "`";
        return std::nullopt;
    }
    return file.string();
}

std::string PackageFileSystem::resolve(std::string_view packagePath,
                                       const core::SourceLocation& where) const {
    std::string error;
    auto file = tryResolve(packagePath, &error);
    if (!file) throw core::Error(where, error);
    return *file;
}

bool PackageFileSystem::exists(std::string_view packagePath) const {
    auto file = tryResolve(packagePath);
    std::error_code ec;
    return file && fs::is_regular_file(*file, ec);
}

std::optional<std::string> PackageFileSystem::packagePathOf(const std::string& file) const {
    std::error_code ec;
    fs::path real = fs::weakly_canonical(fs::absolute(file, ec), ec);
    for (const std::string& root : m_roots) {
        fs::path rootPath(root);
        auto [end, rest] =
            std::mismatch(rootPath.begin(), rootPath.end(), real.begin(), real.end());
        if (end != rootPath.end() || rest == real.end()) continue;
        std::string result;
        for (auto it = rest; it != real.end(); ++it) {
            if (!result.empty()) result += '/';
            result += it->string();
        }
        return result;
    }
    return std::nullopt;
}

void PackageFileSystem::declareDependencies(const std::string& package,
                                            std::vector<std::string> dependencies) {
    m_dependencies[package] = std::move(dependencies);
}

bool PackageFileSystem::mayUse(std::string_view user, std::string_view used) const {
    if (user.empty() || user == used) return true;
    auto it = m_dependencies.find(user);
    if (it == m_dependencies.end()) return true;
    return std::find(it->second.begin(), it->second.end(), used) != it->second.end();
}

std::string PackageFileSystem::packageOfFile(const std::string& path) const {
    if (!checkPath(path) && packageFolder(packageOf(path))) return packageOf(path);
    if (auto packagePath = packagePathOf(path)) return packageOf(*packagePath);
    return "";
}

std::optional<std::string> PackageFileSystem::checkUse(std::string_view user,
                                                       std::string_view packagePath) const {
    std::string used = packageOf(packagePath);
    if (mayUse(user, used)) return std::nullopt;
    return "`" + std::string(packagePath) + "`: package `" + std::string(user) +
           "` does not depend on `" + used + "` (declare <dependency name=\"" + used +
           "\"/> in its package.kpackage)";
}

std::vector<std::string> PackageFileSystem::list(std::string_view packageFolderPath,
                                                 const std::vector<std::string>& extensions) const {
    std::vector<std::string> result;
    auto folder = tryResolve(packageFolderPath);
    std::error_code ec;
    if (!folder || !fs::is_directory(*folder, ec)) return result;
    for (auto it = fs::recursive_directory_iterator(*folder, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (!it->is_regular_file(ec)) continue;
        std::string extension = it->path().extension().string();
        if (!extensions.empty() &&
            std::find(extensions.begin(), extensions.end(), extension) == extensions.end())
            continue;
        if (auto path = packagePathOf(it->path().string())) result.push_back(*path);
    }
    std::sort(result.begin(), result.end());
    return result;
}

} // namespace kage::io
