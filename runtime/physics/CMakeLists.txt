# kage_physics: the physics world over Bullet (single precision, as Debian's `bullet` package
# builds it: never define BT_USE_DOUBLE_PRECISION here). Bullet is linked PRIVATE; the public
# headers (PhysicsWorld.h, Collision.h) expose Kage types and GLM only.
find_package(PkgConfig REQUIRED)
# GLOBAL: tests/bench links it too, for the bare-Bullet peer of the benchmark.
pkg_check_modules(KAGE_BULLET REQUIRED IMPORTED_TARGET GLOBAL bullet)

kage_library(kage_physics
    SOURCES Module.cpp PhysicsWorld.cpp Queries.cpp Triggers.cpp CharacterController.cpp
    PUBLIC kage_scene kage_geometry glm::glm
    PRIVATE PkgConfig::KAGE_BULLET)
