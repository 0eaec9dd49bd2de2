# What `cmake --install` puts where (README, "Install"): the program, the libraries and headers
# as a CMake package (find_package(vleader), targets vleader::common ... vleader::importers), the
# shipped scenarios and maps (found by the installed program relative to itself), the docs and the
# licence; and a CPack .deb of all of it.
include(CMakePackageConfigHelpers)

install(TARGETS vleader RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${VLEADER_DATADIR}/scenarios
  FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/maps/ DESTINATION ${VLEADER_DATADIR}/maps FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/CHANGELOG.md
  ${PROJECT_SOURCE_DIR}/CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/vleader)
install(EXPORT vleaderTargets NAMESPACE vleader:: DESTINATION ${_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vleaderConfig.cmake.in
  ${PROJECT_BINARY_DIR}/vleaderConfig.cmake INSTALL_DESTINATION ${_cmake_dir})
# 0.x: a minor version may break the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vleaderConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vleaderConfig.cmake ${PROJECT_BINARY_DIR}/vleaderConfigVersion.cmake
  DESTINATION ${_cmake_dir})

# `cpack -G DEB` in the build directory (scripts/package): one .deb of everything above. Its
# dependencies are the Debian runtime libraries the program links (dpkg-shlibdeps finds them).
set(CPACK_PACKAGE_NAME vleader)
set(CPACK_PACKAGE_VENDOR "the vleader authors")
set(CPACK_PACKAGE_CONTACT "the vleader authors <vleader@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core")
set(CPACK_GENERATOR DEB)
include(CPack)
