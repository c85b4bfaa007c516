# Where the installed data lives, and the build tree's mirror of it (docs/install.md).
#
# Installed (GNUInstallDirs): PREFIX/bin/pourlab, PREFIX/share/pourlab/{scripts,assets},
# PREFIX/share/doc/pourlab. The binary knows only the relative path from its bin/ to the data
# folder (POURLAB_DATA_FROM_BIN, "../share/pourlab"), so an installed tree can be moved or
# unpacked anywhere. The build tree has the same shape: BUILD/bin/ holds the executables
# (CMAKE_RUNTIME_OUTPUT_DIRECTORY) and BUILD/share/pourlab/scripts and .../assets are
# symbolic links to the source tree's folders, so build/bin/pourlab and the tests find the
# source scripts by the same lookup (an edit to a task is seen without a rebuild).
include(GNUInstallDirs)
set(POURLAB_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/pourlab)
file(RELATIVE_PATH POURLAB_DATA_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/pourlab)

set(POURLAB_BUILD_DATA_DIR ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${POURLAB_DATA_FROM_BIN})
cmake_path(NORMAL_PATH POURLAB_BUILD_DATA_DIR)
file(MAKE_DIRECTORY ${POURLAB_BUILD_DATA_DIR})
foreach(folder scripts assets)
  if(NOT IS_SYMLINK ${POURLAB_BUILD_DATA_DIR}/${folder})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${POURLAB_BUILD_DATA_DIR}/${folder} SYMBOLIC)
  endif()
endforeach()
