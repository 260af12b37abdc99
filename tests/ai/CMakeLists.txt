kage_test(ai_tests LABELS unit;ai
    SOURCES SemanticsTest.cpp ValidationTest.cpp SenseTraceTest.cpp GuardTableTest.cpp LibraryTest.cpp
            ComponentsTest.cpp
    LIBS kage_ai)

if(NOT KAGE_FUZZ)
    kage_test(ai_fsm_command_tests LABELS unit;ai SOURCES FsmCommandTest.cpp LIBS kage_ai)
    target_compile_definitions(ai_fsm_command_tests PRIVATE KAGE_EXE="$<TARGET_FILE:kage>")
    add_dependencies(ai_fsm_command_tests kage)
endif()

kage_benchmark(ai_table_walk_benchmark SOURCES TableWalkBenchmark.cpp LIBS kage_ai)

kage_fuzzer(ai_ssmap_fuzzer SOURCE SsmapFuzzer.cpp CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz-corpus LIBS kage_ai)
