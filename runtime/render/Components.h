#pragma once

#include "runtime/core/Property.h"
#include "runtime/lighting/LightComponents.h"
#include "runtime/scene/Entity.h"

#include <glm/vec2.hpp>

#include <array>
#include <string>

namespace kage::render {

/**
 * The Render module's component types as classes (registered in Module.cpp, each property bound
 * to the member of the same name with ComponentTypeBuilder::bind): the renderer, the play view
 * and the particles read members through `entity.find<T>()`, never property names. The Light and
 * SoundHalo classes live below the renderer (lighting/LightComponents.h) so that perception reads
 * the light level without the renderer; they are named here too for the renderer's code.
 * \code
 * if (const auto* mesh = entity.find<render::MeshComponent>(); mesh && mesh->visible)
 *     draw(mesh->mesh, mesh->lods[0].distance);
 * \endcode
 */
using LightComponent = lighting::LightComponent;
using SoundHaloComponent = lighting::SoundHaloComponent;

/** One lower level of detail of a Mesh: `lodNMesh` (empty: no such level) and `lodNDistance`. */
struct LodLevel {
    std::string mesh;
    float distance = 0;
};

/** The Mesh component: a visible mesh and up to three lower levels of detail. */
class MeshComponent : public scene::Component {
public:
    static constexpr int kLodLevels = 3;

    std::string mesh;     // the full-detail mesh (a package path; empty: nothing drawn)
    std::string material; // empty: the mesh's own materials
    bool castShadows = true;
    bool visible = true;
    /** LOD levels 1..3 (`lods[0]` is `lod1Mesh` / `lod1Distance`). */
    std::array<LodLevel, kLodLevels> lods;
    float lodHysteresis = 0.1f;
};

/** The Camera component: a viewpoint's lens, whether it renders and what it follows. */
class CameraComponent : public scene::Component {
public:
    float fieldOfView = 60;
    float nearPlane = 0.1f; // property `near`
    float farPlane = 1000;  // property `far`
    bool active = false;
    core::ComponentRef follow;
};

/** The SoundWave component: a travelling wavefront of light from the entity (thesis 6.3.3.1). */
class SoundWaveComponent : public scene::Component {
public:
    double startTime = 0;
    float speed = 8;
    float duration = 0.25f;
    float range = 10;
    float intensity = 1;
    std::string waveform; // empty: the renderer's default waveform
};

/** The Water component: a lake or river surface at the entity. */
class WaterComponent : public scene::Component {
public:
    glm::vec2 size{10, 10};
    std::string material; // empty: Base/materials/Water.kmaterial
};

/** The Skydome component: the sky behind the level. */
class SkydomeComponent : public scene::Component {
public:
    std::string material; // empty: Base/materials/Sky.kmaterial
};

/** The ParticleSystem component: which preset effect the entity emits, at what rate. */
class ParticleSystemComponent : public scene::Component {
public:
    std::string preset = "torch"; // one of particlePresetNames()
    float rate = -1;              // negative: the preset's own
};

} // namespace kage::render
