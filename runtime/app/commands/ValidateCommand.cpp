// kage validate [--project P] PATH… — schema, then the semantic checks a schema cannot express.

#include "runtime/ai/Validation.h"
#include "runtime/app/Command.h"
#include "runtime/core/Text.h"
#include "runtime/engine/Engine.h"
#include "runtime/gameplay/InputMap.h"
#include "runtime/gameplay/InputScript.h"
#include "runtime/io/KageFile.h"
#include "runtime/io/Schema.h"
#include "runtime/scene/Module.h"
#include "runtime/scene/Scene.h"

#include "runtime/render/Material.h"

#include <filesystem>
#include <iostream>
#include <set>

namespace fs = std::filesystem;
using namespace kage;

namespace {

const char* kUsage = R"(usage: kage validate [--project P] [--report json] PATH...

Checks Kage files: each PATH is a file or a folder (searched recursively for .kproject,
.kpackage, .kscene, .ktemplate, .ssmap, .kmaterial, .kinputmap and .kinput files). Every file is checked against
the schema of the root element its extension names, then semantically: unknown component
types, properties, templates and parents, values of the wrong type, missing assets,
inheritance cycles, duplicate names, bad references, behaviour-table findings, and the package
rules (a manifest names its folder; dependencies exist, form no cycle, and are the only other
packages a package's files may name).

A .kproject is checked exactly as `kage play` loads it (its packages, modules, templates and
start scene), so validate refuses every project play refuses, with the same first error.

Templates and scenes are checked in the context of --project P (its packages and modules);
without it, of every package in the nearest packages/ folder above the first PATH. The action
names of a .kinput are checked against the input map of --project P; without it, against
Base/input/default.kinputmap when that package is there.

One line per finding on stderr: file:line:col: error: message (or warning/note).
Exit status: 0 no errors (warnings allowed), 1 errors, 2 bad usage.
)";

std::string canonicalOf(const std::string& path) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
    return p.string();
}

struct Context {
    io::Project project;
    io::PackageFileSystem files;
    scene::Registries registries;
    std::unique_ptr<scene::TemplateLibrary> templates;
    core::Diagnostics
        diagnostics; // from loading the context; only findings in checked files are shown
};

void buildContext(Context& context, const std::optional<std::string>& project,
                  const std::string& firstPath) {
    context.templates = std::make_unique<scene::TemplateLibrary>(context.registries);
    if (project) {
        engine::loadProjectContext(*project, context.project, context.registries,
                                   *context.templates, context.diagnostics);
        context.files = context.project.fileSystem();
        return;
    }
    std::error_code ec;
    fs::path start =
        fs::is_directory(firstPath, ec) ? fs::path(firstPath) : fs::path(firstPath).parent_path();
    if (start.empty()) start = ".";
    std::string packages = io::findPackagesFolder(start.string());
    if (!packages.empty()) context.files.addRoot(packages);
    io::declarePackages(context.files, context.diagnostics);
    engine::registerBuiltinModules(context.registries);
    scene::loadAllModules(context.registries, context.diagnostics);
    context.templates->loadPackages(context.files, context.files.packages(), context.diagnostics);
}

/** The root element a file's extension promises (<scene> for .kscene), or "" for any. */
std::string rootForExtension(const std::string& file) {
    std::string extension = fs::path(file).extension().string();
    for (const char* root :
         {"project", "package", "scene", "template", "SSMap", "material", "inputmap", "input"})
        if (!extension.empty() && io::extensionForRoot(root) == extension) return root;
    return "";
}

/** The input map a .kinput's action names are checked against: --project's, else Base's default
 *  map when the context holds it, else none (names go unchecked). */
std::optional<gameplay::InputMap> contextInputMap(const Context& context, bool hasProject) {
    core::Diagnostics ignored; // a broken project map is reported with the project
    if (hasProject) return gameplay::loadProjectInputMap(context.project, context.files, ignored);
    auto file = context.files.tryResolve(gameplay::kDefaultInputMap);
    if (!file || !context.files.exists(gameplay::kDefaultInputMap)) return std::nullopt;
    return gameplay::loadInputMap(*file, ignored);
}

/**
 * A project is checked by loading it the way `kage play` does (engine::checkProject), in a
 * context of its own, so validate refuses what play refuses with the same first error.
 */
void checkProjectFile(const std::string& file, core::Diagnostics& diagnostics) {
    engine::checkProject(file, "", diagnostics);
}

/** A package manifest on its own: name, dependencies (cycles are found with the context). */
void checkPackageFile(const std::string& canonical, const io::PackageFileSystem& files,
                      core::Diagnostics& diagnostics) {
    std::string package = fs::path(canonical).parent_path().filename().string();
    if (files.packagePathOf(canonical) == package + "/package.kpackage")
        io::loadPackageManifest(files, package, {}, diagnostics);
}

int run(app::Arguments& args) {
    auto project = args.value("--project");
    auto report = args.value("--report");
    if (report && *report != "json") throw app::UsageError{"--report takes `json`"};
    std::vector<std::string> paths = args.positionals();
    if (paths.empty()) throw app::UsageError{"no PATH given"};

    // Expand folders; keep the user's spelling of each path for messages.
    core::Diagnostics diagnostics;
    std::vector<std::string> files;
    for (const std::string& file : app::expandPaths(paths, io::isKageFile)) {
        std::error_code ec;
        if (fs::exists(file, ec))
            files.push_back(file);
        else
            diagnostics.error({file, 1, 1}, "no such file or folder");
    }

    Context context;
    buildContext(context, project, paths.front());
    std::map<std::string, std::string> display; // canonical → as the user wrote it
    for (const std::string& f : files)
        display[canonicalOf(f)] = f;
    if (project) diagnostics.append(context.diagnostics); // a broken project is always worth saying

    std::vector<const scene::SceneDescription*> scenes;
    std::vector<std::unique_ptr<scene::SceneDescription>> sceneStore;
    std::optional<gameplay::InputMap> inputMap; // read at the first .kinput
    bool inputMapRead = false;
    for (const std::string& file : files) {
        core::Diagnostics local;
        std::string canonical = canonicalOf(file);
        auto document = io::loadKageFile(canonical, rootForExtension(canonical), local);
        if (document) {
            const std::string& root = document->root.name;
            if (root == "project") {
                local = {};
                checkProjectFile(canonical, local);
            } else if (root == "package") {
                checkPackageFile(canonical, context.files, local);
            } else if (root == "template") {
                auto packagePath = context.files.packagePathOf(canonical);
                std::string package =
                    packagePath ? io::PackageFileSystem::packageOf(*packagePath) : "Local";
                if (auto t = scene::templateFromXml(*document, package, local)) {
                    const scene::EntityTemplate* existing = context.templates->find(t->name);
                    if (existing && canonicalOf(existing->file) != canonical)
                        local.error(t->where, "template `" + t->name + "` is also defined in " +
                                                  existing->file);
                    else
                        context.templates->put(std::move(*t));
                }
            } else if (root == "scene") {
                if (auto s = scene::sceneFromXml(*document, local)) {
                    sceneStore.push_back(std::make_unique<scene::SceneDescription>(std::move(*s)));
                    scenes.push_back(sceneStore.back().get());
                }
            } else if (root == "material") {
                // Resolution, texture files, aliases the shaders sample; located by package path,
                // reported under the file's name as given (schema findings repeat: shown once).
                if (auto packagePath = context.files.packagePathOf(canonical)) {
                    core::Diagnostics material;
                    render::checkMaterial(context.files, *packagePath, material);
                    for (core::Diagnostic d : material.items()) {
                        if (d.location.file == *packagePath) d.location.file = canonical;
                        local.add(d);
                    }
                }
            } else if (root == "inputmap") {
                gameplay::inputMapFromXml(*document, local);
            } else if (root == "input") {
                if (!inputMapRead) inputMap = contextInputMap(context, bool(project));
                inputMapRead = true;
                gameplay::inputScriptFromXml(*document, inputMap ? &*inputMap : nullptr,
                                             project ? context.project.fixedStepRate : 60.0, local);
            } else if (root == "SSMap") {
                local = {};
                ai::checkTableFile(canonical, local);
            }
        }
        diagnostics.append(local);
    }
    // Semantic checks that need every file: template inheritance and values, then scenes.
    core::Diagnostics semantic;
    context.templates->check(semantic, &context.files);
    for (const scene::SceneDescription* s : scenes)
        scene::checkScene(*s, *context.templates, &context.files, semantic);
    semantic.append(context.diagnostics);

    // Report each finding once, with the file named as the user named it.
    core::Diagnostics shown;
    std::set<std::string> seen;
    auto show = [&](core::Diagnostic d, bool onlyCheckedFiles) {
        std::string canonical = d.location.file.empty() ? "" : canonicalOf(d.location.file);
        auto it = display.find(canonical);
        if (onlyCheckedFiles && it == display.end()) return;
        if (it != display.end()) d.location.file = it->second;
        if (seen.insert(d.toString()).second) shown.add(d);
    };
    for (const core::Diagnostic& d : diagnostics.items())
        show(d, false);
    for (const core::Diagnostic& d : semantic.items())
        show(d, true);

    for (const core::Diagnostic& d : shown.items())
        std::cerr << d.toString() << "\n";
    if (report) {
        std::cout << "{\"files\":" << files.size() << ",\"errors\":" << shown.errorCount()
                  << ",\"warnings\":" << shown.warningCount() << ",\"findings\":[";
        bool first = true;
        for (const core::Diagnostic& d : shown.items()) {
            std::cout << (first ? "" : ",") << "{\"file\":" << core::jsonQuote(d.location.file)
                      << ",\"line\":" << d.location.line << ",\"column\":" << d.location.column
                      << ",\"severity\":\"" << core::severityName(d.severity)
                      << "\",\"message\":" << core::jsonQuote(d.message) << "}";
            first = false;
        }
        std::cout << "]}\n";
    }
    return shown.hasErrors() ? app::kExitBadInput : app::kExitOk;
}

} // namespace

KAGE_COMMAND({"validate", "check files against their schema and semantics", kUsage, run});
