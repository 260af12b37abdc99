# kage_cutting: plane cutting, cap triangulation (CGAL constrained Delaunay), piece separation.
# CGAL is wrapped here and linked PRIVATE; it is included by CapTriangulator.cpp and
# ReferenceClip.cpp only (CGAL is slow to compile). Public headers expose Kage types and GLM.
find_package(CGAL CONFIG REQUIRED)

kage_library(kage_cutting
    SOURCES PlaneCutter.cpp CapTriangulator.cpp ReferenceClip.cpp
    PUBLIC kage_geometry kage_core glm::glm
    PRIVATE CGAL::CGAL)
# CGAL's headers trip GCC 12's maybe-uninitialized in their own templates.
set_source_files_properties(CapTriangulator.cpp ReferenceClip.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
