if(NOT KAGE_FUZZ)
    add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-includes.sh)
    set_tests_properties(layering PROPERTIES LABELS "unit")
endif()
