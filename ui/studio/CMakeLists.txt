# The interactive app (issue 5): GLFW window + Dear ImGui over the renderer's views.
#   es_studio   panels, learners, feedback collection, session files; platform independent
#               (needs a current GL 3.3 context and an ImGui context), so the headless UI tests
#               drive exactly the code the window runs
#   es_studio_glfw the window: GLFW + ImGui's GLFW backend (compiled from Debian's sources)
find_package(glfw3 REQUIRED)

file(GLOB APP_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.cpp)
list(FILTER APP_UI_SOURCES EXCLUDE REGEX "/glfw_[^/]*\\.cpp$")
add_library(es_studio STATIC ${APP_UI_SOURCES})
target_include_directories(es_studio PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(es_studio PUBLIC es_ui es_ui_imgui es_engine)
target_compile_options(es_studio PRIVATE -Wall -Wextra)

# GLFW loads libGL itself; glad is initialised from glfwGetProcAddress (no -lGL here).
set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
file(GLOB APP_GLFW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glfw_*.cpp)
add_library(es_studio_glfw STATIC ${APP_GLFW_SOURCES} ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp)
set_source_files_properties(${IMGUI_BACKENDS}/imgui_impl_glfw.cpp PROPERTIES COMPILE_OPTIONS "-w")
target_link_libraries(es_studio_glfw PUBLIC es_studio glfw)
target_compile_options(es_studio_glfw PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra>)
