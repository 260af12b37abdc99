# `kage`: the command-line tool and the standalone game window. Each subcommand is one file in
# commands/ that registers itself with KAGE_COMMAND, so adding a command touches nothing else.
file(GLOB kage_command_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(kage main.cpp Command.cpp GameWindow.cpp ${kage_command_files})
target_include_directories(kage PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(kage PRIVATE kage_core kage_io kage_scene kage_geometry kage_cutting kage_ai
                                   kage_render kage_engine ${CMAKE_DL_LIBS})
# Modules loaded at start link against the scene registries exported from here.
set_target_properties(kage PROPERTIES ENABLE_EXPORTS ON)
# The game window of `kage play` (GameWindow.cpp): GLFW and libepoxy, linked here only.
find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(KAGE_APP_EPOXY REQUIRED IMPORTED_TARGET epoxy)
target_link_libraries(kage PRIVATE glfw PkgConfig::KAGE_APP_EPOXY)
