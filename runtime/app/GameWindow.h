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
    bool fly = false;       // the free-fly spectator camera instead of playing (`--fly`)
};

/**
 * The standalone game window of `kage play`: a GLFW window with an OpenGL 3.3 core context and
 * the runtime renderer drawing the engine's scene. Each frame, in this order: events are polled;
 * the keys and mouse buttons the input map binds, and the mouse motion, go to the engine's
 * input system (gameplay::InputSystem, which ignores them while a script plays); the engine
 * advances; the camera is placed; the frame is drawn. Escape quits.
 *
 * With `fly` the window is a spectator instead: a free-fly camera (W/A/S/D/Q/E move, the mouse
 * looks while the right button is held, Shift goes fast) and the input map gets no keys. The
 * camera starts at the scene's active Camera entity if there is one, else above the player start
 * looking at the scene's centre.
 *
 * The simulation advances in the engine's fixed steps; with `frames` set each frame advances
 * exactly one fixed step, so a screenshot after N frames is reproducible.
 */
class GameWindow {
public:
    /** Runs until the window closes or the frames are done. False (with reasons) when no window or
     * GL 3.3 context can be made. */
    bool run(engine::Engine& engine, const GameWindowOptions& options,
             core::Diagnostics& diagnostics);
};

} // namespace kage::app
