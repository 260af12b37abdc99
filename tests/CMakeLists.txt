find_package(GTest REQUIRED)
if(NOT KAGE_FUZZ)
    find_package(benchmark REQUIRED)
endif()

# One folder per area (tests/core, tests/io, tests/geometry, ...), each with its unit tests,
# benchmarks and fuzz targets. An area is added once it has a CMakeLists.txt.
file(GLOB kage_test_areas LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area IN LISTS kage_test_areas)
    get_filename_component(area_name ${area} NAME)
    if(area_name IN_LIST KAGE_SKIP_LAYERS)
        continue()
    endif()
    if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
        add_subdirectory(${area})
    endif()
endforeach()
