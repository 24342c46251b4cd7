# The test suite. Run with ctest; scripts/run_tests.sh configures, builds and runs it all.
#
#   unit/*.cpp                 one Catch2 executable and one ctest test each
#   standalone/                the scalar laws with neither Eigen nor GSL on the include path
#   consumer/                  small outside projects: find_package on the installed package,
#                              add_subdirectory and FetchContent on the source tree
#   cuda/*.cu                  nvcc compile-only checks of every kernel (skipped without nvcc)

# ---- unit tests ---------------------------------------------------------------------------
find_package(Catch2 2 REQUIRED)

add_library(cohesive_catch_main OBJECT support/catch_main.cpp)
target_link_libraries(cohesive_catch_main PUBLIC Catch2::Catch2)

file(GLOB COHESIVE_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
foreach(source IN LISTS COHESIVE_UNIT_TESTS)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} $<TARGET_OBJECTS:cohesive_catch_main>)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${name} PRIVATE cohesive::cohesive cohesive_warnings Catch2::Catch2)
  # A test that includes collision.hpp (or cohesive.hpp, which may) needs cohesive::collision.
  file(STRINGS ${source} gsl_includes REGEX "#[ \t]*include[ \t]*[<\"]cohesive/(collision|cohesive)\\.hpp")
  if(gsl_includes OR name MATCHES "^test_collision")
    if(TARGET cohesive::collision)
      target_link_libraries(${name} PRIVATE cohesive::collision)
    else()
      set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
      message(STATUS "cohesive: ${name} needs GSL, which was not found; skipped")
      continue()
    endif()
  endif()
  add_test(NAME ${name} COMMAND ${name})
endforeach()

# ---- the scalar laws on their own ---------------------------------------------------------
# Compiled against the include directory alone (not cohesive::cohesive, which brings Eigen):
# a scalar law header must compile with neither Eigen nor GSL on the include path.
add_executable(scalar_laws_without_eigen standalone/scalar_laws_only.cpp)
target_include_directories(scalar_laws_without_eigen PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_features(scalar_laws_without_eigen PRIVATE cxx_std_17)
target_link_libraries(scalar_laws_without_eigen PRIVATE cohesive_warnings)
add_test(NAME scalar_laws_without_eigen COMMAND scalar_laws_without_eigen)

# ---- consumer projects --------------------------------------------------------------------
# Each is configured, built and run by `ctest --build-and-test` with this build's compiler and
# flags (so the sanitizer build checks them too), and with the C++ standard the caller chose on
# the command line, if any. They build tests/consumer/consumer.cpp, which checks the closed forms
# through the contract names only, with warnings as errors.
set(consumer_options
  -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
  "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
  -DCMAKE_BUILD_TYPE=Release)
foreach(var CMAKE_CXX_STANDARD CMAKE_CXX_STANDARD_REQUIRED CMAKE_CXX_EXTENSIONS)
  if(DEFINED ${var})
    list(APPEND consumer_options -D${var}=${${var}})
  endif()
endforeach()
if(DEFINED Eigen3_DIR AND Eigen3_DIR)
  list(APPEND consumer_options -DEigen3_DIR=${Eigen3_DIR})
endif()

function(cohesive_consumer_test name source_dir)
  add_test(NAME ${name}
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
      ${source_dir} ${CMAKE_CURRENT_BINARY_DIR}/consumer/${name}
      --build-generator ${CMAKE_GENERATOR}
      --build-noclean
      --build-options ${consumer_options} ${ARGN}
      --test-command consumer)
endfunction()

if(COHESIVE_INSTALL)
  # Install into a private prefix (fixture), then build against what was installed.
  set(prefix ${CMAKE_CURRENT_BINARY_DIR}/consumer-prefix)
  add_test(NAME consumer_install
    COMMAND ${CMAKE_COMMAND} -DPREFIX=${prefix} -DBINARY_DIR=${PROJECT_BINARY_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/install.cmake)
  set_tests_properties(consumer_install PROPERTIES FIXTURES_SETUP cohesive_installed)
  cohesive_consumer_test(consumer_find_package ${CMAKE_CURRENT_SOURCE_DIR}/consumer/find_package
    -DCMAKE_PREFIX_PATH=${prefix} -DCOHESIVE_EXPECTED_PREFIX=${prefix})
  set_tests_properties(consumer_find_package PROPERTIES FIXTURES_REQUIRED cohesive_installed)
else()
  message(STATUS "cohesive: COHESIVE_INSTALL is off; the find_package consumer test is skipped")
endif()
cohesive_consumer_test(consumer_add_subdirectory
  ${CMAKE_CURRENT_SOURCE_DIR}/consumer/add_subdirectory -DCOHESIVE_SOURCE_DIR=${PROJECT_SOURCE_DIR})
cohesive_consumer_test(consumer_fetch_content ${CMAKE_CURRENT_SOURCE_DIR}/consumer/fetch_content
  -DFETCHCONTENT_SOURCE_DIR_COHESIVE=${PROJECT_SOURCE_DIR})

# ---- CUDA compile-only checks -------------------------------------------------------------
# Every tests/cuda/*.cu is compiled by nvcc (no GPU needed) with all warnings as errors, in the
# C++ standard of this build (17 unless the caller asked for more). A check that includes only
# the scalar laws gets nothing but the include directory: they must need neither Eigen nor any
# suppression. A check of the vector layer (any other cohesive header, or Eigen) also gets
# Eigen's include directory and the suppression of the warnings Debian's Eigen 3.4 raises under
# nvcc 13 (20012, 20013, 20015: __host__ __device__ on its defaulted members), nothing more.
find_program(COHESIVE_NVCC nvcc HINTS /usr/local/cuda/bin ENV CUDA_PATH PATH_SUFFIXES bin)
if(COHESIVE_NVCC)
  set(cuda_std 17)
  if(DEFINED CMAKE_CXX_STANDARD AND CMAKE_CXX_STANDARD GREATER 17)
    set(cuda_std ${CMAKE_CXX_STANDARD})
  endif()
  set(scalar_headers config math errors material jkr_hooke dmt_hertz dmt_hooke_hysteretic)
  file(GLOB COHESIVE_CUDA_CHECKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cuda/*.cu)
  foreach(source IN LISTS COHESIVE_CUDA_CHECKS)
    get_filename_component(name ${source} NAME_WE)
    file(STRINGS ${source} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](cohesive|Eigen)/")
    set(vector_layer OFF)
    foreach(line IN LISTS includes)
      if(line MATCHES "Eigen/")
        set(vector_layer ON)
      elseif(line MATCHES "cohesive/([A-Za-z0-9_]+)\\.hpp" AND NOT CMAKE_MATCH_1 IN_LIST scalar_headers)
        set(vector_layer ON)
      endif()
    endforeach()
    set(extra_flags)
    if(vector_layer)
      if(NOT TARGET Eigen3::Eigen)
        message(STATUS "cohesive: Eigen not found; the CUDA check ${name} is skipped")
        continue()
      endif()
      get_target_property(eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
      foreach(dir IN LISTS eigen_includes)
        list(APPEND extra_flags -isystem ${dir})
      endforeach()
      list(APPEND extra_flags -diag-suppress 20012,20013,20015)
    endif()
    add_test(NAME cuda_compile_${name}
      COMMAND ${COHESIVE_NVCC} -std=c++${cuda_std} -Werror all-warnings
        -Xcompiler=-Wall,-Wextra,-Wshadow,-Werror
        -I${PROJECT_SOURCE_DIR}/include ${extra_flags} -c ${source}
        -o ${CMAKE_CURRENT_BINARY_DIR}/cuda_${name}.o)
  endforeach()
  message(STATUS "cohesive: CUDA compile checks with ${COHESIVE_NVCC} (C++${cuda_std})")
else()
  message(STATUS "cohesive: nvcc not found; the CUDA compile checks are skipped")
endif()
