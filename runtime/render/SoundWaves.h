#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace kage::render {

/** One sound made visible as a travelling wavefront (the thesis's per-fragment approach). */
struct SoundWaveSource {
    glm::vec3 position{0, 0, 0};
    double startTime = 0;   // seconds, on the clock the renderer is given
    float speed = 8;        // metres per second the wave travels
    float duration = 0.25f; // seconds the waveform lasts: the ring is speed * duration wide
    float range = 10;       // metres at which it has faded to nothing
    float intensity = 1;
    std::string
        waveform; // package path of its waveform image (first row); empty: the renderer's default

    /** Radius of the wavefront at `time` (negative before the sound starts). */
    float front(double time) const { return float(time - startTime) * speed; }
    /** Whether any point can still receive the wave at `time`. */
    bool active(double time) const {
        float f = front(time);
        return f >= 0 && f - speed * duration <= range;
    }
};

/**
 * The CPU side of the fast wavefront: sources binned into a world-space grid of (x, z) cells,
 * each cell listing the sources whose ring (between front - width and front, within range)
 * can touch the cell's box (with the scene's height range). A fragment then loops over its
 * cell's list only, so fragments no ring covers pay one texel fetch. The lists are packed for
 * upload: `cells` holds `first << 8 | count` per cell (row-major, x fastest) and `entries`
 * the source indices. The test is conservative, so the image equals the plain loop's.
 */
struct SoundWaveGrid {
    glm::vec3 origin{0, 0, 0}; // world x, (unused), z of the grid's corner
    float cellSize = 0.5f;
    int width = 0;  // cells along x
    int height = 0; // cells along z
    std::vector<std::uint32_t> cells;
    std::vector<std::uint32_t> entries;

    /**
     * Rebuilds the grid for the sources active at `time` (indices into `sources`), clipped to
     * the scene's bounds [sceneMin, sceneMax]. Cells are at least `cellSize` wide; the grid is
     * kept within `maxCells` per side.
     */
    void build(const std::vector<SoundWaveSource>& sources, double time, glm::vec3 sceneMin,
               glm::vec3 sceneMax, float cellSize = 0.5f, int maxCells = 256);
};

} // namespace kage::render
