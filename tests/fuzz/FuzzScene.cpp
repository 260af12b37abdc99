// Fuzz target: the scene and template loaders, schema and semantic checks, and instantiation,
// against the built-in registries and Base templates. Invariant: no crash, no hang, and a
// refusal always carries a located reason.

#include "runtime/engine/Engine.h"
#include "runtime/io/KageFile.h"
#include "runtime/io/Schema.h"
#include "runtime/scene/Scene.h"

#include <cstdint>
#include <cstdlib>

using namespace kage;

namespace {

struct World {
    scene::Registries registries;
    scene::TemplateLibrary templates{registries};
    io::PackageFileSystem files;
    World() {
        engine::registerBuiltinModules(registries);
        files.addRoot(io::dataRoot() + "/packages");
        core::Diagnostics ignored;
        templates.loadPackages(files, {"Base"}, ignored);
    }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static World world;
    std::string_view text(reinterpret_cast<const char*>(data), size);
    core::Diagnostics d;
    auto document = io::loadKageText(text, "fuzz.kscene", "", d);
    if (!document) {
        if (!d.hasErrors()) std::abort();
        return 0;
    }
    if (document->root.name == "scene") {
        auto description = scene::sceneFromXml(*document, d);
        if (!description) return 0;
        scene::checkScene(*description, world.templates, &world.files, d);
        scene::EntityManager entities(world.registries, world.templates);
        entities.instantiate(*description, d);
        io::writeXml(scene::sceneToXml(*description));
    } else if (document->root.name == "template") {
        if (auto t = scene::templateFromXml(*document, "Fuzz", d)) {
            scene::TemplateLibrary local(world.registries);
            local.put(*t);
            local.check(d);
            io::writeXml(scene::templateToXml(*t));
        }
    }
    return 0;
}
