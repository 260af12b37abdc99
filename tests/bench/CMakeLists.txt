kage_benchmark(scene_bench SOURCES SceneBench.cpp LIBS kage_engine)

# Plane cutting against CGAL's clip and the classify floor, on the cutting corpus.
kage_benchmark(kage_cutting_benchmark SOURCES CuttingBenchmark.cpp LIBS kage_cutting kage_geometry)
