# What the modules' tests share and what tests the whole package: the real
# datasets (Data/: post.vtk, disk_out_ref.ex2, office.binary.vtk, VTK's test
# data, Data/README.md; PIECEWISE_DATA_DIR), the C++ tests' helpers
# (Support/), the Python tests, the installed package and piecewise-bench.
# The modules' own C++ tests are beside them (Module/<module>/Testing/Cxx).
add_subdirectory(Support)
if (PIECEWISE_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()

# The installed CMake package, consumed by examples/consumer.
find_program(PIECEWISE_PYTHON_FOR_INSTALL NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME PiecewiseInstall-Consumer
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "-DWORK_DIR=${CMAKE_BINARY_DIR}/consumer-test"
    "-DPYTHON=$<$<BOOL:${PIECEWISE_WRAP_PYTHON}>:${PIECEWISE_PYTHON_FOR_INSTALL}>"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ConsumerTest.cmake")
set_tests_properties(PiecewiseInstall-Consumer PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)

# piecewise-bench end to end on a tiny image: CSV, chart, EXR files, errors.
add_test(NAME PiecewiseBench-Smoke
  COMMAND "${CMAKE_COMMAND}" -DBENCH=$<TARGET_FILE:piecewise-bench>
    -DOUT=${CMAKE_BINARY_DIR}/bench-smoke
    -P "${CMAKE_CURRENT_SOURCE_DIR}/BenchSmokeTest.cmake")
set_tests_properties(PiecewiseBench-Smoke PROPERTIES TIMEOUT 600)
