#pragma once

// Private to kage_render (see DrawContext.h).

#include "runtime/render/DrawContext.h"

#include <vector>

namespace kage::render {

class ParticleSystem;

/**
 * Particle systems' live particles as camera-facing billboards, drawn after the scene's meshes:
 * each system in submission order with its material, its particles back to front so alpha
 * blending composites correctly. The vertices (position, uv in attribute 3, colour in
 * attribute 4) are streamed into one buffer pair each draw.
 */
class ParticlePass {
public:
    ParticlePass() = default;
    ~ParticlePass();
    ParticlePass(const ParticlePass&) = delete;
    ParticlePass& operator=(const ParticlePass&) = delete;

    void draw(const Frame& frame, const std::vector<const ParticleSystem*>& systems);

private:
    GLuint m_vao = 0, m_buffers[2] = {0, 0};
};

} // namespace kage::render
