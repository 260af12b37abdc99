# The input map, scripted input, the input system, and kage play's headless options.
kage_test(kage_input_tests
    LABELS input;unit
    SOURCES InputMapTest.cpp InputScriptTest.cpp InputSystemTest.cpp
    LIBS kage_engine)
kage_test(input_cli_tests
    LABELS input;e2e
    SOURCES PlayOptionsTest.cpp
    LIBS kage_engine)
if(TARGET input_cli_tests)
    add_dependencies(input_cli_tests kage kage_module_ReferenceExample)
endif()
