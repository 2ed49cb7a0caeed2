file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gyropanel_core STATIC ${core_sources} ${CMAKE_BINARY_DIR}/generated/embedded_files.cpp)
target_include_directories(gyropanel_core PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(gyropanel_core PRIVATE PkgConfig::TOMLPP PUBLIC Threads::Threads)
# The step kernels are written for the auto-vectoriser.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/kinematics.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fopenmp-simd;-fno-math-errno")
if(NOT GYROPANEL_MULTIVERSION)
  target_compile_definitions(gyropanel_core PRIVATE GYROPANEL_NO_MULTIVERSION)
endif()
