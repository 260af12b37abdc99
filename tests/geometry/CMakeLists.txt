set(kage_geometry_tests
    MeshTest.cpp TopologyTest.cpp PrimitivesTest.cpp BvhTest.cpp ObjFormatTest.cpp ImportTest.cpp
    GltfImportTest.cpp HalfEdgeTest.cpp LodTest.cpp MeshReportTest.cpp ImportHonestyTest.cpp)
kage_test(kage_geometry_tests
    LABELS unit;geometry
    SOURCES ${kage_geometry_tests}
    LIBS kage_geometry)

kage_benchmark(kage_geometry_benchmark SOURCES GeometryBenchmark.cpp LIBS kage_geometry)

if(EXISTS ${PROJECT_SOURCE_DIR}/tests/fuzz/ReplayMain.cpp)
    kage_fuzzer(fuzz_mesh_import SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/FuzzMeshImport.cpp
                CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz-corpus LIBS kage_geometry)
endif()

# The CLI contract of `kage mesh` / `kage lod`, when the kage executable is in this build.
if(TARGET kage AND NOT KAGE_FUZZ)
    set(meshes ${PROJECT_SOURCE_DIR}/packages/Reference/meshes)
    add_test(NAME geometry_cli_mesh_json COMMAND kage mesh ${meshes}/cube_seams.obj --report json)
    set_tests_properties(geometry_cli_mesh_json PROPERTIES LABELS "unit;geometry"
        PASS_REGULAR_EXPRESSION "\"triangles\":12,.*\"closed\":true,\"manifold\":true.*\"volume\":1,")
    add_test(NAME geometry_cli_mesh_bad_input COMMAND kage mesh ${meshes}/../meshes/missing.obj)
    set_tests_properties(geometry_cli_mesh_bad_input PROPERTIES LABELS "unit;geometry" WILL_FAIL TRUE)
    add_test(NAME geometry_cli_lod COMMAND kage lod ${meshes}/skinned_crate.gltf --ratio 1 --out ${CMAKE_BINARY_DIR}/lod_crate.obj --report json)
    set_tests_properties(geometry_cli_lod PROPERTIES LABELS "unit;geometry" PASS_REGULAR_EXPRESSION "\"triangles\":24,.*\"closed\":true")
    add_test(NAME geometry_cli_help COMMAND kage lod --help)
    set_tests_properties(geometry_cli_help PROPERTIES LABELS "unit;geometry" PASS_REGULAR_EXPRESSION "usage: kage lod MESH")
endif()
