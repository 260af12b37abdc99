kage_test(scene_tests LABELS unit SOURCES RegistryTest.cpp TemplateTest.cpp EntityManagerTest.cpp ConsoleTest.cpp
          ModuleTest.cpp LIBS kage_engine)
add_dependencies(scene_tests kage_module_ReferenceExample)
kage_fuzzer(fuzz_scene SOURCE FuzzScene.cpp CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz-corpus LIBS kage_engine)
kage_benchmark(scene_bench SOURCES SceneBench.cpp LIBS kage_engine)
