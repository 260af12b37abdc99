# kage_studio_ui: the main window and its docks (outliner, inspector, log, console) around the
# viewport.
find_package(Qt5 5.15 REQUIRED COMPONENTS Concurrent) # the LOD panel's background jobs
kage_library(kage_studio_ui
    SOURCES MainWindow.cpp Outliner.cpp Inspector.cpp ComponentForm.cpp PropertyEditors.cpp LogView.cpp
            ConsoleView.cpp Studio.cpp ProjectBrowser.cpp TemplateEditor.cpp LodPanel.cpp CommandPalette.cpp
    PUBLIC kage_studio_model kage_studio_viewport kage_geometry Qt5::Widgets Qt5::Concurrent
    PRIVATE kage_engine) # the document's compiled-in modules
set_target_properties(kage_studio_ui PROPERTIES AUTOMOC ON)
