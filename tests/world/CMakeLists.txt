# The living world through the real engine: PhysicsSystem (bodies from components), the player
# controller, the follow camera, on the headless scenes packages/Reference/scenes/World*.kscene.
kage_test(kage_world_tests
    LABELS world;unit
    SOURCES BodiesTest.cpp PlayerTest.cpp FollowCameraTest.cpp
    LIBS kage_engine)
if(TARGET kage_world_tests)
    add_dependencies(kage_world_tests kage_module_ReferenceExample)
endif()
