# The real binary under hostile input (label cli): tests/cli/rejections.sh (every rejection the
# README documents and more: exit code and message, a hang is a failure) and
# tests/cli/atomic_writes.sh (kills at every fsync and rename leave a run directory whole).
if(NOT TARGET empowered)
  return()
endif()
add_test(NAME cli_rejections
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rejections.sh $<TARGET_FILE:empowered> ${CMAKE_CURRENT_BINARY_DIR}/rejections)
set_tests_properties(cli_rejections PROPERTIES LABELS cli TIMEOUT 900)
add_test(NAME cli_atomic_writes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/atomic_writes.sh $<TARGET_FILE:empowered> ${CMAKE_CURRENT_BINARY_DIR}/atomic)
set_tests_properties(cli_atomic_writes PROPERTIES LABELS cli TIMEOUT 900)
add_test(NAME cli_compare COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare.sh $<TARGET_FILE:empowered>
                                  ${CMAKE_CURRENT_BINARY_DIR}/compare)
set_tests_properties(cli_compare PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME cli_library COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/library.sh $<TARGET_FILE:empowered>
                                  ${CMAKE_CURRENT_BINARY_DIR}/library)
set_tests_properties(cli_library PROPERTIES LABELS cli TIMEOUT 600)
# The README's skill-library tables (issue 14): minutes of runs, label bench.
add_test(NAME library_tables COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/library_tables.sh $<TARGET_FILE:empowered>
                                     ${CMAKE_CURRENT_BINARY_DIR}/library_tables)
set_tests_properties(library_tables PROPERTIES LABELS bench TIMEOUT 3600)
