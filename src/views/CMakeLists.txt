# views: the analysis views (the seed's Figures 11-17) over ImDrawList. Eigen only in the 3D
# panel's files (camera.cpp, path_view_3d.cpp: projection_3d.hpp).
file(GLOB views_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gyropanel_views STATIC ${views_sources})
target_link_libraries(gyropanel_views PUBLIC gyropanel_model PkgConfig::IMGUI PRIVATE Eigen3::Eigen)
