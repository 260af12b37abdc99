#pragma once

// Private to kage_render (see DrawContext.h).

#include "runtime/render/DrawContext.h"

#include <memory>

namespace kage::render {

/**
 * The glow post-process. While it is on, the frame is drawn offscreen into a colour and a glow
 * attachment (bindTarget, clearGlowBuffer); only lit passes write the glow attachment (their
 * materials' `map` textures). composite() then blurs the glow at half size, horizontally then
 * vertically, and draws colour + intensity x blurred glow into the host's framebuffer.
 */
class GlowPass {
public:
    GlowPass();
    ~GlowPass();
    GlowPass(const GlowPass&) = delete;
    GlowPass& operator=(const GlowPass&) = delete;

    /** Binds the offscreen target (made, or remade when the size changed) with both attachments
     * drawn. */
    void bindTarget(int width, int height);
    /** Clears the glow attachment to black and leaves only the colour attachment drawn (after
     * the frame's clear). */
    void clearGlowBuffer();
    /** Which attachments the next draws write: colour and glow (lit passes) or colour only. */
    static void drawColourAndGlow();
    static void drawColourOnly();
    /** Blurs the glow and composites the frame into `hostFramebuffer`. */
    void composite(const Frame& frame, GLuint hostFramebuffer, float intensity);

private:
    struct Targets;
    std::unique_ptr<Targets> m_targets;
};

} // namespace kage::render
