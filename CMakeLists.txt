cmake_minimum_required(VERSION 3.18)
project(planbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_compile_options(-Wall -Wextra)
# The networks of learners/nn run 2-3 times faster with AVX2 and FMA than with the x86-64
# baseline; -DPLANBENCH_NATIVE=OFF builds a binary that runs on any x86-64 machine.
option(PLANBENCH_NATIVE "compile for this machine's processor (-march=native)" ON)
if(PLANBENCH_NATIVE)
  # AVX2 and FMA, but not AVX-512: GCC 12 reports false "(may be) used uninitialized" warnings
  # inside Eigen's AVX-512 packet code, and our 64-wide layers gain nothing measurable from it.
  add_compile_options(-march=native -mno-avx512f)
endif()

# Sanitizers (scripts/test --sanitize LIST builds in its own folder): a comma list for
# -fsanitize=, e.g. address,undefined or thread. Any report fails the test that caused it.
set(PLANBENCH_SANITIZE "" CACHE STRING "comma list of sanitizers for -fsanitize=")
if(PLANBENCH_SANITIZE)
  add_compile_options(-fsanitize=${PLANBENCH_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${PLANBENCH_SANITIZE})
endif()

# libFuzzer targets (scripts/fuzz TARGET SECONDS, clang only, its own build folder): every
# library is instrumented for the fuzzer and for ASan and UBSan; only tests/fuzz is added.
option(PLANBENCH_FUZZ "build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(PLANBENCH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(benchmark REQUIRED)
find_package(GTest REQUIRED)

# The repository root is the include root: #include "geometry/world.h".
set(PLANBENCH_INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
# shared/ sits beside the checkout; tests read the paper's scenes and the real maps there.
get_filename_component(PLANBENCH_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" ABSOLUTE)

add_subdirectory(geometry)
add_subdirectory(method)
add_subdirectory(maps)
foreach(folder planners learners results)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
add_subdirectory(bench)

# The Python module (`import planbench`, bench/python): on by default where pybind11 and
# Debian's /usr/bin/python3 are found; -DPLANBENCH_PYTHON=OFF turns it off. It is off in every
# sanitizer and fuzz build (PLANBENCH_SANITIZE, PLANBENCH_FUZZ, or -fsanitize in the flags, as
# scripts/test --sanitize thread gives them): an extension built with ASan or TSan cannot be
# loaded by an uninstrumented /usr/bin/python3 without LD_PRELOAD of the sanitizer's runtime,
# so those builds have neither the module nor its ctest. The libraries it links are then
# compiled as position-independent code (a shared module cannot link -fPIE objects).
option(PLANBENCH_PYTHON "build the Python module of bench/python where pybind11 is found" ON)
if(PLANBENCH_PYTHON AND (PLANBENCH_SANITIZE OR PLANBENCH_FUZZ OR CMAKE_CXX_FLAGS MATCHES
                                                                 "-fsanitize"))
  message(STATUS "planbench: the Python module is off in a sanitizer or fuzz build")
  set(PLANBENCH_PYTHON OFF)
endif()
if(PLANBENCH_PYTHON)
  # Debian's interpreter, the one with python3-numpy and python3-pytest (not the first on PATH).
  if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    # The package as it is imported: build/python/planbench (PYTHONPATH=build/python).
    set(PLANBENCH_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
    add_subdirectory(bench/python)
  else()
    # Not silently dropped: tests/python then registers a test that fails, saying this.
    string(CONCAT PLANBENCH_PYTHON_MISSING "pybind11 or the Python 3 headers not found "
           "(scripts/install-deps installs pybind11-dev; -DPLANBENCH_PYTHON=OFF builds without)")
    message(WARNING "planbench: ${PLANBENCH_PYTHON_MISSING}")
  endif()
endif()

if(PLANBENCH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
