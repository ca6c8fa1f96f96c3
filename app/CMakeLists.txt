find_package(CLI11 REQUIRED)
file(GLOB_RECURSE APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(empowered ${APP_SOURCES})
target_include_directories(empowered PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(empowered PRIVATE es_engine CLI11::CLI11)
target_link_libraries(empowered PRIVATE es_ui)  # export, figures, render bench
target_link_libraries(empowered PRIVATE es_studio_glfw)  # gui: the interactive app (ui/studio)
