# The Debian package: cpack -G DEB in the build folder makes gyropanel_VERSION_ARCH.deb
# (docs/packaging.md). Its dependencies come from dpkg-shlibdeps on the program and its module.
set(CPACK_PACKAGE_NAME gyropanel)
set(CPACK_PACKAGE_VENDOR "The gyropanel authors")
set(CPACK_PACKAGE_CONTACT "The gyropanel authors <gyropanel@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "replay a flight on animated aircraft instruments")
set(CPACK_PACKAGE_HOMEPAGE_URL "${GYROPANEL_HOMEPAGE}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION education)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The font the panel's labels are drawn with, read at run time (src/render/fonts.cpp), and the
# icon theme the icons go into.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "hicolor-icon-theme")
# The extended description: CPack puts the summary first and a space before each line.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "gyropanel is a desktop cockpit for pilot trainees. It replays a flight, given
as a table of maneuvers (horizontal speed, vertical speed, heading and
duration) or fitted to a recorded GPS track (GPX, IGC, KML, Tacview ACMI), on
the animated instruments of a light aircraft: magnetic compass, attitude
indicator, turn and slip, altimeter, vertical speed, airspeed, heading
indicator and more.

The instruments can be ideal or real, with the errors a pilot learns about:
the compass's turning and acceleration errors, blocked pitot or static ports,
a vacuum failure. Bundled lessons ask what the instruments show and grade the
answers.

The same engine runs headless from the command line: simulate, trace, export,
import a track, and render the panel to PNG.")
include(CPack)
