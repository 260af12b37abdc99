# The engine, bottom layer first. A folder is added once it has a CMakeLists.txt,
# so each layer arrives with its own issue.
set(KAGE_RUNTIME_LAYERS core io scene geometry cutting physics navigation ai audio script render gameplay engine app)
set(KAGE_SKIP_LAYERS "" CACHE STRING "Layers to leave out of this build (a developer's partial build)")
foreach(layer IN LISTS KAGE_RUNTIME_LAYERS)
    if(layer IN_LIST KAGE_SKIP_LAYERS)
        continue()
    endif()
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
        add_subdirectory(${layer})
    endif()
endforeach()
