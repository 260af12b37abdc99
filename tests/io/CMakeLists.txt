kage_test(io_tests LABELS unit;io SOURCES XmlTest.cpp SchemaTest.cpp PackageFileSystemTest.cpp LIBS kage_io)
