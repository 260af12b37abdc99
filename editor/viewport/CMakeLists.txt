# kage_studio_viewport: the VTK scene view and its level tools. All VTK code is in SceneViewport.cpp (VTK compiles
# slowly); the header shows no VTK type.
if(NOT TARGET kage_geometry)
    message(STATUS "Kage Studio: no kage_geometry in this build, so no 3D viewport")
    return()
endif()
find_package(VTK REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 RenderingCore InteractionStyle
             InteractionWidgets FiltersSources FiltersCore FiltersGeneral CommonCore CommonTransforms
             RenderingFreeType)
kage_library(kage_studio_viewport
    SOURCES SceneViewport.cpp
    PUBLIC kage_studio_model Qt5::Widgets
    PRIVATE kage_geometry ${VTK_LIBRARIES})
set_target_properties(kage_studio_viewport PROPERTIES AUTOMOC ON)
vtk_module_autoinit(TARGETS kage_studio_viewport MODULES ${VTK_LIBRARIES})
