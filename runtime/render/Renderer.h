#pragma once

#include "runtime/core/Error.h"
#include "runtime/geometry/Lighting.h"
#include "runtime/lighting/LightComponents.h"
#include "runtime/render/Image.h"
#include "runtime/render/Material.h"
#include "runtime/render/Shader.h"
#include "runtime/render/SoundWaves.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kage::io {
class PackageFileSystem;
}
namespace kage::geometry {
struct Mesh;
}
namespace kage::scene {
class EntityManager;
class Entity;
} // namespace kage::scene

namespace kage::render {

struct GpuMesh;
class ParticleSystem;
class MeshComponent;

/** A viewpoint: position, looking along `forward`, with a vertical field of view in degrees. */
struct Camera {
    glm::vec3 position{0, 5, 10};
    glm::vec3 forward{0, 0, -1};
    glm::vec3 up{0, 1, 0};
    float fieldOfView = 60;
    float nearPlane = 0.1f;
    float farPlane = 1000;

    static Camera lookAt(glm::vec3 eye, glm::vec3 target, glm::vec3 up = {0, 1, 0});
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
};

/** The renderer's lights are plain records below it (geometry/Lighting.h), made from the
 *  scene's Light components by lighting::collectLights or by hand. */
using LightType = geometry::LightType;
using Light = geometry::Light;
using SoundHalo = geometry::SoundHalo;

/** Handle of a mesh uploaded with Renderer::uploadMesh. */
using MeshId = int;

/** One thing to draw: a mesh, a material (package path; empty = Base/materials/Lit.kmaterial), a
 * model matrix. */
struct DrawItem {
    MeshId mesh = -1;
    std::string material;
    glm::mat4 model{1.0f};
    /** Clock time its flip-book textures start from: frame 0 is shown then (submitScene: when the
     * entity first appeared). */
    double animationStart = 0;
};

/** The frame of a flip-book texture at `time` for an animation started at `start`: 0 until then,
 * then `fps` a second. */
int flipbookFrame(const MaterialTexture& texture, double start, double time);

/**
 * A 2D quad drawn over the scene: HUD bars, notifications, loading and end screens (thesis 6.4).
 * Placed in pixels from the window's top left; `uv` picks the texture window (animation frames).
 */
struct OverlayQuad {
    glm::vec2 position{0, 0};
    glm::vec2 size{0, 0};
    std::string material = "Base/materials/UnlitAlpha.kmaterial";
    glm::vec4 colour{1, 1, 1, 1};
    glm::vec4 uv{0, 0, 1, 1}; // u0, v0, u1, v1 (v up)
};

/** How the wavefront is computed: culled per grid cell (the shipped path) or the plain loop
 * (reference). */
enum class SoundWaveMode { Culled, Reference };

/** What the last frame cost. */
struct FrameStatistics {
    int drawCalls = 0;
    long long trianglesDrawn = 0;
    int lights = 0;
    int soundSources = 0;     // active this frame
    int soundGridEntries = 0; // cell-source pairs after culling
    std::array<int, 4> meshesPerLod{0, 0, 0, 0};
};

/**
 * The runtime renderer: OpenGL 3.3 core through libepoxy, drawing into whatever framebuffer
 * is bound in the context its host made current (a GLFW window in `kage play`, an FBO in the
 * render tests, a QOpenGLWidget in the studio). It never creates windows or contexts.
 *
 * Each frame: beginFrame(), then submit draw items, lights and sound sources (by hand or
 * with submitScene, which reads the Mesh, Light, SoundHalo and SoundWave components), then
 * render(camera, time). Draws are bucketed by the material's sort type (background, opaque,
 * alpha-tested, transparent back to front, overlay), each pass of a material drawn in order.
 * \code
 * render::Renderer renderer(files);
 * core::Diagnostics d;
 * if (!renderer.initialize(d)) fail(d);
 * renderer.resize(1280, 720);
 * MeshId floor = renderer.uploadMesh(geometry::makeBox({40, 0.1f, 40}));
 * renderer.beginFrame();
 * renderer.submit(DrawItem{floor, "Base/materials/Stone.kmaterial"});
 * renderer.submit(Light{.position = {0, 3, 0}});
 * renderer.render(Camera::lookAt({0, 20, 10}, {0, 0, 0}), 0.0);
 * \endcode
 */
class Renderer {
public:
    explicit Renderer(const io::PackageFileSystem& files);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /** Needs a current context of GL 3.3 or later; loads the built-in textures. False with reasons
     * otherwise. */
    bool initialize(core::Diagnostics& diagnostics);
    void resize(int width, int height);
    int width() const { return m_width; }
    int height() const { return m_height; }

    MeshId uploadMesh(const geometry::Mesh& mesh);
    /** Loads (once) and uploads a mesh file by package path; -1 with diagnostics when it cannot. */
    MeshId meshFile(const std::string& packagePath, core::Diagnostics& diagnostics);
    /** A flat x-z rectangle centred on the origin, UVs in metres (water surfaces); cached by size.
     */
    MeshId planeMesh(float width, float depth);
    MaterialLibrary& materials() { return *m_materials; }

    void beginFrame();
    void submit(const DrawItem& item);
    void submit(const Light& light);
    void submit(const SoundWaveSource& source);
    /** A particle system's live particles, drawn as camera-facing billboards after the meshes (the
     * system must outlive render()). */
    void submit(const ParticleSystem& particles);
    std::size_t submittedLights() const { return m_lights.size(); }
    /** Overlays are drawn after the 3D scene, in submission order. */
    void submit(const OverlayQuad& overlay);
    /** The skydome material (a cube map under the alias `sky`), drawn behind everything; "" for
     * none. */
    void setSkydome(const std::string& material) { m_skyMaterial = material; }
    /** Submits every visible Mesh (choosing its LOD for `camera`), Light, SoundHalo and SoundWave
     * of the scene. */
    void submitScene(scene::EntityManager& entities, const Camera& camera, double time,
                     core::Diagnostics& diagnostics);
    /** Draws what was submitted into the bound framebuffer. Problems (shader errors...) go to
     * `diagnostics`, once each. */
    void render(const Camera& camera, double time, core::Diagnostics& diagnostics);

    void setSoundWaveMode(SoundWaveMode mode);
    /** The waveform of sources that name none (an image whose first row is f over the sound's
     * duration). */
    void setSoundWaveform(const std::string& packagePath);
    /** Smallest side of the wavefront culling grid's cells in metres (smaller: tighter lists, more
     * CPU work per frame). */
    void setSoundGridCellSize(float metres);
    void setSoundColour(glm::vec3 colour);
    void setAmbient(glm::vec3 ambient) { m_ambient = ambient; }
    glm::vec3 ambient() const { return m_ambient; }
    /** The glow post-process: lit materials' `map` textures bloom (rendered offscreen, then
     * composited). */
    void setGlow(bool enabled, float intensity = 1.5f) {
        m_glow = enabled;
        m_glowIntensity = intensity;
    }
    void setClearColour(glm::vec4 colour) { m_clearColour = colour; }

    /** The bound framebuffer's colour as an image, top row first. */
    Image readPixels() const;
    const FrameStatistics& statistics() const { return m_statistics; }
    const SoundWaveGrid& soundGrid() const;

private:
    struct Passes;
    /** Submits a Mesh component at the level of detail `distance` selects (submitScene's). */
    void submitMesh(const scene::Entity& entity, const MeshComponent& mesh, const glm::mat4& model,
                    float distance, double time, std::uint64_t pass,
                    core::Diagnostics& diagnostics);

    const io::PackageFileSystem& m_files;
    std::unique_ptr<MaterialLibrary> m_materials;
    /** The draw context and the passes, with their GL objects (see Renderer.cpp). */
    std::unique_ptr<Passes> m_passes;
    std::vector<std::unique_ptr<GpuMesh>> m_meshes;
    std::map<std::string, MeshId> m_meshFiles;
    std::map<std::pair<float, float>, MeshId> m_planes;

    std::vector<DrawItem> m_items;
    std::vector<Light> m_lights;
    std::vector<SoundWaveSource> m_sources;
    std::vector<OverlayQuad> m_overlays;
    std::vector<const ParticleSystem*> m_particles;
    std::string m_skyMaterial;
    /** What submitScene keeps per drawn entity between frames, by name: dropped in the first
     *  frame the entity is not there, and started afresh when the name belongs to another
     *  entity (a destroyed one's name is handed out again). */
    struct EntityDrawState {
        std::uint64_t serial = 0;   // the entity's (Entity::serial)
        double firstSeen = 0;       // clock time its mesh was first submitted (flip-books start)
        int lod = 0;                // level drawn last frame (hysteresis)
        std::uint64_t lastPass = 0; // the submitScene call that last saw it
    };
    std::map<std::string, EntityDrawState, std::less<>> m_drawState;
    std::uint64_t m_submitPass = 0;

    bool m_glow = false;
    float m_glowIntensity = 1.5f;
    glm::vec3 m_ambient = lighting::kDefaultAmbient;
    glm::vec4 m_clearColour{0.02f, 0.02f, 0.035f, 1};
    int m_width = 1, m_height = 1;
    FrameStatistics m_statistics;
};

} // namespace kage::render
