#pragma once

namespace kage::studio::viewport {

/** The viewport's colours in one place (the image baseline depends on every one of them). */

/** Colours told apart on a dark background; each mesh file gets the next. */
inline constexpr double kPalette[][3] = {{0.62, 0.60, 0.55}, {0.75, 0.38, 0.30},
                                         {0.33, 0.52, 0.80}, {0.40, 0.68, 0.64},
                                         {0.45, 0.66, 0.40}, {0.62, 0.48, 0.75}};
/** A selected mesh; no palette colour is near it. */
inline constexpr double kHighlight[3] = {1.0, 0.55, 0.0};
/** The LOD preview: level 0 (full mesh) green, 1 yellow, 2 orange, 3 red. */
inline constexpr double kLodColours[4][3] = {
    {0.30, 0.80, 0.35}, {0.92, 0.85, 0.25}, {0.95, 0.52, 0.15}, {0.88, 0.20, 0.20}};
/** A selected icon, trigger box or picked waypoint. */
inline constexpr unsigned char kSelected[3] = {255, 140, 0};
/** The gizmo's x, y and z handles. */
inline constexpr double kAxisColours[3][3] = {
    {0.95, 0.25, 0.25}, {0.35, 0.9, 0.3}, {0.3, 0.5, 1.0}};

} // namespace kage::studio::viewport
