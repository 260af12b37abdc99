kage_test(cli_tests LABELS e2e;io
    SOURCES CliTest.cpp ShippedFilesTest.cpp FormatSafetyTest.cpp MeshInputsTest.cpp ValidatePlayParityTest.cpp
            CommandCheckCliTest.cpp
    LIBS kage_engine)
if(TARGET cli_tests)
    add_dependencies(cli_tests kage kage_module_ReferenceExample)
    add_test(NAME shipped_files_xmllint COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/xmllint-shipped.sh)
    set_tests_properties(shipped_files_xmllint PROPERTIES LABELS "io;e2e")
endif()
