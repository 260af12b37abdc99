#include "runtime/render/SoundWaves.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace kage::render {

void SoundWaveGrid::build(const std::vector<SoundWaveSource>& sources, double time, glm::vec3 sceneMin,
                          glm::vec3 sceneMax, float requestedCellSize, int maxCells) {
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
    // Per cell, the list of sources; built source by source so lists stay in source order
    // (the shader then sums in the same order as the reference loop).
    std::vector<std::vector<std::uint16_t>> lists(std::size_t(width) * std::size_t(height));
    const float margin = 1e-3f; // metres: keeps float rounding on the ring's edges inside the test
    float yLo = sceneMin.y, yHi = sceneMax.y;
    for (std::size_t i = 0; i < sources.size(); ++i) {
        const SoundWaveSource& s = sources[i];
        if (!s.active(time)) continue;
        float outer = std::min(s.front(time), s.range) + margin;
        float inner = s.front(time) - s.speed * s.duration - margin;
        int x0 = std::max(0, int(std::floor((s.position.x - outer - origin.x) / cellSize)));
        int x1 = std::min(width - 1, int(std::floor((s.position.x + outer - origin.x) / cellSize)));
        int z0 = std::max(0, int(std::floor((s.position.z - outer - origin.z) / cellSize)));
        int z1 = std::min(height - 1, int(std::floor((s.position.z + outer - origin.z) / cellSize)));
        float dy0 = std::max({0.0f, yLo - s.position.y, s.position.y - yHi});
        float dy1 = std::max(std::abs(yLo - s.position.y), std::abs(yHi - s.position.y));
        for (int z = z0; z <= z1; ++z) {
            float cz0 = origin.z + float(z) * cellSize, cz1 = cz0 + cellSize;
            float dz0 = std::max({0.0f, cz0 - s.position.z, s.position.z - cz1});
            float dz1 = std::max(std::abs(cz0 - s.position.z), std::abs(cz1 - s.position.z));
            for (int x = x0; x <= x1; ++x) {
                float cx0 = origin.x + float(x) * cellSize, cx1 = cx0 + cellSize;
                float dx0 = std::max({0.0f, cx0 - s.position.x, s.position.x - cx1});
                float dx1 = std::max(std::abs(cx0 - s.position.x), std::abs(cx1 - s.position.x));
                float nearest2 = dx0 * dx0 + dy0 * dy0 + dz0 * dz0;
                float farthest2 = dx1 * dx1 + dy1 * dy1 + dz1 * dz1;
                if (nearest2 > outer * outer) continue;
                if (inner > 0 && farthest2 < inner * inner) continue;
                lists[std::size_t(z) * std::size_t(width) + std::size_t(x)].push_back(std::uint16_t(i));
            }
        }
    }
    cells.resize(lists.size());
    for (std::size_t c = 0; c < lists.size(); ++c) {
        std::size_t count = std::min<std::size_t>(lists[c].size(), 255);
        cells[c] = std::uint32_t(entries.size()) << 8 | std::uint32_t(count);
        entries.insert(entries.end(), lists[c].begin(), lists[c].begin() + std::ptrdiff_t(count));
    }
}

} // namespace kage::render
