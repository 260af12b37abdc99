kage_library(kage_gameplay
    SOURCES
        Module.cpp
        InputMap.cpp
        InputScript.cpp
        InputSystem.cpp
    PUBLIC kage_scene)
