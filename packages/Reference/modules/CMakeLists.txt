# An example module: a shared library a project lists in its .kproject (<module name="ReferenceExample"/>)
# and the engine loads at start, adding types without rebuilding kage.
add_library(kage_module_ReferenceExample MODULE ReferenceExample.cpp)
target_link_libraries(kage_module_ReferenceExample PRIVATE kage_scene)
set_target_properties(kage_module_ReferenceExample PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${KAGE_MODULE_OUTPUT_DIRECTORY}
    CXX_VISIBILITY_PRESET hidden)
