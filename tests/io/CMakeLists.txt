kage_test(io_tests LABELS unit;io SOURCES XmlTest.cpp SchemaTest.cpp PackageFileSystemTest.cpp LIBS kage_io)
kage_fuzzer(fuzz_xml SOURCE FuzzXml.cpp CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz-corpus LIBS kage_io)
