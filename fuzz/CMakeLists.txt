# libFuzzer harnesses (docs/robustness.md). Built when COHESIVE_BUILD_FUZZERS is ON and the
# compiler is Clang; fuzz/run_fuzzers.sh builds and runs them without CMake as well.
#
#   fuzz_normal_laws   the three scalar laws, float and double, long sequences on one history
#   fuzz_peer_laws     the laws of the peer codes (full JKR, ...), the same way
#   fuzz_contact       composed contacts, 2D and 3D, tangential + rolling + twisting parts
#   fuzz_batch         batch_force against the scalar kernels
#   fuzz_pairs         batch_evaluate_pairs on arbitrary scenes and pair lists
#   fuzz_collision     collide and critical_velocity (needs GSL: cohesive::collision)
#
# Each is an ordinary executable taking libFuzzer's options, e.g.
#   ./fuzz_normal_laws -max_total_time=60 corpus/
# and replays files given on the command line (a crash-* artifact, for instance).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "cohesive: the fuzzers need Clang's libFuzzer; skipped with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

set(cohesive_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer -g -O1)

function(cohesive_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                             ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_options(${name} PRIVATE ${cohesive_fuzz_flags})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE cohesive::cohesive ${ARGN})
  if(TARGET cohesive_warnings)
    target_link_libraries(${name} PRIVATE cohesive_warnings)
  endif()
endfunction()

cohesive_add_fuzzer(fuzz_normal_laws)
cohesive_add_fuzzer(fuzz_peer_laws)
if(COHESIVE_WITH_EIGEN)
  cohesive_add_fuzzer(fuzz_contact)
  cohesive_add_fuzzer(fuzz_batch)
  cohesive_add_fuzzer(fuzz_pairs)
else()
  message(STATUS "cohesive: Eigen not found; fuzz_contact, fuzz_batch and fuzz_pairs are skipped")
endif()
if(TARGET cohesive::collision)
  cohesive_add_fuzzer(fuzz_collision cohesive::collision)
else()
  message(STATUS "cohesive: GSL not found; fuzz_collision is skipped")
endif()
