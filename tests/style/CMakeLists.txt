# House rules as tests (label style): formatting, file and function sizes.
if(NOT KAGE_FUZZ)
    find_package(Python3 REQUIRED COMPONENTS Interpreter)
    add_test(NAME style_format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-format.sh ${PROJECT_SOURCE_DIR})
    add_test(NAME style_sizes COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check-sizes.py ${PROJECT_SOURCE_DIR})
    add_test(NAME style_refuses COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/self-test.sh)
    set_tests_properties(style_format style_sizes style_refuses PROPERTIES LABELS "style")
endif()
