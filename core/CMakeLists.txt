# marionette_core: all logic, no GL, no GLFW, no ImGui (checked by tests/core_isolation_check.cmake).
file(GLOB_RECURSE MARIONETTE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(marionette_core STATIC ${MARIONETTE_CORE_SOURCES})
target_include_directories(marionette_core PUBLIC ${PROJECT_SOURCE_DIR})
# tinygltf and assimp are private: only the glTF reader and the FBX scene in core/io use them;
# core/io/gltf_reader.h and core/io/fbx_scene.h hide them. stb (stb_image, stb_image_write) is
# private to core/image.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MARIONETTE_CORE_STB REQUIRED IMPORTED_TARGET stb)
target_link_libraries(marionette_core PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF assimp::assimp PkgConfig::MARIONETTE_CORE_STB)
target_compile_options(marionette_core PRIVATE ${MARIONETTE_WARNINGS})
marionette_precompile(marionette_core)
# No code reads errno after a math function; without the errno path sqrt vectorises (the float
# kernels renormalise 8 normals at once). Results are the same IEEE operations.
target_compile_options(marionette_core PRIVATE -fno-math-errno)
if(MARIONETTE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MARIONETTE_FUZZ=ON needs clang (libFuzzer): configure with CC=clang "
                        "CXX=clang++ (the compiler is ${CMAKE_CXX_COMPILER_ID})")
  endif()
  # Coverage instrumentation for the harnesses of tests/fuzz (linked with -fsanitize=fuzzer). Every
  # other program linking the core (its tests) gets the coverage callbacks from the link option.
  target_compile_options(marionette_core PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(marionette_core INTERFACE -fsanitize=fuzzer-no-link)
endif()
