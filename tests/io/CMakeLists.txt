kage_test(io_tests LABELS unit;io SOURCES FileTest.cpp AtomicWriteTest.cpp XmlTest.cpp SchemaTest.cpp PackageFileSystemTest.cpp LIBS kage_io)
