kage_test(kage_cutting_tests
    LABELS unit;cutting
    SOURCES PlaneCutterTest.cpp CapTriangulatorTest.cpp CutReportTest.cpp
    LIBS kage_cutting kage_geometry)

# Against CGAL's clip (slower: two corefinement clips per plane), separate so CTest runs it alongside.
kage_test(kage_cutting_reference_tests
    LABELS unit;cutting
    SOURCES ReferenceClipTest.cpp
    LIBS kage_cutting kage_geometry)

# Many disjoint components in one mesh; replaces the global operator new to bound a cut's memory.
kage_test(kage_cutting_components_tests
    LABELS unit;cutting
    SOURCES ManyComponentsTest.cpp
    LIBS kage_cutting kage_geometry)

# The benchmark (against CGAL's clip and the classify floor) is tests/bench/CuttingBenchmark.cpp.

# `kage cut` end to end (needs the kage executable of this build).
if(TARGET kage)
    kage_test(kage_cutting_cli_tests
        LABELS unit;cutting;e2e
        SOURCES CutCommandTest.cpp
        LIBS kage_cutting kage_geometry)
    if(TARGET kage_cutting_cli_tests)
        add_dependencies(kage_cutting_cli_tests kage)
    endif()
endif()
