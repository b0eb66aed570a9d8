// Building GLSL programs from the embedded shaders (shaders/shader_sources.h).
#pragma once

#include <glad/gl.h>

#include <string_view>
#include <vector>

#include "core/base/result.h"

namespace marionette::render {

// An OpenGL program object, deleted with its owner. Needs a current context.
class GlProgram {
 public:
  GlProgram() = default;
  explicit GlProgram(GLuint id) : id_(id) {}
  GlProgram(GlProgram&& other) noexcept : id_(other.id_) { other.id_ = 0; }
  GlProgram& operator=(GlProgram&& other) noexcept;
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  ~GlProgram();

  GLuint id() const { return id_; }
  GLint Uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

// Compiles shaders/<vertex_file> and, unless empty, shaders/<fragment_file>, each as
// "#version 330 core" + `defines` (lines such as "#define NAME 1\n") + shaders/skin_abi.glsl +
// the file, and links them. With `feedback_varyings`, those vertex outputs are captured
// interleaved by transform feedback.
// Errors name the file and quote the driver's log ("skin.vert: compile error: 0:12(3): ...").
Result<GlProgram> BuildProgram(std::string_view vertex_file, std::string_view fragment_file,
                               const std::vector<const char*>& feedback_varyings = {},
                               std::string_view defines = "");

}  // namespace marionette::render
