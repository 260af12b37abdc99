#include "runtime/render/Renderer.h"

#include "runtime/geometry/LevelOfDetail.h"
#include "runtime/geometry/Mesh.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/io/PackageFileSystem.h"
#include "runtime/render/DrawContext.h"
#include "runtime/render/GlowPass.h"
#include "runtime/render/LitPass.h"
#include "runtime/render/OverlayPass.h"
#include "runtime/render/ParticlePass.h"
#include "runtime/render/SoundWavePass.h"
#include "runtime/scene/Entity.h"
#include "runtime/scene/EntityManager.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace kage::render {

namespace {

template <class T> const T* property(const scene::Component& c, const char* name) {
    int index = c.type().propertyIndex(name);
    return index < 0 ? nullptr : std::get_if<T>(&c.get(index));
}

template <class T> T propertyOr(const scene::Component& c, const char* name, T fallback) {
    const T* v = property<T>(c, name);
    return v ? *v : fallback;
}

} // namespace

bool entityLight(const scene::Entity& entity, const glm::vec3& position, double time, Light& out) {
    const scene::Component* l = entity.componentOfType("Light");
    if (!l) return false;
    Light light;
    std::string type = propertyOr<core::EnumValue>(*l, "type", {"point"}).name;
    light.type = type == "box"           ? LightType::Box
                 : type == "directional" ? LightType::Directional
                                         : LightType::Point;
    core::Colour c = propertyOr<core::Colour>(*l, "colour", {});
    light.colour = {c.r, c.g, c.b};
    light.intensity = float(propertyOr<double>(*l, "intensity", 1));
    light.range = float(propertyOr<double>(*l, "range", 10));
    light.extents = propertyOr<glm::vec3>(*l, "extents", glm::vec3(1));
    light.direction = propertyOr<glm::vec3>(*l, "direction", glm::vec3(0, -1, 0));
    light.position = position;
    bool on = true;
    if (scene::Component* h = entity.componentOfType("SoundHalo")) {
        SoundHalo halo;
        halo.start = propertyOr<double>(*h, "start", 0);
        halo.end = propertyOr<double>(*h, "end", 1);
        halo.startExtents = propertyOr<glm::vec3>(*h, "startExtents", halo.startExtents);
        halo.endExtents = propertyOr<glm::vec3>(*h, "endExtents", halo.endExtents);
        halo.startIntensity = float(propertyOr<double>(*h, "startIntensity", halo.startIntensity));
        halo.endIntensity = float(propertyOr<double>(*h, "endIntensity", halo.endIntensity));
        on = halo.at(time, light);
    }
    if (on) out = light;
    return on;
}

float lightLevelAt(const std::vector<Light>& lights, const glm::vec3& point, glm::vec3 ambient) {
    // The lit shader's terms without the surface: colour x intensity x attenuation, summed,
    // as luminance (Rec. 709 weights). Point: (1 - d / range)^2 as in lighting.glsl; box:
    // inside the box only, the shader's attenuation and falloff textures approximated by
    // linear ramps to the box's edges; directional: full. Sound halos are not light.
    auto luminance = [](glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; };
    float sum = luminance(ambient);
    for (const Light& light : lights) {
        if (light.halo) continue;
        float a = 0;
        if (light.type == LightType::Point) {
            float x = std::clamp(1.0f - glm::distance(point, light.position) /
                                            std::max(1e-4f, light.range),
                                 0.0f, 1.0f);
            a = x * x;
        } else if (light.type == LightType::Box) {
            glm::vec3 q =
                glm::abs(point - light.position) / glm::max(light.extents, glm::vec3(1e-4f));
            if (q.x <= 1 && q.y <= 1 && q.z <= 1) a = (1 - std::max(q.x, q.z)) * (1 - q.y);
        } else {
            a = 1;
        }
        sum += luminance(light.colour) * light.intensity * a;
    }
    return std::clamp(sum, 0.0f, 1.0f);
}

Camera Camera::lookAt(glm::vec3 eye, glm::vec3 target, glm::vec3 up) {
    Camera c;
    c.position = eye;
    c.forward = glm::normalize(target - eye);
    c.up = up;
    return c;
}

glm::mat4 Camera::view() const {
    glm::vec3 u = up;
    if (std::abs(glm::dot(glm::normalize(forward), glm::normalize(u))) > 0.999f) u = {0, 0, -1};
    return glm::lookAt(position, position + forward, u);
}

glm::mat4 Camera::projection(float aspect) const {
    return glm::perspective(glm::radians(fieldOfView), aspect, nearPlane, farPlane);
}

int flipbookFrame(const MaterialTexture& texture, double start, double time) {
    if (texture.frames <= 1 || time <= start) return 0;
    double elapsed = (time - start) * double(texture.fps);
    long long frame = (long long)(std::floor(elapsed + 1e-9));
    return texture.loop ? int(frame % texture.frames)
                        : int(std::min<long long>(frame, texture.frames - 1));
}

bool SoundHalo::at(double time, Light& light) const {
    if (time < start || time > end || end <= start) return false;
    float a = float((time - start) / (end - start));
    light.type = LightType::Box;
    light.halo = true;
    light.extents = glm::mix(startExtents, endExtents, a);
    light.intensity = startIntensity + (endIntensity - startIntensity) * a;
    return true;
}

/** The passes of a frame and the context they draw with (the skydome and the overlays are drawn
 * by OverlayPass.h's functions, which keep no state). */
struct Renderer::Passes {
    explicit Passes(const io::PackageFileSystem& files, MaterialLibrary& materials)
        : context(files, materials), soundWaves(files) {}
    DrawContext context;
    GlowPass glow;
    LitPass lit;
    SoundWavePass soundWaves;
    ParticlePass particles;
};

Renderer::Renderer(const io::PackageFileSystem& files)
    : m_files(files), m_materials(std::make_unique<MaterialLibrary>(files)),
      m_passes(std::make_unique<Passes>(files, *m_materials)) {}

Renderer::~Renderer() {
    // GL objects go with their owners: the meshes, then the passes' programs, textures and
    // buffers. The host's context is current, as for every other call.
    m_meshes.clear();
    m_passes.reset();
}

bool Renderer::initialize(core::Diagnostics& diagnostics) {
    int version = epoxy_gl_version();
    if (epoxy_is_desktop_gl() == 0 || version < 33) {
        diagnostics.error(
            {}, "the renderer needs desktop OpenGL 3.3 or later; the current context offers " +
                    std::to_string(version / 10) + "." + std::to_string(version % 10));
        return false;
    }
    for (const char* t : {"Base/textures/box_attenuation.png", "Base/textures/halo.png",
                          "Base/textures/box_falloff.png"})
        if (!m_passes->context.textures().get(t, diagnostics)) return false;
    m_passes->soundWaves.initialize();
    m_passes->context.initialize();
    return true;
}

void Renderer::resize(int width, int height) {
    m_width = std::max(1, width);
    m_height = std::max(1, height);
}

MeshId Renderer::uploadMesh(const geometry::Mesh& source) {
    geometry::Mesh mesh = source;
    if (mesh.normals.size() != mesh.positions.size()) mesh.computeNormals();
    if (mesh.uv0.size() != mesh.positions.size()) {
        // Planar projection so textures still show on meshes without UVs.
        mesh.uv0.resize(mesh.positions.size());
        for (std::size_t i = 0; i < mesh.positions.size(); ++i)
            mesh.uv0[i] = {mesh.positions[i].x, mesh.positions[i].z};
    }
    if (mesh.tangents.size() != mesh.positions.size()) mesh.computeTangents();
    auto gpu = std::make_unique<GpuMesh>();
    glGenVertexArrays(1, &gpu->vao);
    glBindVertexArray(gpu->vao);
    glGenBuffers(6, gpu->buffers);
    auto attribute = [&](int index, int components, const void* data, std::size_t bytes) {
        glBindBuffer(GL_ARRAY_BUFFER, gpu->buffers[index]);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
        glEnableVertexAttribArray(GLuint(index));
        glVertexAttribPointer(GLuint(index), components, GL_FLOAT, GL_FALSE, 0, nullptr);
    };
    attribute(0, 3, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
    attribute(1, 3, mesh.normals.data(), mesh.normals.size() * sizeof(glm::vec3));
    attribute(2, 4, mesh.tangents.data(), mesh.tangents.size() * sizeof(glm::vec4));
    attribute(3, 2, mesh.uv0.data(), mesh.uv0.size() * sizeof(glm::vec2));
    gpu->hasColours = mesh.colors.size() == mesh.positions.size() && !mesh.colors.empty();
    if (gpu->hasColours)
        attribute(4, 4, mesh.colors.data(), mesh.colors.size() * sizeof(glm::vec4));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu->buffers[5]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * 4), mesh.indices.data(),
                 GL_STATIC_DRAW);
    glBindVertexArray(0);
    gpu->indexCount = GLsizei(mesh.indices.size());
    if (!mesh.positions.empty()) {
        gpu->boundsMin = gpu->boundsMax = mesh.positions[0];
        for (const glm::vec3& p : mesh.positions) {
            gpu->boundsMin = glm::min(gpu->boundsMin, p);
            gpu->boundsMax = glm::max(gpu->boundsMax, p);
        }
    }
    m_meshes.push_back(std::move(gpu));
    return MeshId(m_meshes.size() - 1);
}

MeshId Renderer::meshFile(const std::string& packagePath, core::Diagnostics& diagnostics) {
    if (auto it = m_meshFiles.find(packagePath); it != m_meshFiles.end()) return it->second;
    MeshId id = -1;
    std::string error;
    if (auto file = m_files.tryResolve(packagePath, &error)) {
        if (auto mesh = geometry::importMesh(*file, diagnostics, packagePath))
            id = uploadMesh(*mesh);
    } else {
        diagnostics.error({packagePath}, "unknown mesh `" + packagePath + "`: " + error);
    }
    m_meshFiles[packagePath] = id;
    return id;
}

void Renderer::beginFrame() {
    m_items.clear();
    m_lights.clear();
    m_sources.clear();
    m_overlays.clear();
    m_particles.clear();
    m_statistics.meshesPerLod = {0, 0, 0, 0}; // submitScene counts this frame's meshes
}

void Renderer::submit(const DrawItem& item) {
    m_items.push_back(item);
}
void Renderer::submit(const Light& light) {
    m_lights.push_back(light);
}
void Renderer::submit(const SoundWaveSource& source) {
    m_sources.push_back(source);
}
void Renderer::submit(const OverlayQuad& overlay) {
    m_overlays.push_back(overlay);
}
void Renderer::submit(const ParticleSystem& particles) {
    m_particles.push_back(&particles);
}

MeshId Renderer::planeMesh(float width, float depth) {
    auto key = std::make_pair(width, depth);
    if (auto it = m_planes.find(key); it != m_planes.end()) return it->second;
    geometry::Mesh mesh;
    float x = width / 2, z = depth / 2;
    mesh.positions = {{-x, 0, -z}, {-x, 0, z}, {x, 0, z}, {x, 0, -z}};
    mesh.normals.assign(4, glm::vec3(0, 1, 0));
    mesh.tangents.assign(4, glm::vec4(1, 0, 0, 1));
    mesh.uv0 = {{0, depth}, {0, 0}, {width, 0}, {width, depth}};
    mesh.submeshes.push_back({});
    mesh.addTriangle(0, 1, 2);
    mesh.addTriangle(0, 2, 3);
    return m_planes[key] = uploadMesh(mesh);
}

void Renderer::submitScene(scene::EntityManager& entities, const Camera& camera, double time,
                           core::Diagnostics& diagnostics) {
    const std::uint64_t pass = ++m_submitPass;
    for (scene::Entity* entity : entities.entities()) {
        if (entity->isPendingDestroy()) continue;
        glm::mat4 model(1.0f);
        glm::vec3 position(0);
        glm::quat rotation(1, 0, 0, 0);
        if (scene::Component* t = entity->componentOfType("Transform")) {
            position = propertyOr<glm::vec3>(*t, "position", glm::vec3(0));
            rotation = propertyOr<glm::quat>(*t, "rotation", glm::quat(1, 0, 0, 0));
            glm::vec3 scale = propertyOr<glm::vec3>(*t, "scale", glm::vec3(1));
            model = glm::translate(glm::mat4(1.0f), position) * glm::mat4_cast(rotation) *
                    glm::scale(glm::mat4(1.0f), scale);
        }
        if (scene::Component* m = entity->componentOfType("Mesh");
            m && propertyOr<bool>(*m, "visible", true)) {
            std::array<std::string, 4> files{propertyOr<core::AssetPath>(*m, "mesh", {}).path};
            std::array<float, 3> distances{};
            int levels = 0;
            for (int level = 1; level <= 3; ++level) {
                std::string n = std::to_string(level);
                files[std::size_t(level)] =
                    propertyOr<core::AssetPath>(*m, ("lod" + n + "Mesh").c_str(), {}).path;
                distances[std::size_t(level - 1)] =
                    float(propertyOr<double>(*m, ("lod" + n + "Distance").c_str(), 20.0 * level));
                if (!files[std::size_t(level)].empty() && levels == level - 1) levels = level;
            }
            auto [slot, fresh] = m_drawState.try_emplace(entity->name());
            EntityDrawState& drawn = slot->second;
            // A name seen for the first time, or now another entity's: start afresh. The
            // clock going back (a replay) restarts the flip-books too.
            if (fresh || drawn.serial != entity->serial() || time < drawn.firstSeen)
                drawn = EntityDrawState{entity->serial(), time, 0, pass};
            drawn.lastPass = pass;
            int& state = drawn.lod;
            float distance = glm::distance(camera.position, position);
            state =
                geometry::selectLevelOfDetail(distance, state, distances, levels,
                                              float(propertyOr<double>(*m, "lodHysteresis", 0.1)));
            if (!files[std::size_t(state)].empty()) {
                MeshId id = meshFile(files[std::size_t(state)], diagnostics);
                if (id >= 0) {
                    m_items.push_back({id, propertyOr<core::AssetPath>(*m, "material", {}).path,
                                       model, drawn.firstSeen});
                    ++m_statistics.meshesPerLod[std::size_t(state)];
                }
            }
        }
        if (Light light; entityLight(*entity, position, time, light)) m_lights.push_back(light);
        if (scene::Component* w = entity->componentOfType("Water")) {
            glm::vec2 size = propertyOr<glm::vec2>(*w, "size", glm::vec2(10));
            std::string material = propertyOr<core::AssetPath>(*w, "material", {}).path;
            m_items.push_back({planeMesh(size.x, size.y),
                               material.empty() ? "Base/materials/Water.kmaterial" : material,
                               glm::translate(glm::mat4(1.0f), position)});
        }
        if (scene::Component* sky = entity->componentOfType("Skydome")) {
            std::string material = propertyOr<core::AssetPath>(*sky, "material", {}).path;
            m_skyMaterial = material.empty() ? "Base/materials/Sky.kmaterial" : material;
        }
        if (scene::Component* w = entity->componentOfType("SoundWave")) {
            SoundWaveSource s;
            s.position = position;
            s.startTime = propertyOr<double>(*w, "startTime", 0);
            s.speed = float(propertyOr<double>(*w, "speed", 8));
            s.duration = float(propertyOr<double>(*w, "duration", 0.25));
            s.range = float(propertyOr<double>(*w, "range", 10));
            s.intensity = float(propertyOr<double>(*w, "intensity", 1));
            s.waveform = propertyOr<core::AssetPath>(*w, "waveform", {}).path;
            m_sources.push_back(s);
        }
    }
    std::erase_if(m_drawState, [pass](const auto& entry) { return entry.second.lastPass != pass; });
}

void Renderer::setSoundWaveMode(SoundWaveMode mode) {
    m_passes->soundWaves.setMode(mode);
}
void Renderer::setSoundWaveform(const std::string& packagePath) {
    m_passes->soundWaves.setDefaultWaveform(packagePath);
}
void Renderer::setSoundGridCellSize(float metres) {
    m_passes->soundWaves.setCellSize(std::max(0.05f, metres));
}
void Renderer::setSoundColour(glm::vec3 colour) {
    m_passes->soundWaves.setColour(colour);
}
const SoundWaveGrid& Renderer::soundGrid() const {
    return m_passes->soundWaves.grid();
}

void Renderer::render(const Camera& camera, double time, core::Diagnostics& diagnostics) {
    Passes& passes = *m_passes;
    FrameStatistics stats;
    // submitScene counted this frame's meshes per level into m_statistics (from 0 at beginFrame).
    stats.meshesPerLod = m_statistics.meshesPerLod;
    GLint host = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &host);
    if (m_glow) passes.glow.bindTarget(m_width, m_height);
    glViewport(0, 0, m_width, m_height);
    glClearColor(m_clearColour.r, m_clearColour.g, m_clearColour.b, m_clearColour.a);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (m_glow) passes.glow.clearGlowBuffer();

    // What the frame draws: the lit pass's draws first, as the wavefront grid covers their
    // bounds.
    passes.lit.collect(m_items, m_meshes, camera.position, passes.context, diagnostics);
    passes.soundWaves.prepare(m_sources, time, passes.lit.sceneMin(), passes.lit.sceneMax(), stats,
                              diagnostics);
    stats.lights = passes.lit.setLights(m_lights);

    const glm::mat4 viewProjection =
        camera.projection(float(m_width) / float(m_height)) * camera.view();
    const Frame frame{.camera = camera,
                      .viewProjection = viewProjection,
                      .time = time,
                      .width = m_width,
                      .height = m_height,
                      .glow = m_glow,
                      .context = passes.context,
                      .statistics = stats,
                      .diagnostics = diagnostics};
    passes.lit.bindTextures(frame);
    passes.soundWaves.bindTextures();
    if (!m_skyMaterial.empty()) drawSkydome(frame, m_skyMaterial);
    passes.lit.draw(frame, m_ambient, passes.soundWaves);
    if (m_glow) GlowPass::drawColourOnly();
    if (!m_particles.empty()) passes.particles.draw(frame, m_particles);
    if (m_glow) passes.glow.composite(frame, GLuint(host), m_glowIntensity);
    if (!m_overlays.empty()) drawOverlays(frame, m_overlays);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    m_statistics = stats;
}

Image Renderer::readPixels() const {
    Image image;
    image.width = m_width;
    image.height = m_height;
    image.pixels.resize(std::size_t(m_width) * std::size_t(m_height) * 4);
    std::vector<std::uint8_t> raw(image.pixels.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, m_width, m_height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
    std::size_t row = std::size_t(m_width) * 4;
    for (int y = 0; y < m_height; ++y)
        std::copy_n(raw.data() + std::size_t(m_height - 1 - y) * row, row,
                    image.pixels.data() + std::size_t(y) * row);
    return image;
}

} // namespace kage::render
