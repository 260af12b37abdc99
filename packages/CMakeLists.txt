# Code that packages ship: modules (shared libraries a project loads at start).
add_subdirectory(Reference/modules ${CMAKE_BINARY_DIR}/packages/Reference)
