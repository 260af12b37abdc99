kage_library(kage_render SOURCES Module.cpp PUBLIC kage_scene)
