kage_test(io_tests LABELS unit;io SOURCES FileTest.cpp XmlTest.cpp SchemaTest.cpp PackageFileSystemTest.cpp LIBS kage_io)
