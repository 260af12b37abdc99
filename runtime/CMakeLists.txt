# The engine, bottom layer first. A folder is added once it has a CMakeLists.txt,
# so each layer arrives with its own issue.
set(KAGE_RUNTIME_LAYERS core io scene geometry cutting physics navigation ai audio script render gameplay engine app)
foreach(layer IN LISTS KAGE_RUNTIME_LAYERS)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
        add_subdirectory(${layer})
    endif()
endforeach()
