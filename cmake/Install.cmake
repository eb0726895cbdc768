# `cmake --install`: the ocpgen program, the runtime headers, the templates and the CMake package
# (find_package(ocpgen) gives ocpgen::runtime, ocpgen::ocpgen and ocpgen_add_solver; docs/packaging.md).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(OCPGEN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ocpgen)
set(OCPGEN_INSTALL_TEMPLATEDIR ${CMAKE_INSTALL_DATADIR}/ocpgen/templates)

install(TARGETS ocpgen_runtime EXPORT ocpgenTargets)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/ocpgen DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET ocpgen)
  install(TARGETS ocpgen EXPORT ocpgenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/templates/ DESTINATION ${OCPGEN_INSTALL_TEMPLATEDIR}
        FILES_MATCHING PATTERN "*.mustache")
install(EXPORT ocpgenTargets NAMESPACE ocpgen:: DESTINATION ${OCPGEN_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ocpgenConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/ocpgenConfig.cmake
                              INSTALL_DESTINATION ${OCPGEN_INSTALL_CMAKEDIR}
                              PATH_VARS OCPGEN_INSTALL_TEMPLATEDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ocpgenConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ocpgenConfig.cmake ${PROJECT_BINARY_DIR}/ocpgenConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/OcpgenSolver.cmake
        DESTINATION ${OCPGEN_INSTALL_CMAKEDIR})
