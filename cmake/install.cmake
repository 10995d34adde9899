# Installation, the CMake package and the Debian packages.
#   cmake --install build --prefix PREFIX   the command, its man page, scenes and docs, and the
#                                           engine (headers, static library, CMake package)
#   cd build && cpack -G DEB                dem2d_<version>_<arch>.deb (the command) and
#                                           dem2d-dev_<version>_<arch>.deb (the engine)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(DEM2D_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/dem2d)
set(DEM2D_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/dem2d)

# The man page is made from the command's own --help (cmake/manpage.cmake) each time the binary
# changes, so it says what the binary says.
set(DEM2D_MANPAGE ${CMAKE_BINARY_DIR}/dem2d.1)
add_custom_command(OUTPUT ${DEM2D_MANPAGE}
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:dem2d> -DOUT=${DEM2D_MANPAGE}
          -P ${CMAKE_SOURCE_DIR}/cmake/manpage.cmake
  DEPENDS dem2d ${CMAKE_SOURCE_DIR}/cmake/manpage.cmake
  COMMENT "Man page dem2d.1 from dem2d --help" VERBATIM)
add_custom_target(dem2d_manpage ALL DEPENDS ${DEM2D_MANPAGE})

# The command.
install(TARGETS dem2d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(FILES ${DEM2D_MANPAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/data/scenes/ DESTINATION ${DEM2D_INSTALL_DATADIR}/scenes
  COMPONENT runtime FILES_MATCHING PATTERN "*.toml")
file(GLOB DEM2D_DOCS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/*.md)
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${DEM2D_DOCS} DESTINATION ${DEM2D_INSTALL_DATADIR}/docs
  COMPONENT runtime)

# The engine. Headers keep the tree's include paths ("world/step.hpp") under include/dem2d/;
# the command line and the benchmark (app/) are the program's own, not the engine's.
set_target_properties(dem2d_engine PROPERTIES EXPORT_NAME dem2d OUTPUT_NAME dem2d)
install(TARGETS dem2d_engine EXPORT dem2dTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dem2d
  COMPONENT dev FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_SOURCE_DIR}/app/aligned_heap.cpp DESTINATION ${DEM2D_INSTALL_DATADIR}/src
  COMPONENT dev)
install(EXPORT dem2dTargets NAMESPACE dem2d:: DESTINATION ${DEM2D_INSTALL_CMAKEDIR} COMPONENT dev)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/dem2dConfig.cmake.in
  ${CMAKE_BINARY_DIR}/dem2dConfig.cmake INSTALL_DESTINATION ${DEM2D_INSTALL_CMAKEDIR}
  PATH_VARS DEM2D_INSTALL_DATADIR)
# 0.x: a new minor version may change the engine's interface.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/dem2dConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/dem2dConfig.cmake ${CMAKE_BINARY_DIR}/dem2dConfigVersion.cmake
  DESTINATION ${DEM2D_INSTALL_CMAKEDIR} COMPONENT dev)

# Debian packages, one per component. The command's library dependencies come from
# dpkg-shlibdeps (libhdf5, libgsl, libfmt, libgomp, ...); gnuplot is started as a program, so
# it is named here. The binary is built for -march=${DEM2D_ARCH}: a package for other machines
# is built with -DDEM2D_ARCH=x86-64-v2.
set(CPACK_PACKAGE_NAME dem2d)
set(CPACK_PACKAGE_VENDOR "dem2d")
set(CPACK_PACKAGE_CONTACT "dem2d maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "2D discrete element solver for dry granular soils")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME dem2d)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "gnuplot-nox | gnuplot")
# Each description follows the summary (CPACK_PACKAGE_DESCRIPTION_SUMMARY); CPack wraps it.
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION "The dem2d command (run, verify, bench, prepare, plot, \
reproduce) with its man page, the shipped scenes and the documentation. Built for \
-march=${DEM2D_ARCH}, commit ${DEM2D_GIT_COMMIT}.")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME dem2d-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_SHLIBDEPS OFF)  # a static library and headers: no shared objects
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
  "dem2d (= ${PROJECT_VERSION}), libeigen3-dev, libgsl-dev, libhdf5-dev, libfmt-dev, cmake, g++")
set(CPACK_DEBIAN_DEV_DESCRIPTION "The dem2d engine for studies written in C++: headers, the \
static library and the CMake package (find_package(dem2d), target dem2d::dem2d). Built for \
-march=${DEM2D_ARCH}, commit ${DEM2D_GIT_COMMIT}.")
include(CPack)

# The package works for a user: installed into a temporary prefix, examples/own_study is
# configured, built and run against it alone (tests/install/own_study.sh).
add_test(NAME install_own_study COMMAND bash ${CMAKE_SOURCE_DIR}/tests/install/own_study.sh
  ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_COMMAND} ${CMAKE_CXX_COMPILER})
set_tests_properties(install_own_study PROPERTIES TIMEOUT 900)
