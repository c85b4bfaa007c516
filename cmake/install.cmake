# cmake --install BUILD --prefix PREFIX, and the .deb (cpack -G DEB in BUILD, or
# tools/package). The layout (docs/install.md, "Layout"):
#   PREFIX/bin/pourlab                     the command
#   PREFIX/bin/fake-isotrak                the ISOTRAK II simulator (below)
#   PREFIX/bin/fake-opentrack              an opentrack UDP sender (below)
#   PREFIX/share/pourlab/scripts/          the exercises (tasks/), the authors' lib/, and every
#                                          other folder of scripts/ (courses, types, ...)
#   PREFIX/share/pourlab/assets/           meshes, the calibration default
#   PREFIX/share/doc/pourlab/              README.md, docs/, scripts/README.md (the authors' guide)
# at the same relative places the README's paths name, so its links hold in the doc folder.

# fake-isotrak and fake-opentrack ship: an instructor tests a station (the tracker input,
# calibration, the game) with them before the real device or opentrack is set up, or when it
# is away for repair (docs/tracker.md). The developers' tools (rebless, bench, replay-dump) stay in tools/.
install(TARGETS pourlab fake-isotrak fake-opentrack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Whole folders, read at install time: a new folder of scripts/ ships without a CMake change.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/ DESTINATION ${POURLAB_INSTALL_DATADIR}/scripts
        PATTERN README.md EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${POURLAB_INSTALL_DATADIR}/assets)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(FILES ${PROJECT_SOURCE_DIR}/scripts/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/scripts)

# The Debian package. Its library dependencies come from dpkg-shlibdeps (dpkg-dev) reading
# the binaries; what the binary opens at run time is listed by hand: the HUD font (by path)
# and OSMesa, the offscreen context (dlopen'ed: engine/render/context_osmesa.cpp).
set(POURLAB_MAINTAINER "Pourlab maintainers <maintainers@pourlab.invalid>" CACHE STRING
    "The .deb's Maintainer field: who a lab's administrator writes to")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME pourlab)
set(CPACK_PACKAGE_VENDOR "Pourlab")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "cooking and lab training game with a real-time liquid model")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${POURLAB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION education)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, libosmesa6")
# The window (SDL2's GL) and the EGL context load Mesa's drivers at run time through glvnd.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1, libglx-mesa0, libegl-mesa0")
# --video FILE.mp4 pipes frames to ffmpeg; everything else works without it.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "ffmpeg")
# The long description (CPack puts the summary line above it and indents each line).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "A trainee holds a real cup with a magnetic tracker on it (Polhemus ISOTRAK II),
or uses a mouse or a gamepad; a virtual vessel follows it. Liquid falls from a tap,
is caught, held, poured by tilting and skimmed, in real time and without losing a drop.
Exercises are Lua scripts scored on the pour itself; attempts are kept in SQLite
training records with an instructor's report and xAPI export.")
set(CPACK_STRIP_FILES ON)
include(CPack)
