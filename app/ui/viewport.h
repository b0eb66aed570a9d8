// The 3D view: the orbit camera, the GPU-drawn scene, and the mouse tools (app/tools) that pose the
// character (bone picking, rotation by trackball, rotation rings and the R key, IK handle
// dragging), all through the edit::Editor (one undo step per drag or rotate). Mouse and keys
// (Blender-like; Maya's Alt combinations too):
//   left click        select the bone under the mouse (Shift: add/remove), or nothing
//   left drag         on a rotation ring of the active bone: rotate it about that local axis;
//                     on an IK handle: move its target in the view plane at its depth (IK);
//                     on the active bone: rotate it with a trackball about its joint
//   R                 rotate the active bone about the view axis following the mouse; then R
//                     trackball, X/Y/Z world axis (twice: local), typed degrees, Enter or click
//                     confirm (rotate_tool.h)
//   G                 move the active bone (one with a translation track) in the view plane;
//                     X/Y/Z world axis, Enter or click confirm (grab_tool.h)
//   middle drag / Alt+left drag         orbit      Shift+middle / Alt+middle / Alt+Shift+left  pan
//   wheel                               zoom       Esc or right click during a drag          cancel
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "app/render/scene_renderer.h"
#include "app/tools/bone_drag_tool.h"
#include "app/tools/camera_tool.h"
#include "app/tools/grab_tool.h"
#include "app/tools/ik_drag_tool.h"
#include "app/tools/rotate_tool.h"
#include "core/base/result.h"
#include "core/edit/editor.h"
#include "core/ik/ik_result.h"
#include "core/view/motion_trail.h"
#include "core/view/onion_skin.h"
#include "core/view/orbit_camera.h"

namespace marionette::app {

struct ViewOptions {
  bool wireframe = false;
  bool textures = true;      // the materials' colours and textures (false: plain shading)
  bool heat_map = false;     // the active bone's weights
  bool onion_skin = false;   // ghosts at the previous and next keys
  bool motion_trail = true;  // the active bone's tip over the range
  bool bones = true;
  bool grid = true;
  bool graph_editor = false;  // the timeline shows the graph editor instead of the dope sheet
};

// Where an IK handle is drawn, for tests that drive the window with real input.
struct HandleOnScreen {
  int bone = -1;
  double x = 0, y = 0;  // window pixels, top-left origin
  bool visible = false;
};

class Viewport {
 public:
  static Result<std::unique_ptr<Viewport>> Create(const rig::Rig& rig);

  // Reads the mouse over the area (window pixels: top-left `pos`, `size`) and runs the tools.
  // Call every frame between ImGui::NewFrame and ImGui::Render.
  void HandleInput(edit::Editor& editor, double pos_x, double pos_y, double width, double height);
  // Where the viewport is (window pixels), every frame, even while a modal takes the input.
  void Place(double pos_x, double pos_y, double width, double height);
  // The scene to draw into the area of the default framebuffer this frame; `framebuffer_scale`
  // is framebuffer pixels per window pixel.
  render::SceneFrame Scene(const edit::Editor& editor, const ViewOptions& options,
                           double framebuffer_scale, int framebuffer_height);
  // Draws a scene made by Scene(); only the pixels of *within when given (SceneRenderer::Draw).
  void Draw(const render::SceneFrame& scene, const render::PixelRect* within = nullptr);
  // The pixels that the scene's mesh, ghosts, bones, handles, trail and gizmo can cover
  // (SceneRenderer::DrawnRect).
  std::optional<render::PixelRect> DrawnRect(const render::SceneFrame& scene) {
    return renderer_->DrawnRect(scene);
  }
  // Different for every viewport made (a new one uploads another mesh).
  uint64_t id() const { return id_; }

  // Looks at the selected bones (all of the character when none is selected).
  void FrameSelection(const edit::Editor& editor);
  std::vector<HandleOnScreen> HandlesOnScreen(const edit::Editor& editor) const;
  // The middle of each bone (#bones, in skeleton order), where a click selects it.
  std::vector<HandleOnScreen> BoneMiddlesOnScreen(const edit::Editor& editor) const;
  // The active bone's joint (its posed tail; bone −1 when none is active), and its rotation
  // rings with a point of each to grab in window pixels (none while they are hidden).
  HandleOnScreen ActiveJointOnScreen(const edit::Editor& editor) const;
  std::vector<RingOnScreen> RingsOnScreen(const edit::Editor& editor) const;
  // The R-key rotate or ring drag, while it runs (its Hint is shown at the top of the view).
  const RotateTool& rotate_tool() const { return rotate_; }
  // Whether the keyboard belongs to the view (a rotate runs): no global shortcuts meanwhile.
  bool TakesKeyboard() const { return rotate_.active() || grab_.active(); }
  const GrabTool& grab_tool() const { return grab_; }

  // The last IK solve of the current IK drag, or of the last committed one (the status bar keeps
  // showing it); nothing before the first IK drag or after a cancelled one.
  const std::optional<ik::IkResult>& last_ik() const { return last_ik_; }
  // Bones whose transform in the last drawn pose has scale or shear (their vertices are skinned
  // by LBS under DQS).
  int nonrigid_bones() const { return nonrigid_bones_; }
  view::OrbitCamera& camera() { return camera_; }

 private:
  enum class Tool { kNone, kCamera, kBone, kIkDrag };  // the mouse tool held down (app/tools)
  Viewport() = default;
  void BeginLeftPress(edit::Editor& editor, double x, double y, bool shift);
  // The held tool's share of HandleInput: cancel, release or move.
  void ContinueTool(edit::Editor& editor, double x, double y);
  void EndTool(edit::Editor& editor);
  // The rotate tool's share of HandleInput: runs it, or starts it on R; true when it took the
  // frame's input.
  bool HandleRotateTool(edit::Editor& editor, double x, double y, bool inside);
  bool HandleGrabTool(edit::Editor& editor, double x, double y, bool inside);
  // A note at the view's top-left corner, over a dark box: `text` in `color`, and `below` (when
  // not empty) on a second line in grey.
  void DrawViewNote(const std::string& text, unsigned color, const std::string& below = "") const;
  void DrawRotateHint(const edit::Editor& editor) const;
  RotateView RotateArea() const { return {&camera_, width_, height_}; }
  HandleOnScreen OnScreen(int bone, const Vec3& world) const;
  void AddHandles(const edit::Editor& editor, const std::vector<Vec3>& tips,
                  render::SceneFrame* frame) const;
  // The onion skin's ghosts (cached in onion_skin_), coloured: earlier warm, later cool.
  std::vector<render::Ghost> Ghosts(const edit::Document& document, double playhead);

  view::OrbitCamera camera_;
  std::unique_ptr<render::SceneRenderer> renderer_;
  uint64_t id_ = 0;
  double x_ = 0, y_ = 0, width_ = 1, height_ = 1;  // the area, window pixels
  Tool tool_ = Tool::kNone;
  double last_x_ = 0, last_y_ = 0;  // the mouse last frame, viewport pixels
  CameraTool camera_tool_;
  BoneDragTool bone_tool_;
  IkDragTool ik_tool_;
  RotateTool rotate_;
  GrabTool grab_;
  double refusal_until_ = 0;  // ImGui time until which the grab tool's refusal is shown
  std::optional<ik::IkResult> last_ik_;
  int nonrigid_bones_ = 0;

  view::MotionTrail motion_trail_;  // cached per document revision
  view::OnionSkin onion_skin_;
};

}  // namespace marionette::app
