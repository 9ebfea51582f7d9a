# Under MPI (docs/distributed.md): `mpirun -np 1, 2, 3 pvbatch` with an Xvfb the test starts.
find_program(CONFOCAL_MPIRUN NAMES mpirun)
find_program(CONFOCAL_PVBATCH_MPI NAMES pvbatch)
find_program(CONFOCAL_XVFB_MPI NAMES Xvfb)
if (ParaView_FOUND AND CONFOCAL_PYTHON_PACKAGE_DIR AND CONFOCAL_MPIRUN AND CONFOCAL_PVBATCH_MPI AND
  CONFOCAL_XVFB_MPI)
  # The ray-cast filter's picture and the Confocal Volume representation's screenshots from 2
  # and 3 ranks against 1: every mode, three cameras, shading and the Hanning filter.
  add_test(NAME mpi.pvbatch
    COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_distributed.py"
      "${CONFOCAL_MPIRUN}" "${CONFOCAL_PVBATCH_MPI}" "${CONFOCAL_PYTHON_PACKAGE_DIR}"
      "$<TARGET_FILE:ConfocalDVR>" "${CONFOCAL_TEST_TEMP_DIR}/mpi-pvbatch")
  set_tests_properties(mpi.pvbatch PROPERTIES LABELS "mpi;paraview;xvfb" TIMEOUT 1200
    RUN_SERIAL TRUE)
else ()
  confocal_skip_test(mpi.pvbatch "mpi;paraview"
    "mpirun, pvbatch, Xvfb and the Python package (ParaView 5.11 SDK with Open MPI)")
endif ()
