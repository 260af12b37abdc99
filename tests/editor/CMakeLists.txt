# Kage Studio tests: QtTest executables under CTest (label editor). The window tests need a
# display; test.sh runs ctest under xvfb-run.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Test)

function(kage_studio_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt5::Test)
    add_dependencies(${name} kage_module_ReferenceExample) # the demo project loads it
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    # Autosave recovery files and QSettings (recent projects) go to folders of the test's own,
    # never the user's state and config folders.
    set_tests_properties(${name} PROPERTIES LABELS editor TIMEOUT 120
                         ENVIRONMENT "KAGE_ROOT=${PROJECT_SOURCE_DIR};QT_QPA_PLATFORM=xcb;XDG_STATE_HOME=${CMAKE_BINARY_DIR}/test-state/${name};XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-config/${name}")
endfunction()

# The test is the host that gives the document its modules (the engine's compiled-in ones).
kage_studio_test(studio_document_test SOURCES DocumentTest.cpp LIBS kage_studio_model kage_engine)
# The model needs no display: it runs headless as well.
set_tests_properties(studio_document_test PROPERTIES ENVIRONMENT
                     "KAGE_ROOT=${PROJECT_SOURCE_DIR};QT_QPA_PLATFORM=offscreen;XDG_STATE_HOME=${CMAKE_BINARY_DIR}/test-state/studio_document_test;XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-config/studio_document_test")

# The studio in a window as the window tests set it up (StudioFixture.h), compiled once.
add_library(kage_studio_test_fixture STATIC StudioFixture.cpp)
set_target_properties(kage_studio_test_fixture PROPERTIES AUTOMOC ON)
target_link_libraries(kage_studio_test_fixture PUBLIC kage_studio_ui Qt5::Test)

kage_studio_test(studio_window_test SOURCES MainWindowTest.cpp LIBS kage_studio_test_fixture)
kage_studio_test(studio_screenshot_test SOURCES ScreenshotTest.cpp LIBS Qt5::Gui)
target_compile_definitions(studio_screenshot_test PRIVATE KAGE_STUDIO_EXE="$<TARGET_FILE:kage-studio>")
add_dependencies(studio_screenshot_test kage-studio)

# Tests of the viewport's level tools and of the panels, each in its own list.
include(${CMAKE_CURRENT_SOURCE_DIR}/ViewportTests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/PanelTests.cmake)
