# Install rules and packaging (docs/install.md). `cmake --install build --prefix P` gives
#   P/bin/rotorwake                         the executable; it finds P/share/rotorwake/gallery
#   P/share/rotorwake/gallery/              the gallery's manifest, cases and tables
#   P/share/man/man1/rotorwake.1            the man page
#   P/include/rotorwake/{solver,render,analysis}/, P/include/rotorwake/status.h,
#   P/lib/librotorwake_*.a
#   P/lib/cmake/rotorwake/                  find_package(rotorwake) → rotorwake::solver, ::render,
#                                           ::analysis
# and `cpack -G DEB` (in build/) a .deb of the same.
include(CMakePackageConfigHelpers)

install(TARGETS rotorwake RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/gallery/ DESTINATION ${ROTORWAKE_INSTALL_DATADIR}/gallery)
install(FILES ${CMAKE_SOURCE_DIR}/docs/rotorwake.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# The physics libraries: the solver, the renderer and the identification, each with its headers,
# and the header-only common module they share (status.h).
set(rotorwake_exported common solver render analysis)
foreach(module ${rotorwake_exported})
  set_target_properties(rotorwake_${module} PROPERTIES EXPORT_NAME ${module})
  install(TARGETS rotorwake_${module} EXPORT rotorwakeTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
set(rotorwake_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/rotorwake)
install(EXPORT rotorwakeTargets NAMESPACE rotorwake:: DESTINATION ${rotorwake_cmake_dir})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/rotorwakeConfig.cmake.in
  ${CMAKE_BINARY_DIR}/rotorwakeConfig.cmake INSTALL_DESTINATION ${rotorwake_cmake_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/rotorwakeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/rotorwakeConfig.cmake
  ${CMAKE_BINARY_DIR}/rotorwakeConfigVersion.cmake DESTINATION ${rotorwake_cmake_dir})

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rotorwake)
set(CPACK_PACKAGE_CONTACT "rotorwake developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Free-vortex rotor wake simulation in maneuvering flight, with figures and inflow identification")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends: from the executable's shared libraries
set(CPACK_PACKAGE_INSTALL_DIRECTORY rotorwake)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
