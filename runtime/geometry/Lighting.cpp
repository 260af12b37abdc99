#include "runtime/geometry/Lighting.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>

namespace kage::geometry {

bool SoundHalo::at(double time, Light& light) const {
    if (time < start || time > end || end <= start) return false;
    float a = float((time - start) / (end - start));
    light.type = LightType::Box;
    light.halo = true;
    light.extents = glm::mix(startExtents, endExtents, a);
    light.intensity = startIntensity + (endIntensity - startIntensity) * a;
    return true;
}

float lightLevelAt(const std::vector<Light>& lights, const glm::vec3& point, glm::vec3 ambient) {
    auto luminance = [](glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; };
    float sum = luminance(ambient);
    for (const Light& light : lights) {
        if (light.halo) continue;
        float a = 0;
        if (light.type == LightType::Point) {
            float x = std::clamp(1.0f - glm::distance(point, light.position) /
                                            std::max(1e-4f, light.range),
                                 0.0f, 1.0f);
            a = x * x;
        } else if (light.type == LightType::Box) {
            glm::vec3 q =
                glm::abs(point - light.position) / glm::max(light.extents, glm::vec3(1e-4f));
            if (q.x <= 1 && q.y <= 1 && q.z <= 1) a = (1 - std::max(q.x, q.z)) * (1 - q.y);
        } else {
            a = 1;
        }
        sum += luminance(light.colour) * light.intensity * a;
    }
    return std::clamp(sum, 0.0f, 1.0f);
}

} // namespace kage::geometry
