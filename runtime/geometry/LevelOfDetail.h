#pragma once

#include <array>

namespace kage::geometry {

/**
 * Picks the level of detail to draw from the camera distance, with hysteresis so a camera
 * hovering at a switch distance does not make the mesh flicker: a coarser level is taken as
 * soon as `distance` reaches its switch distance; a finer level returns only once `distance`
 * is below the coarser level's switch distance by the fraction `hysteresis`.
 * Level 0 is the full mesh; `levels` (0..3) says how many coarser levels exist; `current` is
 * the level drawn last frame.
 * \code
 * int lod = selectLevelOfDetail(25.f, 0, {20, 40, 60}, 3, 0.1f); // 1
 * lod = selectLevelOfDetail(19.f, lod, {20, 40, 60}, 3, 0.1f);   // still 1 (needs < 18)
 * \endcode
 */
inline int selectLevelOfDetail(float distance, int current,
                               const std::array<float, 3>& switchDistances, int levels,
                               float hysteresis) {
    if (current > levels) current = levels;
    if (current < 0) current = 0;
    while (current < levels && distance >= switchDistances[std::size_t(current)])
        ++current;
    while (current > 0 &&
           distance < switchDistances[std::size_t(current - 1)] * (1.0f - hysteresis))
        --current;
    return current;
}

} // namespace kage::geometry
