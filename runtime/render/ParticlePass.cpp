#include "runtime/render/ParticlePass.h"

#include "runtime/render/Particles.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace kage::render {

ParticlePass::~ParticlePass() {
    if (m_vao) {
        glDeleteBuffers(2, m_buffers);
        glDeleteVertexArrays(1, &m_vao);
    }
}

void ParticlePass::draw(const Frame& frame, const std::vector<const ParticleSystem*>& systems) {
    const Camera& camera = frame.camera;
    glm::vec3 forward = glm::normalize(camera.forward);
    glm::vec3 right = glm::normalize(
        glm::cross(forward, std::abs(forward.y) > 0.999f ? glm::vec3(0, 0, -1) : camera.up));
    glm::vec3 up = glm::cross(right, forward);
    if (!m_vao) {
        glGenVertexArrays(1, &m_vao);
        glGenBuffers(2, m_buffers);
        glBindVertexArray(m_vao);
        glBindBuffer(GL_ARRAY_BUFFER, m_buffers[0]);
        const GLsizei stride = 9 * sizeof(float);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
        glEnableVertexAttribArray(3);
        glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<void*>(3 * sizeof(float)));
        glEnableVertexAttribArray(4);
        glVertexAttribPointer(4, 4, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<void*>(5 * sizeof(float)));
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_buffers[1]);
    }
    std::vector<float> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<const Particle*> order;
    for (const ParticleSystem* system : systems) {
        if (system->particles().empty()) continue;
        const Material* material =
            frame.context.resolveMaterial(system->settings().material(), frame.diagnostics);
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
        glBindVertexArray(m_vao);
        glBindBuffer(GL_ARRAY_BUFFER, m_buffers[0]);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(),
                     GL_STREAM_DRAW);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * 4), indices.data(),
                     GL_STREAM_DRAW);
        frame.context.applyStates(material->states);
        for (const MaterialPass& pass : material->passes) {
            MaterialProgram* p = frame.context.program(pass, frame.diagnostics);
            if (!p) continue;
            p->shader->use();
            frame.context.bindMaterial(*p, *material, frame.time, frame.diagnostics);
            glUniformMatrix4fv(p->shader->uniform("uViewProjection"), 1, GL_FALSE,
                               glm::value_ptr(frame.viewProjection));
            glBindVertexArray(m_vao);
            glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, nullptr);
            ++frame.statistics.drawCalls;
            frame.statistics.trianglesDrawn += GLsizei(indices.size() / 3);
        }
    }
    glBindVertexArray(0);
}

} // namespace kage::render
