cmake_minimum_required(VERSION 3.25)
project(Phosphor VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Nothing reads errno after a math function, and without this every
# std::sqrt carries a branch to a libm call for negative arguments.
add_compile_options(-fno-math-errno)

option(PHOSPHOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PHOSPHOR_BUILD_TESTS "Build the GoogleTest suite" ON)
# libFuzzer targets for the readers (tests/fuzz, driven by tools/fuzz.sh).
# Needs clang; implies the sanitizers. The tests are built beside them from
# the same objects (setup.sh --sanitize and --fuzz share build-asan/).
option(PHOSPHOR_FUZZ "Build the libFuzzer targets too (clang)" OFF)
if(PHOSPHOR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PHOSPHOR_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++), "
                        "not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(PHOSPHOR_SANITIZE ON CACHE BOOL "" FORCE)
endif()
# Wavelengths per camera path (spectral/wavelength_distribution.h). 1 gives a
# monochromatic path tracer, to measure what the lanes cost; the test suite
# is written for the default and is built only with it.
set(PHOSPHOR_LANES 4 CACHE STRING "Wavelength lanes per camera path")
if(NOT PHOSPHOR_LANES MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "PHOSPHOR_LANES must be a positive integer, not '${PHOSPHOR_LANES}'")
endif()
if(PHOSPHOR_BUILD_TESTS AND NOT PHOSPHOR_LANES EQUAL 4)
  message(STATUS "PHOSPHOR_LANES=${PHOSPHOR_LANES}: the tests assume 4 lanes and are not built")
  set(PHOSPHOR_BUILD_TESTS OFF)
endif()

include(cmake/warnings.cmake)
include(cmake/dependencies.cmake)
include(cmake/link_time_optimisation.cmake)

# Where the binary looks for data/ when neither $PHOSPHOR_DATA nor an installed
# share/phosphor is found (see spectral/data_directory.h).
set(PHOSPHOR_SOURCE_DATA_DIR ${CMAKE_SOURCE_DIR}/data)

add_subdirectory(spectral)
add_subdirectory(core)
add_subdirectory(integrators)
add_subdirectory(tools)

if(PHOSPHOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PHOSPHOR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

install(DIRECTORY data/ DESTINATION share/phosphor)
