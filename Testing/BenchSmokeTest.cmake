# Smoke test of piecewise-bench, run as
#   cmake -DBENCH=<path to piecewise-bench> -DOUT=<scratch dir> -P BenchSmokeTest.cmake
# Renders the generated scene at 48x48 with two integrators (plus the
# reference, always rendered) and checks results.csv, chart.png and the EXR
# images; then checks that a missing --scene file is reported with exit code 2.
# piecewise-bench draws its chart with OpenGL: without a DISPLAY the run goes
# through `xvfb-run -a` when that is available.
cmake_minimum_required(VERSION 3.12)

if (NOT BENCH OR NOT OUT)
  message(FATAL_ERROR "usage: cmake -DBENCH=<piecewise-bench> -DOUT=<dir> -P BenchSmokeTest.cmake")
endif ()
if (NOT EXISTS "${BENCH}")
  message(FATAL_ERROR "BENCH='${BENCH}' does not exist")
endif ()

set(launcher)
if ("$ENV{DISPLAY}" STREQUAL "" AND "$ENV{WAYLAND_DISPLAY}" STREQUAL "")
  find_program(XVFB_RUN xvfb-run)
  if (XVFB_RUN)
    set(launcher "${XVFB_RUN}" -a)
  endif ()
endif ()

file(REMOVE_RECURSE "${OUT}")

# 1. A small run.
execute_process(
  COMMAND ${launcher} "${BENCH}" --output "${OUT}" --size 48 --repeats 1
          --integrators PiecewiseLinear,VTKHomogeneous
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "piecewise-bench failed (${rc})\nstdout:\n${out}\nstderr:\n${err}")
endif ()
# stderr: the progress bar only, ending at 3/3.
if (NOT err MATCHES "3/3" OR err MATCHES "ERR|[Ww]arning")
  message(FATAL_ERROR "unexpected stderr:\n${err}")
endif ()
if (NOT out MATCHES "PiecewiseLinear" OR NOT out MATCHES "results\\.csv")
  message(FATAL_ERROR "unexpected stdout:\n${out}")
endif ()

# results.csv: '#' comment lines, the header, one row per integrator.
set(csv "${OUT}/results.csv")
if (NOT EXISTS "${csv}")
  message(FATAL_ERROR "${csv} was not written")
endif ()
file(STRINGS "${csv}" lines)
set(rows)
set(header)
foreach (line IN LISTS lines)
  if (line MATCHES "^#" OR line STREQUAL "")
    continue()
  endif ()
  if (NOT header)
    set(header "${line}")
  else ()
    list(APPEND rows "${line}")
  endif ()
endforeach ()
set(expected_header
  "integrator,family,frame_ms,ns_per_segment,segments,rms_error,max_error,relative_rms,valid,integrate_ms,integrate_ns_per_segment")
if (NOT header STREQUAL expected_header)
  message(FATAL_ERROR "results.csv header is '${header}', expected '${expected_header}'")
endif ()
list(LENGTH rows nrows)
if (NOT nrows EQUAL 3)
  message(FATAL_ERROR "results.csv has ${nrows} rows, expected 3:\n${rows}")
endif ()
set(number "^[-+]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][-+]?[0-9]+)?$")
set(names)
foreach (row IN LISTS rows)
  string(REPLACE "," ";" fields "${row}")
  list(LENGTH fields nfields)
  if (NOT nfields EQUAL 11)
    message(FATAL_ERROR "row '${row}' has ${nfields} fields, expected 11")
  endif ()
  list(GET fields 0 name)
  list(GET fields 1 family)
  list(APPEND names "${name}")
  if (NOT family MATCHES "^(Piecewise|VTK)$")
    message(FATAL_ERROR "row '${row}': family '${family}' is neither Piecewise nor VTK")
  endif ()
  foreach (i RANGE 2 10)
    list(GET fields ${i} value)
    if (NOT value MATCHES "${number}")
      message(FATAL_ERROR "row '${row}': field ${i} '${value}' is not a number")
    endif ()
  endforeach ()
  list(GET fields 4 segments)
  list(GET fields 8 valid)
  if (segments LESS_EQUAL 0 OR NOT valid STREQUAL "1")
    message(FATAL_ERROR "row '${row}': no segments or not valid")
  endif ()
  if (name STREQUAL "PiecewiseReference")
    list(GET fields 7 relative)
    if (NOT relative EQUAL 0)
      message(FATAL_ERROR "the reference's own error is ${relative}, expected 0")
    endif ()
  endif ()
endforeach ()
foreach (name IN ITEMS PiecewiseReference PiecewiseLinear VTKHomogeneous)
  if (NOT name IN_LIST names)
    message(FATAL_ERROR "results.csv has no row for ${name}: ${names}")
  endif ()
endforeach ()

# chart.png: a non-empty PNG.
set(chart "${OUT}/chart.png")
if (NOT EXISTS "${chart}")
  message(FATAL_ERROR "${chart} was not written")
endif ()
file(SIZE "${chart}" chart_size)
file(READ "${chart}" magic LIMIT 8 HEX)
if (chart_size LESS 1000 OR NOT magic STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "${chart} is not a PNG (${chart_size} bytes, starts ${magic})")
endif ()

# The EXR images: the image and the error image of every integrator.
foreach (name IN ITEMS PiecewiseReference PiecewiseLinear VTKHomogeneous)
  foreach (file IN ITEMS "${OUT}/${name}.exr" "${OUT}/${name}-error.exr")
    if (NOT EXISTS "${file}")
      message(FATAL_ERROR "${file} was not written")
    endif ()
    file(READ "${file}" magic LIMIT 4 HEX)
    if (NOT magic STREQUAL "762f3101")
      message(FATAL_ERROR "${file} is not an OpenEXR file (starts ${magic})")
    endif ()
  endforeach ()
endforeach ()

# 2. A missing scene file: exit code 2 and a message on stderr.
execute_process(
  COMMAND ${launcher} "${BENCH}" --output "${OUT}/missing" --size 8
          --scene "${OUT}/no-such-file.vtk" --array Pressure
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT rc EQUAL 2)
  message(FATAL_ERROR "a missing --scene file gave exit code ${rc}, expected 2\n${err}")
endif ()
if (NOT err MATCHES "no-such-file\\.vtk")
  message(FATAL_ERROR "a missing --scene file gave no message naming it; stderr:\n${err}")
endif ()

message(STATUS "piecewise-bench smoke test passed")
