kage_library(kage_physics SOURCES Module.cpp PUBLIC kage_scene)
