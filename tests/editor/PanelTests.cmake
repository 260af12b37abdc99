# Tests of the studio's panels, one executable per feature, each on the shared StudioFixture: the
# project browser, the template editor, the inspector with several entities, component commands
# and asset pickers, rename, comments kept on save, the command palette, recent projects, the LOD
# panel, autosave and recovery; and the studio benchmark.
function(kage_studio_panel_test name source)
    kage_studio_test(${name} SOURCES ${source} LIBS kage_studio_test_fixture)
    set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endfunction()
kage_studio_panel_test(studio_project_browser_test ProjectBrowserTest.cpp)
kage_studio_panel_test(studio_template_editor_test TemplateEditorTest.cpp)
kage_studio_panel_test(studio_inspector_multi_edit_test InspectorMultiEditTest.cpp)
kage_studio_panel_test(studio_commands_pickers_test CommandsAndPickersTest.cpp)
kage_studio_panel_test(studio_rename_test RenameTest.cpp)
kage_studio_panel_test(studio_scene_comments_test SceneCommentsTest.cpp)
kage_studio_panel_test(studio_command_palette_test CommandPaletteTest.cpp)
kage_studio_panel_test(studio_recent_projects_test RecentProjectsTest.cpp)
kage_studio_panel_test(studio_lod_panel_test LodPanelTest.cpp)
kage_studio_panel_test(studio_autosave_test AutosaveTest.cpp)

# The studio benchmark (bin/bench/studio_bench): a 10,000-entity scene, time to interactive and
# selection → inspector. CTest runs it small as a smoke test; numbers come from a manual run.
add_executable(studio_bench ${PROJECT_SOURCE_DIR}/tests/bench/StudioBench.cpp)
target_link_libraries(studio_bench PRIVATE kage_studio_test_fixture)
set_target_properties(studio_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/bench)
add_dependencies(studio_bench kage_module_ReferenceExample)
add_test(NAME studio_bench_smoke COMMAND studio_bench WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(studio_bench_smoke PROPERTIES LABELS "editor;bench" TIMEOUT 300
                     ENVIRONMENT "KAGE_ROOT=${PROJECT_SOURCE_DIR};QT_QPA_PLATFORM=xcb;KAGE_BENCH_SMOKE=1;XDG_STATE_HOME=${CMAKE_BINARY_DIR}/test-state/studio_bench;XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-config/studio_bench")
