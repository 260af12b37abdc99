// kage play PROJECT [--scene S] --headless [--ticks N] [--report json]

#include "runtime/app/Command.h"
#include "runtime/core/Text.h"
#include "runtime/engine/Engine.h"

#include <iostream>

using namespace kage;

namespace {

const char* kUsage = R"(usage: kage play PROJECT [--scene S] --headless [--ticks N] [--report json]

Loads a project and plays a scene. PROJECT is a .kproject file or its folder; S is a scene's
package path (default: the project's start scene). With --headless no window opens: the
engine runs N fixed steps (default 60) and stops.

  --report json   print one JSON object: project, scene, entities, primary_entities, ticks,
                  seconds (simulated), components (count per type), errors

The game window (--size, --frames, --screenshot, --input) arrives with the renderer; until
then --headless is required.
)";

int run(app::Arguments& args) {
    auto scene = args.value("--scene");
    auto ticksText = args.value("--ticks");
    auto report = args.value("--report");
    bool headless = args.flag("--headless");
    for (const char* later : {"--size", "--frames", "--screenshot", "--input"}) {
        if (args.value(later)) throw app::UsageError{std::string(later) + " needs the game window, which is not built yet"};
    }
    if (report && *report != "json") throw app::UsageError{"--report takes `json`"};
    std::vector<std::string> positionals = args.positionals();
    if (positionals.size() != 1) throw app::UsageError{"expected one PROJECT"};
    if (!headless) throw app::UsageError{"the game window is not built yet: use --headless"};
    long long ticks = 60;
    if (ticksText) {
        auto parsed = core::parseInteger(*ticksText);
        if (!parsed || *parsed < 0 || *parsed > 100000000) throw app::UsageError{"--ticks takes a whole number >= 0"};
        ticks = *parsed;
    }

    engine::Engine engine;
    core::Diagnostics diagnostics;
    bool loaded = engine.loadProject(positionals.front(), scene.value_or(""), diagnostics);
    for (const core::Diagnostic& d : diagnostics.items()) std::cerr << d.toString() << "\n";
    if (loaded)
        for (long long i = 0; i < ticks; ++i) engine.step();
    engine::PlayReport result = engine.report();
    for (const core::Diagnostic& d : diagnostics.items())
        if (d.severity == core::Severity::Error) result.errors.push_back(d);
    if (report) {
        std::cout << result.toJson() << "\n";
    } else if (loaded) {
        std::cout << "played " << result.scene << ": " << result.entities << " entities, " << result.ticks
                  << " ticks (" << core::formatNumber(result.seconds) << " s)\n";
    }
    return loaded ? app::kExitOk : app::kExitBadInput;
}

} // namespace

KAGE_COMMAND({"play", "play a project's scene (headless for now)", kUsage, run});
