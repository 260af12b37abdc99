# A libFuzzer target per loader, each with its seed corpus in corpus/NAME. In the fuzz build
# (preset `fuzz`, clang) they run briefly; in every other build the corpus is replayed.
kage_fuzzer(fuzz_xml SOURCE FuzzXml.cpp CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/xml LIBS kage_io)
kage_fuzzer(fuzz_scene SOURCE FuzzScene.cpp CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/scene LIBS kage_engine)
kage_fuzzer(fuzz_project SOURCE FuzzProject.cpp CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/project LIBS kage_io)
