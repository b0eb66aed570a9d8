find_package(GTest REQUIRED)
include(GoogleTest)

# The IK soak's problems, checks and counts: shared by the IkSoak tests and the ik_soak program.
set(MARIONETTE_IK_SOAK_SUPPORT
  ${CMAKE_CURRENT_SOURCE_DIR}/support/random_ik_problem.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/ik_soak_check.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/ik_soak_tally.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/ik_soak_run.cpp)

# Unit tests of core/: tests/core/<module>/<file>_test.cpp, one executable.
file(GLOB_RECURSE MARIONETTE_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
add_executable(marionette_core_tests ${MARIONETTE_CORE_TESTS}
  ${CMAKE_CURRENT_SOURCE_DIR}/support/test_data.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/rig_builders.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/gltf_scenes.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/dense_rig.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/shared_rigs.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/float_contract.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/textured_fbx.cpp ${MARIONETTE_IK_SOAK_SUPPORT})
# tests/support/textured_fbx.cpp calls assimp, which reaches this program through marionette_core's
# own link (after tinygltf). Named here, it came before tinygltf on the link line, and loading a
# glTF file with images then crashed in the freeing of tinygltf's model.
target_include_directories(marionette_core_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(marionette_core_tests PRIVATE marionette_core GTest::gtest GTest::gmock GTest::gtest_main
  nlohmann_json::nlohmann_json)
# The test files are compiled at -O1 in Release builds: about half the compile time of -O3 for
# them, while the code under test (marionette_core, the app) keeps the build type's optimisation.
set(MARIONETTE_TEST_OPTIMISATION $<$<CONFIG:Release>:-O1>)
if(MARIONETTE_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND
   CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # At -O1 GCC 12 reports the same false warning in avx512fintrin.h as -Wuninitialized (see the
  # top-level CMakeLists.txt), wherever Eigen's AVX-512 reductions are inlined into a test.
  list(APPEND MARIONETTE_TEST_OPTIMISATION $<$<CONFIG:Release>:-Wno-uninitialized>)
endif()
target_compile_options(marionette_core_tests PRIVATE ${MARIONETTE_WARNINGS} ${MARIONETTE_TEST_OPTIMISATION})
marionette_precompile(marionette_core_tests <gtest/gtest.h>)
target_compile_definitions(marionette_core_tests PRIVATE
  MARIONETTE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  MARIONETTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(marionette_core_tests DISCOVERY_TIMEOUT 60)

# The full IK soak (10^6 problems, docs/RELIABILITY.md): built with the tests, not run by ctest.
add_executable(ik_soak ${CMAKE_CURRENT_SOURCE_DIR}/soak/ik_soak.cpp ${MARIONETTE_IK_SOAK_SUPPORT})
target_include_directories(ik_soak PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ik_soak PRIVATE marionette_core Threads::Threads)
target_compile_options(ik_soak PRIVATE ${MARIONETTE_WARNINGS})

# core/ must never include GL, GLFW, glad or ImGui headers.
add_test(NAME core_has_no_gui_includes
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core
          -P ${CMAKE_CURRENT_SOURCE_DIR}/core_isolation_check.cmake)

if(MARIONETTE_BUILD_APP)
  # Tests of the executable: tests/app/**/*_test.cpp (CLI verbs run as real processes), and
  # tests/gl/*_test.cpp (real OpenGL; the test script starts Xvfb when there is no display).
  file(GLOB_RECURSE MARIONETTE_APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/gl/*_test.cpp)
  if(MARIONETTE_APP_TESTS)
    add_executable(marionette_app_tests ${MARIONETTE_APP_TESTS}
      ${CMAKE_CURRENT_SOURCE_DIR}/support/test_data.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/rig_builders.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/support/run_command.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/dense_rig.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/support/png_image.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/gltf_scenes.cpp)
    target_include_directories(marionette_app_tests PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(marionette_app_tests PRIVATE marionette_app_lib GTest::gtest GTest::gmock
      GTest::gtest_main nlohmann_json::nlohmann_json)
    target_compile_options(marionette_app_tests PRIVATE ${MARIONETTE_WARNINGS}
      ${MARIONETTE_TEST_OPTIMISATION})
    marionette_precompile(marionette_app_tests <gtest/gtest.h>)
    target_compile_definitions(marionette_app_tests PRIVATE
      MARIONETTE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
      MARIONETTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      MARIONETTE_EXECUTABLE="$<TARGET_FILE:marionette>")
    add_dependencies(marionette_app_tests marionette)
    gtest_discover_tests(marionette_app_tests DISCOVERY_TIMEOUT 60)
  endif()
endif()
