# Benchmarks and accuracy studies.
#
# bench_laws       each normal law's kernel against a hand-written function of the same
#                  formula, in the same binary (Google Benchmark; docs/performance.md)
# bench_matrix     the kernel matrix: each law and composition, float/double, 2D/3D, L1 to main
#                  memory; hand-written, virtual-dispatch and batch variants; roofline ceilings
# bench_peer_lanes the peer codes' laws (full JKR, Luding, adhesion sums, liquid bridges) and a
#                  Hertz–Mindlin contact in SIMD lanes against their scalar loops
# bench_collision  cost of one collision and one critical-velocity search (Google Benchmark)
# timestep_study   velocity-Verlet time step against restitution and sticking velocity
# work_precision   collision solver: tolerance and stepper against error and time
#                  (the last three need GSL; docs/collision.md)
# precision_study  float kernels against long double (docs/robustness.md; never -march=native,
#                  no FMA contraction: it measures the formulas as written)
# stiff_timestep   velocity Verlet at multiples of recommended_time_step in the stiff corner
#                  (needs GSL; docs/robustness.md)
# All are compiled with -O3 in Release, and with -march=native when COHESIVE_NATIVE is ON.
find_package(benchmark REQUIRED)

function(cohesive_benchmark_flags target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O3>)
  if(COHESIVE_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
endfunction()

add_executable(bench_laws bench_laws.cpp)
target_link_libraries(bench_laws PRIVATE cohesive::cohesive cohesive_warnings benchmark::benchmark)
cohesive_benchmark_flags(bench_laws)

add_executable(bench_matrix bench_matrix.cpp)
target_link_libraries(bench_matrix PRIVATE cohesive::cohesive cohesive_warnings benchmark::benchmark)
cohesive_benchmark_flags(bench_matrix)

add_executable(bench_peer_lanes bench_peer_lanes.cpp)
target_link_libraries(bench_peer_lanes PRIVATE cohesive::cohesive cohesive_warnings
                      benchmark::benchmark)
cohesive_benchmark_flags(bench_peer_lanes)

add_executable(precision_study precision_study.cpp)
target_link_libraries(precision_study PRIVATE cohesive::cohesive cohesive_warnings)
target_compile_options(precision_study PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)

if(TARGET cohesive::collision)
  add_executable(bench_collision bench_collision.cpp)
  target_link_libraries(bench_collision PRIVATE cohesive::collision cohesive_warnings
                        benchmark::benchmark)
  cohesive_benchmark_flags(bench_collision)
  foreach(study timestep_study work_precision stiff_timestep)
    add_executable(${study} ${study}.cpp)
    target_link_libraries(${study} PRIVATE cohesive::collision cohesive_warnings)
    cohesive_benchmark_flags(${study})
  endforeach()
else()
  message(STATUS "cohesive: GSL not found; bench_collision, timestep_study, work_precision skipped")
endif()

# Each program runs once at a tiny size in the test suite, so that none can rot.
if(COHESIVE_BUILD_TESTS)
  add_test(NAME smoke_bench_laws COMMAND bench_laws --benchmark_min_time=0.0001
           --benchmark_filter=contacts:4096$)
  add_test(NAME smoke_bench_peer_lanes COMMAND bench_peer_lanes --benchmark_min_time=0.0001
           --benchmark_filter=contacts:4096$)
  add_test(NAME smoke_bench_matrix COMMAND bench_matrix --quick --benchmark_min_time=0.0001
           --benchmark_filter=L1|ceiling/fma)
  if(TARGET bench_collision)
    add_test(NAME smoke_bench_collision COMMAND bench_collision --benchmark_min_time=0.0001)
    add_test(NAME smoke_work_precision
             COMMAND work_precision --quick --out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
    add_test(NAME smoke_timestep_study
             COMMAND timestep_study --quick --out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
    add_test(NAME smoke_stiff_timestep
             COMMAND stiff_timestep --quick --out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  endif()
  add_test(NAME smoke_precision_study
           COMMAND precision_study --quick --out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/smoke)
endif()
