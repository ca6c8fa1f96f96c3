# The engine: algorithms, movement primitives, tasks and learning sessions. No GL, no ImGui.
# Sources are globbed so each subsystem (tasks/reacher, tasks/table_tennis, ...) only adds files.
file(GLOB_RECURSE ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(es_engine STATIC ${ENGINE_SOURCES})
target_include_directories(es_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(es_engine SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS})
find_package(Threads REQUIRED)
target_link_libraries(es_engine PUBLIC Eigen3::Eigen box2d::box2d nlohmann_json::nlohmann_json
                                       ${BULLET_LIBRARIES} Threads::Threads)
