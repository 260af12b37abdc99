#include "runtime/io/Project.h"

#include "runtime/core/Text.h"
#include "runtime/io/KageFile.h"
#include "runtime/io/Schema.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

namespace kage::io {

namespace fs = std::filesystem;

PackageFileSystem Project::fileSystem() const {
    PackageFileSystem files;
    std::string tree = findPackagesFolder(folder);
    if (!tree.empty()) files.addRoot(tree);
    for (const std::string& extra : packageFolders)
        files.addRoot(extra);
    for (const PackageManifest& manifest : manifests)
        files.declareDependencies(manifest.name, manifest.dependencies);
    return files;
}

std::optional<std::string> Project::setting(const std::string& key) const {
    for (const auto& [k, v] : settings)
        if (k == key) return v;
    return std::nullopt;
}

std::string findPackagesFolder(const std::string& folder) {
    std::error_code ec;
    fs::path at = fs::weakly_canonical(fs::absolute(folder, ec), ec);
    for (int i = 0; i < 16 && !at.empty(); ++i) {
        if (fs::is_directory(at / "packages", ec)) return (at / "packages").string();
        if (at == at.parent_path()) break;
        at = at.parent_path();
    }
    fs::path root = fs::path(dataRoot()) / "packages";
    return fs::is_directory(root, ec) ? root.string() : std::string();
}

std::optional<std::string> findProjectFile(const std::string& fileOrFolder, std::string* error) {
    std::error_code ec;
    fs::path path(fileOrFolder);
    if (fs::is_regular_file(path, ec)) return path.string();
    if (!fs::is_directory(path, ec)) {
        if (error) *error = "no such project file or folder";
        return std::nullopt;
    }
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(path, ec))
        if (entry.path().extension() == ".kproject") found.push_back(entry.path());
    if (found.size() != 1) {
        if (error)
            *error = found.empty() ? "the folder holds no .kproject file"
                                   : "the folder holds several .kproject files";
        return std::nullopt;
    }
    return found.front().string();
}

namespace {

std::string manifestFile(const std::string& folder) {
    return (fs::path(folder) / "package.kpackage").string();
}

/** The first token of a setting's value that reads as a number but is not a finite one. */
std::optional<std::string> nonFiniteNumber(const std::string& value) {
    for (std::string_view token : core::splitTokens(value, " \t\r\n,")) {
        std::string text(token);
        char* end = nullptr;
        double number = std::strtod(text.c_str(), &end);
        if (end == text.c_str() + text.size() && !text.empty() && !std::isfinite(number))
            return text;
    }
    return std::nullopt;
}

/** Project-level rules on its packages: each manifest valid, dependencies listed, no cycle. */
void checkProjectPackages(Project& project, const PackageFileSystem& files,
                          core::Diagnostics& diagnostics) {
    for (std::size_t i = 0; i < project.packages.size(); ++i) {
        const std::string& name = project.packages[i];
        if (!files.packageFolder(name)) continue; // reported as unknown
        if (std::find(project.packages.begin(), project.packages.begin() + long(i), name) !=
            project.packages.begin() + long(i))
            continue; // reported as listed twice
        auto manifest = loadPackageManifest(files, name, project.packageLocations[i], diagnostics);
        if (!manifest) continue;
        for (const std::string& dependency : manifest->dependencies)
            if (std::find(project.packages.begin(), project.packages.end(), dependency) ==
                    project.packages.end() &&
                files.packageFolder(dependency))
                diagnostics.error(project.packageLocations[i],
                                  "package `" + name + "` depends on `" + dependency +
                                      "`, which the project does not list (add <package name=\"" +
                                      dependency + "\"/>)");
        project.manifests.push_back(std::move(*manifest));
    }
    checkDependencyCycles(project.manifests, diagnostics);
}

} // namespace

std::optional<PackageManifest> loadPackageManifest(const PackageFileSystem& files,
                                                   const std::string& package,
                                                   const core::SourceLocation& where,
                                                   core::Diagnostics& diagnostics) {
    auto folder = files.packageFolder(package);
    if (!folder) {
        diagnostics.error(where, "unknown package `" + package + "`" +
                                     core::didYouMean(package, files.packages()));
        return std::nullopt;
    }
    PackageManifest manifest;
    manifest.name = package;
    manifest.file = manifestFile(*folder);
    std::error_code ec;
    if (!fs::is_regular_file(manifest.file, ec)) {
        core::SourceLocation at = where.file.empty() ? core::SourceLocation{*folder, 1, 1} : where;
        diagnostics.error(at, "package `" + package + "` has no manifest (" + package +
                                  "/package.kpackage)");
        return std::nullopt;
    }
    int before = diagnostics.errorCount();
    auto document = loadKageFile(manifest.file, "package", diagnostics);
    if (!document) return std::nullopt;
    const XmlElement& root = document->root;
    if (const XmlAttribute* name = root.attribute("name"); name && name->value != package)
        diagnostics.error(document->locate(*name), "the manifest names package `" + name->value +
                                                       "`, but its folder is `" + package +
                                                       "` (a package is named by its folder)");
    for (const XmlElement* dependency : root.childrenNamed("dependency")) {
        const XmlAttribute* name = dependency->attribute("name");
        if (!name) continue; // the schema requires it
        core::SourceLocation at = document->locate(*name);
        if (name->value == package)
            diagnostics.error(at, "package `" + package + "` depends on itself");
        else if (!files.packageFolder(name->value))
            diagnostics.error(at, "unknown package `" + name->value + "`" +
                                      core::didYouMean(name->value, files.packages()));
        manifest.dependencies.push_back(name->value);
        manifest.dependencyLocations.push_back(at);
    }
    if (diagnostics.errorCount() > before) return std::nullopt;
    return manifest;
}

void checkDependencyCycles(const std::vector<PackageManifest>& manifests,
                           core::Diagnostics& diagnostics) {
    std::map<std::string, const PackageManifest*> byName;
    for (const PackageManifest& m : manifests)
        byName.emplace(m.name, &m);
    enum class Mark { New, Open, Done };
    std::map<std::string, Mark> marks;
    std::vector<std::string> path;
    // Depth first: an edge to a package still open closes a cycle, reported at that edge.
    auto visit = [&](auto& self, const PackageManifest& m) -> void {
        marks[m.name] = Mark::Open;
        path.push_back(m.name);
        for (std::size_t i = 0; i < m.dependencies.size(); ++i) {
            auto next = byName.find(m.dependencies[i]);
            if (next == byName.end()) continue;
            Mark mark = marks[next->first];
            if (mark == Mark::Open) {
                std::string cycle;
                auto from = std::find(path.begin(), path.end(), next->first);
                for (auto it = from; it != path.end(); ++it)
                    cycle += *it + " → ";
                diagnostics.error(m.dependencyLocations[i],
                                  "package dependency cycle: " + cycle + next->first);
            } else if (mark == Mark::New) {
                self(self, *next->second);
            }
        }
        path.pop_back();
        marks[m.name] = Mark::Done;
    };
    for (const PackageManifest& m : manifests)
        if (marks[m.name] == Mark::New) visit(visit, m);
}

void declarePackages(PackageFileSystem& files, core::Diagnostics& diagnostics) {
    std::vector<PackageManifest> manifests;
    for (const std::string& package : files.packages()) {
        std::error_code ec;
        auto folder = files.packageFolder(package);
        if (!folder || !fs::is_regular_file(manifestFile(*folder), ec)) continue;
        if (auto manifest = loadPackageManifest(files, package, {}, diagnostics))
            manifests.push_back(std::move(*manifest));
    }
    checkDependencyCycles(manifests, diagnostics);
    for (const PackageManifest& m : manifests)
        files.declareDependencies(m.name, m.dependencies);
}

std::optional<Project> loadProject(const std::string& file, core::Diagnostics& diagnostics) {
    auto document = loadKageFile(file, "project", diagnostics);
    if (!document) return std::nullopt;
    const XmlElement& root = document->root;
    Project project;
    std::error_code ec;
    project.file = fs::absolute(file, ec).string();
    project.folder = fs::path(project.file).parent_path().string();
    project.name = root.get("name", "");
    project.startScene = root.get("startScene", "");
    int before = diagnostics.errorCount();
    if (const XmlAttribute* rate = root.attribute("fixedStepRate")) {
        auto value = core::parseDouble(rate->value);
        if (!value || !std::isfinite(*value) || *value < 1 || *value > 1000)
            diagnostics.error(document->locate(*rate),
                              "fixedStepRate must be a number from 1 to 1000 (steps per second)");
        else
            project.fixedStepRate = *value;
    }
    auto nameAt = [&](const XmlElement& element, const char* attribute) {
        const XmlAttribute* a = element.attribute(attribute);
        return a ? document->locate(*a) : document->locate(element);
    };
    for (const XmlElement& child : root.children) {
        if (child.isComment) continue;
        if (child.name == "package") {
            std::string name = child.get("name", "");
            auto first = std::find(project.packages.begin(), project.packages.end(), name);
            if (first != project.packages.end())
                diagnostics.error(
                    nameAt(child, "name"),
                    "package `" + name + "` is listed twice (first on line " +
                        std::to_string(
                            project.packageLocations[std::size_t(first - project.packages.begin())]
                                .line) +
                        ")");
            project.packages.push_back(name);
            project.packageLocations.push_back(nameAt(child, "name"));
        } else if (child.name == "packageFolder") {
            project.packageFolders.push_back(
                (fs::path(project.folder) / child.get("path", "")).lexically_normal().string());
        } else if (child.name == "module") {
            project.modules.push_back(child.get("name", ""));
            project.moduleLocations.push_back(nameAt(child, "name"));
        } else if (child.name == "setting") {
            std::string name = child.get("name", ""), value = child.get("value", "");
            if (auto bad = nonFiniteNumber(value))
                diagnostics.error(nameAt(child, "value"),
                                  "setting `" + name + "`: `" + *bad + "` is not a finite number");
            project.settings.emplace_back(name, value);
        }
    }
    PackageFileSystem files = project.fileSystem();
    for (std::size_t i = 0; i < project.packages.size(); ++i)
        if (!files.packageFolder(project.packages[i]))
            diagnostics.error(project.packageLocations[i],
                              "unknown package `" + project.packages[i] + "`" +
                                  core::didYouMean(project.packages[i], files.packages()));
    checkProjectPackages(project, files, diagnostics);
    if (const XmlAttribute* start = root.attribute("startScene")) {
        project.startSceneWhere = document->locate(*start);
        std::string error;
        std::string extension = fs::path(start->value).extension().string();
        auto scene = files.tryResolve(start->value, &error);
        if (!scene)
            diagnostics.error(project.startSceneWhere, error);
        else if (extension == ".ktemplate")
            diagnostics.error(project.startSceneWhere,
                              "start scene `" + start->value + "` is a template, not a scene");
        else if (extension != ".kscene")
            diagnostics.error(project.startSceneWhere,
                              "start scene `" + start->value + "` is not a scene (.kscene) file");
        else if (!fs::is_regular_file(*scene, ec))
            diagnostics.error(project.startSceneWhere,
                              "start scene `" + start->value + "` does not exist");
    }
    if (diagnostics.errorCount() > before) return std::nullopt;
    return project;
}

} // namespace kage::io
