# The library's contact laws inside LAMMPS (docs/lammps.md).
#
#   cohesive_lammps  the cohesive/* pair styles (one per law of laws.hpp), their history
#                    fix and fix cohesive/wall (wall_fix.hpp), built against an installed
#                    liblammps (Debian: liblammps-dev)
#   lmp_cohesive     `lmp` with those styles registered
# Debian 12's LAMMPS headers include "fmt/format.h" without shipping it: Debian's libfmt-dev
# provides it (lammps_headers.hpp says why that is safe).
find_path(COHESIVE_FMT_INCLUDE_DIR fmt/format.h)
if(NOT COHESIVE_FMT_INCLUDE_DIR)
  message(STATUS "cohesive: fmt/format.h not found (Debian: libfmt-dev), which the LAMMPS "
                 "headers need; the LAMMPS adapter is skipped")
  return()
endif()

if(NOT TARGET cohesive_warnings)  # tests, examples and benchmarks all off
  add_library(cohesive_warnings INTERFACE)
endif()

# The pair styles' batch kernels, one object library per instruction set (pair_kernels.hpp):
# the namespaces are renamed in each so that no inline function or template is shared between
# them, and no multiply-add is fused (the same bits in every ISA).
set(COHESIVE_LAMMPS_ISAS sse2)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  list(APPEND COHESIVE_LAMMPS_ISAS avx2 avx512)
endif()
set(isa_flags_sse2 "")
set(isa_flags_avx2 -mavx2)
set(isa_flags_avx512 -mavx512f -mavx512dq -mfma)  # (Eigen needs -mfma beside -mavx512f)
set(isa_objects)
foreach(isa IN LISTS COHESIVE_LAMMPS_ISAS)
  add_library(cohesive_lammps_kernel_${isa} OBJECT pair_kernels_isa.cpp)
  target_compile_definitions(cohesive_lammps_kernel_${isa} PRIVATE
    COHESIVE_LAMMPS_KERNEL=kernel_${isa} cohesive=cohesive_${isa}
    cohesive_lammps=cohesive_lammps_${isa} Eigen=Eigen_${isa})
  target_compile_options(cohesive_lammps_kernel_${isa} PRIVATE ${isa_flags_${isa}} -ffp-contract=off)
  target_include_directories(cohesive_lammps_kernel_${isa} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(cohesive_lammps_kernel_${isa} PRIVATE cohesive::cohesive cohesive_warnings)
  list(APPEND isa_objects $<TARGET_OBJECTS:cohesive_lammps_kernel_${isa}>)
endforeach()

add_library(cohesive_lammps STATIC contact_history_fix.cpp register_styles.cpp wall_fix.cpp pair_kernels.cpp
            ${isa_objects})
target_include_directories(cohesive_lammps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(cohesive_lammps SYSTEM PUBLIC ${COHESIVE_FMT_INCLUDE_DIR})
target_link_libraries(cohesive_lammps PUBLIC cohesive::cohesive LAMMPS::lammps
                      PRIVATE cohesive_warnings)
target_compile_features(cohesive_lammps PUBLIC cxx_std_17)

add_executable(lmp_cohesive lmp_cohesive.cpp)
target_link_libraries(lmp_cohesive PRIVATE cohesive_lammps cohesive_warnings)

# ---- the laws of the pair styles against the library's own constructions (no LAMMPS run) ---
if(COHESIVE_BUILD_TESTS)
  add_executable(laws_traits checks/laws_traits.cpp)
  target_include_directories(laws_traits PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(laws_traits PRIVATE cohesive::cohesive cohesive_warnings)
  add_test(NAME lammps_laws_traits COMMAND laws_traits)
endif()

# ---- checks against LAMMPS's own granular styles (need Debian's lmp and mpirun) -----------
find_program(COHESIVE_LMP lmp)
find_program(COHESIVE_MPIRUN NAMES mpirun mpiexec)
if(COHESIVE_BUILD_TESTS AND COHESIVE_LMP AND COHESIVE_MPIRUN)
  set(checks ${CMAKE_CURRENT_SOURCE_DIR}/checks)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/checks)
  file(MAKE_DIRECTORY ${work})
  add_test(NAME lammps_dmt_collision
           COMMAND bash ${checks}/dmt_collision.sh ${COHESIVE_LMP} $<TARGET_FILE:lmp_cohesive> ${work})
  add_test(NAME lammps_oblique_collision
           COMMAND bash ${checks}/oblique_collision.sh ${COHESIVE_LMP} $<TARGET_FILE:lmp_cohesive> ${work})
  add_test(NAME lammps_rolling_twisting
           COMMAND bash ${checks}/rolling_twisting.sh ${COHESIVE_LMP} $<TARGET_FILE:lmp_cohesive> ${work})
  add_test(NAME lammps_jkr_style
           COMMAND bash ${checks}/jkr_style.sh ${COHESIVE_LMP} $<TARGET_FILE:lmp_cohesive> ${work})
  add_test(NAME lammps_styles_smoke
           COMMAND bash ${checks}/styles_smoke.sh ${COHESIVE_MPIRUN} $<TARGET_FILE:lmp_cohesive> ${work})
  if(TARGET cohesive::collision)  # the full JKR check needs critical_velocity (GSL)
    add_executable(jkr_reference checks/jkr_reference.cpp)
    target_link_libraries(jkr_reference PRIVATE cohesive::cohesive cohesive::collision cohesive_warnings)
    add_test(NAME lammps_jkr
             COMMAND bash ${checks}/jkr_lammps.sh ${COHESIVE_LMP} $<TARGET_FILE:jkr_reference> ${work})
    set_tests_properties(lammps_jkr PROPERTIES TIMEOUT 300)
  endif()
  add_test(NAME lammps_poly_gas
           COMMAND bash ${checks}/poly_gas.sh ${COHESIVE_LMP} $<TARGET_FILE:lmp_cohesive>
                   ${COHESIVE_MPIRUN} ${work})
  add_test(NAME lammps_clear
           COMMAND bash ${checks}/clear_loop.sh $<TARGET_FILE:lmp_cohesive> ${work})
  add_test(NAME lammps_block_ranks
           COMMAND bash ${checks}/block_ranks.sh ${COHESIVE_MPIRUN} $<TARGET_FILE:lmp_cohesive> ${work})
  add_test(NAME lammps_rigid_collision
           COMMAND bash ${checks}/rigid_collision.sh ${COHESIVE_LMP} $<TARGET_FILE:lmp_cohesive> ${work})
  add_test(NAME lammps_batch_kernels
           COMMAND bash ${checks}/batch_kernels.sh ${COHESIVE_MPIRUN} $<TARGET_FILE:lmp_cohesive> ${work})
  add_test(NAME lammps_wall_drop
           COMMAND bash ${checks}/wall_drop.sh ${COHESIVE_LMP} $<TARGET_FILE:lmp_cohesive> ${work})
  add_test(NAME lammps_wall_rest
           COMMAND bash ${checks}/wall_rest.sh $<TARGET_FILE:lmp_cohesive> ${work})
  add_test(NAME lammps_wall_ranks
           COMMAND bash ${checks}/wall_ranks.sh ${COHESIVE_MPIRUN} $<TARGET_FILE:lmp_cohesive> ${work})
  add_test(NAME lammps_incline_ranks
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/lammps/incline/check_ranks.sh
                   ${COHESIVE_MPIRUN} $<TARGET_FILE:lmp_cohesive> ${work})
  set_tests_properties(lammps_incline_ranks PROPERTIES TIMEOUT 300)
  add_test(NAME lammps_pour_ranks
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/lammps/pour/check_ranks.sh
                   ${COHESIVE_MPIRUN} $<TARGET_FILE:lmp_cohesive> ${work})
  set_tests_properties(lammps_wall_drop lammps_wall_rest lammps_wall_ranks lammps_pour_ranks
                       PROPERTIES TIMEOUT 120
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${checks}/lsan.supp:fast_unwind_on_malloc=0")
  set_tests_properties(lammps_dmt_collision lammps_oblique_collision lammps_rolling_twisting
                       lammps_block_ranks lammps_clear
                       lammps_batch_kernels lammps_rigid_collision
                       lammps_poly_gas lammps_jkr_style lammps_styles_smoke
                       PROPERTIES TIMEOUT 120
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${checks}/lsan.supp:fast_unwind_on_malloc=0")
elseif(COHESIVE_BUILD_TESTS)
  message(STATUS "cohesive: lmp or mpirun not found; the LAMMPS checks are skipped")
endif()
