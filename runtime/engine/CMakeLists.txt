kage_library(kage_engine SOURCES Engine.cpp View.cpp ParticleStage.cpp
    PUBLIC kage_scene kage_render kage_audio kage_physics kage_gameplay kage_ai)
