# Tests by layer. Engine and session tests also run under sanitizers (tests/run_all.sh builds
# this tree again with ES_SANITIZE=address,undefined and =thread and ES_ENGINE_ONLY=ON).
find_package(GTest REQUIRED)

# Formatting is part of the suite: an unformatted file fails it (label lint).
add_test(NAME format_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_format.sh)
set_tests_properties(format_check PROPERTIES LABELS lint)
# No task or algorithm name compared outside its registration files (issue 10).
add_test(NAME name_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_names.sh)
set_tests_properties(name_check PROPERTIES LABELS lint)
include(GoogleTest)

file(GLOB_RECURSE ENGINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*_test.cpp)  # tests/engine/ mirrors engine/
if(ENGINE_TEST_SOURCES)
  add_executable(es_engine_tests ${ENGINE_TEST_SOURCES})
  target_link_libraries(es_engine_tests PRIVATE es_engine GTest::gtest_main)
  target_compile_definitions(es_engine_tests PRIVATE ES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(es_engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS engine)
endif()

add_subdirectory(sweep)  # engine/sweep's unit tests join es_engine_tests; `empowered sweep`'s tests

file(GLOB SESSION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/session/*_test.cpp)
if(SESSION_TEST_SOURCES)
  add_executable(es_session_tests ${SESSION_TEST_SOURCES})
  target_link_libraries(es_session_tests PRIVATE es_engine GTest::gtest_main)
  target_compile_definitions(es_session_tests PRIVATE ES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(es_session_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS session)
endif()

# The paper's tables, reduced: whole learning runs, so not in the sanitizer builds (label
# reproduction, excluded there by -L engine/session).
file(GLOB REPRODUCTION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reproduction/*_test.cpp)
if(REPRODUCTION_TEST_SOURCES AND NOT ES_SANITIZE)
  add_executable(es_reproduction_tests ${REPRODUCTION_TEST_SOURCES})
  target_link_libraries(es_reproduction_tests PRIVATE es_engine GTest::gtest_main)
  target_compile_definitions(es_reproduction_tests PRIVATE ES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(es_reproduction_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS reproduction TIMEOUT 900)
endif()

if(NOT ES_ENGINE_ONLY AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
add_subdirectory(studio)  # the window application (issue 5): tests/studio/CMakeLists.txt
add_subdirectory(cli)  # the real binary under hostile input and kills (issue 11)
add_subdirectory(soak)  # long runs, label soak (not in the normal suite)
