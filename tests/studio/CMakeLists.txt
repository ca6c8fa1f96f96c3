if(NOT TARGET es_studio)  # engine-only builds have no app
  return()
endif()
# Tests of the interactive app (issue 5), label `ui`:
#   es_studio_tests   headless ImGui frames under OSMesa with scripted input, whole-window goldens
#                  (tests/studio/golden), and the app's pure logic (editor, ranking, frame stats)
#   app_window_e2e the real window under Xvfb driven by xdotool (needs xvfb, xdotool)
# Regenerate the goldens on purpose with:  ES_UPDATE_GOLDENS=1 ctest --test-dir build -R AppGolden
file(GLOB APP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(es_studio_tests ${APP_TEST_SOURCES} ${PROJECT_SOURCE_DIR}/tests/ui/golden.cpp)
target_link_libraries(es_studio_tests PRIVATE es_studio GTest::gtest_main)
target_compile_definitions(es_studio_tests PRIVATE
  ES_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ES_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  ES_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
gtest_discover_tests(es_studio_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)

find_program(XVFB_RUN Xvfb)
find_program(XDOTOOL xdotool)
if(XVFB_RUN AND XDOTOOL)
  add_test(NAME app_window_e2e
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window_e2e.sh $<TARGET_FILE:empowered> ${CMAKE_CURRENT_BINARY_DIR}/e2e)
  set_tests_properties(app_window_e2e PROPERTIES LABELS ui TIMEOUT 120)
endif()

# Frame-time benchmark (label bench, not part of the ui suite): median and p95 per task.
if(XVFB_RUN)
  add_test(NAME app_gui_frame_times COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_bench.sh $<TARGET_FILE:empowered> 600)
  set_tests_properties(app_gui_frame_times PROPERTIES LABELS bench TIMEOUT 600)
endif()
