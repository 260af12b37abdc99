# kage_gameplay: trigger rules, health and death, pickups, score and awards, the mission's end,
# floorboard noise — on hand-made worlds and on the Reference scenes through the engine.
kage_test(gameplay_tests
    LABELS gameplay;unit
    SOURCES TriggerRulesTest.cpp RulesTest.cpp PlayTest.cpp
    LIBS kage_engine)
if(TARGET gameplay_tests)
    add_dependencies(gameplay_tests kage_module_ReferenceExample)
endif()
