#include "runtime/render/Renderer.h"

#include "runtime/geometry/LevelOfDetail.h"
#include "runtime/geometry/Mesh.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/io/PackageFileSystem.h"
#include "runtime/render/Components.h"
#include "runtime/render/DrawContext.h"
#include "runtime/render/GlowPass.h"
#include "runtime/render/LitPass.h"
#include "runtime/render/OverlayPass.h"
#include "runtime/render/ParticlePass.h"
#include "runtime/render/SoundWavePass.h"
#include "runtime/scene/CoreTypes.h"
#include "runtime/scene/Entity.h"
#include "runtime/scene/EntityManager.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace kage::render {

namespace {

/** An entity's Transform. Transform is the Core module's plain component (no class of its own
 *  yet), so it is still read by name; the Render module's components are read as members. */
struct Placement {
    glm::vec3 position{0};
    glm::mat4 model{1.0f};
};

Placement placementOf(const scene::Entity& entity) {
    Placement p;
    const auto* t = entity.find<scene::Transform>();
    if (!t) return p;
    p.position = t->position;
    p.model = glm::translate(glm::mat4(1.0f), p.position) * glm::mat4_cast(t->rotation) *
              glm::scale(glm::mat4(1.0f), t->scale);
    return p;
}

} // namespace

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
        const Placement placed = placementOf(*entity);
        if (const auto* mesh = entity->find<MeshComponent>(); mesh && mesh->visible)
            submitMesh(*entity, *mesh, placed.model,
                       glm::distance(camera.position, placed.position), time, pass, diagnostics);
        if (Light light; lighting::entityLight(*entity, placed.position, time, light))
            m_lights.push_back(light);
        if (const auto* water = entity->find<WaterComponent>())
            m_items.push_back(
                {planeMesh(water->size.x, water->size.y),
                 water->material.empty() ? "Base/materials/Water.kmaterial" : water->material,
                 glm::translate(glm::mat4(1.0f), placed.position)});
        if (const auto* sky = entity->find<SkydomeComponent>())
            m_skyMaterial = sky->material.empty() ? "Base/materials/Sky.kmaterial" : sky->material;
        if (const auto* wave = entity->find<SoundWaveComponent>()) {
            SoundWaveSource s;
            s.position = placed.position;
            s.startTime = wave->startTime;
            s.speed = wave->speed;
            s.duration = wave->duration;
            s.range = wave->range;
            s.intensity = wave->intensity;
            s.waveform = wave->waveform;
            m_sources.push_back(s);
        }
    }
    std::erase_if(m_drawState, [pass](const auto& entry) { return entry.second.lastPass != pass; });
}

void Renderer::submitMesh(const scene::Entity& entity, const MeshComponent& mesh,
                          const glm::mat4& model, float distance, double time, std::uint64_t pass,
                          core::Diagnostics& diagnostics) {
    std::array<float, MeshComponent::kLodLevels> distances{};
    int levels = 0; // levels in use: 1..n each with a mesh, without gaps
    for (int level = 1; level <= MeshComponent::kLodLevels; ++level) {
        const LodLevel& lod = mesh.lods[std::size_t(level - 1)];
        distances[std::size_t(level - 1)] = lod.distance;
        if (!lod.mesh.empty() && levels == level - 1) levels = level;
    }
    auto [slot, fresh] = m_drawState.try_emplace(entity.name());
    EntityDrawState& drawn = slot->second;
    // A name seen for the first time, or now another entity's: start afresh. The clock going
    // back (a replay) restarts the flip-books too.
    if (fresh || drawn.serial != entity.serial() || time < drawn.firstSeen)
        drawn = EntityDrawState{entity.serial(), time, 0, pass};
    drawn.lastPass = pass;
    drawn.lod =
        geometry::selectLevelOfDetail(distance, drawn.lod, distances, levels, mesh.lodHysteresis);
    const std::string& file =
        drawn.lod == 0 ? mesh.mesh : mesh.lods[std::size_t(drawn.lod - 1)].mesh;
    if (file.empty()) return;
    MeshId id = meshFile(file, diagnostics);
    if (id < 0) return;
    m_items.push_back({id, mesh.material, model, drawn.firstSeen});
    ++m_statistics.meshesPerLod[std::size_t(drawn.lod)];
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
