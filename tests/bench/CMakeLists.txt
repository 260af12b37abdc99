kage_benchmark(scene_bench SOURCES SceneBench.cpp LIBS kage_engine)

# Plane cutting (issue 3) against CGAL's clip and the classify floor, on the cutting corpus.
if(TARGET kage_cutting)
    kage_benchmark(kage_cutting_benchmark SOURCES CuttingBenchmark.cpp LIBS kage_cutting kage_geometry)
endif()
kage_benchmark(kage_physics_benchmark SOURCES PhysicsBench.cpp LIBS kage_physics kage_geometry PkgConfig::KAGE_BULLET)
