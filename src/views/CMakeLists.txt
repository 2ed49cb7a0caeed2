# Analysis views (the seed's Figures 11-17): plots, path projections, convergence.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# PkgConfig::IMGUI comes from src/gauges (GLOBAL).
file(GLOB views_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(views_sources)
  add_library(gyropanel_views STATIC ${views_sources})
else()
  add_library(gyropanel_views INTERFACE)
endif()
target_include_directories(gyropanel_views INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
if(views_sources)
  target_include_directories(gyropanel_views PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(gyropanel_views PUBLIC gyropanel_core PkgConfig::IMGUI Eigen3::Eigen)
endif()
