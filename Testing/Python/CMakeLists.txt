# vtk_add_test_python passes --enable-bt, which /usr/bin/python3 rejects: plain add_test.
find_program(PIECEWISE_PYTHON_EXECUTABLE NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
foreach (test IN ITEMS TestPiecewisePython TestReadmeSnippets TestProfileScripts)
  add_test(NAME "PiecewisePython-${test}"
    COMMAND "${PIECEWISE_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
  set_tests_properties("PiecewisePython-${test}" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PIECEWISE_BUILD_PYTHONPATH};PIECEWISE_DATA_DIR=${PIECEWISE_DATA_DIR}")
endforeach ()
# The Python example of the projected-tetrahedra mapper (examples/), on the
# generated scene: it must draw and agree with the exact float filter.
foreach (integrator IN ITEMS Linear PartialPre)
  add_test(NAME "PiecewisePython-ExampleProjectedTetrahedra${integrator}"
    COMMAND "${PIECEWISE_PYTHON_EXECUTABLE}"
      "${CMAKE_CURRENT_SOURCE_DIR}/../../examples/projected_tetrahedra.py"
      --integrator ${integrator} --size 96)
  set_tests_properties("PiecewisePython-ExampleProjectedTetrahedra${integrator}" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PIECEWISE_BUILD_PYTHONPATH}")
endforeach ()
