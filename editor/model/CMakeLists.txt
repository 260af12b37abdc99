# kage_studio_model: the open project and scene document, selection and undo. QtCore only:
# no widgets and no VTK, so it is unit-tested without a display. It links no engine: the host
# gives the Document its compiled-in modules (engine::registerBuiltinModules in the studio).
# kage_ai for the patrol route types the level edits speak in.
kage_library(kage_studio_model
    SOURCES UndoStack.cpp Document.cpp DocumentSceneEdits.cpp DocumentRename.cpp
            DocumentTemplateEdits.cpp EditCommands.cpp SceneConsole.cpp Autosave.cpp LevelEdits.cpp
    PUBLIC kage_scene kage_io kage_ai Qt5::Core)
set_target_properties(kage_studio_model PROPERTIES AUTOMOC ON)
# The runtime's EventBus has an emit() member: Qt's `emit`/`signals`/`slots` macros are off in
# the studio (Q_EMIT, Q_SIGNALS, Q_SLOTS instead).
target_compile_definitions(kage_studio_model PUBLIC QT_NO_KEYWORDS)
