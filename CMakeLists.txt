cmake_minimum_required(VERSION 3.16)
project(axisph VERSION 0.1.0 LANGUAGES CXX)

# The plugin is built against the headers of the LAMMPS wheel from PyPI and is
# loaded into that wheel's liblammps, which the host process has already opened
# with global symbol visibility.  It therefore does not link liblammps itself.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Python3 REQUIRED COMPONENTS Interpreter)
execute_process(
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/lammps_paths.py
  OUTPUT_VARIABLE _lammps_facts
  RESULT_VARIABLE _lammps_rc
  ERROR_VARIABLE _lammps_err)
if(NOT _lammps_rc EQUAL 0)
  message(FATAL_ERROR "Cannot locate the LAMMPS wheel (pip install 'lammps[mpi]'): ${_lammps_err}")
endif()
string(REPLACE "\n" ";" _lammps_facts "${_lammps_facts}")
foreach(_line IN LISTS _lammps_facts)
  if(_line MATCHES "^([A-Z_]+)=(.*)$")
    set(${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
  endif()
endforeach()

# the LAMMPS release the plugin is compiled for; overridable only for tests
set(AXISPH_LAMMPS_VERSION "${LAMMPS_VERSION_STRING}" CACHE STRING
    "LAMMPS version string the plugin is compiled for")
message(STATUS "axisph: LAMMPS ${LAMMPS_PYPI_VERSION} (\"${AXISPH_LAMMPS_VERSION}\") headers in ${LAMMPS_INCLUDE_DIR}")

file(GLOB AXISPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/USER-AXISPH/*.cpp)
add_library(axisphplugin MODULE ${AXISPH_SOURCES})
target_include_directories(axisphplugin PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/USER-AXISPH ${LAMMPS_INCLUDE_DIR} ${MPI_INCLUDE_DIR})
target_compile_definitions(axisphplugin PRIVATE
  LAMMPS_SMALLBIG
  AXISPH_VERSION="${PROJECT_VERSION}"
  AXISPH_LAMMPS_VERSION="${AXISPH_LAMMPS_VERSION}")
target_compile_options(axisphplugin PRIVATE -Wall -Wextra -Wno-unused-parameter)

# the pair loops carry "omp simd" directives (no threads); sqrt without errno lets the
# compiler vectorise the loops that take square roots
include(CheckCXXCompilerFlag)
foreach(flag -fopenmp-simd -fno-math-errno)
  string(MAKE_C_IDENTIFIER "AXISPH_HAS${flag}" have_flag)
  check_cxx_compiler_flag(${flag} ${have_flag})
  if(${have_flag})
    target_compile_options(axisphplugin PRIVATE ${flag})
  endif()
endforeach()

# the plugin is compiled on the machine that runs it (pip install builds it from source):
# use that CPU's instruction set (measured 8 % faster on the lattice benchmark)
option(AXISPH_NATIVE "Compile for the instruction set of the build machine" ON)
if(AXISPH_NATIVE)
  check_cxx_compiler_flag(-march=native AXISPH_HAS_MARCH_NATIVE)
  if(AXISPH_HAS_MARCH_NATIVE)
    target_compile_options(axisphplugin PRIVATE -march=native)
  endif()
endif()
set_target_properties(axisphplugin PROPERTIES PREFIX "" SUFFIX ".so")

if(SKBUILD)
  install(TARGETS axisphplugin LIBRARY DESTINATION axisph)
else()
  install(TARGETS axisphplugin LIBRARY DESTINATION lib)
endif()
