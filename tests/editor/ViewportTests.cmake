# The viewport's level tools in a real window (xvfb-run): picking, box selection, template drop,
# the gizmo, the trigger box widget, waypoints, fly mode, LOD preview, an image baseline.
# KAGE_UPDATE_BASELINES=1 in the environment rewrites tests/editor/baselines/*.png instead of comparing.
kage_studio_test(studio_viewport_test SOURCES ViewportTest.cpp LIBS kage_studio_viewport kage_engine)
target_compile_definitions(studio_viewport_test PRIVATE
                           KAGE_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines")

# The viewport's VTK-free maths (rays, snapping, the gizmo's drag, box selection, waypoint
# insertion): no VTK and no display, so it runs headless.
kage_studio_test(studio_viewport_math_test SOURCES ViewportMathTest.cpp LIBS kage_studio_viewport_math)
set_tests_properties(studio_viewport_math_test PROPERTIES ENVIRONMENT
                     "KAGE_ROOT=${PROJECT_SOURCE_DIR};QT_QPA_PLATFORM=offscreen")

# The viewport's share of a 10,000-entity scene (bin/bench/studio_viewport_bench); CTest runs it
# small as a smoke test, numbers come from a manual pinned run.
add_executable(studio_viewport_bench ViewportTestBench.cpp)
target_link_libraries(studio_viewport_bench PRIVATE kage_studio_viewport kage_engine kage_studio_test_fixture Qt5::Test)
set_target_properties(studio_viewport_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/bench)
add_dependencies(studio_viewport_bench kage_module_ReferenceExample)
add_test(NAME studio_viewport_bench_smoke COMMAND studio_viewport_bench WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(studio_viewport_bench_smoke PROPERTIES LABELS "editor;bench" TIMEOUT 300
                     ENVIRONMENT "KAGE_ROOT=${PROJECT_SOURCE_DIR};QT_QPA_PLATFORM=xcb;KAGE_BENCH_SMOKE=1")
