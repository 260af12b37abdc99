# kage_lighting: the scene's lights below the renderer — the Light and SoundHalo components'
# classes and the light level at a point (geometry/Lighting.h's records summed), which the HUD
# and perception read without linking kage_render. The Render module registers the types.
kage_library(kage_lighting
    SOURCES LightComponents.cpp
    PUBLIC kage_scene kage_geometry glm::glm)
