# cli: the command line (CLI11, private to this folder) and the headless commands.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gyropanel_cli STATIC ${cli_sources})
target_link_libraries(gyropanel_cli PUBLIC gyropanel_model PRIVATE CLI11::CLI11)
target_compile_definitions(gyropanel_cli PRIVATE GYROPANEL_VERSION="${PROJECT_VERSION}")
target_precompile_headers(gyropanel_cli PRIVATE <CLI/CLI.hpp>)
