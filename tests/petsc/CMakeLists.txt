# The PETSc backend (cmake/TmdfePetsc.cmake) against the serial solvers, on 1 and 2 MPI ranks.
# Each test starts mpirun itself (solver/petsc_client.cpp sets OpenMPI's run-as-root and
# oversubscribe switches), so ctest needs no MPI wrapper.
tmdfe_add_test(petsc_backend_tests petsc_backend_test.cpp LIBS tmdfe::study)
add_dependencies(petsc_backend_tests tmdfe-petsc)
target_compile_definitions(petsc_backend_tests PRIVATE
  TMDFE_PETSC_WORKER="$<TARGET_FILE:tmdfe-petsc>" TMDFE_MPIRUN="${TMDFE_MPIRUN}")
tmdfe_add_test(petsc_cli_tests petsc_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(petsc_cli_tests tmdfe tmdfe-petsc)
target_compile_definitions(petsc_cli_tests PRIVATE TMDFE_EXE="$<TARGET_FILE:tmdfe>")
