# kage-studio: main.cpp only.
find_package(VTK REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 RenderingCore InteractionStyle
             InteractionWidgets FiltersSources CommonCore)
add_executable(kage-studio main.cpp)
target_link_libraries(kage-studio PRIVATE kage_studio_ui VTK::GUISupportQt)
vtk_module_autoinit(TARGETS kage-studio MODULES ${VTK_LIBRARIES})
add_dependencies(kage-studio kage_module_ReferenceExample) # the demo project loads it
