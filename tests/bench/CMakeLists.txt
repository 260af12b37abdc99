kage_benchmark(scene_bench SOURCES SceneBench.cpp LIBS kage_engine)

# Plane cutting against CGAL's clip and the classify floor, on the cutting corpus.
kage_benchmark(kage_cutting_benchmark SOURCES CuttingBenchmark.cpp LIBS kage_cutting kage_geometry)
# The physics step and a ray batch against bare Bullet doing the same work in the same run.
kage_benchmark(kage_physics_benchmark SOURCES PhysicsBench.cpp LIBS kage_physics kage_geometry PkgConfig::KAGE_BULLET)
# The engine's physics system (entities and their component sync) against bare Bullet.
kage_benchmark(kage_physics_system_benchmark SOURCES PhysicsSystemBench.cpp LIBS kage_engine kage_physics kage_geometry PkgConfig::KAGE_BULLET)
if(TARGET kage_physics_system_benchmark)
    add_dependencies(kage_physics_system_benchmark kage_module_ReferenceExample)
endif()
