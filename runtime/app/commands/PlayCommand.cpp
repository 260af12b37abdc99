// kage play PROJECT [--scene S] --headless [--ticks N] [--report json]
// kage play PROJECT [--scene S] [--size WxH] [--frames N --screenshot PNG] [--report json]

#include "runtime/app/Command.h"
#include "runtime/app/GameWindow.h"
#include "runtime/core/Text.h"
#include "runtime/engine/Engine.h"

#include <iostream>
#include <optional>
#include <utility>

using namespace kage;

namespace {

const char* kUsage = R"(usage: kage play PROJECT [--scene S] --headless [--ticks N] [--report json]
       kage play PROJECT [--scene S] [--size WxH] [--frames N [--screenshot PNG]] [--report json]

Loads a project and plays a scene. PROJECT is a .kproject file or its folder; S is a scene's
package path (default: the project's start scene).

With --headless no window opens: the engine runs N fixed steps (default 60) and stops.

Without it a game window opens (OpenGL 3.3 core; under no display use `xvfb-run -a`) with a
free-fly camera: W/A/S/D/Q/E move, hold the right mouse button to look, Shift runs, Escape quits.
The simulation runs in fixed steps.

  --size WxH         window size in pixels (default 1280x720)
  --frames N         render N frames, one fixed step each, then exit
  --screenshot PNG   with --frames: write the last frame as a PNG
  --report json      print one JSON object: project, scene, entities, primary_entities, ticks,
                     seconds (simulated), components (count per type), errors

Only the guards' think step runs: nothing moves or collides, and there is no player input
(so no --input).
)";

/** The windowed game: `kage play` without --headless. */
int runWindow(const std::string& project, const std::optional<std::string>& scene,
              const std::optional<std::string>& sizeText,
              const std::optional<std::string>& framesText,
              const std::optional<std::string>& screenshot, bool report) {
    app::GameWindowOptions options;
    if (sizeText) {
        auto x = sizeText->find('x');
        auto w = x == std::string::npos ? std::nullopt : core::parseInteger(sizeText->substr(0, x));
        auto h =
            x == std::string::npos ? std::nullopt : core::parseInteger(sizeText->substr(x + 1));
        if (!w || !h || *w < 16 || *h < 16 || *w > 8192 || *h > 8192)
            throw app::UsageError{
                "--size takes WIDTHxHEIGHT in pixels, each 16..8192 (e.g. 1280x720)"};
        options.width = int(*w);
        options.height = int(*h);
    }
    if (framesText) {
        auto parsed = core::parseInteger(*framesText);
        if (!parsed || *parsed < 1 || *parsed > 100000000)
            throw app::UsageError{"--frames takes a whole number >= 1"};
        options.frames = *parsed;
    }
    if (screenshot) {
        if (!framesText)
            throw app::UsageError{"--screenshot needs --frames N (the frame to capture)"};
        options.screenshot = *screenshot;
    }
    engine::Engine engine;
    core::Diagnostics diagnostics;
    bool loaded = engine.loadProject(project, scene.value_or(""), diagnostics);
    for (const core::Diagnostic& d : diagnostics.items())
        std::cerr << d.toString() << "\n";
    bool played = false;
    core::Diagnostics windowDiagnostics;
    if (loaded) {
        app::GameWindow window;
        played = window.run(engine, options, windowDiagnostics);
        for (const core::Diagnostic& d : windowDiagnostics.items())
            std::cerr << d.toString() << "\n";
    }
    engine::PlayReport result = engine.report();
    for (const core::Diagnostics* list : {&diagnostics, &windowDiagnostics})
        for (const core::Diagnostic& d : list->items())
            if (d.severity == core::Severity::Error) result.errors.push_back(d);
    if (report) {
        std::cout << result.toJson() << "\n";
    } else if (played) {
        std::cout << "played " << result.scene << ": " << result.ticks << " ticks ("
                  << core::formatNumber(result.seconds) << " s)";
        if (!options.screenshot.empty()) std::cout << ", screenshot " << options.screenshot;
        std::cout << "\n";
    }
    return loaded && played ? app::kExitOk : app::kExitBadInput;
}

int run(app::Arguments& args) {
    auto scene = args.value("--scene");
    auto ticksText = args.value("--ticks");
    auto report = args.value("--report");
    bool headless = args.flag("--headless");
    auto sizeText = args.value("--size");
    auto framesText = args.value("--frames");
    auto screenshot = args.value("--screenshot");
    if (args.value("--input"))
        throw app::UsageError{
            "--input: kage play has no player input to script (the game has no character control)"};
    if (headless) {
        for (const auto& [name, given] :
             {std::pair{"--size", bool(sizeText)}, std::pair{"--frames", bool(framesText)},
              std::pair{"--screenshot", bool(screenshot)}})
            if (given)
                throw app::UsageError{std::string(name) +
                                      " needs the game window: leave out --headless"};
    } else if (ticksText) {
        throw app::UsageError{"--ticks is for --headless; the window counts --frames"};
    }
    if (report && *report != "json") throw app::UsageError{"--report takes `json`"};
    std::vector<std::string> positionals = args.positionals();
    if (positionals.size() != 1) throw app::UsageError{"expected one PROJECT"};
    long long ticks = 60;
    if (ticksText) {
        auto parsed = core::parseInteger(*ticksText);
        if (!parsed || *parsed < 0 || *parsed > 100000000)
            throw app::UsageError{"--ticks takes a whole number >= 0"};
        ticks = *parsed;
    }
    if (!headless)
        return runWindow(positionals.front(), scene, sizeText, framesText, screenshot,
                         bool(report));

    engine::Engine engine;
    core::Diagnostics diagnostics;
    bool loaded = engine.loadProject(positionals.front(), scene.value_or(""), diagnostics);
    for (const core::Diagnostic& d : diagnostics.items())
        std::cerr << d.toString() << "\n";
    if (loaded)
        for (long long i = 0; i < ticks; ++i)
            engine.step();
    engine::PlayReport result = engine.report();
    for (const core::Diagnostic& d : diagnostics.items())
        if (d.severity == core::Severity::Error) result.errors.push_back(d);
    if (report) {
        std::cout << result.toJson() << "\n";
    } else if (loaded) {
        std::cout << "played " << result.scene << ": " << result.entities << " entities, "
                  << result.ticks << " ticks (" << core::formatNumber(result.seconds) << " s)\n";
    }
    return loaded ? app::kExitOk : app::kExitBadInput;
}

} // namespace

KAGE_COMMAND({"play", "play a project's scene in a window, or headless", kUsage, run});
