# Code that packages ship: modules (shared libraries a project loads at start).
file(GLOB kage_package_module_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/modules)
foreach(dir IN LISTS kage_package_module_dirs)
    if(EXISTS ${dir}/CMakeLists.txt)
        get_filename_component(package ${dir} DIRECTORY)
        get_filename_component(package ${package} NAME)
        add_subdirectory(${dir} ${CMAKE_BINARY_DIR}/packages/${package})
    endif()
endforeach()
