# The marionette executable: CLI verbs (app/cli) and the editor window (app/ui, app/render).
# marionette_app_lib holds everything but main() so tests can link the verbs directly.
file(GLOB MARIONETTE_APP_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
add_library(marionette_app_lib STATIC ${MARIONETTE_APP_SOURCES})
target_include_directories(marionette_app_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(marionette_app_lib PUBLIC marionette_core marionette_gui_deps marionette_shaders
  CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(marionette_app_lib PRIVATE ${MARIONETTE_WARNINGS})
marionette_precompile(marionette_app_lib)
target_compile_definitions(marionette_app_lib PRIVATE
  MARIONETTE_DEFAULT_CHARACTER="${MARIONETTE_DEFAULT_CHARACTER}")

add_executable(marionette main.cpp)
target_link_libraries(marionette PRIVATE marionette_app_lib)
add_dependencies(marionette marionette_default_character)
target_compile_options(marionette PRIVATE ${MARIONETTE_WARNINGS})
