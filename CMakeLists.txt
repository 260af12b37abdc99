cmake_minimum_required(VERSION 3.25)
# C is required: Debian's VTK pulls in an MPI target that needs a C compiler.
project(Kage VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(KAGE_BUILD_STUDIO "Build Kage Studio (Qt 5 + VTK)" ON)
option(KAGE_BUILD_TESTS "Build the test suite and benchmarks" ON)
option(KAGE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KAGE_FUZZ "Build only the runtime and the libFuzzer targets (needs clang)" OFF)
option(KAGE_WERROR "Treat compiler warnings as errors (the CI build does)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(KageTarget)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(KAGE_MODULE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/modules)

# Every target of ours is built with -Wall -Wextra; third-party headers come in as system headers.
add_compile_options(-Wall -Wextra)
if(KAGE_WERROR)
    add_compile_options(-Werror)
endif()
if(KAGE_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
    # Every executable keeps Mesa's GL driver loaded until exit, so LeakSanitizer can name it in
    # tests/lsan-system.supp (tests/support/KeepGlDriverLoaded.cpp says why).
    add_library(kage_keep_gl_driver_loaded OBJECT tests/support/KeepGlDriverLoaded.cpp)
    link_libraries(kage_keep_gl_driver_loaded ${CMAKE_DL_LIBS})
endif()
if(KAGE_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "KAGE_FUZZ needs clang (use the 'fuzz' preset)")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
    set(KAGE_BUILD_STUDIO OFF)
endif()

# Third-party packages, all from Debian. Each is linked PRIVATE by the one target that wraps it.
find_package(glm CONFIG REQUIRED)
find_package(tinyxml2 CONFIG REQUIRED)
find_package(LibXml2 REQUIRED)
# OpenMesh's own config must come before CGAL, whose FindOpenMesh would otherwise shadow it.
find_package(OpenMesh CONFIG QUIET)
find_package(Threads REQUIRED)

enable_testing()

add_subdirectory(runtime)
if(KAGE_BUILD_STUDIO)
    add_subdirectory(editor)
endif()
add_subdirectory(packages)
if(KAGE_BUILD_TESTS)
    add_subdirectory(tests)
endif()
