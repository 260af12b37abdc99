# Kage Studio: model (document + undo, QtCore only), viewport (VTK), ui (widgets), app (kage-studio).
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Test)
add_subdirectory(model)
add_subdirectory(viewport)
add_subdirectory(ui)
add_subdirectory(app)
