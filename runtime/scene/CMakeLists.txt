kage_library(kage_scene
    SOURCES CoreTypes.cpp Registry.cpp Entity.cpp EntityManager.cpp Template.cpp Scene.cpp Console.cpp CommandCheck.cpp Module.cpp
            ProjectContext.cpp
    PUBLIC kage_io ${CMAKE_DL_LIBS})
