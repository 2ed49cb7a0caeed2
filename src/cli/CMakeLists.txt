file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gyropanel_cli STATIC ${cli_sources})
target_include_directories(gyropanel_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gyropanel_cli PUBLIC gyropanel_core CLI11::CLI11)
