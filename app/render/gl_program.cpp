#include "app/render/gl_program.h"

#include <algorithm>
#include <string>

#include "shaders/shader_sources.h"

namespace marionette::render {
namespace {

std::string InfoLog(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program) {
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  } else {
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  }
  std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
  if (is_program) {
    glGetProgramInfoLog(object, length, nullptr, log.data());
  } else {
    glGetShaderInfoLog(object, length, nullptr, log.data());
  }
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  for (char& c : log) c = c == '\n' ? ' ' : c;  // one line
  return log;
}

Result<GLuint> Compile(GLenum stage, std::string_view file, std::string_view defines) {
  const std::string_view body = shaders::ShaderSource(file);
  if (body.empty()) return Error{std::string(file) + ": no such embedded shader"};
  const std::string source = "#version 330 core\n" + std::string(defines) +
                             std::string(shaders::ShaderSource("skin_abi.glsl")) + "#line 1\n" +
                             std::string(body);
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = InfoLog(shader, false);
    glDeleteShader(shader);
    return Error{std::string(file) + ": compile error: " + log};
  }
  return shader;
}

}  // namespace

GlProgram& GlProgram::operator=(GlProgram&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteProgram(id_);
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

GlProgram::~GlProgram() {
  if (id_ != 0) glDeleteProgram(id_);
}

Result<GlProgram> BuildProgram(std::string_view vertex_file, std::string_view fragment_file,
                               const std::vector<const char*>& feedback_varyings,
                               std::string_view defines) {
  Result<GLuint> vertex = Compile(GL_VERTEX_SHADER, vertex_file, defines);
  if (!vertex.ok()) return vertex.error();
  GLuint fragment = 0;
  if (!fragment_file.empty()) {
    Result<GLuint> compiled = Compile(GL_FRAGMENT_SHADER, fragment_file, defines);
    if (!compiled.ok()) {
      glDeleteShader(*vertex);
      return compiled.error();
    }
    fragment = *compiled;
  }
  GlProgram program(glCreateProgram());
  glAttachShader(program.id(), *vertex);
  if (fragment != 0) glAttachShader(program.id(), fragment);
  if (!feedback_varyings.empty()) {
    glTransformFeedbackVaryings(program.id(), static_cast<GLsizei>(feedback_varyings.size()),
                                feedback_varyings.data(), GL_INTERLEAVED_ATTRIBS);
  }
  glLinkProgram(program.id());
  glDeleteShader(*vertex);
  if (fragment != 0) glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    return Error{std::string(vertex_file) + " + " +
                 std::string(fragment_file.empty() ? "(no fragment shader)" : fragment_file) +
                 ": link error: " + InfoLog(program.id(), true)};
  }
  return program;
}

}  // namespace marionette::render
