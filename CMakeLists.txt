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

# ES_SIMD: the vector instructions the code is compiled for. "baseline" is Debian's x86-64 (two
# doubles per instruction, no fused multiply-add), the build every recorded number in tests/
# (seeded regression values, dual records, goldens) was made with. "x86-64-v3" (AVX2, FMA, for a
# CPU that has them: checked here, as the tool is built on the machine that runs it) makes
# Eigen's products in the Empowered update about twice as fast; its numbers differ from
# baseline's by round-off per operation, which degenerate fits and Box2D's float poses carry
# further (README, "Determinism and threads"), so the recorded values hold for baseline only.
set(ES_SIMD "baseline" CACHE STRING "Vector instructions: baseline | x86-64-v3 (AVX2 and FMA)")
set_property(CACHE ES_SIMD PROPERTY STRINGS baseline x86-64-v3)
if(ES_SIMD STREQUAL "x86-64-v3")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
  check_cxx_source_runs("int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"x86-64-v3\") ? 0 : 1; }"
                        ES_CPU_HAS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(NOT ES_CPU_HAS_X86_64_V3)
    message(FATAL_ERROR "ES_SIMD=x86-64-v3: this CPU (or compiler) has no x86-64-v3 (AVX2, FMA); use ES_SIMD=baseline")
  endif()
  # GCC 12 warns of Eigen 3.4's 4-wide loads from 2- and 3-vectors on a branch only dynamic
  # sizes take: a known false positive (e.g. lab-cosmo/librascal#378), in avxintrin.h only.
  add_compile_options(-march=x86-64-v3 -Wno-array-bounds)
elseif(NOT ES_SIMD STREQUAL "baseline")
  message(FATAL_ERROR "ES_SIMD must be baseline or x86-64-v3, not '${ES_SIMD}'")
endif()
message(STATUS "Vector instructions: ${ES_SIMD}")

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
