#include "runtime/io/Project.h"

#include "runtime/core/Text.h"
#include "runtime/io/KageFile.h"
#include "runtime/io/Schema.h"

#include <filesystem>

namespace kage::io {

namespace fs = std::filesystem;

PackageFileSystem Project::fileSystem() const {
    PackageFileSystem files;
    std::string tree = findPackagesFolder(folder);
    if (!tree.empty()) files.addRoot(tree);
    for (const std::string& extra : packageFolders)
        files.addRoot(extra);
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
    if (const XmlAttribute* rate = root.attribute("fixedStepRate")) {
        auto value = core::parseDouble(rate->value);
        if (!value || *value < 1 || *value > 1000)
            diagnostics.error(document->locate(*rate),
                              "fixedStepRate must be a number from 1 to 1000 (steps per second)");
        else
            project.fixedStepRate = *value;
    }
    for (const XmlElement& child : root.children) {
        if (child.isComment) continue;
        if (child.name == "package")
            project.packages.push_back(child.get("name", ""));
        else if (child.name == "packageFolder")
            project.packageFolders.push_back(
                (fs::path(project.folder) / child.get("path", "")).lexically_normal().string());
        else if (child.name == "module")
            project.modules.push_back(child.get("name", ""));
        else if (child.name == "setting")
            project.settings.emplace_back(child.get("name", ""), child.get("value", ""));
    }
    PackageFileSystem files = project.fileSystem();
    for (const XmlElement* child : root.childrenNamed("package")) {
        std::string name = child->get("name", "");
        if (!files.packageFolder(name))
            diagnostics.error(document->locate(*child->attribute("name")),
                              "unknown package `" + name + "`" +
                                  core::didYouMean(name, files.packages()));
    }
    if (const XmlAttribute* start = root.attribute("startScene")) {
        std::string error;
        auto scene = files.tryResolve(start->value, &error);
        if (!scene)
            diagnostics.error(document->locate(*start), error);
        else if (!fs::is_regular_file(*scene, ec))
            diagnostics.error(document->locate(*start),
                              "start scene `" + start->value + "` does not exist");
    }
    if (diagnostics.hasErrors()) return std::nullopt;
    return project;
}

} // namespace kage::io
