##
#  ValveFSI: fluid-structure interaction of bioprosthetic heart valves.
#
#  Configure with
#    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
#  (contrib/run and contrib/test do this for you).
##

cmake_minimum_required(VERSION 3.13.4)

# An unset build type silently means Debug with deal.II (about 13x slower).
# Default to Release unless the user asks for something else.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING
    "Choose the type of build: Release or Debug." FORCE)
endif()

find_package(deal.II 9.4 REQUIRED
  HINTS ${DEAL_II_DIR} ../ ../../ $ENV{DEAL_II_DIR})

foreach(_feature MPI P4EST TRILINOS HDF5 MUPARSER)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR
      "\nValveFSI needs a deal.II library configured with ${_feature} "
      "(DEAL_II_WITH_${_feature} is OFF in ${DEAL_II_PATH}).\n"
      "On Debian 12, install the distribution package: "
      "apt-get install libdeal.ii-dev\n")
  endif()
endforeach()

DEAL_II_INITIALIZE_CACHED_VARIABLES()

project(valvefsi CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

file(GLOB_RECURSE VALVEFSI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM VALVEFSI_SOURCES ${CMAKE_SOURCE_DIR}/source/main.cc)

# The library is shared so that the static registration objects of the
# components and boundary conditions are never dropped by the linker.
add_library(valvefsi_lib SHARED ${VALVEFSI_SOURCES})
set_target_properties(valvefsi_lib PROPERTIES OUTPUT_NAME valvefsi)
target_include_directories(valvefsi_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
DEAL_II_SETUP_TARGET(valvefsi_lib)
target_compile_options(valvefsi_lib PRIVATE -g0 -Wall -Wextra)

# The matrix-free kernels (about 80 % of a matrix-free Q2 solve) are
# compiled for the build machine's instruction set: Debian's deal.II is
# built for generic x86-64 without SIMD lanes, and -O3 -march=native on
# this one file shortened a Womersley GMRES phase by about 13 %
# (doc/design.md, p-multigrid). Turn off for a binary that must run on
# other CPUs than the build machine's.
option(VALVEFSI_NATIVE_KERNELS
  "Compile the matrix-free kernels with -O3 -march=native (Release)." ON)
if(VALVEFSI_NATIVE_KERNELS AND CMAKE_BUILD_TYPE STREQUAL "Release")
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-march=native" VALVEFSI_HAVE_MARCH_NATIVE)
  if(VALVEFSI_HAVE_MARCH_NATIVE)
    set_source_files_properties(
      ${CMAKE_SOURCE_DIR}/source/fluid/matrix_free_vms.cc
      PROPERTIES COMPILE_OPTIONS "-O3;-march=native")
  endif()
endif()

add_executable(valvefsi ${CMAKE_SOURCE_DIR}/source/main.cc)
target_link_libraries(valvefsi valvefsi_lib)
DEAL_II_SETUP_TARGET(valvefsi)
target_compile_options(valvefsi PRIVATE -g0)

enable_testing()
add_subdirectory(tests)
