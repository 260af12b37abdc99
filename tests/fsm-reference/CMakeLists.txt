# kage fsm against an independent implementation of the semantics, on seeded random tables.
if(NOT KAGE_FUZZ AND TARGET kage_ai)
    find_package(Python3 REQUIRED COMPONENTS Interpreter)
    add_test(NAME fsm_reference COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/reference_fsm.py $<TARGET_FILE:kage> 300)
    set_tests_properties(fsm_reference PROPERTIES LABELS "ai;e2e" ENVIRONMENT "KAGE_ROOT=${PROJECT_SOURCE_DIR}")
endif()
