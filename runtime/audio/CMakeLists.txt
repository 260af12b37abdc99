kage_library(kage_audio SOURCES Module.cpp PUBLIC kage_scene)
