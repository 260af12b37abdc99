#pragma once

#include "runtime/render/Renderer.h"

#include <string_view>
#include <vector>

namespace kage::render {

/**
 * Text for the HUD as overlay quads: a built-in 5 x 7 pixel font (capitals, digits and common
 * punctuation; lower case is drawn as capitals, anything else as `?`), each lit run of a glyph
 * row one quad, so no font file or texture is needed. `pixel` is the size of one font pixel in
 * window pixels; a glyph advances 6 font pixels.
 * \code
 * for (const OverlayQuad& q : textQuads("MISSION COMPLETE", {20, 40}, 4, {1, 1, 1, 1}))
 *     renderer.submit(q);
 * \endcode
 */
std::vector<OverlayQuad> textQuads(std::string_view text, glm::vec2 topLeft, float pixel,
                                   glm::vec4 colour);

/** The width in window pixels textQuads draws `text` at (no trailing gap). */
float textWidth(std::string_view text, float pixel);

/** Font pixels of a glyph row and of a glyph's height. */
inline constexpr int kGlyphColumns = 5, kGlyphRows = 7;

} // namespace kage::render
