# Kage Studio: model (document + undo, QtCore only), viewport (VTK), ui (widgets), app (kage-studio).
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Test)
add_subdirectory(model)
foreach(part IN ITEMS viewport ui app)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
        add_subdirectory(${part})
    endif()
endforeach()
