# `kage`: the command-line tool. Each subcommand is one file in commands/ that registers
# itself with KAGE_COMMAND, so adding a command touches nothing else.
file(GLOB kage_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(kage main.cpp Command.cpp ${kage_commands})
target_include_directories(kage PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(kage PRIVATE -Wall -Wextra)
# Every runtime layer that exists is linked; commands use what they need.
foreach(layer IN ITEMS core io scene geometry cutting physics navigation ai audio script render gameplay engine)
    if(TARGET kage_${layer})
        target_link_libraries(kage PRIVATE kage_${layer})
    endif()
endforeach()
target_link_libraries(kage PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(kage PROPERTIES ENABLE_EXPORTS ON)
