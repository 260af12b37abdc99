# kage_gameplay: the session's state and the gameplay systems of the engine's step.
kage_library(kage_gameplay
    SOURCES
        Module.cpp
        PhysicsSystem.cpp
        PlayerSystem.cpp
        FollowCamera.cpp
        InputMap.cpp
        InputScript.cpp
        InputSystem.cpp
        TriggerRules.cpp
        TriggerSystem.cpp
        RulesSystem.cpp
        Statistics.cpp
        Footsteps.cpp
    PUBLIC kage_io kage_scene kage_physics kage_geometry kage_ai)
