kage_benchmark(scene_bench SOURCES SceneBench.cpp LIBS kage_engine)
