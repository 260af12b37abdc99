#pragma once

#include "runtime/core/Error.h"

#include <string>

namespace kage::engine {
class Engine;
}

namespace kage::app {

/** How `kage play` opens its window. */
struct GameWindowOptions {
    int width = 1280;
    int height = 720;
    long long frames = -1;  // > 0: render this many frames, then stop
    std::string screenshot; // with frames: write the last frame here as PNG
};

/**
 * The standalone game window of `kage play`: a GLFW window with an OpenGL 3.3 core context,
 * the runtime renderer drawing the engine's scene, and a free-fly camera until character
 * control exists (W/A/S/D/Q/E move, the mouse looks while the right button is held, Shift runs,
 * Escape quits). The simulation advances in the engine's fixed steps; with `frames` set each
 * frame advances exactly one fixed step, so a screenshot after N frames is reproducible.
 * The camera starts at the scene's active Camera entity if there is one, else above the
 * player start looking at the scene's centre.
 */
class GameWindow {
public:
    /** Runs until the window closes or the frames are done. False (with reasons) when no window or
     * GL 3.3 context can be made. */
    bool run(engine::Engine& engine, const GameWindowOptions& options,
             core::Diagnostics& diagnostics);
};

} // namespace kage::app
