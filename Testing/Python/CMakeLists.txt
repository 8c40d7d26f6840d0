# vtk_add_test_python passes --enable-bt, which /usr/bin/python3 rejects: plain add_test.
find_program(PIECEWISE_PYTHON_EXECUTABLE NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
foreach (test IN ITEMS TestPiecewisePython)
  add_test(NAME "PiecewisePython-${test}"
    COMMAND "${PIECEWISE_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
  set_tests_properties("PiecewisePython-${test}" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PIECEWISE_BUILD_PYTHONPATH};PIECEWISE_DATA_DIR=${PIECEWISE_DATA_DIR}"
    SKIP_RETURN_CODE 125)
endforeach ()
