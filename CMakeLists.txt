# cohesive: header-only contact laws for cohesive granular media.
#
# Targets:   cohesive::cohesive   the headers (+ Eigen3::Eigen for the vector layer, when found)
#            cohesive::collision  adds GSL::gsl for collision.hpp (only where GSL is found)
# Use it by find_package(cohesive) after an install, or by add_subdirectory / FetchContent.
# Nothing here sets global flags or CMAKE_CXX_STANDARD: the targets require C++17 through
# target_compile_features and a consumer may ask for more.
cmake_minimum_required(VERSION 3.16...3.28)
# One source of truth for the version: COHESIVE_VERSION_STRING in config.hpp.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/cohesive/config.hpp" cohesive_version_line
     REGEX "^#define COHESIVE_VERSION_STRING \"[0-9]+\\.[0-9]+\\.[0-9]+\"")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" cohesive_version "${cohesive_version_line}")
project(cohesive VERSION ${cohesive_version} DESCRIPTION "Contact laws for cohesive granular media"
        LANGUAGES CXX)

if(NOT DEFINED PROJECT_IS_TOP_LEVEL)  # CMake < 3.21
  string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" PROJECT_IS_TOP_LEVEL)
endif()

option(COHESIVE_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(COHESIVE_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(COHESIVE_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
option(COHESIVE_INSTALL "Generate the install rules" ${PROJECT_IS_TOP_LEVEL})
option(COHESIVE_WARNINGS_AS_ERRORS "Treat warnings as errors in the project's own targets" OFF)
option(COHESIVE_NATIVE "Compile benchmarks with -march=native" OFF)
if(PROJECT_IS_TOP_LEVEL OR COHESIVE_BUILD_LAMMPS)  # not looked for when consumed as a subproject
  find_package(LAMMPS CONFIG QUIET)  # Debian: liblammps-dev (adapters/lammps, docs/lammps.md)
endif()
set(COHESIVE_LAMMPS_DEFAULT OFF)
if(LAMMPS_FOUND AND PROJECT_IS_TOP_LEVEL)
  set(COHESIVE_LAMMPS_DEFAULT ON)
endif()
option(COHESIVE_BUILD_LAMMPS "Build the LAMMPS pair styles and lmp_cohesive" ${COHESIVE_LAMMPS_DEFAULT})
option(COHESIVE_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (needs Clang)" OFF)

include(GNUInstallDirs)

# ---- the libraries (header-only) --------------------------------------------------------
find_package(Eigen3 3.3 QUIET NO_MODULE)
find_package(GSL QUIET)

add_library(cohesive INTERFACE)
add_library(cohesive::cohesive ALIAS cohesive)
target_include_directories(cohesive INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(cohesive INTERFACE cxx_std_17)
set(COHESIVE_WITH_EIGEN OFF)
if(TARGET Eigen3::Eigen)
  set(COHESIVE_WITH_EIGEN ON)
  target_link_libraries(cohesive INTERFACE Eigen3::Eigen)
else()
  message(STATUS "cohesive: Eigen3 not found; only the scalar laws are usable")
endif()

set(COHESIVE_WITH_GSL OFF)
if(TARGET GSL::gsl)
  set(COHESIVE_WITH_GSL ON)
  add_library(cohesive_collision INTERFACE)
  add_library(cohesive::collision ALIAS cohesive_collision)
  set_target_properties(cohesive_collision PROPERTIES EXPORT_NAME collision)
  target_link_libraries(cohesive_collision INTERFACE cohesive GSL::gsl)
else()
  message(STATUS "cohesive: GSL not found; cohesive::collision is not available")
endif()

# ---- the Python bindings (python/, docs/python.md) --------------------------------------
# On by default at top level where pybind11, Python, GSL and Eigen are found, and not in a
# sanitizer build (an instrumented extension cannot be loaded by an uninstrumented interpreter
# without preloading the sanitizer runtime).
set(COHESIVE_PYTHON_DEFAULT OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize" AND
   TARGET cohesive_collision AND COHESIVE_WITH_EIGEN)
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)  # Debian: pybind11-dev
  endif()
  if(pybind11_FOUND)
    set(COHESIVE_PYTHON_DEFAULT ON)
  else()
    message(STATUS "cohesive: pybind11 or Python 3 not found (Debian: pybind11-dev, python3-dev); "
                   "the Python bindings are skipped")
  endif()
endif()
option(COHESIVE_BUILD_PYTHON "Build the Python module and cohesive-calc (needs pybind11)"
       ${COHESIVE_PYTHON_DEFAULT})

# ---- warnings for the project's own targets (never exported, never set globally) ---------
if(COHESIVE_BUILD_TESTS OR COHESIVE_BUILD_EXAMPLES OR COHESIVE_BUILD_BENCHMARKS OR
   COHESIVE_BUILD_FUZZERS)
  add_library(cohesive_warnings INTERFACE)
  target_compile_options(cohesive_warnings INTERFACE
    $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion>
    $<$<AND:$<CXX_COMPILER_ID:GNU,Clang,AppleClang>,$<BOOL:${COHESIVE_WARNINGS_AS_ERRORS}>>:-Werror>
    $<$<CXX_COMPILER_ID:MSVC>:/W4 $<$<BOOL:${COHESIVE_WARNINGS_AS_ERRORS}>:/WX>>)
endif()

# ---- install and export -----------------------------------------------------------------
if(COHESIVE_INSTALL)
  include(CMakePackageConfigHelpers)
  # Architecture-independent (header-only): share/, not lib/.
  set(COHESIVE_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cohesive/cmake)
  install(DIRECTORY include/cohesive DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/cohesive OPTIONAL)
  # Two export sets, so that a consumer without GSL still gets cohesive::cohesive.
  install(TARGETS cohesive EXPORT cohesive-targets)
  install(EXPORT cohesive-targets NAMESPACE cohesive:: DESTINATION ${COHESIVE_CMAKE_DIR})
  if(TARGET cohesive_collision)
    install(TARGETS cohesive_collision EXPORT cohesive-collision-targets)
    install(EXPORT cohesive-collision-targets NAMESPACE cohesive::
            DESTINATION ${COHESIVE_CMAKE_DIR})
  endif()
  configure_package_config_file(cmake/cohesive-config.cmake.in
    ${PROJECT_BINARY_DIR}/cohesive-config.cmake INSTALL_DESTINATION ${COHESIVE_CMAKE_DIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/cohesive-config-version.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/cohesive-config.cmake
    ${PROJECT_BINARY_DIR}/cohesive-config-version.cmake DESTINATION ${COHESIVE_CMAKE_DIR})
endif()

# ---- tests, examples, benchmarks --------------------------------------------------------
if(COHESIVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(COHESIVE_BUILD_EXAMPLES)
  if(EXISTS ${PROJECT_SOURCE_DIR}/examples/CMakeLists.txt)
    add_subdirectory(examples)
  else()
    message(STATUS "cohesive: examples/CMakeLists.txt not found; the examples are skipped")
  endif()
endif()

if(COHESIVE_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(NOT TARGET benchmark::benchmark)
    message(STATUS "cohesive: Google Benchmark not found (Debian: libbenchmark-dev); "
                   "the benchmarks are skipped")
  elseif(NOT EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
    message(STATUS "cohesive: benchmarks/CMakeLists.txt not found; the benchmarks are skipped")
  else()
    add_subdirectory(benchmarks)
  endif()
endif()

if(COHESIVE_BUILD_FUZZERS)
  add_subdirectory(fuzz)  # docs/robustness.md; fuzz/run_fuzzers.sh builds and runs them too
endif()

# The library's kernels on the LAMMPS yardstick's contacts (needs no LAMMPS to build).
if(COHESIVE_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/lammps/CMakeLists.txt)
  add_subdirectory(benchmarks/lammps)
endif()

if(COHESIVE_BUILD_PYTHON)
  if(NOT TARGET pybind11::module)
    find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
    find_package(pybind11 CONFIG REQUIRED)
  endif()
  add_subdirectory(python)
endif()

if(COHESIVE_BUILD_LAMMPS)
  if(NOT TARGET LAMMPS::lammps)
    message(FATAL_ERROR "cohesive: COHESIVE_BUILD_LAMMPS needs LAMMPS (Debian: liblammps-dev)")
  endif()
  add_subdirectory(adapters/lammps)
endif()
