kage_library(kage_gameplay
    SOURCES
        Module.cpp
        PhysicsSystem.cpp
        PlayerSystem.cpp
        FollowCamera.cpp
        InputMap.cpp
        InputScript.cpp
        InputSystem.cpp
    PUBLIC kage_scene kage_physics kage_geometry)
