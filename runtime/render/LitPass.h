#pragma once

// Private to kage_render (see DrawContext.h).

#include "runtime/render/DrawContext.h"

#include <glm/vec4.hpp>

#include <memory>
#include <vector>

namespace kage::render {

class SoundWavePass;

/**
 * The scene's meshes with their materials: lit passes with the frame's lights (and the sound
 * wavefront), the others as their materials say. Each frame: collect() the draws, setLights(),
 * bindTextures(), then draw(). Draws are ordered by the material's sort type (background,
 * opaque, alpha-tested, transparent back to front, overlay), within a type by material to save
 * state changes; each pass of a material is drawn in order.
 */
class LitPass {
public:
    /** Resolves each item's material (items with an unknown mesh or material are skipped),
     * orders the draws, and takes the world bounds of everything drawn. */
    void collect(const std::vector<DrawItem>& items,
                 const std::vector<std::unique_ptr<GpuMesh>>& meshes, glm::vec3 eye,
                 DrawContext& context, core::Diagnostics& diagnostics);
    /** The world bounds of the collected draws (min > max when there are none). */
    glm::vec3 sceneMin() const { return m_sceneMin; }
    glm::vec3 sceneMax() const { return m_sceneMax; }

    /**
     * The light uniforms every lit program shares: points, then boxes, then directionals (at
     * most 16 lights in all, in submission order within a type), each type padded with black
     * lights up to its budget. lighting.glsl compiles its loops with these counts; budgets come
     * in a few sizes so lights coming and going rarely compile. Returns the lights drawn.
     */
    int setLights(const std::vector<Light>& lights);
    /** Binds the box attenuation, halo and box falloff textures lit programs sample. */
    void bindTextures(const Frame& frame);
    void draw(const Frame& frame, glm::vec3 ambient, const SoundWavePass& sound);

private:
    struct Draw {
        const DrawItem* item;
        const GpuMesh* mesh;
        const Material* material;
        float distance; // of its bounds' centre from the eye
    };
    void setFrameUniforms(const Frame& frame, ShaderProgram& shader, glm::vec3 ambient);

    std::vector<Draw> m_draws;
    glm::vec3 m_sceneMin{0}, m_sceneMax{0};
    std::vector<glm::vec4> m_lightPosition, m_lightColour, m_lightShape;
    ShaderDefines m_lightDefines;
};

} // namespace kage::render
