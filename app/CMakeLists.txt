add_executable(tmdfe main.cpp dry_run.cpp export.cpp)
target_link_libraries(tmdfe PRIVATE tmdfe::study CLI11::CLI11 tmdfe_warnings)
target_compile_definitions(tmdfe PRIVATE TMDFE_VERSION="${PROJECT_VERSION}")
set_target_properties(tmdfe PROPERTIES EXPORT_NAME tmdfe)
install(TARGETS tmdfe EXPORT tmdfeTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The ranks of the PETSc backend (solver/petsc_client.h says why a program of its own).
if(TMDFE_HAVE_PETSC)
  add_executable(tmdfe-petsc tmdfe_petsc.cpp)
  target_link_libraries(tmdfe-petsc PRIVATE tmdfe::fem tmdfe_solver_petsc tmdfe_warnings)
  target_compile_definitions(tmdfe PRIVATE TMDFE_HAVE_PETSC=1)
  install(TARGETS tmdfe-petsc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
