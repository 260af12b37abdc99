# The viewport's level tools in a real window (xvfb-run): picking, box selection, template drop,
# the gizmo, the trigger box widget, waypoints, fly mode, LOD preview, an image baseline.
# KAGE_UPDATE_BASELINES=1 in the environment rewrites tests/editor/baselines/*.png instead of comparing.
if(TARGET kage_studio_viewport)
    kage_studio_test(studio_viewport_test SOURCES ViewportTest.cpp LIBS kage_studio_viewport)
    target_compile_definitions(studio_viewport_test PRIVATE
                               KAGE_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines")
endif()
