kage_test(core_tests LABELS unit SOURCES TextTest.cpp PropertyTest.cpp LogProfileTest.cpp LIBS kage_core)
