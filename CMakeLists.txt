cmake_minimum_required(VERSION 3.20)
project(marionette VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MARIONETTE_WERROR "Treat warnings as errors" OFF)
option(MARIONETTE_NATIVE "Optimise for the build machine's CPU (-march=native)" ON)
option(MARIONETTE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MARIONETTE_BUILD_APP "Build the marionette executable (needs GLFW, ImGui, glad)" ON)
option(MARIONETTE_BUILD_TESTS "Build the tests" ON)
option(MARIONETTE_BUILD_BENCH "Build the benchmarks" ON)
option(MARIONETTE_FUZZ "Build the libFuzzer harnesses of the file readers (clang only)" OFF)
option(MARIONETTE_PCH "Precompile Eigen's (and the tests' GoogleTest) headers per target" ON)

# Eigen's headers take about 1.7 s of each translation unit's 4.4 (and with GoogleTest 2.4 s of a
# test's 4.1): precompiled once per target, the first stage of .ci/run (clean build and tests)
# went from 1036 s to 597 s.
set(MARIONETTE_PCH_HEADERS <Eigen/Core> <Eigen/Geometry>)
function(marionette_precompile target)
  if(MARIONETTE_PCH)
    target_precompile_headers(${target} PRIVATE ${MARIONETTE_PCH_HEADERS} ${ARGN})
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      # With the headers precompiled, GCC 12 at -O3 reports false -Wstringop-overflow, -overread and
      # -Warray-bounds inside std::string's own memcpy wherever a string literal is pushed into a
      # vector (GCC bugs 105651, 106199; fixed in 13). clang's stage of .ci/run keeps both checks.
      target_compile_options(${target} PRIVATE -Wno-stringop-overflow -Wno-stringop-overread
        -Wno-array-bounds)
    endif()
  endif()
endfunction()

set(MARIONETTE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports a false -Wrestrict for `"literal" + std::string&&` once inlined (GCC bug
  # 105329, fixed in 13).
  list(APPEND MARIONETTE_WARNINGS -Wno-restrict)
endif()
if(MARIONETTE_WERROR)
  list(APPEND MARIONETTE_WARNINGS -Werror)
endif()
if(MARIONETTE_NATIVE)
  add_compile_options(-march=native)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 reports a false -Wmaybe-uninitialized inside its own avx512fintrin.h
    # (_mm512_undefined_pd) wherever Eigen's AVX-512 reductions are inlined; GCC 13 fixed it.
    list(APPEND MARIONETTE_WARNINGS -Wno-maybe-uninitialized)
  endif()
endif()
if(MARIONETTE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(TinyGLTF REQUIRED)  # Debian's libtinygltf-dev: a shared library, not header-only
find_package(assimp 5.2 REQUIRED)  # Debian's libassimp-dev: the FBX import (core/io/fbx_scene.h)
find_package(Threads REQUIRED)

add_subdirectory(core)
add_subdirectory(assets)
if(MARIONETTE_BUILD_APP)
  find_package(CLI11 2.1 REQUIRED CONFIG)  # Debian's libcli11-dev: the verbs' command line
  add_subdirectory(third_party)
  add_subdirectory(shaders)
  add_subdirectory(app)
endif()
if(MARIONETTE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MARIONETTE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MARIONETTE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
