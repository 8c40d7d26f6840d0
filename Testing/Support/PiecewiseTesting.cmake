# CMake helpers of the modules' C++ tests (included by the top-level
# CMakeLists.txt before the modules are built).

# One test per name in INTEGRATORS from the source file <test>.cxx: test
# <test><integrator>, run with --integrator <integrator> and vtk_add_test_cxx's
# OPTIONS (NO_DATA, ...). Appends to the list `tests_var` like vtk_add_test_cxx.
function (piecewise_add_integrator_tests exe tests_var test)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "" "INTEGRATORS;OPTIONS")
  foreach (integrator IN LISTS arg_INTEGRATORS)
    set(${test}${integrator}_ARGS --integrator ${integrator})
    vtk_add_test_cxx(${exe} ${tests_var} ${arg_OPTIONS} ${test}${integrator},${test}.cxx)
  endforeach ()
  set(${tests_var} "${${tests_var}}" PARENT_SCOPE)
endfunction ()
