# The installed package: cmake --install into a temporary prefix, then examples/consumer/ is
# configured with find_package(tmdfe), built and run against it (consumer_test.cmake). Also a
# configure-only check that the project configures without GoogleTest when BUILD_TESTING is off.
add_test(NAME package_consumer
         COMMAND ${CMAKE_COMMAND}
                 -DTMDFE_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DTMDFE_BINARY_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DBINDIR=${CMAKE_INSTALL_BINDIR}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DCCACHE=${TMDFE_CCACHE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(package_consumer PROPERTIES TIMEOUT 300 LABELS package)
