# Sweeps (engine/sweep, `empowered sweep`). The unit tests join es_engine_tests, so that they also
# run under the sanitizers; the command-line tests need the `empowered` executable:
#   sweep_reference      one machine: unsharded, --shard for N = 2 and 3, all merged byte for byte
#                        (the fixture the next two compare against)
#   sweep_cli            exit codes, bad presets, plans that grow, status and the sbatch file
#   sweep_figures        `figures --sweep`: fig_front.png of the reference sweep, its bad input
#   sweep_gnu_parallel   GNU parallel --joblog with --resume / --resume-failed after killed jobs
#   sweep_slurm_cluster  a real single-node Slurm cluster (label cluster): an array job, one task
#                        cancelled half way, resubmitted
#   sweep_bench          throughput on 2 cores and plan/status/merge of 10,000 points (label bench)
# A test that cannot run here (no root, no package) exits 77 with the reason: ctest shows it skipped.
file(GLOB SWEEP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(TARGET es_engine_tests AND SWEEP_TEST_SOURCES)
  target_sources(es_engine_tests PRIVATE ${SWEEP_TEST_SOURCES})
endif()

if(TARGET empowered)
  set(SWEEP_TEST_ARGS $<TARGET_FILE:empowered> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME sweep_reference COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_reference_test.sh ${SWEEP_TEST_ARGS})
  set_tests_properties(sweep_reference PROPERTIES LABELS sweep FIXTURES_SETUP sweep_reference TIMEOUT 300)
  add_test(NAME sweep_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli_test.sh ${SWEEP_TEST_ARGS})
  set_tests_properties(sweep_cli PROPERTIES LABELS sweep TIMEOUT 300)
  add_test(NAME sweep_figures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_figures_test.sh ${SWEEP_TEST_ARGS})
  set_tests_properties(sweep_figures PROPERTIES LABELS sweep FIXTURES_REQUIRED sweep_reference TIMEOUT 300)
  add_test(NAME sweep_gnu_parallel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gnu_parallel_test.sh ${SWEEP_TEST_ARGS})
  set_tests_properties(sweep_gnu_parallel PROPERTIES LABELS sweep FIXTURES_REQUIRED sweep_reference
                                                     SKIP_RETURN_CODE 77 TIMEOUT 300)
  add_test(NAME sweep_slurm_cluster COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.sh ${SWEEP_TEST_ARGS})
  set_tests_properties(sweep_slurm_cluster PROPERTIES LABELS cluster FIXTURES_REQUIRED sweep_reference
                                                      SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL ON)
  add_test(NAME sweep_bench COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_bench.sh ${SWEEP_TEST_ARGS})
  set_tests_properties(sweep_bench PROPERTIES LABELS bench TIMEOUT 1200 RUN_SERIAL ON)
endif()
