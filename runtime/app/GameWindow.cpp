#include "runtime/app/GameWindow.h"

#include "runtime/engine/Engine.h"
#include "runtime/engine/View.h"
#include "runtime/gameplay/InputSystem.h"
#include "runtime/gameplay/Keys.h"
#include "runtime/render/Components.h"
#include "runtime/scene/Entity.h"

#include <epoxy/gl.h>
// GLFW after epoxy, and without its own GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace kage::app {

// The input map names keys by GLFW's tokens and stores GLFW's codes (runtime/gameplay/Keys.h),
// so the window hands codes over unchanged; these samples from each range keep the table honest.
static_assert(gameplay::keyCode("Space") == GLFW_KEY_SPACE &&
              gameplay::keyCode("0") == GLFW_KEY_0 && gameplay::keyCode("W") == GLFW_KEY_W &&
              gameplay::keyCode("GraveAccent") == GLFW_KEY_GRAVE_ACCENT &&
              gameplay::keyCode("World2") == GLFW_KEY_WORLD_2 &&
              gameplay::keyCode("Escape") == GLFW_KEY_ESCAPE &&
              gameplay::keyCode("PageDown") == GLFW_KEY_PAGE_DOWN &&
              gameplay::keyCode("PrintScreen") == GLFW_KEY_PRINT_SCREEN &&
              gameplay::keyCode("F25") == GLFW_KEY_F25 &&
              gameplay::keyCode("Kp0") == GLFW_KEY_KP_0 &&
              gameplay::keyCode("KpEqual") == GLFW_KEY_KP_EQUAL &&
              gameplay::keyCode("LeftShift") == GLFW_KEY_LEFT_SHIFT &&
              gameplay::keyCode("RightControl") == GLFW_KEY_RIGHT_CONTROL &&
              gameplay::keyCode("Menu") == GLFW_KEY_MENU);
static_assert(gameplay::mouseButtonCode("left") == GLFW_MOUSE_BUTTON_LEFT &&
              gameplay::mouseButtonCode("right") == GLFW_MOUSE_BUTTON_RIGHT &&
              gameplay::mouseButtonCode("middle") == GLFW_MOUSE_BUTTON_MIDDLE &&
              gameplay::mouseButtonCode("button8") == GLFW_MOUSE_BUTTON_8);

namespace {

/** The free-fly camera: a position and yaw/pitch in radians. */
struct FreeFly {
    glm::vec3 position{0, 12, 24};
    float yaw = 0; // 0 looks along -z
    float pitch = -0.45f;

    glm::vec3 forward() const {
        return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
    }
    void lookAt(glm::vec3 target) {
        glm::vec3 d = glm::normalize(target - position);
        pitch = std::asin(std::clamp(d.y, -1.0f, 1.0f));
        yaw = std::atan2(d.x, -d.z);
    }
};

template <class T> const T* property(const scene::Component& c, const char* name) {
    int index = c.type().propertyIndex(name);
    return index < 0 ? nullptr : std::get_if<T>(&c.get(index));
}

/** The first active Camera entity of the scene (with its lens), else a view from above the player
 * start. */
void startCamera(engine::Engine& engine, FreeFly& fly, render::Camera& lens) {
    glm::vec3 centre(0), start(0, 0, 15);
    std::vector<glm::vec3> meshes;
    bool hasStart = false;
    int count = 0;
    for (scene::Entity* e : engine.entities().entities()) {
        const scene::Component* t = e->componentOfType("Transform");
        const glm::vec3* p = t ? property<glm::vec3>(*t, "position") : nullptr;
        if (!p) continue;
        if (e->componentOfType("Mesh")) {
            centre += *p;
            meshes.push_back(*p);
            ++count;
        }
        if (e->componentOfType("PlayerStart")) {
            start = *p;
            hasStart = true;
        }
        if (const auto* c = e->find<render::CameraComponent>(); c && c->active) {
            fly.position = *p;
            if (const glm::quat* q = property<glm::quat>(*t, "rotation")) {
                glm::vec3 f = *q * glm::vec3(0, 0, -1);
                fly.lookAt(*p + f);
            }
            lens.fieldOfView = c->fieldOfView;
            lens.nearPlane = c->nearPlane;
            lens.farPlane = c->farPlane;
            return;
        }
    }
    if (count) centre /= float(count);
    if (hasStart) {
        fly.position = start + glm::vec3(0, 10, 12);
    } else {
        // No player start: frame every mesh from the front and above.
        float extent = 0;
        for (const glm::vec3& p : meshes)
            extent = std::max(extent, glm::distance(p, centre));
        fly.position =
            centre + glm::normalize(glm::vec3(0, 0.55f, 1)) * std::max(4.0f, (extent + 1) * 2.2f);
    }
    fly.lookAt(centre);
}

/** The free-fly spectator (--fly): the right button held looks, W/A/S/D/Q/E move. */
void flyFrame(GLFWwindow* window, FreeFly& fly, double dt, double dx, double dy) {
    if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS) {
        fly.yaw += float(dx) * 0.004f;
        fly.pitch = std::clamp(fly.pitch - float(dy) * 0.004f, -1.55f, 1.55f);
    }
    glm::vec3 f = fly.forward(), right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
    float speed = float(dt) * (glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ? 20.f : 6.f);
    auto key = [&](int k) { return glfwGetKey(window, k) == GLFW_PRESS ? 1.f : 0.f; };
    fly.position += speed * (f * (key(GLFW_KEY_W) - key(GLFW_KEY_S)) +
                             right * (key(GLFW_KEY_D) - key(GLFW_KEY_A)) +
                             glm::vec3(0, 1, 0) * (key(GLFW_KEY_E) - key(GLFW_KEY_Q)));
}

/** Playing: the state of every key and button the input map binds, and the mouse motion, to the
 *  input system (it turns them into actions at the next step). */
void sendInput(GLFWwindow* window, gameplay::InputSystem& input, double dx, double dy) {
    for (const gameplay::InputAction& action : input.map().actions)
        for (const gameplay::InputBinding& binding : action.bindings) {
            if (binding.device == gameplay::InputBinding::Device::Key)
                input.setKey(binding.code, glfwGetKey(window, binding.code) == GLFW_PRESS);
            else
                input.setMouseButton(binding.code,
                                     glfwGetMouseButton(window, binding.code) == GLFW_PRESS);
        }
    input.addMouseMotion(dx, dy);
}

/**
 * The camera while playing (not --fly): the engine's follow camera (engine::followCamera: behind
 * whom `Camera.follow` names, else the player, pulled in at walls, never by a trigger volume),
 * or, with nobody to follow, the start camera `camera` already holds.
 */
void placePlayCamera(engine::Engine& engine, render::Camera& camera) {
    engine::followCamera(engine, camera);
}

} // namespace

bool GameWindow::run(engine::Engine& engine, const GameWindowOptions& options,
                     core::Diagnostics& diagnostics) {
    if (!glfwInit()) {
        diagnostics.error({}, "cannot open a window: GLFW could not initialise (is there a "
                              "display? try xvfb-run -a)");
        return false;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_RESIZABLE, options.frames > 0 ? GLFW_FALSE : GLFW_TRUE);
    std::string title = "Kage — " + engine.scene().name;
    GLFWwindow* window =
        glfwCreateWindow(options.width, options.height, title.c_str(), nullptr, nullptr);
    if (!window) {
        diagnostics.error({}, "cannot create a window with an OpenGL 3.3 core context");
        glfwTerminate();
        return false;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(options.frames > 0 ? 0 : 1);
    bool ok = true;
    {
        engine::View view(engine); // what the studio's play viewport draws through too
        if (!view.initialize(diagnostics)) {
            ok = false;
        } else {
            render::Camera lens;
            FreeFly fly;
            startCamera(engine, fly, lens);
            double last = glfwGetTime();
            // Playing with mouse look: the cursor is hidden and unbounded, so motion never stops
            // at the window's edge (not for --frames runs, which must not grab a desktop).
            gameplay::InputSystem* input = engine.input();
            if (!options.fly && options.frames <= 0 && input && input->map().look.enabled &&
                !input->scripted())
                glfwSetInputMode(window, GLFW_CURSOR, GLFW_CURSOR_DISABLED);
            double lastX = 0, lastY = 0;
            glfwGetCursorPos(window, &lastX, &lastY);
            long long frame = 0;
            while (!glfwWindowShouldClose(window)) {
                glfwPollEvents();
                double now = glfwGetTime();
                double dt = std::min(now - last, 0.25);
                last = now;
                double x = 0, y = 0;
                glfwGetCursorPos(window, &x, &y);
                if (options.fly)
                    flyFrame(window, fly, dt, x - lastX, y - lastY);
                else if (input)
                    sendInput(window, *input, x - lastX, y - lastY);
                lastX = x;
                lastY = y;
                if (glfwGetKey(window, GLFW_KEY_ESCAPE) == GLFW_PRESS)
                    glfwSetWindowShouldClose(window, GLFW_TRUE);

                if (options.frames > 0)
                    engine.step();
                else
                    engine.tick(dt);
                view.update(); // particles follow the ticks, the HUD reads the game's values

                int width = 0, height = 0;
                glfwGetFramebufferSize(window, &width, &height);
                render::Camera camera = lens;
                camera.position = fly.position;
                camera.forward = fly.forward();
                if (!options.fly) placePlayCamera(engine, camera);
                core::Diagnostics frameDiagnostics;
                view.render(camera, width, height, glfwGetTime(), frameDiagnostics);
                diagnostics.append(frameDiagnostics); // the renderer reports each problem once
                ++frame;
                if (options.frames > 0 && frame >= options.frames) {
                    if (!options.screenshot.empty()) {
                        glReadBuffer(GL_BACK);
                        std::string error;
                        if (!render::savePng(view.renderer().readPixels(), options.screenshot,
                                             &error)) {
                            diagnostics.error({options.screenshot},
                                              "cannot write the screenshot: " + error);
                            ok = false;
                        }
                    }
                    break;
                }
                glfwSwapBuffers(window);
            }
        }
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return ok;
}

} // namespace kage::app
