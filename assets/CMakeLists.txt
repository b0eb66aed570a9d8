# The default character: generated at build time by the project's own code (no file is committed).
add_executable(marionette_make_character make_default_character.cpp)
target_link_libraries(marionette_make_character PRIVATE marionette_core)
target_compile_options(marionette_make_character PRIVATE ${MARIONETTE_WARNINGS})

set(MARIONETTE_DEFAULT_CHARACTER_DIR ${CMAKE_BINARY_DIR}/assets/default_character)
set(MARIONETTE_DEFAULT_CHARACTER ${MARIONETTE_DEFAULT_CHARACTER_DIR}/wave.keys.json
  CACHE INTERNAL "The default character's keyframe file")
add_custom_command(
  OUTPUT ${MARIONETTE_DEFAULT_CHARACTER}
         ${MARIONETTE_DEFAULT_CHARACTER_DIR}/default_character.json
         ${MARIONETTE_DEFAULT_CHARACTER_DIR}/default_character.ply
         ${MARIONETTE_DEFAULT_CHARACTER_DIR}/default_character.dmat
  COMMAND marionette_make_character ${MARIONETTE_DEFAULT_CHARACTER_DIR}
  DEPENDS marionette_make_character
  COMMENT "Generating the default character")
add_custom_target(marionette_default_character ALL DEPENDS ${MARIONETTE_DEFAULT_CHARACTER})
