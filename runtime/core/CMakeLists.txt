kage_library(kage_core
    SOURCES Error.cpp Log.cpp Profile.cpp Property.cpp Text.cpp
    PUBLIC glm::glm Threads::Threads)
