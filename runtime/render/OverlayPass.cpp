#include "runtime/render/OverlayPass.h"

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

namespace kage::render {

namespace {

/** Each pass of the material at `path` on the unit quad: full screen with white colour, or
 * placed and tinted by `quad`. */
void drawScreenQuad(const Frame& frame, const std::string& path,
                    const glm::mat4& inverseViewProjection, const OverlayQuad* quad) {
    DrawContext& context = frame.context;
    const Material* material = context.resolveMaterial(path, frame.diagnostics);
    if (!material) return;
    context.applyStates(material->states);
    for (const MaterialPass& pass : material->passes) {
        MaterialProgram* p = context.program(pass, frame.diagnostics);
        if (!p) continue;
        ShaderProgram& s = *p->shader;
        s.use();
        context.bindMaterial(*p, *material, frame.time, frame.diagnostics);
        glUniformMatrix4fv(s.uniform("uInverseViewProjection"), 1, GL_FALSE,
                           glm::value_ptr(inverseViewProjection));
        if (quad) {
            // Pixels from the top left to NDC.
            float x0 = quad->position.x / float(frame.width) * 2 - 1,
                  x1 = (quad->position.x + quad->size.x) / float(frame.width) * 2 - 1;
            float y0 = 1 - (quad->position.y + quad->size.y) / float(frame.height) * 2,
                  y1 = 1 - quad->position.y / float(frame.height) * 2;
            glUniform4f(s.uniform("uRect"), x0, y0, x1, y1);
            glUniform4fv(s.uniform("uUvRect"), 1, glm::value_ptr(quad->uv));
            glUniform4fv(s.uniform("uColour"), 1, glm::value_ptr(quad->colour));
        } else {
            glUniform4f(s.uniform("uColour"), 1, 1, 1, 1);
        }
        glBindVertexArray(context.screenQuad());
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        ++frame.statistics.drawCalls;
        frame.statistics.trianglesDrawn += 2;
    }
}

} // namespace

void drawSkydome(const Frame& frame, const std::string& material) {
    drawScreenQuad(frame, material, glm::inverse(frame.viewProjection), nullptr);
    glBindVertexArray(0);
}

void drawOverlays(const Frame& frame, const std::vector<OverlayQuad>& overlays) {
    for (const OverlayQuad& quad : overlays)
        drawScreenQuad(frame, quad.material, glm::mat4(1), &quad);
    glBindVertexArray(0);
}

} // namespace kage::render
