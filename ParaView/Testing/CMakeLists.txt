# The plugin inside ParaView: pvbatch serial and under MPI, pvserver with a
# client, each image checked against the float filter (the main build's
# Python, VTK 9.1) and against the serial image. Run them with a display,
# as ./run paraview does (xvfb-run -a -s -noreset ctest). The render tests pass by their
# exit code; the checks verify what they wrote (rank counts included).
set(PIECEWISE_MAIN_BUILD "" CACHE PATH
  "The main Piecewise build (its Python package renders the reference images)")
if (NOT EXISTS "${PIECEWISE_MAIN_BUILD}/lib/python3/site-packages/piecewise/__init__.py")
  message(FATAL_ERROR "PIECEWISE_MAIN_BUILD (${PIECEWISE_MAIN_BUILD}) is not a built main "
    "Piecewise build with Python: ./run paraview builds it first.")
endif ()
find_program(PIECEWISE_PVBATCH pvbatch REQUIRED)
find_program(PIECEWISE_PVSERVER pvserver REQUIRED)
find_program(PIECEWISE_MPIRUN NAMES mpirun mpiexec REQUIRED)
find_program(PIECEWISE_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(pvpython "${PIECEWISE_PARAVIEW_PYTHON_ROOT}/usr/bin/pvpython")

set(plugin "$<TARGET_FILE:PiecewiseVolume>")
set(data "${CMAKE_CURRENT_SOURCE_DIR}/../../Testing/Data/post.vtk")
set(out "${CMAKE_CURRENT_BINARY_DIR}/images")
set(render "${CMAKE_CURRENT_SOURCE_DIR}/Python/PiecewiseParaViewRender.py")
set(check "${CMAKE_CURRENT_SOURCE_DIR}/Python/CheckPiecewiseParaView.py")
# ParaView's Python package is in the unpacked python3-paraview; pvpython
# (also from there) finds ParaView's libraries only on the system path.
set(paraview_env
  "PYTHONPATH=${PIECEWISE_PARAVIEW_PYTHON_ROOT}/usr/lib/python3/dist-packages"
  "LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu"
  # CI runs as root, which Open MPI refuses unless told.
  "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  "OMPI_MCA_rmaps_base_oversubscribe=1")
set(check_env "PYTHONPATH=${PIECEWISE_MAIN_BUILD}/lib/python3/site-packages")

function (piecewise_paraview_render tag)
  cmake_parse_arguments(arg "" "RANKS;DATA" "EXTRA" ${ARGN})
  if (NOT arg_DATA)
    set(arg_DATA "${data}")
  endif ()
  set(command "${PIECEWISE_PVBATCH}")
  if (arg_RANKS GREATER 1)
    set(command "${PIECEWISE_MPIRUN}" -np "${arg_RANKS}" "${PIECEWISE_PVBATCH}")
  endif ()
  add_test(NAME "PiecewiseParaView-Render-${tag}"
    COMMAND ${command} "${render}" --plugin "${plugin}" --data "${arg_DATA}" --out "${out}"
      --tag "${tag}" ${arg_EXTRA})
  set_tests_properties("PiecewiseParaView-Render-${tag}" PROPERTIES
    ENVIRONMENT "${paraview_env}" FIXTURES_SETUP "pv_${tag}" TIMEOUT 300)
endfunction ()

function (piecewise_paraview_check name)
  cmake_parse_arguments(arg "" "" "REQUIRES;ARGS" ${ARGN})
  add_test(NAME "PiecewiseParaView-${name}"
    COMMAND "${PIECEWISE_SYSTEM_PYTHON}" "${check}" ${arg_ARGS} --out "${out}")
  set(fixtures)
  foreach (tag IN LISTS arg_REQUIRES)
    list(APPEND fixtures "pv_${tag}")
  endforeach ()
  set_tests_properties("PiecewiseParaView-${name}" PROPERTIES
    ENVIRONMENT "${check_env}" FIXTURES_REQUIRED "${fixtures}" TIMEOUT 300)
endfunction ()

# ParaView's default colour map (Cool to Warm, Diverging, discretized to 256
# values), as ColorBy sets it up.
piecewise_paraview_render(np1 RANKS 1)
piecewise_paraview_check(Filter-np1 REQUIRES np1 ARGS filter --tag np1 --data "${data}")
# A 256-node preset and the exact integrator.
piecewise_paraview_render(viridis RANKS 1
  EXTRA --preset "Viridis (matplotlib)" --integrator Linear)
piecewise_paraview_check(Filter-viridis REQUIRES viridis ARGS filter --tag viridis --data "${data}")
# A structured grid (hexahedra, split by ParaView's preprocessing).
set(office "${CMAKE_CURRENT_SOURCE_DIR}/../../Testing/Data/office.binary.vtk")
piecewise_paraview_render(office RANKS 1 DATA "${office}" EXTRA --array scalars --fit)
piecewise_paraview_check(Filter-office REQUIRES office ARGS filter --tag office --data "${office}")
# Distributed: ordered compositing of the ranks' pieces must give the serial image.
foreach (ranks IN ITEMS 2 4)
  piecewise_paraview_render("np${ranks}" RANKS ${ranks})
  piecewise_paraview_check("Ranks-np${ranks}" REQUIRES np1 "np${ranks}"
    ARGS ranks --tag "np${ranks}" --against np1 --stock)
endforeach ()

# pvserver on 2 ranks, pvpython as the client.
add_test(NAME PiecewiseParaView-Render-cs2
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/client-server.sh" "${PIECEWISE_MPIRUN}" "${PIECEWISE_PVSERVER}"
    "${pvpython}" "${render}" --plugin "${plugin}" --data "${data}" --out "${out}" --tag cs2)
set_tests_properties(PiecewiseParaView-Render-cs2 PROPERTIES
  ENVIRONMENT "${paraview_env}" FIXTURES_SETUP pv_cs2 TIMEOUT 300)
piecewise_paraview_check(Ranks-cs2 REQUIRES np1 cs2 ARGS ranks --tag cs2 --against np1 --stock)

# The installed plugin, loaded by the example from its installed place.
set(prefix "${CMAKE_CURRENT_BINARY_DIR}/install-test")
add_test(NAME PiecewiseParaView-Install
  COMMAND "${CMAKE_COMMAND}" --install "${CMAKE_BINARY_DIR}" --prefix "${prefix}")
set_tests_properties(PiecewiseParaView-Install PROPERTIES FIXTURES_SETUP pv_install)
add_test(NAME PiecewiseParaView-Example
  COMMAND "${PIECEWISE_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/../../examples/paraview_volume.py"
    --plugin "${prefix}/${CMAKE_INSTALL_LIBDIR}/paraview-5.11/plugins/PiecewiseVolume/PiecewiseVolume.so"
    --data "${CMAKE_CURRENT_SOURCE_DIR}/../../Testing/Data/disk_out_ref.ex2"
    --out "${CMAKE_CURRENT_BINARY_DIR}/example")
set_tests_properties(PiecewiseParaView-Example PROPERTIES
  ENVIRONMENT "${paraview_env}" FIXTURES_REQUIRED pv_install TIMEOUT 300)
