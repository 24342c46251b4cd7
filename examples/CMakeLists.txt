# Examples: small programs that use only the public headers.
#
# laws_table        the derived quantities of the three normal laws for the paper's typical
#                   parameters, and the CSV files behind docs/models.md (Fig. S1, Fig. S2 loop)
# binary_collision  collisions and critical sticking velocities (docs/collision.md; needs GSL)
# restitution_table restitution against impact speed and the sticking thresholds of every law,
#                   and the damping rules for a target restitution (docs/collision.md; GSL)
# flow_analysis     effective adhesion, rheology and coarse-graining (docs/analysis.md; Eigen)
# oblique_collision a full contact: normal, tangential and rolling parts (Eigen)
# mini_dem/         a small DEM host: a 2D/3D cohesive layer on a rough incline (Eigen;
#                   docs/embedding.md), with its own smoke test
# paper/            the effective-adhesion study in the mini_dem host (docs/paper.md), with a
#                   smoke test of its quick mode
add_executable(laws_table laws_table.cpp)
target_link_libraries(laws_table PRIVATE cohesive::cohesive cohesive_warnings)

if(TARGET cohesive::collision)
  add_executable(binary_collision binary_collision.cpp)
  target_link_libraries(binary_collision PRIVATE cohesive::collision cohesive_warnings)
  add_executable(restitution_table restitution_table.cpp)
  target_link_libraries(restitution_table PRIVATE cohesive::collision cohesive_warnings)
else()
  message(STATUS "cohesive: GSL not found; examples binary_collision, restitution_table skipped")
endif()

if(COHESIVE_WITH_EIGEN)
  add_executable(flow_analysis flow_analysis.cpp)
  target_link_libraries(flow_analysis PRIVATE cohesive::cohesive cohesive_warnings)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/oblique_collision.cpp)
    add_executable(oblique_collision oblique_collision.cpp)
    target_link_libraries(oblique_collision PRIVATE cohesive::cohesive cohesive_warnings)
  endif()
  # mini_dem: a small DEM host (2D/3D cohesive incline) and its smoke test (docs/embedding.md)
  add_subdirectory(mini_dem)
  # paper: does N_c^eff collapse the flows? The study of docs/paper.md, on the mini_dem host
  add_subdirectory(paper)
else()
  message(STATUS "cohesive: Eigen not found; examples flow_analysis, oblique_collision skipped")
endif()

# Each example runs once in the test suite (output into the build tree).
if(COHESIVE_BUILD_TESTS)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  file(MAKE_DIRECTORY ${out})
  foreach(example laws_table binary_collision flow_analysis oblique_collision)
    if(TARGET ${example})
      add_test(NAME smoke_example_${example} COMMAND ${example} ${out})
    endif()
  endforeach()
  if(TARGET restitution_table)
    add_test(NAME smoke_example_restitution_table COMMAND restitution_table 10)
  endif()
endif()
