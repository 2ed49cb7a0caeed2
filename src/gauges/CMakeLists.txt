# gauges: one file per instrument, free functions over ImDrawList from a readings struct. No
# SDL here; the face cache is an interface the renderer implements with SDL textures.
file(GLOB gauges_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gyropanel_gauges STATIC ${gauges_sources})
target_link_libraries(gyropanel_gauges PUBLIC gyropanel_model PkgConfig::IMGUI)
