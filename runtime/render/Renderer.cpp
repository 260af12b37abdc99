#include "runtime/render/Renderer.h"

#include "runtime/geometry/Mesh.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/io/PackageFileSystem.h"
#include "runtime/render/Gl.h"
#include "runtime/render/LevelOfDetail.h"
#include "runtime/render/Particles.h"
#include "runtime/render/Shader.h"
#include "runtime/render/Texture.h"
#include "runtime/scene/Entity.h"
#include "runtime/scene/EntityManager.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace kage::render {

namespace {

const char* kDefaultMaterial = "Base/materials/Lit.kmaterial";
constexpr int kMaxLights = 16; // lights drawn at once

/** The compile-time light count lighting.glsl is built with for `n` lights of one type. */
int lightBudgetFor(int n) {
    for (int budget : {0, 1, 2, 3, 4, 6, 8, 12, 16})
        if (n <= budget) return budget;
    return n;
}
constexpr int kMaxSoundSources = 128; // soundwaves.glsl
constexpr int kEntriesWidth = 4096;   // texels per row of the wavefront entries texture

enum Unit {
    kUnitDiffuse = 0,
    kUnitNormal,
    kUnitSpecular,
    kUnitMap,
    kUnitBoxAttenuation,
    kUnitHalo,
    kUnitFalloff,
    kUnitWaveform,
    kUnitGrid,
    kUnitEntries,
    kUnitExtra
};

glm::vec4 parseVec4(const std::string& text, glm::vec4 fallback) {
    std::istringstream in(text);
    glm::vec4 v = fallback;
    for (int i = 0; i < 4 && (in >> v[i]); ++i) {
    }
    return v;
}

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

struct Renderer::GpuMesh {
    GLuint vao = 0;
    GLuint buffers[6] = {0, 0, 0, 0, 0, 0};
    GLsizei indexCount = 0;
    bool hasColours = false;
    glm::vec3 boundsMin{0}, boundsMax{0};
    ~GpuMesh() {
        glDeleteBuffers(6, buffers);
        glDeleteVertexArrays(1, &vao);
    }
};

struct Renderer::GlowTargets {
    int width = 0, height = 0;
    GLuint framebuffer = 0, colour = 0, glow = 0, depth = 0;
    GLuint blurFramebuffer[2] = {0, 0}, blurTexture[2] = {0, 0};
    ~GlowTargets() {
        glDeleteFramebuffers(1, &framebuffer);
        glDeleteFramebuffers(2, blurFramebuffer);
        glDeleteTextures(1, &colour);
        glDeleteTextures(1, &glow);
        glDeleteTextures(2, blurTexture);
        glDeleteRenderbuffers(1, &depth);
    }
};

struct Renderer::Program {
    std::unique_ptr<ShaderProgram> shader;
    bool sound = false;
};

Renderer::Renderer(const io::PackageFileSystem& files)
    : m_files(files), m_materials(std::make_unique<MaterialLibrary>(files)),
      m_textures(std::make_unique<TextureCache>(files)) {}

Renderer::~Renderer() {
    if (m_initialized) {
        m_meshes.clear();
        m_programs.clear();
        m_textures->clear();
        glDeleteTextures(1, &m_gridTexture);
        glDeleteTextures(1, &m_entriesTexture);
        if (m_waveformTexture) glDeleteTextures(1, &m_waveformTexture);
        m_glowTargets.reset();
        glDeleteBuffers(1, &m_quadBuffer);
        if (m_particleVao) {
            glDeleteBuffers(2, m_particleBuffers);
            glDeleteVertexArrays(1, &m_particleVao);
        }
        glDeleteVertexArrays(1, &m_quadVao);
    }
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
        if (!m_textures->get(t, diagnostics)) return false;
    glGenTextures(1, &m_gridTexture);
    glGenTextures(1, &m_entriesTexture);
    glActiveTexture(GL_TEXTURE0 + Texture::kScratchUnit);
    for (GLuint t : {m_gridTexture, m_entriesTexture}) {
        // Read with textureLod at texel centres: nearest, and zero (an empty list) outside the
        // grid.
        glBindTexture(GL_TEXTURE_2D, t);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
        const float border[4] = {0, 0, 0, 0};
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 1, 1, 0, GL_RGBA, GL_FLOAT, border);
    }
    const float quad[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
    glGenVertexArrays(1, &m_quadVao);
    glBindVertexArray(m_quadVao);
    glGenBuffers(1, &m_quadBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, m_quadBuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(quad), quad, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);
    m_initialized = true;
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

void Renderer::ensureGlowTargets() {
    if (m_glowTargets && m_glowTargets->width == m_width && m_glowTargets->height == m_height)
        return;
    m_glowTargets = std::make_unique<GlowTargets>();
    GlowTargets& g = *m_glowTargets;
    g.width = m_width;
    g.height = m_height;
    glActiveTexture(GL_TEXTURE0 + Texture::kScratchUnit);
    auto texture = [](GLuint& id, int w, int h) {
        glGenTextures(1, &id);
        glBindTexture(GL_TEXTURE_2D, id);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    };
    texture(g.colour, m_width, m_height);
    texture(g.glow, m_width, m_height);
    glGenRenderbuffers(1, &g.depth);
    glBindRenderbuffer(GL_RENDERBUFFER, g.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, m_width, m_height);
    glGenFramebuffers(1, &g.framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, g.framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.colour, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, g.glow, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              g.depth);
    glGenFramebuffers(2, g.blurFramebuffer);
    for (int i = 0; i < 2; ++i) {
        texture(g.blurTexture[i], std::max(1, m_width / 2), std::max(1, m_height / 2));
        glBindFramebuffer(GL_FRAMEBUFFER, g.blurFramebuffer[i]);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                               g.blurTexture[i], 0);
    }
}

void Renderer::compositeGlow(int host, double time, core::Diagnostics& diagnostics) {
    GlowTargets& g = *m_glowTargets;
    MaterialPass blur{"glowBlur",
                      "Base/shaders/fullscreen.vert",
                      "Base/shaders/glow.frag",
                      {{"GLOW_BLUR", ""}},
                      false};
    MaterialPass composite{
        "glowComposite", "Base/shaders/fullscreen.vert", "Base/shaders/glow.frag", {}, false};
    Program* blurProgram = program(blur, false, diagnostics);
    Program* compositeProgram = program(composite, false, diagnostics);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(m_quadVao);
    if (blurProgram) {
        blurProgram->shader->use();
        glUniform1i(blurProgram->shader->uniform("uSource"), kUnitExtra);
        glViewport(0, 0, std::max(1, g.width / 2), std::max(1, g.height / 2));
        GLuint sources[2] = {g.glow, g.blurTexture[0]};
        for (int i = 0; i < 2; ++i) {
            glBindFramebuffer(GL_FRAMEBUFFER, g.blurFramebuffer[i]);
            glActiveTexture(GL_TEXTURE0 + kUnitExtra);
            glBindTexture(GL_TEXTURE_2D, sources[i]);
            glUniform2f(blurProgram->shader->uniform("uDirection"),
                        i == 0 ? 2.0f / float(g.width) : 0.0f,
                        i == 1 ? 2.0f / float(g.height) : 0.0f);
            glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(host));
    glViewport(0, 0, m_width, m_height);
    if (compositeProgram) {
        compositeProgram->shader->use();
        glActiveTexture(GL_TEXTURE0 + kUnitExtra);
        glBindTexture(GL_TEXTURE_2D, g.colour);
        glActiveTexture(GL_TEXTURE0 + kUnitExtra + 1);
        glBindTexture(GL_TEXTURE_2D, blurProgram ? g.blurTexture[1] : g.glow);
        glUniform1i(compositeProgram->shader->uniform("uSource"), kUnitExtra);
        glUniform1i(compositeProgram->shader->uniform("uGlow"), kUnitExtra + 1);
        glUniform1f(compositeProgram->shader->uniform("uGlowIntensity"), m_glowIntensity);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    glBindVertexArray(0);
    (void)time;
}

void Renderer::drawParticles(const Camera& camera, const glm::mat4& viewProjection, double time,
                             core::Diagnostics& diagnostics) {
    glm::vec3 forward = glm::normalize(camera.forward);
    glm::vec3 right = glm::normalize(
        glm::cross(forward, std::abs(forward.y) > 0.999f ? glm::vec3(0, 0, -1) : camera.up));
    glm::vec3 up = glm::cross(right, forward);
    if (!m_particleVao) {
        glGenVertexArrays(1, &m_particleVao);
        glGenBuffers(2, m_particleBuffers);
        glBindVertexArray(m_particleVao);
        glBindBuffer(GL_ARRAY_BUFFER, m_particleBuffers[0]);
        const GLsizei stride = 9 * sizeof(float);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
        glEnableVertexAttribArray(3);
        glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<void*>(3 * sizeof(float)));
        glEnableVertexAttribArray(4);
        glVertexAttribPointer(4, 4, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<void*>(5 * sizeof(float)));
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_particleBuffers[1]);
    }
    std::vector<float> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<const Particle*> order;
    for (const ParticleSystem* system : m_particles) {
        if (system->particles().empty()) continue;
        const Material* material = resolveMaterial(system->settings().material(), diagnostics);
        if (!material) continue;
        order.clear();
        for (const Particle& p : system->particles())
            order.push_back(&p);
        // Back to front, so alpha-blended particles composite correctly.
        std::sort(order.begin(), order.end(), [&](const Particle* a, const Particle* b) {
            return glm::dot(a->position - camera.position, forward) >
                   glm::dot(b->position - camera.position, forward);
        });
        vertices.clear();
        indices.clear();
        const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const Particle* p : order) {
            auto base = std::uint32_t(vertices.size() / 9);
            for (const auto& c : corners) {
                glm::vec3 v = p->position + (right * c[0] + up * c[1]) * p->size;
                vertices.insert(vertices.end(),
                                {v.x, v.y, v.z, c[0] * 0.5f + 0.5f, c[1] * 0.5f + 0.5f, p->colour.r,
                                 p->colour.g, p->colour.b, p->colour.a});
            }
            indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
        }
        glBindVertexArray(m_particleVao);
        glBindBuffer(GL_ARRAY_BUFFER, m_particleBuffers[0]);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(),
                     GL_STREAM_DRAW);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * 4), indices.data(),
                     GL_STREAM_DRAW);
        applyStates(material->states);
        for (const MaterialPass& pass : material->passes) {
            Program* p = program(pass, false, diagnostics);
            if (!p) continue;
            p->shader->use();
            bindMaterial(*p, *material, time, diagnostics);
            glUniformMatrix4fv(p->shader->uniform("uViewProjection"), 1, GL_FALSE,
                               glm::value_ptr(viewProjection));
            glBindVertexArray(m_particleVao);
            glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, nullptr);
            ++m_statistics.drawCalls;
            m_statistics.trianglesDrawn += GLsizei(indices.size() / 3);
        }
    }
    glBindVertexArray(0);
}

const Material* Renderer::resolveMaterial(const std::string& path, core::Diagnostics& diagnostics) {
    core::Diagnostics local;
    const Material* material = m_materials->load(path, local);
    if (!m_reported[path]) diagnostics.append(local);
    m_reported[path] = true;
    return material && !material->isAbstract ? material : nullptr;
}

void Renderer::applyStates(const MaterialStates& st) {
    if (st.blending == Blending::None) {
        glDisable(GL_BLEND);
    } else {
        glEnable(GL_BLEND);
        if (st.blending == Blending::Alpha)
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        else if (st.blending == Blending::Additive)
            glBlendFunc(GL_SRC_ALPHA, GL_ONE);
        else
            glBlendFunc(GL_DST_COLOR, GL_ZERO);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(st.depthTest == DepthTest::Less        ? GL_LESS
                : st.depthTest == DepthTest::LessEqual ? GL_LEQUAL
                : st.depthTest == DepthTest::Equal     ? GL_EQUAL
                                                       : GL_ALWAYS);
    glDepthMask(st.depthWrite ? GL_TRUE : GL_FALSE);
    if (st.culling == Culling::None) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(st.culling == Culling::Back ? GL_BACK : GL_FRONT);
    }
}

void Renderer::drawScreenPasses(const std::string& materialPath,
                                const glm::mat4& inverseViewProjection,
                                const std::vector<OverlayQuad>* overlays, double time,
                                core::Diagnostics& diagnostics) {
    auto drawOne = [&](const std::string& path, const OverlayQuad* quad) {
        const Material* material = resolveMaterial(path, diagnostics);
        if (!material) return;
        applyStates(material->states);
        for (const MaterialPass& pass : material->passes) {
            Program* p = program(pass, false, diagnostics);
            if (!p) continue;
            ShaderProgram& s = *p->shader;
            s.use();
            bindMaterial(*p, *material, time, diagnostics);
            glUniformMatrix4fv(s.uniform("uInverseViewProjection"), 1, GL_FALSE,
                               glm::value_ptr(inverseViewProjection));
            if (quad) {
                // Pixels from the top left to NDC.
                float x0 = quad->position.x / float(m_width) * 2 - 1,
                      x1 = (quad->position.x + quad->size.x) / float(m_width) * 2 - 1;
                float y0 = 1 - (quad->position.y + quad->size.y) / float(m_height) * 2,
                      y1 = 1 - quad->position.y / float(m_height) * 2;
                glUniform4f(s.uniform("uRect"), x0, y0, x1, y1);
                glUniform4fv(s.uniform("uUvRect"), 1, glm::value_ptr(quad->uv));
                glUniform4fv(s.uniform("uColour"), 1, glm::value_ptr(quad->colour));
            } else {
                glUniform4f(s.uniform("uColour"), 1, 1, 1, 1);
            }
            glBindVertexArray(m_quadVao);
            glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
            ++m_statistics.drawCalls;
            m_statistics.trianglesDrawn += 2;
        }
    };
    if (overlays) {
        for (const OverlayQuad& quad : *overlays)
            drawOne(quad.material, &quad);
    } else {
        drawOne(materialPath, nullptr);
    }
    glBindVertexArray(0);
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
            state = selectLevelOfDetail(distance, state, distances, levels,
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

Renderer::Program* Renderer::program(const MaterialPass& pass, bool sound,
                                     core::Diagnostics& diagnostics, const ShaderDefines& extra) {
    ShaderDefines defines = pass.defines;
    defines.insert(defines.end(), extra.begin(), extra.end());
    if (sound)
        defines.emplace_back(m_soundMode == SoundWaveMode::Reference ? "KAGE_SOUND_WAVES_REFERENCE"
                                                                     : "KAGE_SOUND_WAVES",
                             "1");
    std::string key = pass.vertex + "|" + pass.fragment;
    for (const auto& [n, v] : defines)
        key += "|" + n + "=" + v;
    if (auto it = m_programs.find(key); it != m_programs.end()) return it->second.get();
    core::Diagnostics local;
    std::unique_ptr<Program> result;
    auto vs = loadShaderSource(m_files, pass.vertex, defines, local);
    auto fs = loadShaderSource(m_files, pass.fragment, defines, local);
    if (vs && fs) {
        if (auto shader = ShaderProgram::build(*vs, *fs, local)) {
            result = std::make_unique<Program>();
            result->shader = std::move(shader);
            result->sound = sound;
        }
    }
    diagnostics.append(local);
    return m_programs.emplace(key, std::move(result)).first->second.get();
}

void Renderer::uploadSoundWaves(const std::vector<glm::vec4>& source,
                                const std::vector<glm::vec4>& shape) {
    // soundwaves.glsl reads only floats at texel centres (llvmpipe pays more for integer
    // textures and integer address maths than for the fetch itself): per cell (u, v, count)
    // of its first entry, and per entry two neighbouring texels, the source's position/front
    // and its shape. A cell's list never crosses a row, so the shader steps along u only.
    const int cellCount = m_soundGrid.width * m_soundGrid.height;
    std::vector<glm::vec4>& grid = m_soundUploadGrid;
    std::vector<glm::vec4>& entries = m_soundUploadEntries;
    grid.assign(std::size_t(std::max(1, cellCount)), glm::vec4(0));
    int rows = 1, column = 0;
    for (int c = 0; c < cellCount; ++c) { // place each list, never across a row
        int count = int(m_soundGrid.cells[std::size_t(c)] & 255u);
        if (count == 0) continue;
        if (column + 2 * count > kEntriesWidth) {
            ++rows;
            column = 0;
        }
        grid[std::size_t(c)] = glm::vec4(float(column), float(rows - 1), float(count), 0);
        column += 2 * count;
    }
    entries.resize(std::size_t(rows) * kEntriesWidth);
    for (int c = 0; c < cellCount; ++c) {
        glm::vec4& g = grid[std::size_t(c)];
        if (g.z == 0) continue;
        std::size_t at = std::size_t(g.y) * kEntriesWidth + std::size_t(g.x);
        std::uint32_t first = m_soundGrid.cells[std::size_t(c)] >> 8;
        for (std::uint32_t e = 0; e < std::uint32_t(g.z); ++e) {
            std::uint32_t index = m_soundGrid.entries[first + e];
            entries[at + 2 * e] = source[index];
            entries[at + 2 * e + 1] = shape[index];
        }
        g.x = (g.x + 0.5f) / float(kEntriesWidth);
        g.y = (g.y + 0.5f) / float(rows);
    }
    // Storage is reallocated only when it must grow (entries) or change size (the grid, whose
    // zero border is what the shader reads outside it); otherwise the texels are replaced.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glActiveTexture(GL_TEXTURE0 + Texture::kScratchUnit);
    glBindTexture(GL_TEXTURE_2D, m_gridTexture);
    glm::ivec2 gridSize(std::max(1, m_soundGrid.width), std::max(1, m_soundGrid.height));
    if (gridSize != m_soundGridTextureSize) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, gridSize.x, gridSize.y, 0, GL_RGBA, GL_FLOAT,
                     grid.data());
        m_soundGridTextureSize = gridSize;
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, gridSize.x, gridSize.y, GL_RGBA, GL_FLOAT,
                        grid.data());
    }
    glBindTexture(GL_TEXTURE_2D, m_entriesTexture);
    if (rows != m_soundEntryRows) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, kEntriesWidth, rows, 0, GL_RGBA, GL_FLOAT,
                     entries.data());
        m_soundEntryRows = rows;
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kEntriesWidth, rows, GL_RGBA, GL_FLOAT,
                        entries.data());
    }
}

ShaderDefines Renderer::textureDefines(const Material& material, core::Diagnostics& diagnostics) {
    ShaderDefines defines;
    for (const char* alias : {"diffuse", "normal", "specular", "map"}) {
        auto it = material.textures.find(alias);
        if (it == material.textures.end()) continue;
        Texture* t = m_textures->get(it->second.file, diagnostics);
        if (t && t->constant() && it->second.scroll == glm::vec2(0)) {
            std::string name = alias;
            for (char& c : name)
                c = char(std::toupper(static_cast<unsigned char>(c)));
            defines.emplace_back("KAGE_CONSTANT_" + name, "1");
        }
    }
    for (const char* alias : {"diffuse", "map"}) {
        auto it = material.textures.find(alias);
        if (it != material.textures.end() && it->second.frames > 1)
            defines.emplace_back(
                std::string("KAGE_FLIPBOOK_") + (alias[0] == 'd' ? "DIFFUSE" : "MAP"), "1");
    }
    auto diffuse = material.textures.find("diffuse"), specular = material.textures.find("specular");
    if (diffuse != material.textures.end() && specular != material.textures.end() &&
        diffuse->second.file == specular->second.file && diffuse->second.scroll == glm::vec2(0) &&
        diffuse->second.frames == 1)
        defines.emplace_back("KAGE_SPECULAR_FROM_DIFFUSE", "1");
    return defines;
}

void Renderer::bindMaterial(Program& p, const Material& material, double time,
                            core::Diagnostics& diagnostics) {
    ShaderProgram& s = *p.shader;
    static const std::map<std::string, int> kUnits{{"diffuse", kUnitDiffuse},
                                                   {"normal", kUnitNormal},
                                                   {"specular", kUnitSpecular},
                                                   {"map", kUnitMap}};
    int extra = kUnitExtra;
    for (const auto& [alias, texture] : material.textures) {
        auto unit = kUnits.find(alias);
        int u = unit != kUnits.end() ? unit->second : extra++;
        Texture::Kind kind = Texture::Kind::Texture2D;
        if (alias == "sky" || alias.find("cube") != std::string::npos) kind = Texture::Kind::Cube;
        Texture* t = m_textures->get(texture.file, diagnostics, kind);
        if (!t) continue;
        t->bind(u);
        std::string uniform = "u" + alias;
        uniform[1] = char(std::toupper(uniform[1]));
        glUniform1i(s.uniform(uniform), u);
        if (t->constant()) {
            glm::vec4 c = t->constantColour();
            glUniform4f(s.uniform(uniform + "Constant"), c.r, c.g, c.b, c.a);
        }
        if (alias == "diffuse")
            glUniform2f(s.uniform("uDiffuseScroll"), texture.scroll.x, texture.scroll.y);
        glUniform2f(s.uniform("u" + std::string(1, char(std::toupper(alias[0]))) + alias.substr(1) +
                              "Scroll"),
                    texture.scroll.x, texture.scroll.y);
    }
    glUniform1f(s.uniform("uSpecularPower"), material.number("specularPower", 32));
    glUniform1f(s.uniform("uGlowStrength"), material.number("glowStrength", 1));
    glUniform1f(s.uniform("uAlphaCutoff"), material.states.alphaCutoff);
    auto tint = material.parameters.find("tint");
    glm::vec4 t =
        tint == material.parameters.end() ? glm::vec4(1) : parseVec4(tint->second, glm::vec4(1));
    glUniform4f(s.uniform("uTint"), t.r, t.g, t.b, t.a);
    glUniform1f(s.uniform("uTime"), float(time));
    if (material.parameters.find("uvScale") == material.parameters.end())
        glUniform2f(s.uniform("uUvScale"), 1, 1);
    for (const auto& [name, value] : material.parameters) {
        if (name == "tint" || name == "specularPower" || name == "glowStrength") continue;
        int location =
            s.uniform("u" + std::string(1, char(std::toupper(name[0]))) + name.substr(1));
        if (location < 0) continue;
        // The number of values says the GLSL type: float, vec2, vec3 or vec4.
        std::istringstream in(value);
        float v[4] = {0, 0, 0, 0};
        int n = 0;
        while (n < 4 && (in >> v[n]))
            ++n;
        if (n == 1)
            glUniform1f(location, v[0]);
        else if (n == 2)
            glUniform2f(location, v[0], v[1]);
        else if (n == 3)
            glUniform3f(location, v[0], v[1], v[2]);
        else if (n == 4)
            glUniform4f(location, v[0], v[1], v[2], v[3]);
    }
}

void Renderer::updateWaveforms(const std::vector<SoundWaveSource>& active,
                               core::Diagnostics& diagnostics) {
    // One layer per distinct waveform of the active sources (the default first), all resampled
    // to the widest; rebuilt only when that set changes.
    std::vector<std::string> paths{m_waveformPath};
    for (const SoundWaveSource& s : active)
        if (!s.waveform.empty() && std::find(paths.begin(), paths.end(), s.waveform) == paths.end())
            paths.push_back(s.waveform);
    std::string key;
    for (const std::string& p : paths)
        key += p + "\n";
    if (key == m_waveformKey && m_waveformTexture) return;
    m_waveformKey = key;
    m_waveformLayers.clear();
    std::vector<std::vector<float>> rows;
    std::size_t width = 1;
    for (const std::string& path : paths) {
        std::vector<float> row;
        std::string error;
        if (auto file = m_files.tryResolve(path, &error)) {
            if (auto image = loadImage(*file, diagnostics, path))
                for (int x = 0; x < image->width; ++x)
                    row.push_back(float(image->at(x, 0)[0]) / 255.0f);
        } else {
            diagnostics.error({path}, "unknown waveform `" + path + "`: " + error);
        }
        if (row.empty()) continue; // its sources use the default (layer 0)
        m_waveformLayers[path] = int(rows.size());
        width = std::max(width, row.size());
        rows.push_back(std::move(row));
    }
    if (rows.empty()) rows.push_back({0.0f});
    std::vector<float> texels;
    for (const std::vector<float>& row : rows)
        for (std::size_t x = 0; x < width; ++x) {
            // Linear resampling onto the common width, texel centres to texel centres.
            float at = width == 1 ? 0.0f : float(x) * float(row.size() - 1) / float(width - 1);
            std::size_t i = std::min(row.size() - 1, std::size_t(at));
            std::size_t j = std::min(row.size() - 1, i + 1);
            texels.push_back(row[i] + (row[j] - row[i]) * (at - float(i)));
        }
    if (!m_waveformTexture) glGenTextures(1, &m_waveformTexture);
    glActiveTexture(GL_TEXTURE0 + Texture::kScratchUnit);
    glBindTexture(GL_TEXTURE_1D_ARRAY, m_waveformTexture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_1D_ARRAY, 0, GL_R32F, GLsizei(width), GLsizei(rows.size()), 0, GL_RED,
                 GL_FLOAT, texels.data());
    glTexParameteri(GL_TEXTURE_1D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_1D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

void Renderer::render(const Camera& camera, double time, core::Diagnostics& diagnostics) {
    FrameStatistics stats;
    stats.meshesPerLod = m_statistics.meshesPerLod;
    m_statistics.meshesPerLod = {0, 0, 0, 0};
    GLint host = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &host);
    const GLenum kColourOnly[1] = {GL_COLOR_ATTACHMENT0},
                 kColourAndGlow[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    if (m_glow) {
        ensureGlowTargets();
        glBindFramebuffer(GL_FRAMEBUFFER, m_glowTargets->framebuffer);
        glDrawBuffers(2, kColourAndGlow);
    }
    glViewport(0, 0, m_width, m_height);
    glClearColor(m_clearColour.r, m_clearColour.g, m_clearColour.b, m_clearColour.a);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (m_glow) {
        const float black[4] = {0, 0, 0, 1};
        glClearBufferfv(GL_COLOR, 1, black);
        glDrawBuffers(1, kColourOnly); // only lit passes write the glow buffer
    }

    // Resolve materials; order draws by sort type, then by program to save state changes.
    struct Draw {
        const DrawItem* item;
        const Material* material;
        float distance;
    };
    std::vector<Draw> draws;
    glm::vec3 sceneMin(1e30f), sceneMax(-1e30f);
    for (const DrawItem& item : m_items) {
        if (item.mesh < 0 || item.mesh >= MeshId(m_meshes.size())) continue;
        const Material* material =
            resolveMaterial(item.material.empty() ? kDefaultMaterial : item.material, diagnostics);
        if (!material) continue;
        const GpuMesh& mesh = *m_meshes[std::size_t(item.mesh)];
        glm::vec3 centre =
            glm::vec3(item.model * glm::vec4((mesh.boundsMin + mesh.boundsMax) * 0.5f, 1));
        for (int corner = 0; corner < 8; ++corner) {
            glm::vec3 p(corner & 1 ? mesh.boundsMax.x : mesh.boundsMin.x,
                        corner & 2 ? mesh.boundsMax.y : mesh.boundsMin.y,
                        corner & 4 ? mesh.boundsMax.z : mesh.boundsMin.z);
            glm::vec3 w = glm::vec3(item.model * glm::vec4(p, 1));
            sceneMin = glm::min(sceneMin, w);
            sceneMax = glm::max(sceneMax, w);
        }
        draws.push_back({&item, material, glm::distance(centre, camera.position)});
    }
    std::stable_sort(draws.begin(), draws.end(), [](const Draw& a, const Draw& b) {
        if (a.material->states.sort != b.material->states.sort)
            return a.material->states.sort < b.material->states.sort;
        if (a.material->states.sort == SortType::Transparent) return a.distance > b.distance;
        return a.material < b.material;
    });

    // Sound wavefront sources active now.
    std::vector<SoundWaveSource> active;
    for (const SoundWaveSource& s : m_sources)
        if (s.active(time) && int(active.size()) < kMaxSoundSources) active.push_back(s);
    stats.soundSources = int(active.size());
    bool sound = !active.empty();
    if (sound && m_soundMode == SoundWaveMode::Culled) {
        m_soundGrid.build(active, time, sceneMin, sceneMax, m_soundCellSize);
        stats.soundGridEntries = int(m_soundGrid.entries.size());
    }

    // Light uniforms, shared by every lit program: points, then boxes, then directionals, each
    // type padded with black lights up to its budget (lighting.glsl compiles the loops with
    // these counts; budgets come in a few sizes so lights coming and going rarely compile).
    std::vector<glm::vec4> lightPosition, lightColour, lightShape;
    glm::ivec3 lightCounts(0), lightBudget(0);
    int realLights = 0;
    for (LightType type : {LightType::Point, LightType::Box, LightType::Directional}) {
        int index = type == LightType::Point ? 0 : type == LightType::Box ? 1 : 2;
        for (const Light& l : m_lights) {
            if (l.type != type || realLights == kMaxLights) continue;
            lightPosition.emplace_back(l.position, 0);
            lightColour.emplace_back(l.colour * l.intensity, 1.0f / std::max(1e-4f, l.range));
            if (type == LightType::Directional) {
                glm::vec3 d = glm::length(l.direction) > 0 ? -glm::normalize(l.direction)
                                                           : glm::vec3(0, 1, 0);
                lightShape.emplace_back(d, 0);
            } else {
                lightShape.emplace_back(l.extents, l.halo ? 1.f : 0.f);
            }
            ++lightCounts[index];
            ++realLights;
        }
        lightBudget[index] = lightBudgetFor(lightCounts[index]);
        for (int pad = lightCounts[index]; pad < lightBudget[index]; ++pad) {
            lightPosition.emplace_back(0, 1e6f, 0, 0);
            lightColour.emplace_back(0, 0, 0, 1);
            lightShape.emplace_back(type == LightType::Directional ? glm::vec4(0, 1, 0, 0)
                                                                   : glm::vec4(1, 1, 1, 0));
        }
    }
    const ShaderDefines lightDefines{{"KAGE_POINT_LIGHTS", std::to_string(lightBudget.x)},
                                     {"KAGE_BOX_LIGHTS", std::to_string(lightBudget.y)},
                                     {"KAGE_DIRECTIONAL_LIGHTS", std::to_string(lightBudget.z)}};
    stats.lights = realLights;
    std::vector<glm::vec4> soundSource, soundShape;
    if (sound) updateWaveforms(active, diagnostics);
    for (const SoundWaveSource& s : active) {
        soundSource.emplace_back(s.position, s.front(time));
        float width = std::max(1e-4f, s.speed * s.duration);
        auto layer = m_waveformLayers.find(s.waveform.empty() ? m_waveformPath : s.waveform);
        float row = layer == m_waveformLayers.end() ? 0.0f : float(layer->second);
        soundShape.emplace_back(1.0f / width, 1.0f / std::max(1e-4f, s.range), row, s.intensity);
    }

    if (sound && m_soundMode == SoundWaveMode::Culled) uploadSoundWaves(soundSource, soundShape);

    float aspect = float(m_width) / float(m_height);
    glm::mat4 viewProjection = camera.projection(aspect) * camera.view();
    m_textures->get("Base/textures/box_attenuation.png", diagnostics)->bind(kUnitBoxAttenuation);
    m_textures->get("Base/textures/halo.png", diagnostics)->bind(kUnitHalo);
    m_textures->get("Base/textures/box_falloff.png", diagnostics)->bind(kUnitFalloff);
    if (sound) {
        glActiveTexture(GL_TEXTURE0 + kUnitWaveform);
        glBindTexture(GL_TEXTURE_1D_ARRAY, m_waveformTexture);
        glActiveTexture(GL_TEXTURE0 + kUnitGrid);
        glBindTexture(GL_TEXTURE_2D, m_gridTexture);
        glActiveTexture(GL_TEXTURE0 + kUnitEntries);
        glBindTexture(GL_TEXTURE_2D, m_entriesTexture);
    }

    m_statistics.drawCalls = 0;
    m_statistics.trianglesDrawn = 0;
    if (!m_skyMaterial.empty())
        drawScreenPasses(m_skyMaterial, glm::inverse(viewProjection), nullptr, time, diagnostics);

    Program* current = nullptr;
    const Material* boundMaterial = nullptr;
    for (const Draw& draw : draws) {
        const Material& material = *draw.material;
        applyStates(material.states);
        const GpuMesh& mesh = *m_meshes[std::size_t(draw.item->mesh)];
        for (const MaterialPass& pass : material.passes) {
            ShaderDefines extra;
            if (pass.lighting) {
                extra = lightDefines;
                ShaderDefines textures = textureDefines(material, diagnostics);
                extra.insert(extra.end(), textures.begin(), textures.end());
            }
            Program* p = program(pass, pass.lighting && sound, diagnostics, extra);
            if (!p) continue;
            if (m_glow) {
                if (pass.lighting)
                    glDrawBuffers(2, kColourAndGlow);
                else
                    glDrawBuffers(1, kColourOnly);
            }
            ShaderProgram& s = *p->shader;
            if (p != current) {
                s.use();
                current = p;
                boundMaterial = nullptr;
                glUniformMatrix4fv(s.uniform("uViewProjection"), 1, GL_FALSE,
                                   glm::value_ptr(viewProjection));
                glUniform3fv(s.uniform("uCameraPosition"), 1, glm::value_ptr(camera.position));
                glUniform3fv(s.uniform("uAmbient"), 1, glm::value_ptr(m_ambient));
                if (!lightPosition.empty()) {
                    glUniform4fv(s.uniform("uLightPosition[0]"), GLsizei(lightPosition.size()),
                                 glm::value_ptr(lightPosition[0]));
                    glUniform4fv(s.uniform("uLightColour[0]"), GLsizei(lightColour.size()),
                                 glm::value_ptr(lightColour[0]));
                    glUniform4fv(s.uniform("uLightShape[0]"), GLsizei(lightShape.size()),
                                 glm::value_ptr(lightShape[0]));
                }
                glUniform1i(s.uniform("uBoxAttenuation"), kUnitBoxAttenuation);
                glUniform1i(s.uniform("uHaloAttenuation"), kUnitHalo);
                glUniform1i(s.uniform("uBoxFalloff"), kUnitFalloff);
                if (p->sound) {
                    glUniform1i(s.uniform("uSoundCount"), GLint(soundSource.size()));
                    glUniform4fv(s.uniform("uSoundSource[0]"), GLsizei(soundSource.size()),
                                 glm::value_ptr(soundSource[0]));
                    glUniform4fv(s.uniform("uSoundShape[0]"), GLsizei(soundShape.size()),
                                 glm::value_ptr(soundShape[0]));
                    glUniform3fv(s.uniform("uSoundColour"), 1, glm::value_ptr(m_soundColour));
                    glUniform1i(s.uniform("uSoundWaveforms"), kUnitWaveform);
                    glUniform1i(s.uniform("uSoundGrid"), kUnitGrid);
                    glUniform1i(s.uniform("uSoundEntries"), kUnitEntries);
                    glUniform4f(
                        s.uniform("uSoundGridTransform"), m_soundGrid.origin.x,
                        m_soundGrid.origin.z,
                        1.0f / (m_soundGrid.cellSize * float(std::max(1, m_soundGrid.width))),
                        1.0f / (m_soundGrid.cellSize * float(std::max(1, m_soundGrid.height))));
                    glUniform1f(s.uniform("uSoundEntryStep"), 1.0f / float(kEntriesWidth));
                }
            }
            if (boundMaterial != &material) {
                bindMaterial(*p, material, time, diagnostics);
                boundMaterial = &material;
            }
            for (const char* alias : {"diffuse", "map"}) {
                const MaterialTexture* t = material.texture(alias);
                if (!t || t->frames <= 1) continue;
                // Frames stacked top to bottom; v runs bottom to top: frame k is row frames - 1 -
                // k.
                int frame = flipbookFrame(*t, draw.item->animationStart, time);
                glUniform2f(s.uniform(alias[0] == 'd' ? "uDiffuseFlipbook" : "uMapFlipbook"),
                            float(t->frames), float(t->frames - 1 - frame));
            }
            glUniformMatrix4fv(s.uniform("uModel"), 1, GL_FALSE, glm::value_ptr(draw.item->model));
            glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(draw.item->model));
            glUniformMatrix3fv(s.uniform("uNormalMatrix"), 1, GL_FALSE,
                               glm::value_ptr(normalMatrix));
            glBindVertexArray(mesh.vao);
            if (!mesh.hasColours) glVertexAttrib4f(4, 1, 1, 1, 1);
            glDrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
            ++stats.drawCalls;
            stats.trianglesDrawn += mesh.indexCount / 3;
        }
    }
    glBindVertexArray(0);
    if (m_glow) glDrawBuffers(1, kColourOnly);
    if (!m_particles.empty()) drawParticles(camera, viewProjection, time, diagnostics);
    if (m_glow) compositeGlow(host, time, diagnostics);
    if (!m_overlays.empty()) drawScreenPasses("", glm::mat4(1), &m_overlays, time, diagnostics);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    stats.drawCalls += m_statistics.drawCalls;
    stats.trianglesDrawn += m_statistics.trianglesDrawn;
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
