kage_library(kage_gameplay SOURCES Module.cpp PUBLIC kage_scene)
