#include "runtime/render/SoundWaves.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace kage::render {

void SoundWaveGrid::build(const std::vector<SoundWaveSource>& sources, double time,
                          glm::vec3 sceneMin, glm::vec3 sceneMax, float requestedCellSize,
                          int maxCells) {
    cells.clear();
    entries.clear();
    width = height = 0;
    // Area any active ring can reach, clipped to the scene.
    glm::vec3 lo(1e30f), hi(-1e30f);
    bool any = false;
    for (const SoundWaveSource& s : sources) {
        if (!s.active(time)) continue;
        float reach = std::min(s.front(time), s.range);
        lo = glm::min(lo, s.position - glm::vec3(reach));
        hi = glm::max(hi, s.position + glm::vec3(reach));
        any = true;
    }
    if (!any) return;
    lo = glm::max(lo, sceneMin);
    hi = glm::min(hi, sceneMax);
    if (lo.x > hi.x || lo.z > hi.z) return;
    float extent = std::max(hi.x - lo.x, hi.z - lo.z);
    cellSize = std::max(requestedCellSize, extent / float(maxCells));
    origin = {lo.x, 0, lo.z};
    width = std::max(1, int(std::ceil((hi.x - lo.x) / cellSize)));
    height = std::max(1, int(std::ceil((hi.z - lo.z) / cellSize)));
    // Per source and grid row, the cells its ring can touch are one run along x minus the
    // run of cells lying wholly inside the ring's inner edge (both found analytically from
    // the cell's nearest and farthest distances to the source). Two passes, counting then
    // filling, keep each cell's list in source order, so the shader sums in the same order
    // as the reference loop.
    struct Run {
        std::uint16_t source;
        int z, x0, x1, hole0, hole1; // cells x0..x1 of row z, except hole0..hole1
    };
    std::vector<Run> runs;
    const float margin = 1e-3f; // metres: keeps float rounding on the ring's edges inside the test
    float yLo = sceneMin.y, yHi = sceneMax.y;
    std::vector<std::uint32_t> counts(std::size_t(width) * std::size_t(height) + 1, 0);
    for (std::size_t i = 0; i < sources.size(); ++i) {
        const SoundWaveSource& s = sources[i];
        if (!s.active(time)) continue;
        float outer = std::min(s.front(time), s.range) + margin;
        float inner = s.front(time) - s.speed * s.duration - margin;
        int z0 = std::max(0, int(std::floor((s.position.z - outer - origin.z) / cellSize)));
        int z1 =
            std::min(height - 1, int(std::floor((s.position.z + outer - origin.z) / cellSize)));
        float dy0 = std::max({0.0f, yLo - s.position.y, s.position.y - yHi});
        float dy1 = std::max(std::abs(yLo - s.position.y), std::abs(yHi - s.position.y));
        float sx = (s.position.x - origin.x) / cellSize; // source x in cells
        for (int z = z0; z <= z1; ++z) {
            float cz0 = origin.z + float(z) * cellSize, cz1 = cz0 + cellSize;
            float dz0 = std::max({0.0f, cz0 - s.position.z, s.position.z - cz1});
            float dz1 = std::max(std::abs(cz0 - s.position.z), std::abs(cz1 - s.position.z));
            // Nearest distance within reach: |dx| <= reach, i.e. cells overlapping [sx - reach, sx
            // + reach].
            float reach2 = outer * outer - dy0 * dy0 - dz0 * dz0;
            if (reach2 < 0) continue;
            float reach = std::sqrt(reach2) / cellSize;
            Run run{std::uint16_t(i),
                    z,
                    std::max(0, int(std::floor(sx - reach))),
                    std::min(width - 1, int(std::floor(sx + reach))),
                    0,
                    -1};
            if (run.x0 > run.x1) continue;
            // Farthest distance below the inner edge: both x edges within `hole` of the source.
            float hole2 = inner > 0 ? inner * inner - dy1 * dy1 - dz1 * dz1 : -1;
            if (hole2 > 0) {
                float hole = std::sqrt(hole2) / cellSize;
                run.hole0 = int(std::ceil(sx - hole));
                run.hole1 = int(std::floor(sx + hole)) - 1;
            }
            for (int x = run.x0; x <= run.x1; ++x)
                if (x < run.hole0 || x > run.hole1)
                    ++counts[std::size_t(z) * std::size_t(width) + std::size_t(x)];
            runs.push_back(run);
        }
    }
    cells.resize(std::size_t(width) * std::size_t(height));
    std::uint32_t total = 0;
    for (std::size_t c = 0; c < cells.size(); ++c) {
        std::uint32_t count =
            std::min<std::uint32_t>(counts[c], 255); // the shader's list length limit
        cells[c] = total << 8 | count;
        counts[c] = total; // now: where the next entry of cell c goes
        total += count;
    }
    entries.resize(total);
    for (const Run& run : runs) {
        for (int x = run.x0; x <= run.x1; ++x) {
            if (x >= run.hole0 && x <= run.hole1) continue;
            std::size_t c = std::size_t(run.z) * std::size_t(width) + std::size_t(x);
            if (counts[c] < (cells[c] >> 8) + (cells[c] & 255u)) entries[counts[c]++] = run.source;
        }
    }
}

} // namespace kage::render
