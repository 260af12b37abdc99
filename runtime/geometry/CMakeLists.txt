# kage_geometry: the render-ready mesh, its adjacency index, import/export, bounds/BVH and LOD.
# OpenMesh and tinygltf are wrapped here and linked PRIVATE; public headers expose Kage types and GLM.
if(NOT TARGET OpenMeshCore)
    find_package(OpenMesh CONFIG REQUIRED)
endif()
if(NOT TARGET TinyGLTF::TinyGLTF)
    find_package(TinyGLTF CONFIG REQUIRED)
endif()

set(kage_geometry_sources
    Mesh.cpp Topology.cpp Primitives.cpp Bounds.cpp Bvh.cpp
    ObjFormat.cpp MeshImport.cpp ModelChecks.cpp GltfImport.cpp
    HalfEdge.cpp Lod.cpp MeshReport.cpp Lighting.cpp)

kage_library(kage_geometry
    SOURCES ${kage_geometry_sources}
    PUBLIC kage_core glm::glm
    PRIVATE kage_io
    PRIVATE OpenMeshCore OpenMeshTools TinyGLTF::TinyGLTF)
target_compile_definitions(kage_geometry PRIVATE _USE_MATH_DEFINES)
# GCC 12 reports a false maybe-uninitialized inside OpenMesh's property templates where they are instantiated.
set_source_files_properties(MeshImport.cpp HalfEdge.cpp Lod.cpp PROPERTIES COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
