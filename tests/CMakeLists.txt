# The ValveFSI test suite. Labels: 'quick' (CI, each case well below a
# minute on 2 cores) and 'long' (fine resolutions, full time intervals).
# Every test compares numbers with an independent reference (analytic,
# manufactured or published benchmark value) at a stated tolerance; the
# references and their sources are given next to each test.

find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(VALVEFSI_MPIEXEC NAMES mpirun mpiexec REQUIRED)

set(EXE $<TARGET_FILE:valvefsi>)
set(TOOLS ${CMAKE_CURRENT_SOURCE_DIR}/tools)
set(PRM ${CMAKE_SOURCE_DIR}/prm)
set(TPRM ${CMAKE_CURRENT_SOURCE_DIR}/prm)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/output)
set(MPI_ENV
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  OMPI_MCA_hwloc_base_binding_policy=none OMPI_MCA_rmaps_base_oversubscribe=1)

# valvefsi_test(NAME <name> LABEL <quick|long> [NP <n>] COMMAND ...)
function(valvefsi_test)
  cmake_parse_arguments(T "" "NAME;LABEL;NP" "COMMAND" ${ARGN})
  if(NOT T_NP)
    set(T_NP 1)
  endif()
  add_test(NAME ${T_NAME} COMMAND ${T_COMMAND})
  # Each test gets its own Open MPI session directory: with the shared
  # default (/tmp/ompi.<host>.<uid>) a process that finishes removes the
  # directory while a concurrently starting one creates its job folder in
  # it, and the second dies in orte_init ("mkdir ... No such file").
  get_property(count GLOBAL PROPERTY VALVEFSI_TEST_COUNT)
  if("${count}" STREQUAL "")
    set(count 0)
  endif()
  math(EXPR count "${count} + 1")
  set_property(GLOBAL PROPERTY VALVEFSI_TEST_COUNT ${count})
  set_tests_properties(${T_NAME} PROPERTIES
    LABELS ${T_LABEL} PROCESSORS ${T_NP} ENVIRONMENT
    "${MPI_ENV};OMPI_MCA_orte_tmpdir_base=${CMAKE_BINARY_DIR}/ompi/${count}")
endfunction()

# Unit tests: one executable per .cc, linked against the library.
file(GLOB_RECURSE UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cc)
foreach(src ${UNIT_SOURCES})
  get_filename_component(area ${src} DIRECTORY)
  get_filename_component(area ${area} NAME)
  get_filename_component(name ${src} NAME_WE)
  set(target test_${area}_${name})
  add_executable(${target} ${src})
  target_link_libraries(${target} valvefsi_lib)
  DEAL_II_SETUP_TARGET(${target})
  target_compile_options(${target} PRIVATE -g0)
  valvefsi_test(NAME unit/${area}/${name} LABEL quick COMMAND ${target})
endforeach()

include(${CMAKE_CURRENT_SOURCE_DIR}/fluid.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cardiovascular.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/wall.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/shell.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/coupling.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/solvers.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/golden.cmake)

# The layering of doc/design.md: no forbidden #include edge between folders,
# and the check itself reports a planted fluid -> wall include.
valvefsi_test(NAME tools/layering LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/layering.py --root ${CMAKE_SOURCE_DIR})
valvefsi_test(NAME tools/layering-detects-violation LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/layering.py --root ${CMAKE_SOURCE_DIR}
  --self-test)
# Small functions (doc/design.md): none over 150 lines in fluid/, app/ and
# linear_algebra/.
valvefsi_test(NAME tools/function-length LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/function_length.py --root ${CMAKE_SOURCE_DIR}
  --max 150 --list 5 fluid app linear_algebra)
