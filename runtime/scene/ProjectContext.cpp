#include "runtime/scene/ProjectContext.h"

namespace kage::scene {

bool loadProjectContext(const std::string& project, ModuleRegisterFunction registerModules,
                        io::Project& out, Registries& registries, TemplateLibrary& templates,
                        core::Diagnostics& diagnostics) {
    std::string error;
    auto file = io::findProjectFile(project, &error);
    if (!file) {
        diagnostics.error({project, 1, 1}, error);
        return false;
    }
    auto loaded = io::loadProject(*file, diagnostics);
    if (!loaded) return false;
    out = std::move(*loaded);
    if (registerModules) registerModules(registries);
    int before = diagnostics.errorCount();
    for (std::size_t i = 0; i < out.modules.size(); ++i)
        loadModule(registries, out.modules[i], diagnostics,
                   i < out.moduleLocations.size() ? out.moduleLocations[i]
                                                  : core::SourceLocation{out.file, 1, 1});
    io::PackageFileSystem files = out.fileSystem();
    templates.loadPackages(files, out.packages, diagnostics);
    templates.check(diagnostics, &files);
    return diagnostics.errorCount() == before;
}

std::optional<SceneDescription>
checkProject(const std::string& project, const std::string& scenePath,
             ModuleRegisterFunction registerModules, io::Project& out, Registries& registries,
             TemplateLibrary& templates, core::Diagnostics& diagnostics) {
    if (!loadProjectContext(project, registerModules, out, registries, templates, diagnostics))
        return std::nullopt;
    io::PackageFileSystem files = out.fileSystem();
    std::string path = scenePath.empty() ? out.startScene : scenePath;
    core::SourceLocation where =
        scenePath.empty() ? out.startSceneWhere : core::SourceLocation{out.file, 1, 1};
    std::string error;
    auto file = files.tryResolve(path, &error);
    if (!file) {
        diagnostics.error(where, error);
        return std::nullopt;
    }
    int before = diagnostics.errorCount();
    auto scene = loadScene(*file, diagnostics);
    if (!scene) return std::nullopt;
    scene->path = path;
    checkScene(*scene, templates, &files, diagnostics);
    if (diagnostics.errorCount() > before) return std::nullopt;
    return scene;
}

} // namespace kage::scene
