# The ParaView plugin "PiecewiseVolume": a separate project, built against
# ParaView 5.11 (its own VTK 9.2) from the same Module/ sources as the main
# build, which knows nothing of it. ./run paraview configures, builds and
# tests it (Documentation/paraview.md).
cmake_minimum_required(VERSION 3.21)
project(PiecewiseParaView VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
include(GNUInstallDirs)
include(CTest)
# A plugin is a shared library (a static build would make static plugins).
set(BUILD_SHARED_LIBS ON)

# Debian splits ParaView: paraview-dev has the libraries and CMake package,
# python3-paraview (which conflicts with python3-vtk9, so it is unpacked, not
# installed: ./run paraview) has the Python package and the wrapping
# hierarchy files the client-server wrapping of a plugin reads.
set(PIECEWISE_PARAVIEW_PYTHON_ROOT "" CACHE PATH
  "Root of the unpacked python3-paraview package (holds usr/lib/...)")
if (NOT EXISTS "${PIECEWISE_PARAVIEW_PYTHON_ROOT}/usr/lib/x86_64-linux-gnu/vtk/hierarchy/ParaView")
  message(FATAL_ERROR "PIECEWISE_PARAVIEW_PYTHON_ROOT (${PIECEWISE_PARAVIEW_PYTHON_ROOT}) does not "
    "hold an unpacked python3-paraview: run ./run paraview, or apt-get download "
    "python3-paraview and dpkg -x it there.")
endif ()

# ParaView's config imports target files whose files are in python3-paraview
# (Python modules, pvpython); declaring all their targets beforehand makes
# CMake skip those files (none of the targets is linked here).
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(paraview_cmake_dir "/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11")
foreach (targets_file IN ITEMS
    "${paraview_cmake_dir}/vtk/VTKPython-targets.cmake"
    "${paraview_cmake_dir}/ParaViewPython-targets.cmake"
    "${paraview_cmake_dir}/ParaViewTools-targets.cmake")
  if (NOT EXISTS "${targets_file}")
    continue ()
  endif ()
  file(STRINGS "${targets_file}" expected REGEX "^foreach\\(_cmake_expected_target IN ITEMS ")
  string(REGEX REPLACE "^foreach\\(_cmake_expected_target IN ITEMS (.*)\\)$" "\\1" expected "${expected}")
  separate_arguments(expected)
  foreach (target IN LISTS expected)
    if (NOT TARGET "${target}")
      add_library("${target}" INTERFACE IMPORTED)
    endif ()
  endforeach ()
endforeach ()

# RemotingViews only: Debian has no Qt development package for the GUI parts.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews)

# The wrapping hierarchy files live in the unpacked package, not under /usr.
get_property(imported DIRECTORY PROPERTY IMPORTED_TARGETS)
foreach (target IN LISTS imported)
  get_property(hierarchy TARGET "${target}" PROPERTY INTERFACE_vtk_module_hierarchy)
  if (hierarchy AND NOT EXISTS "${hierarchy}")
    set_property(TARGET "${target}" PROPERTY INTERFACE_vtk_module_hierarchy
      "${PIECEWISE_PARAVIEW_PYTHON_ROOT}${hierarchy}")
  endif ()
endforeach ()

set(piecewise_plugin_subdir "paraview-5.11/plugins")
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  piecewise_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS              ${piecewise_plugins}
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${piecewise_plugin_subdir}"
  TARGET               PiecewiseParaView::plugins)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
