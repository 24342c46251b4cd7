# The library's contact laws inside LAMMPS (docs/lammps.md).
#
#   cohesive_lammps  the pair styles cohesive/jkr, cohesive/dmt, cohesive/hysteretic and their
#                    history fix, built against an installed liblammps (Debian: liblammps-dev)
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

add_library(cohesive_lammps STATIC contact_history_fix.cpp register_styles.cpp)
target_include_directories(cohesive_lammps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(cohesive_lammps SYSTEM PUBLIC ${COHESIVE_FMT_INCLUDE_DIR})
target_link_libraries(cohesive_lammps PUBLIC cohesive::cohesive LAMMPS::lammps
                      PRIVATE cohesive_warnings)
target_compile_features(cohesive_lammps PUBLIC cxx_std_17)

add_executable(lmp_cohesive lmp_cohesive.cpp)
target_link_libraries(lmp_cohesive PRIVATE cohesive_lammps cohesive_warnings)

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
  set_tests_properties(lammps_dmt_collision lammps_oblique_collision lammps_block_ranks lammps_clear
                       lammps_poly_gas
                       PROPERTIES TIMEOUT 120
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${checks}/lsan.supp:fast_unwind_on_malloc=0")
elseif(COHESIVE_BUILD_TESTS)
  message(STATUS "cohesive: lmp or mpirun not found; the LAMMPS checks are skipped")
endif()
