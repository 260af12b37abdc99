// kage play PROJECT [--scene S] --headless [--ticks N | --seconds T] [--input F] [--seed N]
//           [--report json] [--trace FILE.csv]
// kage play PROJECT [--scene S] [--size WxH] [--frames N --screenshot PNG] [--input F] [--seed N]
//           [--report json] [--fly]

#include "runtime/app/Command.h"
#include "runtime/app/GameWindow.h"
#include "runtime/core/Text.h"
#include "runtime/engine/Engine.h"
#include "runtime/gameplay/InputScript.h"
#include "runtime/gameplay/InputSystem.h"
#include "runtime/io/File.h"

#include <charconv>
#include <iostream>
#include <optional>
#include <utility>

using namespace kage;

namespace {

const char* kUsage =
    R"(usage: kage play PROJECT [--scene S] --headless [--ticks N | --seconds T] [--input FILE.kinput]
                 [--seed N] [--report json] [--trace FILE.csv]
       kage play PROJECT [--scene S] [--size WxH] [--frames N [--screenshot PNG]]
                 [--input FILE.kinput] [--seed N] [--report json] [--fly]

Loads a project and plays a scene. PROJECT is a .kproject file or its folder; S is a scene's
package path (default: the project's start scene). The same scene, input and seed give the same
run, bit for bit (the report's `hash`).

With --headless no window opens: the engine runs its fixed steps and stops.

  --ticks N          run N fixed steps (default 60)
  --seconds T        run ceil(T x the project's fixedStepRate) steps: the fewest whose simulated
                     time reaches T (T is a decimal; 1 at 60 Hz is 60 steps, 0.01 is 1)
  --trace FILE.csv   write `tick,entity,x,y,z,state`: after each step (tick 0 is the first) one
                     row for the player (state empty) and one per agent by name

Without --headless a game window opens (OpenGL 3.3 core; under no display use `xvfb-run -a`).
Keys and the mouse go through the project's input map (its `inputMap` setting, default
Base/input/default.kinputmap: W/A/S/D walk, the mouse looks, Shift runs, Ctrl sneaks, C
crouches, Space jumps, the mouse buttons attack, E uses) to the player; Escape quits.

  --fly              a free-fly spectator camera instead: W/A/S/D/Q/E move, hold the right mouse
                     button to look, Shift goes fast; the input map gets no keys
  --size WxH         window size in pixels (default 1280x720)
  --frames N         render N frames, one fixed step each, then exit
  --screenshot PNG   with --frames: write the last frame as a PNG

Both ways:

  --input FILE.kinput  scripted input (timed actions and look directions in the input map's
                       action names) drives the player instead of the keyboard and mouse
  --seed N             the seed of the run's randomness, 0..18446744073709551615 (default 0)
  --report json        print one JSON object: project, scene, entities, primary_entities, ticks,
                       seconds (simulated), seed, components, player, agents, triggers, pickups,
                       score, ended, hash, errors

A bad project, scene, input map or input file gives file:line:col: error: lines and exit 1.
)";

/** What the command line asked for, checked before anything is loaded. */
struct PlayOptions {
    std::string project;
    std::optional<std::string> scene;
    bool headless = false;
    long long ticks = 60;
    std::optional<std::string> seconds; // decimal text, converted once the step rate is known
    std::optional<std::string> input;
    std::uint64_t seed = 0;
    bool report = false;
    std::optional<std::string> trace;
    app::GameWindowOptions window;
};

std::uint64_t parseSeed(const std::string& text) {
    std::uint64_t seed = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seed);
    if (text.empty() || error != std::errc() || end != text.data() + text.size())
        throw app::UsageError{"--seed takes a whole number 0..18446744073709551615"};
    return seed;
}

void parseWindowOptions(app::Arguments& args, PlayOptions& options) {
    auto sizeText = args.value("--size");
    auto framesText = args.value("--frames");
    auto screenshot = args.value("--screenshot");
    options.window.fly = args.flag("--fly");
    if (options.headless) {
        for (const auto& [name, given] :
             {std::pair{"--size", bool(sizeText)}, std::pair{"--frames", bool(framesText)},
              std::pair{"--screenshot", bool(screenshot)}, std::pair{"--fly", options.window.fly}})
            if (given)
                throw app::UsageError{std::string(name) +
                                      " needs the game window: leave out --headless"};
        return;
    }
    if (sizeText) {
        auto x = sizeText->find('x');
        auto w = x == std::string::npos ? std::nullopt : core::parseInteger(sizeText->substr(0, x));
        auto h =
            x == std::string::npos ? std::nullopt : core::parseInteger(sizeText->substr(x + 1));
        if (!w || !h || *w < 16 || *h < 16 || *w > 8192 || *h > 8192)
            throw app::UsageError{
                "--size takes WIDTHxHEIGHT in pixels, each 16..8192 (e.g. 1280x720)"};
        options.window.width = int(*w);
        options.window.height = int(*h);
    }
    if (framesText) {
        auto parsed = core::parseInteger(*framesText);
        if (!parsed || *parsed < 1 || *parsed > 100000000)
            throw app::UsageError{"--frames takes a whole number >= 1"};
        options.window.frames = *parsed;
    }
    if (screenshot) {
        if (!framesText)
            throw app::UsageError{"--screenshot needs --frames N (the frame to capture)"};
        options.window.screenshot = *screenshot;
    }
}

PlayOptions parseOptions(app::Arguments& args) {
    PlayOptions options;
    options.scene = args.value("--scene");
    options.headless = args.flag("--headless");
    auto ticksText = args.value("--ticks");
    options.seconds = args.value("--seconds");
    options.input = args.value("--input");
    auto seedText = args.value("--seed");
    auto report = args.value("--report");
    options.trace = args.value("--trace");
    parseWindowOptions(args, options);
    if (ticksText && options.seconds)
        throw app::UsageError{"--ticks and --seconds both say how long to play: give one"};
    if (!options.headless) {
        for (const auto& [name, given] :
             {std::pair{"--ticks", bool(ticksText)}, std::pair{"--seconds", bool(options.seconds)},
              std::pair{"--trace", bool(options.trace)}})
            if (given)
                throw app::UsageError{std::string(name) +
                                      " is for --headless; the window counts --frames"};
    }
    if (report && *report != "json") throw app::UsageError{"--report takes `json`"};
    options.report = bool(report);
    if (options.trace && options.trace->empty()) throw app::UsageError{"--trace takes a FILE.csv"};
    if (options.input && options.input->empty())
        throw app::UsageError{"--input takes a FILE.kinput"};
    if (seedText) options.seed = parseSeed(*seedText);
    if (ticksText) {
        auto parsed = core::parseInteger(*ticksText);
        if (!parsed || *parsed < 0 || *parsed > 100000000)
            throw app::UsageError{"--ticks takes a whole number >= 0"};
        options.ticks = *parsed;
    }
    if (options.seconds && !gameplay::firstTickAtOrAfter(*options.seconds, 1.0))
        throw app::UsageError{"--seconds takes a decimal number of seconds >= 0 (e.g. 1 or 2.5)"};
    std::vector<std::string> positionals = args.positionals();
    if (positionals.size() != 1) throw app::UsageError{"expected one PROJECT"};
    options.project = positionals.front();
    return options;
}

/** `--trace`: one row per tracked entity after each step, written atomically at the end. */
class Trace {
public:
    Trace() : m_text("tick,entity,x,y,z,state\n") {}

    /** Rows for the step that just ran (its tick is one less than the engine's count). */
    void record(const engine::Engine& engine) {
        long long tick = engine.ticks() - 1;
        engine::PlayerState player = engine.playerState();
        if (player.present) row(tick, player.name, player.position, "");
        for (const engine::AgentState& agent : engine.agentStates())
            row(tick, agent.name, agent.position, agent.state);
    }
    bool write(const std::string& path, core::Diagnostics& diagnostics) const {
        std::string error;
        if (io::writeFileAtomically(path, m_text, &error)) return true;
        diagnostics.error({path}, "cannot write the trace: " + error);
        return false;
    }

private:
    void row(long long tick, const std::string& name, const glm::vec3& p,
             const std::string& state) {
        m_text += std::to_string(tick) + "," + name + "," + core::formatFloat(p.x) + "," +
                  core::formatFloat(p.y) + "," + core::formatFloat(p.z) + "," + state + "\n";
    }
    std::string m_text;
};

/** Loads the project and, with --input, the script (checked against the project's input map). */
bool load(engine::Engine& engine, const PlayOptions& options, core::Diagnostics& diagnostics) {
    engine.setSeed(options.seed);
    if (!engine.loadProject(options.project, options.scene.value_or(""), diagnostics)) return false;
    if (!options.input) return true;
    gameplay::InputSystem& input = *engine.input();
    auto script = gameplay::loadInputScript(*options.input, &input.map(),
                                            engine.project().fixedStepRate, diagnostics);
    if (!script) return false;
    input.setScript(std::move(*script));
    return true;
}

int finish(const engine::Engine& engine, const PlayOptions& options, bool ok,
           const core::Diagnostics& diagnostics, const std::string& playedLine) {
    for (const core::Diagnostic& d : diagnostics.items())
        std::cerr << d.toString() << "\n";
    engine::PlayReport result = engine.report();
    for (const core::Diagnostic& d : diagnostics.items())
        if (d.severity == core::Severity::Error) result.errors.push_back(d);
    if (options.report)
        std::cout << result.toJson() << "\n";
    else if (ok)
        std::cout << playedLine << "\n";
    return ok ? app::kExitOk : app::kExitBadInput;
}

int runHeadless(const PlayOptions& options) {
    engine::Engine engine;
    core::Diagnostics diagnostics;
    bool ok = load(engine, options, diagnostics);
    std::optional<Trace> trace;
    if (options.trace) trace.emplace();
    if (ok) {
        long long ticks = options.ticks;
        if (options.seconds)
            ticks = gameplay::firstTickAtOrAfter(*options.seconds, engine.project().fixedStepRate)
                        .value_or(0);
        for (long long i = 0; i < ticks; ++i) {
            engine.step();
            if (trace) trace->record(engine);
        }
        if (trace) ok = trace->write(*options.trace, diagnostics);
    }
    engine::PlayReport result = engine.report();
    return finish(engine, options, ok, diagnostics,
                  "played " + result.scene + ": " + std::to_string(result.entities) +
                      " entities, " + std::to_string(result.ticks) + " ticks (" +
                      core::formatNumber(result.seconds) + " s)");
}

/** The windowed game: `kage play` without --headless. */
int runWindow(const PlayOptions& options) {
    engine::Engine engine;
    core::Diagnostics diagnostics;
    bool ok = load(engine, options, diagnostics);
    if (ok) {
        app::GameWindow window;
        ok = window.run(engine, options.window, diagnostics);
    }
    engine::PlayReport result = engine.report();
    std::string played = "played " + result.scene + ": " + std::to_string(result.ticks) +
                         " ticks (" + core::formatNumber(result.seconds) + " s)";
    if (!options.window.screenshot.empty()) played += ", screenshot " + options.window.screenshot;
    return finish(engine, options, ok, diagnostics, played);
}

int run(app::Arguments& args) {
    PlayOptions options = parseOptions(args);
    return options.headless ? runHeadless(options) : runWindow(options);
}

} // namespace

KAGE_COMMAND({"play", "play a project's scene in a window, or headless", kUsage, run});
