// The Reference package's example module: a property type and a component type added at run
// time. A project lists it with <module name="ReferenceExample"/>; `kage` loads
// libkage_module_ReferenceExample.so from the build's modules/ folder (or $KAGE_MODULE_PATH).

#include "runtime/core/Text.h"
#include "runtime/scene/Entity.h"
#include "runtime/scene/Registry.h"

#include <cmath>

using namespace kage;

namespace {

/** "angle": degrees in files and the console, kept as a number. Shows a module's own property type.
 */
scene::PropertyType angleType() {
    scene::PropertyType type;
    type.name = "angle";
    type.kind = core::PropertyKind::Float;
    type.doc = "an angle in degrees, written with or without a trailing `deg`";
    type.parse = [](std::string_view text,
                    std::string* error) -> std::optional<core::PropertyValue> {
        std::string_view t = core::trim(text);
        if (t.size() > 3 && t.substr(t.size() - 3) == "deg")
            t = core::trim(t.substr(0, t.size() - 3));
        auto value = core::parseDouble(t);
        if (!value || !std::isfinite(*value)) {
            if (error) *error = "`" + std::string(text) + "` is not an angle in degrees";
            return std::nullopt;
        }
        return core::PropertyValue(std::fmod(*value, 360.0));
    };
    type.format = [](const core::PropertyValue& value) {
        return core::formatNumber(std::get<double>(value));
    };
    return type;
}

} // namespace

extern "C" __attribute__((visibility("default"))) void
kageRegisterModule(scene::Registries& registries) {
    registries.propertyTypes.add(angleType());
    registries
        .component("Lantern",
                   "A paper lantern that flickers (the red lanterns of the demo). Example of a "
                   "component type registered by a module loaded at start.")
        .module("ReferenceExample")
        .property("flickerRate", "float", "2", "Flickers per second.")
        .range(0, 60)
        .property("swing", "angle", "5", "How far the lantern swings, in degrees.")
        .command(
            "Gust", {{"strength", "float"}}, "A gust of wind: the lantern swings further.",
            [](scene::Component& lantern, const std::vector<core::PropertyValue>& args) {
                double swing = lantern.value<double>("swing") + 10.0 * std::get<double>(args.at(0));
                lantern.set("swing", std::fmod(swing, 360.0));
                return scene::CommandResult::success(core::formatNumber(std::fmod(swing, 360.0)));
            })
        .done();
}
