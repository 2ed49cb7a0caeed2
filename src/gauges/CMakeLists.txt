# The instruments: free functions over ImDrawList, one file per instrument. No SDL here; the
# face cache is an interface the app implements with SDL textures.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui)
file(GLOB gauges_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gyropanel_gauges STATIC ${gauges_sources})
target_include_directories(gyropanel_gauges PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gyropanel_gauges PUBLIC gyropanel_core PkgConfig::IMGUI)
