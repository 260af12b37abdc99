# kage_gameplay: the session's state and the gameplay systems of the engine's step.
kage_library(kage_gameplay
    SOURCES
        Module.cpp
        TriggerRules.cpp
        TriggerSystem.cpp
        RulesSystem.cpp
        Statistics.cpp
    PUBLIC kage_io kage_scene kage_physics kage_ai)
