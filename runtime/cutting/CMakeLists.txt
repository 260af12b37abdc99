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
# The cut's passes over every triangle and vertex gain 5-8% from -O3's unrolling and
# vectorisation (measured on the 100k torus and 60k character of kage_cutting_benchmark).
set_source_files_properties(PlaneCutter.cpp PROPERTIES COMPILE_OPTIONS $<$<NOT:$<CONFIG:Debug>>:-O3>)
