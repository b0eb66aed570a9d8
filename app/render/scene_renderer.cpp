#include "app/render/scene_renderer.h"

#include <array>
#include <cmath>

#include "core/base/affine_f.h"
#include "core/skinning/dual_quaternion_skinning_f.h"
#include "core/skinning/linear_blend_skinning_f.h"
#include "core/skinning/shader_abi.h"

namespace marionette::render {
namespace {

Eigen::Matrix4f ToFloat(const Eigen::Matrix4d& m) { return m.cast<float>(); }

void SetViewProjection(const GlProgram& program, const SceneCamera& camera) {
  const Eigen::Matrix4f vp = ToFloat(camera.projection * camera.view);
  glUniformMatrix4fv(program.Uniform("u_view_projection"), 1, GL_FALSE, vp.data());
}

// A diamond (octahedron) of half-size s at p, shaded by facing the eye.
void AddDiamond(ColoredGeometry* g, const Vec3& p, double s, const Color& color, const Vec3& eye) {
  const std::array<Vec3, 6> v = {p + Vec3(s, 0, 0), p - Vec3(s, 0, 0), p + Vec3(0, s, 0),
                                 p - Vec3(0, s, 0), p + Vec3(0, 0, s), p - Vec3(0, 0, s)};
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                           {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (const auto& f : faces) {
    const Vec3 n = (v[f[1]] - v[f[0]]).cross(v[f[2]] - v[f[0]]).normalized();
    const float shade = 0.55F + 0.45F * static_cast<float>(std::abs(n.dot((eye - p).normalized())));
    Color c = color;
    c.head<3>() *= shade;
    g->AddTriangle(v[f[0]], v[f[1]], v[f[2]], c);
  }
}

// Blender's octahedral bone: tail and tip joined through a square waist at 10% of the length.
void AddBone(ColoredGeometry* g, const BoneDrawing& bone, const Vec3& eye) {
  const double l = bone.length, s = 0.08 * l;
  const Vec3 tail = bone.frame * Vec3::Zero(), tip = bone.frame * Vec3(l, 0, 0);
  const std::array<Vec3, 4> waist = {
      bone.frame * Vec3(0.1 * l, s, 0), bone.frame * Vec3(0.1 * l, 0, s),
      bone.frame * Vec3(0.1 * l, -s, 0), bone.frame * Vec3(0.1 * l, 0, -s)};
  const Vec3 to_eye = (eye - tail).normalized();
  for (int i = 0; i < 4; ++i) {
    const Vec3& a = waist[static_cast<size_t>(i)];
    const Vec3& b = waist[static_cast<size_t>((i + 1) % 4)];
    for (const Vec3& apex : {tail, tip}) {
      const Vec3 n = (a - apex).cross(b - apex).normalized();
      const float shade = 0.5F + 0.5F * static_cast<float>(std::abs(n.dot(to_eye)));
      Color c = bone.color;
      c.head<3>() *= shade;
      g->AddTriangle(apex, a, b, c);
    }
    const Color edge(0.05F, 0.05F, 0.05F, 1.0F);
    g->AddLine(tail, a, edge);
    g->AddLine(a, tip, edge);
    g->AddLine(a, b, edge);
  }
}

// A ribbon along the strip's segments, each a quad of the strip's width facing the eye.
void AddStrip(ColoredGeometry* g, const StripDrawing& strip, const Vec3& eye) {
  const size_t n = strip.points.size();
  const size_t segments = strip.closed && n > 2 ? n : (n > 0 ? n - 1 : 0);
  for (size_t i = 0; i < segments; ++i) {
    const Vec3& a = strip.points[i];
    const Vec3& b = strip.points[(i + 1) % n];
    const Vec3 side = (b - a).cross(eye - a);
    if (side.squaredNorm() == 0) continue;
    const Vec3 half = 0.5 * strip.width * side.normalized();
    g->AddTriangle(a - half, a + half, b + half, strip.color);
    g->AddTriangle(a - half, b + half, b - half, strip.color);
  }
}

// The trail, the bones and the handles of `frame`.
void AddOverlays(const SceneFrame& frame, ColoredGeometry* g) {
  for (size_t i = 1; i < frame.trail.size(); ++i) {
    g->AddLine(frame.trail[i - 1], frame.trail[i], frame.trail_color);
  }
  for (const BoneDrawing& bone : frame.bones) AddBone(g, bone, frame.camera.eye);
  for (const PointDrawing& handle : frame.handles) {
    AddDiamond(g, handle.position, handle.size, handle.color, frame.camera.eye);
  }
}

void AddGizmo(const SceneFrame& frame, ColoredGeometry* g) {
  for (const StripDrawing& strip : frame.gizmo) AddStrip(g, strip, frame.camera.eye);
}

}  // namespace

Result<std::unique_ptr<SceneRenderer>> SceneRenderer::Create(const rig::Rig& rig) {
  std::unique_ptr<SceneRenderer> renderer(new SceneRenderer());
  for (const skinning::SkinningMethod method :
       {skinning::SkinningMethod::kLinearBlend, skinning::SkinningMethod::kDualQuaternion}) {
    Result<GlProgram> surface =
        BuildProgram("skin.vert", "surface.frag", {}, SkinnedMeshGpu::ProgramDefines(method));
    if (!surface.ok()) return surface.error();
    renderer->surfaces_[static_cast<size_t>(method)] = std::move(surface).value();
  }
  Result<GlProgram> lines = BuildProgram("lines.vert", "lines.frag");
  if (!lines.ok()) return lines.error();
  renderer->lines_ = std::move(lines).value();
  renderer->bone_count_ = rig.skeleton.size();
  if (rig.has_mesh()) {
    renderer->mesh_ = std::make_unique<SkinnedMeshGpu>(rig.mesh, rig.weights, rig.skeleton.size());
    renderer->materials_ = rig.materials;
    renderer->textures_ = std::make_unique<MaterialTextures>(rig.textures);
    renderer->skin_ = skinning::PackSkin(rig.mesh.vertices, MatX3d(0, 3), rig.weights);
  }
  renderer->grid_ = std::make_unique<ColoredGeometry>();
  renderer->grid_image_ = std::make_unique<GridImage>();
  renderer->overlay_ = std::make_unique<ColoredGeometry>();
  renderer->bounds_ = std::make_unique<ColoredGeometry>();
  renderer->BuildGrid();
  return renderer;
}

void SceneRenderer::BuildGrid() {
  // y = 0, ±5 m: lines every 0.1 m, brighter every metre, the x axis red and the z axis blue.
  for (int i = -50; i <= 50; ++i) {
    const double u = 0.1 * i;
    const float level = i % 10 == 0 ? 0.42F : 0.27F;
    const Color grey(level, level, level, 1.0F);
    grid_->AddLine(Vec3(u, 0, -5), Vec3(u, 0, 5), i == 0 ? Color(0.2F, 0.3F, 0.8F, 1.0F) : grey);
    grid_->AddLine(Vec3(-5, 0, u), Vec3(5, 0, u), i == 0 ? Color(0.8F, 0.2F, 0.2F, 1.0F) : grey);
  }
}

void SceneRenderer::Draw(const SceneFrame& frame, const PixelRect* within) {
  const PixelRect area{frame.x, frame.y, frame.width, frame.height};
  const PixelRect drawn = within != nullptr ? Intersection(*within, area) : area;
  if (drawn.empty()) return;
  if (frame.grid && frame.grid_image) {
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    grid_image_->Draw(lines_, *grid_, ToFloat(frame.camera.projection * frame.camera.view),
                      frame.background, static_cast<GLuint>(target), frame.x, frame.y, frame.width,
                      frame.height, drawn.x, drawn.y, drawn.width, drawn.height);
    glClear(GL_DEPTH_BUFFER_BIT);
  } else {
    glViewport(frame.x, frame.y, frame.width, frame.height);
    glScissor(drawn.x, drawn.y, drawn.width, drawn.height);
    glEnable(GL_SCISSOR_TEST);  // clears stay inside the frame's area
    glClearColor(frame.background[0], frame.background[1], frame.background[2], 1.0F);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  if (frame.grid && !frame.grid_image) {
    glUseProgram(lines_.id());
    SetViewProjection(lines_, frame.camera);
    grid_->Draw();
  }
  if (frame.mesh && mesh_ != nullptr) {
    const AffineList rest(static_cast<size_t>(bone_count_), Affine::Identity());
    const AffineList& pose = frame.transforms.empty() ? rest : frame.transforms;
    DrawSurface(frame, pose, frame.mesh_color, frame.heat_bone,
                frame.textured && frame.heat_bone < 0 && !materials_.empty());
    if (frame.wireframe) {
      glEnable(GL_POLYGON_OFFSET_LINE);
      glPolygonOffset(-1.0F, -1.0F);
      glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      DrawSurface(frame, pose, Color(0.05F, 0.05F, 0.08F, 0.35F), -1);
      glDisable(GL_BLEND);
      glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
      glDisable(GL_POLYGON_OFFSET_LINE);
    }
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (const Ghost& ghost : frame.ghosts) DrawSurface(frame, ghost.transforms, ghost.color, -1);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  DrawOverlays(frame);
  glUseProgram(0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
}

void SceneRenderer::DrawSurface(const SceneFrame& frame, const AffineList& transforms,
                                const Color& color, int heat_bone, bool materials) {
  const GlProgram& surface = surfaces_[static_cast<size_t>(frame.skinning)];
  glUseProgram(surface.id());
  SetViewProjection(surface, frame.camera);
  mesh_->SetUniforms(surface.id());
  glUniform1i(surface.Uniform("u_heat_bone"), heat_bone);
  glUniform3f(surface.Uniform("u_eye"), static_cast<float>(frame.camera.eye.x()),
              static_cast<float>(frame.camera.eye.y()), static_cast<float>(frame.camera.eye.z()));
  glUniform3f(surface.Uniform("u_base_color"), color[0], color[1], color[2]);
  glUniform1f(surface.Uniform("u_alpha"), color[3]);
  glUniform1i(surface.Uniform("u_base_color_texture"), skinning::shader_abi::kBaseColorTextureUnit);
  glUniform1i(surface.Uniform("u_textured"), 0);
  mesh_->SetBoneTransforms(transforms);
  mesh_->Bind();
  if (!materials) {
    mesh_->DrawTriangles();
  } else {
    // One pointer captured: std::function keeps it without allocating, draw after draw.
    const struct {
      const SceneRenderer* renderer;
      const GlProgram* surface;
      const Color* plain;
    } use{this, &surface, &color};
    mesh_->DrawTriangles([&use](int m) { use.renderer->UseMaterial(*use.surface, m, *use.plain); });
    glActiveTexture(GL_TEXTURE0 + skinning::shader_abi::kBaseColorTextureUnit);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
  }
  glBindVertexArray(0);
}

void SceneRenderer::UseMaterial(const GlProgram& surface, int m, const Color& plain) const {
  const bool known = m >= 0 && static_cast<size_t>(m) < materials_.size();
  const Eigen::Vector4d base = known ? materials_[static_cast<size_t>(m)].base_color
                                     : Eigen::Vector4d(plain[0], plain[1], plain[2], 1.0);
  glUniform3f(surface.Uniform("u_base_color"), static_cast<float>(base[0]),
              static_cast<float>(base[1]), static_cast<float>(base[2]));
  const GLuint texture = known ? textures_->texture(materials_[static_cast<size_t>(m)].texture) : 0;
  glUniform1i(surface.Uniform("u_textured"), texture != 0 ? 1 : 0);
  glActiveTexture(GL_TEXTURE0 + skinning::shader_abi::kBaseColorTextureUnit);
  glBindTexture(GL_TEXTURE_2D, texture);
  glActiveTexture(GL_TEXTURE0);
}

void SceneRenderer::DrawOverlays(const SceneFrame& frame) {
  overlay_->Clear();
  AddOverlays(frame, overlay_.get());
  glUseProgram(lines_.id());
  SetViewProjection(lines_, frame.camera);
  if (!overlay_->empty()) {
    glClear(GL_DEPTH_BUFFER_BIT);  // bones, handles and the trail show through the mesh
    overlay_->Draw();
  }
  if (frame.gizmo.empty()) return;
  overlay_->Clear();
  AddGizmo(frame, overlay_.get());
  glClear(GL_DEPTH_BUFFER_BIT);  // and the gizmo through all of them
  overlay_->Draw();
}

Eigen::AlignedBox3d SceneRenderer::MeshBox(const AffineList& transforms,
                                           skinning::SkinningMethod method) {
  ToAffineF(transforms, &transforms_f_);
  if (method == skinning::SkinningMethod::kDualQuaternion) {
    skinning::DualQuaternionSkinningF(skin_, transforms_f_, &skinned_, nullptr);
  } else {
    skinning::LinearBlendSkinningF(skin_, transforms_f_, &skinned_, nullptr);
  }
  Eigen::AlignedBox3d box;
  if (skinned_.rows() == 0) return box;
  box.extend(skinned_.colwise().minCoeff().transpose().cast<double>());
  box.extend(skinned_.colwise().maxCoeff().transpose().cast<double>());
  return box;
}

std::optional<PixelRect> SceneRenderer::DrawnRect(const SceneFrame& frame) {
  Eigen::AlignedBox3d box;
  if (frame.mesh && mesh_ != nullptr) {
    const AffineList rest(static_cast<size_t>(bone_count_), Affine::Identity());
    box.extend(MeshBox(frame.transforms.empty() ? rest : frame.transforms, frame.skinning));
    for (const Ghost& ghost : frame.ghosts) box.extend(MeshBox(ghost.transforms, frame.skinning));
  }
  bounds_->Clear();
  AddOverlays(frame, bounds_.get());
  AddGizmo(frame, bounds_.get());
  box.extend(bounds_->Bounds());
  return ProjectBox(box, frame.camera.projection * frame.camera.view,
                    PixelRect{frame.x, frame.y, frame.width, frame.height}, 2);
}

}  // namespace marionette::render
