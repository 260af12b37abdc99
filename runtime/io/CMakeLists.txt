kage_library(kage_io
    SOURCES File.cpp Xml.cpp Schema.cpp KageFile.cpp PackageFileSystem.cpp Project.cpp
    PUBLIC kage_core
    PRIVATE tinyxml2::tinyxml2 LibXml2::LibXml2)
target_compile_definitions(kage_io PRIVATE KAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
