# marionette_shaders: the GLSL sources of this folder embedded as strings (shader_sources.h).
set(MARIONETTE_SHADER_FILES skin_abi.glsl skin.vert surface.frag lines.vert lines.frag)
set(MARIONETTE_SHADER_PATHS "")
foreach(name ${MARIONETTE_SHADER_FILES})
  list(APPEND MARIONETTE_SHADER_PATHS ${CMAKE_CURRENT_SOURCE_DIR}/${name})
endforeach()
set(MARIONETTE_SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
string(REPLACE ";" "," MARIONETTE_SHADER_LIST "${MARIONETTE_SHADER_FILES}")
add_custom_command(
  OUTPUT ${MARIONETTE_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${MARIONETTE_SHADER_CPP} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}
          "-DFILES=${MARIONETTE_SHADER_LIST}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${MARIONETTE_SHADER_PATHS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding the GLSL shaders"
  VERBATIM)
add_library(marionette_shaders STATIC ${MARIONETTE_SHADER_CPP})
target_include_directories(marionette_shaders PUBLIC ${PROJECT_SOURCE_DIR})
