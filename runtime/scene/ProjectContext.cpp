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
    for (const std::string& module : out.modules)
        loadModule(registries, module, diagnostics, {out.file, 1, 1});
    int before = diagnostics.errorCount();
    templates.loadPackages(out.fileSystem(), out.packages, diagnostics);
    templates.check(diagnostics);
    return diagnostics.errorCount() == before && !diagnostics.hasErrors();
}

} // namespace kage::scene
