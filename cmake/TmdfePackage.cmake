# The installed CMake package (cmake --install build --prefix X): X/lib/cmake/tmdfe/ holds
# tmdfeConfig.cmake, tmdfeConfigVersion.cmake, the exported targets (tmdfeTargets.cmake) and
# the two find modules the config needs. The libraries, headers and the tmdfe binary are
# installed by tmdfe_library (cmake/TmdfeLibrary.cmake), study/ and app/.
include(CMakePackageConfigHelpers)
set(TMDFE_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/tmdfe")
install(EXPORT tmdfeTargets NAMESPACE tmdfe:: DESTINATION "${TMDFE_INSTALL_CMAKEDIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/tmdfeConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/tmdfeConfig.cmake" INSTALL_DESTINATION "${TMDFE_INSTALL_CMAKEDIR}")
# 0.x: a minor version may break the interface.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/tmdfeConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/tmdfeConfig.cmake"
              "${PROJECT_BINARY_DIR}/tmdfeConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/FindSuiteSparse.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/TmdfeMumps.cmake"
        DESTINATION "${TMDFE_INSTALL_CMAKEDIR}")
