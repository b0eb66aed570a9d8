find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of core/: tests/core/<module>/<file>_test.cpp, one executable.
file(GLOB_RECURSE MARIONETTE_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
add_executable(marionette_core_tests ${MARIONETTE_CORE_TESTS}
  ${CMAKE_CURRENT_SOURCE_DIR}/support/test_data.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/rig_builders.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/gltf_scenes.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/dense_rig.cpp)
target_include_directories(marionette_core_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(marionette_core_tests PRIVATE marionette_core GTest::gtest GTest::gmock GTest::gtest_main
  nlohmann_json::nlohmann_json)
target_compile_options(marionette_core_tests PRIVATE ${MARIONETTE_WARNINGS})
target_compile_definitions(marionette_core_tests PRIVATE
  MARIONETTE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  MARIONETTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(marionette_core_tests DISCOVERY_TIMEOUT 60)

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
      ${CMAKE_CURRENT_SOURCE_DIR}/support/png_image.cpp)
    target_include_directories(marionette_app_tests PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(marionette_app_tests PRIVATE marionette_app_lib GTest::gtest GTest::gmock
      GTest::gtest_main nlohmann_json::nlohmann_json)
    target_compile_options(marionette_app_tests PRIVATE ${MARIONETTE_WARNINGS})
    target_compile_definitions(marionette_app_tests PRIVATE
      MARIONETTE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
      MARIONETTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      MARIONETTE_EXECUTABLE="$<TARGET_FILE:marionette>")
    add_dependencies(marionette_app_tests marionette)
    gtest_discover_tests(marionette_app_tests DISCOVERY_TIMEOUT 60)
  endif()
endif()
