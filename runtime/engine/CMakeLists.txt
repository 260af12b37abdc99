kage_library(kage_engine SOURCES Engine.cpp View.cpp
    PUBLIC kage_scene kage_render kage_audio kage_physics kage_gameplay)
if(TARGET kage_ai)
    target_link_libraries(kage_engine PUBLIC kage_ai)
    target_compile_definitions(kage_engine PRIVATE KAGE_HAS_AI=1)
endif()
