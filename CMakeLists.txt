cmake_minimum_required(VERSION 3.25)
project(EmpoweredSkillsStudio LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# ES_SANITIZE: "" (none), "address,undefined" or "thread". Sanitized builds only need the
# engine and its tests, so ES_ENGINE_ONLY skips the GL/ImGui half to keep CI short.
set(ES_SANITIZE "" CACHE STRING "Sanitizers to build with (address,undefined | thread)")
option(ES_ENGINE_ONLY "Build only the engine and its tests" OFF)

add_compile_options(-Wall -Wextra)
if(ES_SANITIZE)
  add_compile_options(-fsanitize=${ES_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${ES_SANITIZE})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(Bullet REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PkgConfig REQUIRED)

enable_testing()
add_subdirectory(engine)
if(NOT ES_ENGINE_ONLY)
  add_subdirectory(ui)
  add_subdirectory(app)
endif()
add_subdirectory(tests)
