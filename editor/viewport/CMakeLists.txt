# kage_studio_viewport_math: the viewport's maths with no VTK and no widgets (rays, snapping, the
# gizmo's drag, box selection, waypoint insertion), its own small target so that its unit test
# (tests/editor/ViewportMathTest.cpp) builds and runs without VTK or a display.
kage_library(kage_studio_viewport_math
    SOURCES ViewportMath.cpp
    PUBLIC kage_studio_model)

# kage_studio_viewport: the VTK scene view and its level tools. VTK compiles slowly, so its code
# is in six files: the scene's actors, the overlays, the camera, the gizmo, the trigger box widget
# and SceneViewport itself; the other tools and the tool controller include no VTK header, and
# SceneViewport.h shows no VTK type.
find_package(VTK REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 RenderingCore InteractionStyle
             InteractionWidgets FiltersSources FiltersCore FiltersGeneral CommonCore CommonTransforms
             RenderingFreeType)
kage_library(kage_studio_viewport
    SOURCES SceneViewport.cpp SceneActors.cpp SceneOverlays.cpp ViewportCamera.cpp GizmoTool.cpp
            TriggerBoxTool.cpp PatrolRouteTool.cpp SelectTool.cpp FlyCamera.cpp ToolController.cpp
    PUBLIC kage_studio_model Qt5::Widgets
    PRIVATE kage_studio_viewport_math kage_geometry ${VTK_LIBRARIES})
set_target_properties(kage_studio_viewport PROPERTIES AUTOMOC ON)
vtk_module_autoinit(TARGETS kage_studio_viewport MODULES ${VTK_LIBRARIES})
