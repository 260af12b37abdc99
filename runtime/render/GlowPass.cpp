#include "runtime/render/GlowPass.h"

#include <algorithm>

namespace kage::render {

namespace {

const GLenum kColourOnly[1] = {GL_COLOR_ATTACHMENT0},
             kColourAndGlow[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};

} // namespace

struct GlowPass::Targets {
    int width = 0, height = 0;
    GLuint framebuffer = 0, colour = 0, glow = 0, depth = 0;
    GLuint blurFramebuffer[2] = {0, 0}, blurTexture[2] = {0, 0};
    ~Targets() {
        glDeleteFramebuffers(1, &framebuffer);
        glDeleteFramebuffers(2, blurFramebuffer);
        glDeleteTextures(1, &colour);
        glDeleteTextures(1, &glow);
        glDeleteTextures(2, blurTexture);
        glDeleteRenderbuffers(1, &depth);
    }
};

GlowPass::GlowPass() = default;
GlowPass::~GlowPass() = default;

void GlowPass::bindTarget(int width, int height) {
    if (!m_targets || m_targets->width != width || m_targets->height != height) {
        m_targets = std::make_unique<Targets>();
        Targets& g = *m_targets;
        g.width = width;
        g.height = height;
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
        texture(g.colour, width, height);
        texture(g.glow, width, height);
        glGenRenderbuffers(1, &g.depth);
        glBindRenderbuffer(GL_RENDERBUFFER, g.depth);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
        glGenFramebuffers(1, &g.framebuffer);
        glBindFramebuffer(GL_FRAMEBUFFER, g.framebuffer);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.colour, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, g.glow, 0);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                  g.depth);
        glGenFramebuffers(2, g.blurFramebuffer);
        for (int i = 0; i < 2; ++i) {
            texture(g.blurTexture[i], std::max(1, width / 2), std::max(1, height / 2));
            glBindFramebuffer(GL_FRAMEBUFFER, g.blurFramebuffer[i]);
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                                   g.blurTexture[i], 0);
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, m_targets->framebuffer);
    drawColourAndGlow();
}

void GlowPass::clearGlowBuffer() {
    const float black[4] = {0, 0, 0, 1};
    glClearBufferfv(GL_COLOR, 1, black);
    drawColourOnly(); // only lit passes write the glow buffer
}

void GlowPass::drawColourAndGlow() {
    glDrawBuffers(2, kColourAndGlow);
}

void GlowPass::drawColourOnly() {
    glDrawBuffers(1, kColourOnly);
}

void GlowPass::composite(const Frame& frame, GLuint host, float intensity) {
    Targets& g = *m_targets;
    MaterialPass blur{"glowBlur",
                      "Base/shaders/fullscreen.vert",
                      "Base/shaders/glow.frag",
                      {{"GLOW_BLUR", ""}},
                      false};
    MaterialPass composite{
        "glowComposite", "Base/shaders/fullscreen.vert", "Base/shaders/glow.frag", {}, false};
    MaterialProgram* blurProgram = frame.context.program(blur, frame.diagnostics);
    MaterialProgram* compositeProgram = frame.context.program(composite, frame.diagnostics);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(frame.context.screenQuad());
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
    glBindFramebuffer(GL_FRAMEBUFFER, host);
    glViewport(0, 0, frame.width, frame.height);
    if (compositeProgram) {
        compositeProgram->shader->use();
        glActiveTexture(GL_TEXTURE0 + kUnitExtra);
        glBindTexture(GL_TEXTURE_2D, g.colour);
        glActiveTexture(GL_TEXTURE0 + kUnitExtra + 1);
        glBindTexture(GL_TEXTURE_2D, blurProgram ? g.blurTexture[1] : g.glow);
        glUniform1i(compositeProgram->shader->uniform("uSource"), kUnitExtra);
        glUniform1i(compositeProgram->shader->uniform("uGlow"), kUnitExtra + 1);
        glUniform1f(compositeProgram->shader->uniform("uGlowIntensity"), intensity);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    glBindVertexArray(0);
}

} // namespace kage::render
