#pragma once

// Private to kage_render (see DrawContext.h).

#include "runtime/render/DrawContext.h"

#include <string>
#include <vector>

namespace kage::render {

/**
 * Materials drawn on the unit quad in screen space: the skydome behind the scene (full screen,
 * its shader given the inverse view-projection to find each pixel's direction) and the
 * overlays over the finished frame, in submission order, each placed by its OverlayQuad.
 */
void drawSkydome(const Frame& frame, const std::string& material);
void drawOverlays(const Frame& frame, const std::vector<OverlayQuad>& overlays);

} // namespace kage::render
