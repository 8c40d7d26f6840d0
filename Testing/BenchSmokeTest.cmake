# Smoke test of piecewise-bench, run as
#   cmake -DBENCH=<path to piecewise-bench> -DOUT=<scratch dir> -P BenchSmokeTest.cmake
# Renders the generated scene at 48x48 with two integrators (plus the
# reference, always rendered) and checks results.csv, chart.png and the EXR
# images; then checks that a missing --scene file is reported with exit code 2;
# then a run with two colour maps (--colormap default,paraview): one CSV row
# per (map, integrator), the size of the transfer-function models, the EXR
# names <map>-<integrator>.exr; an unknown colour map (exit code 2, nothing
# rendered); and a duplicated map, rendered once.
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

# results.csv of a run in `dir`: its header, its rows and its '#' comment lines.
function (read_results dir header_var rows_var comments_var)
  set(csv "${dir}/results.csv")
  if (NOT EXISTS "${csv}")
    message(FATAL_ERROR "${csv} was not written")
  endif ()
  file(STRINGS "${csv}" lines)
  set(rows)
  set(header)
  set(comments)
  foreach (line IN LISTS lines)
    if (line MATCHES "^#")
      list(APPEND comments "${line}")
      continue()
    endif ()
    if (line STREQUAL "")
      continue()
    endif ()
    if (NOT header)
      set(header "${line}")
    else ()
      list(APPEND rows "${line}")
    endif ()
  endforeach ()
  set(${header_var} "${header}" PARENT_SCOPE)
  set(${rows_var} "${rows}" PARENT_SCOPE)
  set(${comments_var} "${comments}" PARENT_SCOPE)
endfunction ()

# The 14 fields of a results.csv row, as a list in `fields_var`, and its
# first two (colour map, integrator) in `map_var` and `name_var`.
function (row_fields row fields_var map_var name_var)
  string(REPLACE "," ";" fields "${row}")
  list(LENGTH fields nfields)
  if (NOT nfields EQUAL 14)
    message(FATAL_ERROR "row '${row}' has ${nfields} fields, expected 14")
  endif ()
  list(GET fields 0 map)
  list(GET fields 1 name)
  set(${fields_var} "${fields}" PARENT_SCOPE)
  set(${map_var} "${map}" PARENT_SCOPE)
  set(${name_var} "${name}" PARENT_SCOPE)
endfunction ()

# An OpenEXR file (by its magic number).
function (check_exr file)
  if (NOT EXISTS "${file}")
    message(FATAL_ERROR "${file} was not written")
  endif ()
  file(READ "${file}" magic LIMIT 4 HEX)
  if (NOT magic STREQUAL "762f3101")
    message(FATAL_ERROR "${file} is not an OpenEXR file (starts ${magic})")
  endif ()
endfunction ()

# Run piecewise-bench with the arguments after `what`; fail unless it exits
# 0. Its stdout and stderr are left in `out` and `err` for the caller's checks.
function (bench_ok what)
  execute_process(COMMAND ${launcher} "${BENCH}" ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc})\nstdout:\n${out}\nstderr:\n${err}")
  endif ()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction ()

# Run it expecting a usage error: exit code 2 and a message matching `pattern`.
function (bench_refused what pattern)
  execute_process(COMMAND ${launcher} "${BENCH}" ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT rc EQUAL 2)
    message(FATAL_ERROR "${what} gave exit code ${rc}, expected 2\n${err}")
  endif ()
  if (NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${what} gave no message naming it; stderr:\n${err}")
  endif ()
endfunction ()

# 1. A small run.
bench_ok("piecewise-bench" --output "${OUT}" --size 48 --repeats 1
  --integrators PiecewiseLinear,VTKHomogeneous)
# stderr: the progress bar only, ending at 3/3.
if (NOT err MATCHES "3/3" OR err MATCHES "ERR|[Ww]arning")
  message(FATAL_ERROR "unexpected stderr:\n${err}")
endif ()
if (NOT out MATCHES "PiecewiseLinear" OR NOT out MATCHES "results\\.csv")
  message(FATAL_ERROR "unexpected stdout:\n${out}")
endif ()
# The table is headed by its colour map and followed by the models' size.
if (NOT out MATCHES "Colour map: default" OR
    NOT out MATCHES "Transfer-function model: PiecewiseReference [0-9]+ breakpoints")
  message(FATAL_ERROR "stdout has no colour-map heading or model size:\n${out}")
endif ()

# results.csv: '#' comment lines, the header, one row per integrator.
read_results("${OUT}" header rows comments)
if (NOT comments MATCHES "colour maps: default")
  message(FATAL_ERROR "results.csv's comments do not name the colour map:\n${comments}")
endif ()
set(expected_header
  "colormap,integrator,family,frame_ms,ns_per_segment,segments,rms_error,max_error,relative_rms,valid,integrate_ms,integrate_ns_per_segment,model_breakpoints,model_build_ms")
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
  row_fields("${row}" fields map name)
  list(GET fields 2 family)
  list(APPEND names "${name}")
  if (NOT map STREQUAL "default")
    message(FATAL_ERROR "row '${row}': colormap '${map}', expected 'default'")
  endif ()
  if (NOT family MATCHES "^(Piecewise|VTK)$")
    message(FATAL_ERROR "row '${row}': family '${family}' is neither Piecewise nor VTK")
  endif ()
  foreach (i RANGE 3 13)
    list(GET fields ${i} value)
    if (NOT value MATCHES "${number}" AND NOT (i EQUAL 13 AND value STREQUAL "nan"))
      message(FATAL_ERROR "row '${row}': field ${i} '${value}' is not a number")
    endif ()
  endforeach ()
  list(GET fields 5 segments)
  list(GET fields 9 valid)
  if (segments LESS_EQUAL 0 OR NOT valid STREQUAL "1")
    message(FATAL_ERROR "row '${row}': no segments or not valid")
  endif ()
  if (name STREQUAL "PiecewiseReference")
    list(GET fields 8 relative)
    if (NOT relative EQUAL 0)
      message(FATAL_ERROR "the reference's own error is ${relative}, expected 0")
    endif ()
  endif ()
  # The model's size: a Piecewise integrator has one, VTK's have none (-1, nan).
  list(GET fields 12 breakpoints)
  list(GET fields 13 build_ms)
  if (family STREQUAL "Piecewise" AND
      (breakpoints LESS 2 OR NOT build_ms MATCHES "${number}" OR build_ms LESS 0))
    message(FATAL_ERROR "row '${row}': model_breakpoints ${breakpoints}, model_build_ms ${build_ms}")
  endif ()
  if (family STREQUAL "VTK" AND NOT (breakpoints STREQUAL "-1" AND build_ms STREQUAL "nan"))
    message(FATAL_ERROR "row '${row}': a VTK integrator with a model (${breakpoints}, ${build_ms})")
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

# The EXR images: the image and the error image of every integrator, named
# without a colour map (there is one).
foreach (name IN ITEMS PiecewiseReference PiecewiseLinear VTKHomogeneous)
  check_exr("${OUT}/${name}.exr")
  check_exr("${OUT}/${name}-error.exr")
endforeach ()
file(GLOB prefixed "${OUT}/default-*.exr")
if (prefixed)
  message(FATAL_ERROR "a single-map run wrote map-prefixed images: ${prefixed}")
endif ()

# 2. A missing scene file: exit code 2 and a message on stderr.
bench_refused("a missing --scene file" "no-such-file\\.vtk" --output "${OUT}/missing" --size 8
  --scene "${OUT}/no-such-file.vtk" --array Pressure)

# 3. Two colour maps: the whole run once per map, in order.
set(maps_out "${OUT}/maps")
bench_ok("piecewise-bench --colormap default,paraview" --output "${maps_out}"
  --colormap default,paraview --size 32 --repeats 1 --integrators PiecewiseLinear)
# One progress bar over both maps: 2 maps x 2 integrators.
if (NOT err MATCHES "4/4" OR err MATCHES "ERR|[Ww]arning")
  message(FATAL_ERROR "unexpected stderr:\n${err}")
endif ()
# A table per map, in order, each followed by the models' size.
if (NOT out MATCHES
    "Colour map: default[^\n]*\n.*Transfer-function model.*Colour map: paraview\n.*Transfer-function model")
  message(FATAL_ERROR "stdout has no table per colour map, in order:\n${out}")
endif ()
read_results("${maps_out}" header rows comments)
if (NOT header STREQUAL expected_header)
  message(FATAL_ERROR "results.csv header is '${header}', expected '${expected_header}'")
endif ()
if (NOT comments MATCHES "colour maps: default, paraview")
  message(FATAL_ERROR "results.csv's comments do not name the colour maps:\n${comments}")
endif ()
list(LENGTH rows nrows)
if (NOT nrows EQUAL 4)
  message(FATAL_ERROR "results.csv has ${nrows} rows, expected 4 (2 maps x 2 integrators):\n${rows}")
endif ()
# Rows in order: each map's reference first, then PiecewiseLinear.
set(expected_rows default:PiecewiseReference default:PiecewiseLinear paraview:PiecewiseReference
  paraview:PiecewiseLinear)
foreach (i RANGE 3)
  list(GET rows ${i} row)
  list(GET expected_rows ${i} expected)
  row_fields("${row}" fields map name)
  list(GET fields 9 valid)
  list(GET fields 12 breakpoints)
  if (NOT "${map}:${name}" STREQUAL expected)
    message(FATAL_ERROR "row ${i} is ${map}:${name}, expected ${expected}:\n${rows}")
  endif ()
  if (NOT valid STREQUAL "1")
    message(FATAL_ERROR "row '${row}' is not valid")
  endif ()
  # ParaView's default map is discretized into 256 steps: every step is a
  # breakpoint of the model. The scene's default has a handful of nodes.
  if (map STREQUAL "paraview" AND NOT breakpoints GREATER 250)
    message(FATAL_ERROR "row '${row}': ${breakpoints} model breakpoints, expected > 250")
  endif ()
  if (map STREQUAL "default" AND NOT (breakpoints GREATER 1 AND breakpoints LESS 50))
    message(FATAL_ERROR "row '${row}': ${breakpoints} model breakpoints, expected 2 to 49")
  endif ()
endforeach ()
# The EXR images, named <map>-<integrator>; none without the map.
foreach (map IN ITEMS default paraview)
  foreach (name IN ITEMS PiecewiseReference PiecewiseLinear)
    check_exr("${maps_out}/${map}-${name}.exr")
    check_exr("${maps_out}/${map}-${name}-error.exr")
  endforeach ()
endforeach ()
file(GLOB exrs RELATIVE "${maps_out}" "${maps_out}/*.exr")
list(LENGTH exrs nexrs)
if (NOT nexrs EQUAL 8)
  message(FATAL_ERROR "${maps_out} has ${nexrs} EXR files, expected 8: ${exrs}")
endif ()
if (NOT EXISTS "${maps_out}/chart.png")
  message(FATAL_ERROR "${maps_out}/chart.png was not written")
endif ()

# 4. An unknown colour map: exit code 2, a message naming it, nothing rendered.
bench_refused("--colormap nosuchmap" "'nosuchmap'" --output "${OUT}/nosuchmap" --size 8
  --colormap nosuchmap)
if (EXISTS "${OUT}/nosuchmap")
  message(FATAL_ERROR "--colormap nosuchmap created its output directory: it was not checked first")
endif ()

# 5. A duplicated map is rendered once: one map, so today's file names.
set(dup_out "${OUT}/duplicate")
bench_ok("--colormap paraview,paraview" --output "${dup_out}" --colormap paraview,paraview
  --size 8 --repeats 1 --integrators PiecewiseLinear)
read_results("${dup_out}" header rows comments)
list(LENGTH rows nrows)
if (NOT nrows EQUAL 2 OR NOT rows MATCHES "^paraview,PiecewiseReference,")
  message(FATAL_ERROR "--colormap paraview,paraview: ${nrows} rows, expected 2 of paraview:\n${rows}")
endif ()
check_exr("${dup_out}/PiecewiseLinear.exr")

message(STATUS "piecewise-bench smoke test passed")
