# Tests of the studio's panels (project browser, template editor, inspector with several
# entities, LOD panel, command palette, autosave and recovery) and the studio benchmark.
if(TARGET kage_studio_ui)
    kage_studio_test(studio_panels_test SOURCES PanelTest.cpp LIBS kage_studio_ui)
    set_tests_properties(studio_panels_test PROPERTIES TIMEOUT 300)
endif()

# The studio benchmark (bin/bench/studio_bench): a 10,000-entity scene, time to interactive and
# selection → inspector. CTest runs it small as a smoke test; numbers come from a manual run.
if(TARGET kage_studio_ui)
    add_executable(studio_bench ${PROJECT_SOURCE_DIR}/tests/bench/StudioBench.cpp)
    target_compile_options(studio_bench PRIVATE -Wall -Wextra)
    target_link_libraries(studio_bench PRIVATE kage_studio_ui)
    set_target_properties(studio_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/bench)
    if(TARGET kage_module_ReferenceExample)
        add_dependencies(studio_bench kage_module_ReferenceExample)
    endif()
    add_test(NAME studio_bench_smoke COMMAND studio_bench WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(studio_bench_smoke PROPERTIES LABELS "editor;bench" TIMEOUT 300
                         ENVIRONMENT "KAGE_ROOT=${PROJECT_SOURCE_DIR};QT_QPA_PLATFORM=xcb;KAGE_BENCH_SMOKE=1;XDG_STATE_HOME=${CMAKE_BINARY_DIR}/test-state/studio_bench;XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-config/studio_bench")
endif()
