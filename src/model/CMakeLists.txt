# model: the flight model. Tables and profiles in, plans, trajectories, atmosphere,
# instruments and convergence out. No SDL, no ImGui, no file writing.
# The real instruments' models are one file each in instrument_models/.
file(GLOB model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/instrument_models/*.cpp)
add_library(gyropanel_model STATIC ${model_sources} ${CMAKE_BINARY_DIR}/generated/embedded_files.cpp)
target_include_directories(gyropanel_model PUBLIC ${CMAKE_SOURCE_DIR}/include)
# toml++ is compiled into the one file that reads profiles (header-only mode), so the headless
# program loads one shared library fewer at start-up.
target_include_directories(gyropanel_model PRIVATE ${TOMLPP_INCLUDE_DIRS})
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/aircraft_profile.cpp PROPERTIES
  COMPILE_DEFINITIONS "TOML_HEADER_ONLY=1" SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(gyropanel_model PUBLIC Threads::Threads)
# The step kernels are written for the auto-vectoriser.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/kinematics.cpp PROPERTIES
  COMPILE_OPTIONS "-O3;-fopenmp-simd;-fno-math-errno" SKIP_UNITY_BUILD_INCLUSION ON)
if(NOT GYROPANEL_MULTIVERSION)
  target_compile_definitions(gyropanel_model PRIVATE GYROPANEL_NO_MULTIVERSION)
endif()
# The magnetic field (magnetic_field.cpp, magnetic_field_path.cpp) is summed with GeographicLib's
# spherical harmonics, from its shared library: Debian's static archive holds SphericalEngine.o
# built without -fPIC, which the GUI module cannot link.
target_include_directories(gyropanel_model PRIVATE ${GEOGRAPHICLIB_INCLUDE_DIRS})
target_link_libraries(gyropanel_model PRIVATE PkgConfig::GEOGRAPHICLIB)
