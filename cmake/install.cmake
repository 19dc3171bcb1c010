# `cmake --install`: bin/muppm, libmuppm with its public headers and an exported CMake package
# (find_package(muppm) -> muppm::muppm), the Python tools, the shipped cases and the docs; and
# `make package` (CPack) builds a Debian package of the same tree.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS muppm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS muppm_shared EXPORT muppmTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET muppm_petsc)
  install(TARGETS muppm_petsc LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/muppm)
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/muppm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
set(muppm_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/muppm)
install(EXPORT muppmTargets NAMESPACE muppm:: DESTINATION ${muppm_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/muppmConfig.cmake.in ${PROJECT_BINARY_DIR}/muppmConfig.cmake
                              INSTALL_DESTINATION ${muppm_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/muppmConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/muppmConfig.cmake ${PROJECT_BINARY_DIR}/muppmConfigVersion.cmake
        DESTINATION ${muppm_cmake_dir})

install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/ DESTINATION ${CMAKE_INSTALL_DATADIR}/muppm/tools
        FILES_MATCHING PATTERN "*.py")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/muppm/cases)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/CITATION.cff
              ${PROJECT_SOURCE_DIR}/CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_PACKAGE_NAME muppm)
set(CPACK_PACKAGE_VENDOR "The muppm developers")
set(CPACK_PACKAGE_CONTACT "The muppm developers <muppm@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Coupled micro-periporomechanics: dynamic fracture of unsaturated porous media")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # the libraries it links (yaml-cpp, fmt, libgomp, libstdc++) from dpkg-shlibdeps
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-numpy, python3-matplotlib, python3-vtk9, python3-yaml")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev, libyaml-cpp-dev, libfmt-dev")
include(CPack)
