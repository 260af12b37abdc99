# kage_library(NAME folder SOURCES ...): one folder = one static library = one namespace.
# Headers are included from the repository root: #include "runtime/core/Error.h".
function(kage_library name)
    cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
    add_library(${name} STATIC ${ARG_SOURCES})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    if(ARG_PUBLIC)
        target_link_libraries(${name} PUBLIC ${ARG_PUBLIC})
    endif()
    if(ARG_PRIVATE)
        target_link_libraries(${name} PRIVATE ${ARG_PRIVATE})
    endif()
endfunction()

# kage_test(NAME LABELS l1;l2 SOURCES ... LIBS ...): a GoogleTest executable registered with CTest.
function(kage_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
    if(KAGE_FUZZ)
        return()
    endif()
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE KAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               KAGE_BINARY_DIR="${CMAKE_BINARY_DIR}")
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "KAGE_ROOT=${PROJECT_SOURCE_DIR}")
endfunction()

# kage_benchmark(NAME SOURCES ... LIBS ...): a Google Benchmark executable under bin/bench.
# It is also registered as a quick CTest smoke run (label bench) so benchmarks never rot.
function(kage_benchmark name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    if(KAGE_FUZZ)
        return()
    endif()
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
    target_compile_definitions(${name} PRIVATE KAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/bench)
    add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.001)
    set_tests_properties(${name}_smoke PROPERTIES LABELS "bench" ENVIRONMENT "KAGE_ROOT=${PROJECT_SOURCE_DIR};KAGE_BENCH_SMOKE=1")
endfunction()

# kage_fuzzer(NAME SOURCE file CORPUS dir LIBS ...): a libFuzzer target in the fuzz build, and a
# corpus replay test in every other build (the same LLVMFuzzerTestOneInput fed every seed file).
function(kage_fuzzer name)
    cmake_parse_arguments(ARG "" "SOURCE;CORPUS" "LIBS" ${ARGN})
    if(KAGE_FUZZ)
        if(NOT TARGET kage_fuzzers)
            add_custom_target(kage_fuzzers)
        endif()
        add_executable(${name} ${ARG_SOURCE})
        add_dependencies(kage_fuzzers ${name})
        target_link_libraries(${name} PRIVATE ${ARG_LIBS})
        target_link_options(${name} PRIVATE -fsanitize=fuzzer)
        target_compile_definitions(${name} PRIVATE KAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
        set(work ${CMAKE_BINARY_DIR}/fuzz-work/${name})
        add_test(NAME ${name}
                 COMMAND ${CMAKE_COMMAND} -E env KAGE_ROOT=${PROJECT_SOURCE_DIR}
                         ${PROJECT_SOURCE_DIR}/tests/fuzz/run-fuzzer.sh $<TARGET_FILE:${name}> ${ARG_CORPUS} ${work})
        set_tests_properties(${name} PROPERTIES LABELS "fuzz")
    else()
        add_executable(${name}_replay ${ARG_SOURCE} ${PROJECT_SOURCE_DIR}/tests/fuzz/ReplayMain.cpp)
        target_link_libraries(${name}_replay PRIVATE ${ARG_LIBS})
        target_compile_definitions(${name}_replay PRIVATE KAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
        add_test(NAME ${name}_replay COMMAND ${name}_replay ${ARG_CORPUS})
        set_tests_properties(${name}_replay PROPERTIES LABELS "fuzz;unit" ENVIRONMENT "KAGE_ROOT=${PROJECT_SOURCE_DIR}")
    endif()
endfunction()
