# kage_physics: bodies, queries, triggers, character controllers and determinism.
# The benchmark against bare Bullet is tests/bench/PhysicsBench.cpp.
kage_test(kage_physics_tests
    LABELS physics;unit
    SOURCES BodiesTest.cpp QueriesTest.cpp CharacterTest.cpp TriggerTest.cpp DeterminismTest.cpp
    LIBS kage_physics kage_geometry)
