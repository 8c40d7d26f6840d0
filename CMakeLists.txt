cmake_minimum_required(VERSION 3.12)
# C is required: Debian's VTK config runs FindHDF5/FindMPI checks that need it.
project(Piecewise VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# Must precede vtk_module_build, else CMAKE_DESTINATION is absolute and rejected.
include(GNUInstallDirs)
# Installed executables (bin/) and libraries (lib/) find the Piecewise
# libraries relative to themselves: an install anywhere runs without
# LD_LIBRARY_PATH (VTK itself is on the system's path).
file(RELATIVE_PATH piecewise_bin_to_lib "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/${piecewise_bin_to_lib};$ORIGIN")
include(CTest)

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(PIECEWISE_WRAP_PYTHON "Wrap the Piecewise modules for Python" ON)

# Every VTK module linked anywhere (tests, tools, Python) must be named here:
# Debian resolves third-party targets only for the components requested.
set(piecewise_vtk_components
  CommonCore
  CommonDataModel
  CommonExecutionModel
  CommonMath
  RenderingCore
  RenderingVolume
  # Tools and tests.
  FiltersCore
  FiltersExtraction
  FiltersGeneral
  FiltersSources
  ChartsCore
  ViewsContext2D
  RenderingContext2D
  RenderingContextOpenGL2
  RenderingFreeType
  ImagingCore
  IOImage
  IOLegacy
  IOXML
  IOExodus
  jsoncpp
  InteractionStyle
  RenderingOpenGL2
  RenderingVolumeOpenGL2
  TestingCore
  TestingRendering)
if (PIECEWISE_WRAP_PYTHON)
  list(APPEND piecewise_vtk_components Python WrappingPythonCore)
endif ()
find_package(VTK 9.1 REQUIRED COMPONENTS ${piecewise_vtk_components})

set(piecewise_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/Piecewise")
# Debian's default (lib/python3/dist-packages) is not on sys.path under
# /usr/local, so the destination is explicit and reported by the config file.
set(PIECEWISE_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/site-packages"
  CACHE STRING "Where the 'piecewise' Python package is installed (relative to the prefix)")
set(PIECEWISE_BUILD_PYTHONPATH "${CMAKE_BINARY_DIR}/${PIECEWISE_PYTHON_DESTINATION}")

# Baselines are committed files; ExternalData only needs a local store.
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")

vtk_module_find_modules(piecewise_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Module")
vtk_module_scan(
  MODULE_FILES        ${piecewise_module_files}
  REQUEST_MODULES     Piecewise::Integration Piecewise::IOOpenEXR Piecewise::RenderingOpenGL
  PROVIDES_MODULES    piecewise_modules
  ENABLE_TESTS        "${BUILD_TESTING}")

# Each module's C++ tests are beside it (Module/<module>/Testing/Cxx, baselines
# in its Testing/Data/Baseline); the real datasets they read, the Python
# tests, the test helpers and the package tests are in the top-level Testing/.
# Piecewise::IOOpenEXR is a package of its own (PiecewiseIO): it needs nothing
# of the integrators.
set(PIECEWISE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data")
include(Testing/Support/PiecewiseTesting.cmake)
set(piecewise_build_args
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/piecewise"
  CMAKE_DESTINATION   "${piecewise_cmake_destination}"
  LIBRARY_NAME_SUFFIX ""
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           1
  TEST_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")
vtk_module_build(
  MODULES             Piecewise::IOOpenEXR
  PACKAGE             PiecewiseIO
  INSTALL_EXPORT      PiecewiseIO
  ${piecewise_build_args})
vtk_module_build(
  MODULES             Piecewise::Integration Piecewise::RenderingOpenGL
  PACKAGE             Piecewise
  INSTALL_EXPORT      Piecewise
  ${piecewise_build_args})

if (PIECEWISE_WRAP_PYTHON)
  vtk_module_wrap_python(
    MODULES             ${piecewise_modules}
    TARGET              Piecewise::Python
    INSTALL_EXPORT      PiecewisePython
    PYTHON_PACKAGE      piecewise
    MODULE_DESTINATION  "${PIECEWISE_PYTHON_DESTINATION}"
    CMAKE_DESTINATION   "${piecewise_cmake_destination}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    BUILD_STATIC        OFF
    INSTALL_HEADERS     OFF)
  configure_file(Module/Python/__init__.py
    "${CMAKE_BINARY_DIR}/${PIECEWISE_PYTHON_DESTINATION}/piecewise/__init__.py" @ONLY)
  install(FILES "${CMAKE_BINARY_DIR}/${PIECEWISE_PYTHON_DESTINATION}/piecewise/__init__.py"
    DESTINATION "${PIECEWISE_PYTHON_DESTINATION}/piecewise")
  install(EXPORT PiecewisePython NAMESPACE Piecewise:: FILE PiecewisePython-targets.cmake
    DESTINATION "${piecewise_cmake_destination}")
endif ()

add_subdirectory(Module/Tools)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()

# The CMake package: vtk_module_build writes the targets and module properties
# but no config file.
include(CMakePackageConfigHelpers)
configure_package_config_file(Module/PiecewiseConfig.cmake.in
  "${CMAKE_BINARY_DIR}/PiecewiseConfig.cmake"
  INSTALL_DESTINATION "${piecewise_cmake_destination}"
  PATH_VARS PIECEWISE_PYTHON_DESTINATION)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/PiecewiseConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMajorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/PiecewiseConfig.cmake"
  "${CMAKE_BINARY_DIR}/PiecewiseConfigVersion.cmake"
  DESTINATION "${piecewise_cmake_destination}")
install(FILES README.md DESTINATION "${CMAKE_INSTALL_DOCDIR}")
install(DIRECTORY Documentation/ DESTINATION "${CMAKE_INSTALL_DOCDIR}")

if (BUILD_TESTING)
  ExternalData_add_target(Piecewise-data)
endif ()
