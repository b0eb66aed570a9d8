// Draws one frame of the 3D view: the ground grid, the GPU-skinned mesh (shaded plain or with its
// materials' base colours and textures, wireframe or a bone's weight heat map), onion-skin ghosts,
// bones, IK handles, a motion trail and gizmo lines (the rotation rings). The same renderer serves
// the editor's viewport and `marionette render`. Needs a current OpenGL 3.3 core context; all
// positions are posed space (metres).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "app/render/colored_geometry.h"
#include "app/render/gl_program.h"
#include "app/render/grid_image.h"
#include "app/render/material_textures.h"
#include "app/render/screen_rect.h"
#include "app/render/skinned_mesh_gpu.h"
#include "core/base/affine_f.h"
#include "core/base/result.h"
#include "core/rig/rig.h"
#include "core/skinning/packed_skin.h"

namespace marionette::render {

struct SceneCamera {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();        // posed space -> camera space
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();  // camera space -> clip space
  Vec3 eye = Vec3::Zero();                                   // camera position, posed space
};

struct BoneDrawing {
  Affine frame = Affine::Identity();  // the bone's canonical frame posed: T_i · rest_T_i
  double length = 0;                  // metres
  Color color{0.6F, 0.6F, 0.6F, 1.0F};
};

struct PointDrawing {
  Vec3 position = Vec3::Zero();
  double size = 0.02;  // half-size of the diamond, metres
  Color color{1.0F, 0.8F, 0.1F, 1.0F};
};

// A polyline drawn as a flat ribbon of constant width turned towards the eye (lines of any width,
// which OpenGL 3.3 core does not guarantee).
struct StripDrawing {
  std::vector<Vec3> points;  // posed space, in order
  bool closed = false;       // also joins the last point to the first
  double width = 0.004;      // metres
  Color color{1.0F, 1.0F, 1.0F, 1.0F};
};

struct Ghost {
  AffineList transforms;  // #bones, a pose of the mesh drawn translucent
  Color color{0.4F, 0.6F, 1.0F, 0.25F};
};

struct SceneFrame {
  SceneCamera camera;
  int x = 0, y = 0;           // lower-left corner of the drawn area in the framebuffer, pixels
  int width = 0, height = 0;  // size of the drawn area, framebuffer pixels
  AffineList transforms;      // #bones: the pose of the mesh (empty: rest)
  bool grid = true;
  // The grid from an image kept while the camera stays still (GridImage: under everything, for
  // single-sampled targets such as the editor's window); false draws its lines in the depth test.
  bool grid_image = false;
  bool mesh = true;
  bool wireframe = false;  // wires over the shaded mesh
  int heat_bone = -1;      // ≥ 0: colour the mesh by this bone's weight
  // The materials' base colours and textures (false: every triangle in mesh_color, plain).
  bool textured = true;
  // How the mesh, its heat map and its ghosts follow the bones.
  skinning::SkinningMethod skinning = skinning::SkinningMethod::kLinearBlend;
  Color mesh_color{0.74F, 0.66F, 0.58F, 1.0F};
  std::vector<Ghost> ghosts;
  std::vector<BoneDrawing> bones;     // drawn in front of the mesh
  std::vector<PointDrawing> handles;  // drawn in front of everything
  std::vector<Vec3> trail;            // a polyline
  std::vector<StripDrawing> gizmo;    // drawn on top of everything, the rest included
  Color trail_color{1.0F, 0.55F, 0.1F, 1.0F};
  Color background{0.16F, 0.17F, 0.19F, 1.0F};
};

class SceneRenderer {
 public:
  // Builds the programs and uploads the rig's mesh (a rig without a mesh draws no surface).
  static Result<std::unique_ptr<SceneRenderer>> Create(const rig::Rig& rig);

  // Clears the frame's area of the bound framebuffer and draws `frame` into it; only the pixels of
  // *within (inside the area) when given, the rest left as they are.
  void Draw(const SceneFrame& frame, const PixelRect* within = nullptr);
  // The pixels of the frame's area that everything `frame` draws but the background and the grid
  // can cover (the mesh skinned on the CPU by the float kernel of the frame's method, its ghosts,
  // the bones, handles, trail and gizmo), grown by two pixels; nullopt when some of it reaches
  // behind the eye. What a partial redraw redraws when only those moved.
  std::optional<PixelRect> DrawnRect(const SceneFrame& frame);
  // The mesh's draws in flushed parts of `triangles` (SkinnedMeshGpu::set_flush_interval).
  void set_flush_interval(int triangles) {
    if (mesh_ != nullptr) mesh_->set_flush_interval(triangles);
  }
  // How many times the grid's image was drawn (SceneFrame::grid_image).
  int grid_redraws() const { return grid_image_->redraws(); }

 private:
  SceneRenderer() = default;
  // The mesh under `transforms` in `color` (or the heat map of `heat_bone`); with `materials`,
  // each triangle in its material's base colour and texture (mesh_color where it has none).
  void DrawSurface(const SceneFrame& frame, const AffineList& transforms, const Color& color,
                   int heat_bone, bool materials = false);
  // Sets u_base_color, u_textured and the bound texture for material `m` (−1 or unknown: `plain`).
  void UseMaterial(const GlProgram& surface, int m, const Color& plain) const;
  void DrawOverlays(const SceneFrame& frame);
  // The box (posed space) of the mesh under `transforms` (#bones), skinned by `method`.
  Eigen::AlignedBox3d MeshBox(const AffineList& transforms, skinning::SkinningMethod method);
  void BuildGrid();

  int bone_count_ = 0;
  GlProgram surfaces_[2];  // the mesh's program, by skinning::SkinningMethod (LBS, DQS)
  GlProgram lines_;
  std::unique_ptr<SkinnedMeshGpu> mesh_;
  std::vector<rig::Material> materials_;
  std::unique_ptr<MaterialTextures> textures_;
  std::unique_ptr<ColoredGeometry> grid_;
  std::unique_ptr<GridImage> grid_image_;
  std::unique_ptr<ColoredGeometry> overlay_;
  std::unique_ptr<ColoredGeometry> bounds_;  // DrawnRect's overlays, never drawn
  skinning::PackedSkin skin_;                // the mesh's positions and weights, for MeshBox
  AffineFList transforms_f_;                 // MeshBox's scratch
  MatX3f skinned_;
};

}  // namespace marionette::render
