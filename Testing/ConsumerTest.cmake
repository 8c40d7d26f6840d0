# Installs the build into a test prefix, then configures, builds and runs
# examples/consumer against it: the find_package(Piecewise) path users take.
foreach (var IN ITEMS BUILD_DIR SOURCE_DIR WORK_DIR)
  if (NOT DEFINED ${var})
    message(FATAL_ERROR "${var} not set")
  endif ()
endforeach ()
set(prefix "${WORK_DIR}/install")
file(REMOVE_RECURSE "${WORK_DIR}")
macro (step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}")
  endif ()
endmacro ()
step("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
foreach (f IN ITEMS lib/cmake/Piecewise/PiecewiseConfig.cmake include/piecewise/vtkPiecewiseLinearIntegrator.h)
  if (NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif ()
endforeach ()
step("${CMAKE_COMMAND}" -S "${SOURCE_DIR}/examples/consumer" -B "${WORK_DIR}/consumer"
  "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
step("${CMAKE_COMMAND}" --build "${WORK_DIR}/consumer")
step("${WORK_DIR}/consumer/piecewise-consumer")
# The installed tools run from the prefix alone (their run path), without
# LD_LIBRARY_PATH: the README's install example.
foreach (tool IN ITEMS piecewise-bench piecewise-atlas)
  if (NOT EXISTS "${prefix}/bin/${tool}")
    message(FATAL_ERROR "not installed: bin/${tool}")
  endif ()
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH
    "${prefix}/bin/${tool}" --help RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT rc EQUAL 0 OR NOT out MATCHES "usage")
    message(FATAL_ERROR "installed ${tool} --help failed (${rc}):\n${out}\n${err}")
  endif ()
endforeach ()
# The installed Python package imports from the install prefix alone.
if (PYTHON)
  file(GLOB site "${prefix}/lib*/python3/site-packages")
  step("${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH "PYTHONPATH=${site}" "${PYTHON}" -c
    "import piecewise; piecewise.vtkPiecewiseLinearIntegrator(); print('installed python package ok')")
endif ()
message(STATUS "consumer built and ran against ${prefix}")
