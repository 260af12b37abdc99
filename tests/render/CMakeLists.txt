# The fuzz build (KAGE_FUZZ) has no GoogleTest or benchmark targets: nothing to add here.
if(KAGE_FUZZ)
    return()
endif()

# Render tests (label render): materials and LOD without GL; shaders against image baselines in
# an EGL surfaceless Mesa context (no X needed). Refresh baselines: see RenderTestSupport.h.
find_package(PkgConfig REQUIRED)
pkg_check_modules(KAGE_RENDER_TEST_GL REQUIRED IMPORTED_TARGET epoxy egl)
kage_test(render_test LABELS render
    SOURCES EglContext.cpp MaterialTest.cpp LevelOfDetailTest.cpp ShaderTest.cpp ShaderBaselineTest.cpp SoundWaveTest.cpp OverlayTest.cpp EffectsTest.cpp SceneSubmitTest.cpp
    LIBS kage_render kage_geometry PkgConfig::KAGE_RENDER_TEST_GL)
target_include_directories(render_test PRIVATE ${PROJECT_SOURCE_DIR})
# The render façade hosts draw through (engine::View) and the HUD's values from the game.
kage_test(engine_view_test LABELS render
    SOURCES EglContext.cpp EngineViewTest.cpp RenderComponentsTest.cpp
    LIBS kage_engine kage_render PkgConfig::KAGE_RENDER_TEST_GL)
target_include_directories(engine_view_test PRIVATE ${PROJECT_SOURCE_DIR})
# The renderer's wavefront benchmark: its source is with the other benchmarks in
# tests/bench; it is built here, where the EGL context and GL packages are. Its smoke run
# drives the GL driver too, so it is labelled render as well (see test.sh).
kage_benchmark(render_bench SOURCES ${PROJECT_SOURCE_DIR}/tests/bench/RenderBench.cpp EglContext.cpp
    LIBS kage_render kage_geometry PkgConfig::KAGE_RENDER_TEST_GL)
target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR})
set_tests_properties(render_bench_smoke PROPERTIES LABELS "bench;render")

# The game window end to end: `kage play --frames N --screenshot` under xvfb-run.
find_program(KAGE_XVFB_RUN xvfb-run)
if(KAGE_XVFB_RUN AND TARGET kage)
    kage_test(play_window_test LABELS render;e2e SOURCES PlayWindowTest.cpp LIBS kage_render)
    target_compile_definitions(play_window_test PRIVATE KAGE_EXE="$<TARGET_FILE:kage>" KAGE_XVFB_RUN="${KAGE_XVFB_RUN}")
    add_dependencies(play_window_test kage)
    add_dependencies(play_window_test kage_module_ReferenceExample)
endif()
