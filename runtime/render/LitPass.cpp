#include "runtime/render/LitPass.h"

#include "runtime/render/GlowPass.h"
#include "runtime/render/SoundWavePass.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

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

} // namespace

void LitPass::collect(const std::vector<DrawItem>& items,
                      const std::vector<std::unique_ptr<GpuMesh>>& meshes, glm::vec3 eye,
                      DrawContext& context, core::Diagnostics& diagnostics) {
    m_draws.clear();
    m_sceneMin = glm::vec3(1e30f);
    m_sceneMax = glm::vec3(-1e30f);
    for (const DrawItem& item : items) {
        if (item.mesh < 0 || item.mesh >= MeshId(meshes.size())) continue;
        const Material* material = context.resolveMaterial(
            item.material.empty() ? kDefaultMaterial : item.material, diagnostics);
        if (!material) continue;
        const GpuMesh& mesh = *meshes[std::size_t(item.mesh)];
        glm::vec3 centre =
            glm::vec3(item.model * glm::vec4((mesh.boundsMin + mesh.boundsMax) * 0.5f, 1));
        for (int corner = 0; corner < 8; ++corner) {
            glm::vec3 p(corner & 1 ? mesh.boundsMax.x : mesh.boundsMin.x,
                        corner & 2 ? mesh.boundsMax.y : mesh.boundsMin.y,
                        corner & 4 ? mesh.boundsMax.z : mesh.boundsMin.z);
            glm::vec3 w = glm::vec3(item.model * glm::vec4(p, 1));
            m_sceneMin = glm::min(m_sceneMin, w);
            m_sceneMax = glm::max(m_sceneMax, w);
        }
        m_draws.push_back({&item, &mesh, material, glm::distance(centre, eye)});
    }
    std::stable_sort(m_draws.begin(), m_draws.end(), [](const Draw& a, const Draw& b) {
        if (a.material->states.sort != b.material->states.sort)
            return a.material->states.sort < b.material->states.sort;
        if (a.material->states.sort == SortType::Transparent) return a.distance > b.distance;
        return a.material < b.material;
    });
}

int LitPass::setLights(const std::vector<Light>& lights) {
    m_lightPosition.clear();
    m_lightColour.clear();
    m_lightShape.clear();
    glm::ivec3 counts(0), budget(0);
    int drawn = 0;
    for (LightType type : {LightType::Point, LightType::Box, LightType::Directional}) {
        int index = type == LightType::Point ? 0 : type == LightType::Box ? 1 : 2;
        for (const Light& l : lights) {
            if (l.type != type || drawn == kMaxLights) continue;
            m_lightPosition.emplace_back(l.position, 0);
            m_lightColour.emplace_back(l.colour * l.intensity, 1.0f / std::max(1e-4f, l.range));
            if (type == LightType::Directional) {
                glm::vec3 d = glm::length(l.direction) > 0 ? -glm::normalize(l.direction)
                                                           : glm::vec3(0, 1, 0);
                m_lightShape.emplace_back(d, 0);
            } else {
                m_lightShape.emplace_back(l.extents, l.halo ? 1.f : 0.f);
            }
            ++counts[index];
            ++drawn;
        }
        budget[index] = lightBudgetFor(counts[index]);
        for (int pad = counts[index]; pad < budget[index]; ++pad) {
            m_lightPosition.emplace_back(0, 1e6f, 0, 0);
            m_lightColour.emplace_back(0, 0, 0, 1);
            m_lightShape.emplace_back(type == LightType::Directional ? glm::vec4(0, 1, 0, 0)
                                                                     : glm::vec4(1, 1, 1, 0));
        }
    }
    m_lightDefines = {{"KAGE_POINT_LIGHTS", std::to_string(budget.x)},
                      {"KAGE_BOX_LIGHTS", std::to_string(budget.y)},
                      {"KAGE_DIRECTIONAL_LIGHTS", std::to_string(budget.z)}};
    return drawn;
}

void LitPass::bindTextures(const Frame& frame) {
    TextureCache& textures = frame.context.textures();
    textures.get("Base/textures/box_attenuation.png", frame.diagnostics)->bind(kUnitBoxAttenuation);
    textures.get("Base/textures/halo.png", frame.diagnostics)->bind(kUnitHalo);
    textures.get("Base/textures/box_falloff.png", frame.diagnostics)->bind(kUnitFalloff);
}

void LitPass::setFrameUniforms(const Frame& frame, ShaderProgram& s, glm::vec3 ambient) {
    glUniformMatrix4fv(s.uniform("uViewProjection"), 1, GL_FALSE,
                       glm::value_ptr(frame.viewProjection));
    glUniform3fv(s.uniform("uCameraPosition"), 1, glm::value_ptr(frame.camera.position));
    glUniform3fv(s.uniform("uAmbient"), 1, glm::value_ptr(ambient));
    if (!m_lightPosition.empty()) {
        glUniform4fv(s.uniform("uLightPosition[0]"), GLsizei(m_lightPosition.size()),
                     glm::value_ptr(m_lightPosition[0]));
        glUniform4fv(s.uniform("uLightColour[0]"), GLsizei(m_lightColour.size()),
                     glm::value_ptr(m_lightColour[0]));
        glUniform4fv(s.uniform("uLightShape[0]"), GLsizei(m_lightShape.size()),
                     glm::value_ptr(m_lightShape[0]));
    }
    glUniform1i(s.uniform("uBoxAttenuation"), kUnitBoxAttenuation);
    glUniform1i(s.uniform("uHaloAttenuation"), kUnitHalo);
    glUniform1i(s.uniform("uBoxFalloff"), kUnitFalloff);
}

void LitPass::draw(const Frame& frame, glm::vec3 ambient, const SoundWavePass& sound) {
    DrawContext& context = frame.context;
    const ShaderDefines::value_type soundVariant = sound.variant();
    MaterialProgram* current = nullptr;
    const Material* boundMaterial = nullptr;
    for (const Draw& draw : m_draws) {
        const Material& material = *draw.material;
        context.applyStates(material.states);
        const GpuMesh& mesh = *draw.mesh;
        for (const MaterialPass& pass : material.passes) {
            ShaderDefines extra;
            if (pass.lighting) {
                extra = m_lightDefines;
                ShaderDefines textures = context.textureDefines(material, frame.diagnostics);
                extra.insert(extra.end(), textures.begin(), textures.end());
            }
            MaterialProgram* p =
                context.program(pass, frame.diagnostics, extra,
                                pass.lighting && sound.active() ? &soundVariant : nullptr);
            if (!p) continue;
            if (frame.glow) {
                if (pass.lighting)
                    GlowPass::drawColourAndGlow();
                else
                    GlowPass::drawColourOnly();
            }
            ShaderProgram& s = *p->shader;
            if (p != current) {
                s.use();
                current = p;
                boundMaterial = nullptr;
                setFrameUniforms(frame, s, ambient);
                if (p->sound) sound.setUniforms(s);
            }
            if (boundMaterial != &material) {
                context.bindMaterial(*p, material, frame.time, frame.diagnostics);
                boundMaterial = &material;
            }
            for (const char* alias : {"diffuse", "map"}) {
                const MaterialTexture* t = material.texture(alias);
                if (!t || t->frames <= 1) continue;
                // Frames stacked top to bottom; v runs bottom to top: frame k is row frames - 1 -
                // k.
                int frameIndex = flipbookFrame(*t, draw.item->animationStart, frame.time);
                glUniform2f(s.uniform(alias[0] == 'd' ? "uDiffuseFlipbook" : "uMapFlipbook"),
                            float(t->frames), float(t->frames - 1 - frameIndex));
            }
            glUniformMatrix4fv(s.uniform("uModel"), 1, GL_FALSE, glm::value_ptr(draw.item->model));
            glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(draw.item->model));
            glUniformMatrix3fv(s.uniform("uNormalMatrix"), 1, GL_FALSE,
                               glm::value_ptr(normalMatrix));
            glBindVertexArray(mesh.vao);
            if (!mesh.hasColours) glVertexAttrib4f(4, 1, 1, 1, 1);
            glDrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
            ++frame.statistics.drawCalls;
            frame.statistics.trianglesDrawn += mesh.indexCount / 3;
        }
    }
    glBindVertexArray(0);
}

} // namespace kage::render
