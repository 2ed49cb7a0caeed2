# interop: flights in and out of the formats pilots' tools use (GPX, KML, IGC, Tacview ACMI,
# CSV with positions): the WGS84 geodesy, the writers, the track readers and the fit of a
# recorded track to a maneuver table. GeographicLib is private to this folder.
file(GLOB interop_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gyropanel_interop STATIC ${interop_sources})
# Both are linked from their static archives when Debian ships them (it does, position
# independent): each shared library the program loads costs its headless start-up time.
# The Debian package links the shared ones (packaging/make-deb.sh turns this off): a copy of
# expat inside the program would miss Debian's security updates (lintian: embedded-library).
option(GYROPANEL_STATIC_ARCHIVES "Link GeographicLib and expat from their static archives" ON)
find_library(GYROPANEL_GEOGRAPHICLIB_STATIC NAMES libGeographicLib.a HINTS ${GEOGRAPHICLIB_LIBRARY_DIRS})
find_library(GYROPANEL_EXPAT_STATIC NAMES libexpat.a HINTS ${EXPAT_LIBRARY_DIRS})
target_include_directories(gyropanel_interop PRIVATE ${GEOGRAPHICLIB_INCLUDE_DIRS} ${EXPAT_INCLUDE_DIRS})
if(GYROPANEL_STATIC_ARCHIVES AND GYROPANEL_GEOGRAPHICLIB_STATIC AND GYROPANEL_EXPAT_STATIC)
  target_link_libraries(gyropanel_interop PUBLIC gyropanel_model PRIVATE ${GYROPANEL_GEOGRAPHICLIB_STATIC} ${GYROPANEL_EXPAT_STATIC})
else()
  target_link_libraries(gyropanel_interop PUBLIC gyropanel_model PRIVATE PkgConfig::GEOGRAPHICLIB PkgConfig::EXPAT)
endif()
