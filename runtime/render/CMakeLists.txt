# kage_render: the OpenGL 3.3 core renderer (libepoxy; the host makes the context current),
# material files with inheritance, GLSL loading with file:line errors, textures through stb,
# the sound-wavefront grid and LOD selection. Renderer.cpp runs a frame's passes, each in its own
# file (LitPass, SoundWavePass, ParticlePass, GlowPass, OverlayPass) with what they share in
# DrawContext. Component types are registered in Module.cpp, their classes in Components.h
# (Light and SoundHalo below, in kage_lighting).
find_package(PkgConfig REQUIRED)
pkg_check_modules(KAGE_EPOXY REQUIRED IMPORTED_TARGET epoxy)
kage_library(kage_render
    SOURCES Module.cpp DrawContext.cpp GlowPass.cpp Hud.cpp HudText.cpp Image.cpp LitPass.cpp Material.cpp OverlayPass.cpp
        ParticlePass.cpp Particles.cpp Renderer.cpp Shader.cpp SoundWavePass.cpp SoundWaves.cpp Texture.cpp
    PUBLIC kage_scene kage_io kage_geometry kage_lighting glm::glm
    PRIVATE PkgConfig::KAGE_EPOXY)
