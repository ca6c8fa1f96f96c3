# Renderer tests: golden screenshots of every view under OSMesa (no display needed).
# Regenerate the goldens on purpose with:  ES_UPDATE_GOLDENS=1 ctest --test-dir build-ui -L ui
# (or tests/ui/update_goldens.sh); see tests/golden/README.md.
file(GLOB_RECURSE UI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)  # tests/ui/ mirrors ui/; helpers at its top
add_executable(es_ui_tests ${UI_TEST_SOURCES})
target_link_libraries(es_ui_tests PRIVATE es_ui es_ui_imgui GTest::gtest_main)
target_compile_definitions(es_ui_tests PRIVATE
  ES_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ES_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  ES_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
gtest_discover_tests(es_ui_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)
# The goldens again on the EGL surfaceless backend (the headless path once OSMesa is gone): the
# same images within the same tolerance. Skipped (exit 77, reason printed) where EGL cannot start.
add_test(NAME ViewGolden.OnEglSurfaceless
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/egl_goldens.sh $<TARGET_FILE:es_ui_tests>)
set_tests_properties(ViewGolden.OnEglSurfaceless PROPERTIES LABELS ui SKIP_RETURN_CODE 77 TIMEOUT 300)
