find_package(GTest REQUIRED)
if(NOT KAGE_FUZZ)
    find_package(benchmark REQUIRED)
endif()

# One folder per area, each with its unit tests, benchmarks and fuzz targets.
foreach(area IN ITEMS layering style core io scene geometry cutting physics world ai gameplay fsm-reference render input e2e bench fuzz)
    add_subdirectory(${area})
endforeach()
if(KAGE_BUILD_STUDIO)
    add_subdirectory(editor)
endif()
