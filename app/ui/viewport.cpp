#include "app/ui/viewport.h"

#include <GLFW/glfw3.h>
#include <glad/gl.h>
#include <imgui.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>

#include "app/render/bone_drawings.h"
#include "app/render/software_renderer.h"
#include "app/tools/pick_tool.h"
#include "app/ui/key_queue.h"
#include "core/kinematics/transformed_tips.h"
#include "core/skinning/dual_quaternion.h"

namespace marionette::app {
namespace {

constexpr double kHandleSizePixels = 7;
// The mesh's flushed parts on a software rasteriser (SkinnedMeshGpu::set_flush_interval): the
// fastest of the sizes measured (docs/PERFORMANCE.md).
constexpr int kSoftwareFlushTriangles = 6144;

// The mesh's flushed part in triangles: kSoftwareFlushTriangles on a software rasteriser, else 0
// (one draw); MARIONETTE_FLUSH_TRIANGLES=N sets it (0: one draw).
int FlushTriangles() {
  if (const char* set = std::getenv("MARIONETTE_FLUSH_TRIANGLES"))
    return std::max(0, std::atoi(set));
  const bool software =
      render::IsSoftwareRenderer(reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  return software ? kSoftwareFlushTriangles : 0;
}
const render::Color kFreeHandle{1.0F, 0.85F, 0.15F, 1.0F};
const render::Color kPinnedHandle{0.95F, 0.25F, 0.2F, 1.0F};
const render::Color kDraggedHandle{1.0F, 1.0F, 1.0F, 1.0F};

// The part [t0, t1] (pixels from a) of the segment from a to b, `length` long, inside `box`; false
// when none is (Liang and Barsky's clipping).
bool ClipToBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double length,
               const Eigen::AlignedBox2d& box, double* t0, double* t1) {
  *t0 = 0;
  *t1 = length;
  const Eigen::Vector2d d = (b - a) / length;  // unit direction
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0) {
      if (a[axis] < box.min()[axis] || a[axis] > box.max()[axis]) return false;
      continue;
    }
    double enter = (box.min()[axis] - a[axis]) / d[axis];
    double leave = (box.max()[axis] - a[axis]) / d[axis];
    if (enter > leave) std::swap(enter, leave);
    *t0 = std::max(*t0, enter);
    *t1 = std::min(*t1, leave);
  }
  return *t0 < *t1;
}

// Dashes of 5 px every 10 px from a to b (window pixels), only within `view` (the dashes stay where
// they would be on the whole line).
void DrawDashedLine(ImDrawList* draw, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    const Eigen::AlignedBox2d& view) {
  const double length = (b - a).norm();
  // t += 10 stops advancing past 2^53 (a far-off or non-finite end): nothing to dash.
  if (!(length > 0 && length < 1e9)) return;
  double t0 = 0, t1 = 0;
  if (!ClipToBox(a, b, length, view, &t0, &t1)) return;
  auto at = [&](double t) {
    const Eigen::Vector2d p = a + (b - a) * (std::min(t, length) / length);
    return ImVec2(static_cast<float>(p.x()), static_cast<float>(p.y()));
  };
  // Light on dark: seen on the mesh and the background.
  for (double t = 10 * std::floor(t0 / 10); t < t1; t += 10) {
    draw->AddLine(at(t), at(t + 5), IM_COL32(15, 15, 15, 200), 3.5F);
    draw->AddLine(at(t), at(t + 5), IM_COL32(235, 235, 235, 255), 1.5F);
  }
}

// The mouse at (x, y) this frame, as the modal tools read it.
RotateInput MouseInput(double x, double y) {
  RotateInput input;
  input.x = x;
  input.y = y;
  input.left_clicked = ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  input.right_clicked = ImGui::IsMouseClicked(ImGuiMouseButton_Right);
  input.left_down = ImGui::IsMouseDown(ImGuiMouseButton_Left);
  return input;
}

// The first press of `key` without modifiers (not a repeat) in `keys`, or keys.end().
std::vector<KeyPress>::const_iterator PlainPress(const std::vector<KeyPress>& keys, int key) {
  return std::find_if(keys.begin(), keys.end(), [key](const KeyPress& k) {
    return k.key == key && !k.ctrl && !k.shift && !k.alt && !k.repeat;
  });
}

// The input of a modal tool that `start` (a press in `keys`) begins: the keys typed after it in
// the same frame go to the tool, and the press's own clicks do not.
void StartingInput(const std::vector<KeyPress>& keys, std::vector<KeyPress>::const_iterator start,
                   RotateInput* input) {
  input->keys.assign(start + 1, keys.end());
  input->left_clicked = input->right_clicked = false;
}

}  // namespace

Result<std::unique_ptr<Viewport>> Viewport::Create(const rig::Rig& rig) {
  std::unique_ptr<Viewport> viewport(new Viewport());
  Result<std::unique_ptr<render::SceneRenderer>> renderer = render::SceneRenderer::Create(rig);
  if (!renderer.ok()) return renderer.error();
  viewport->renderer_ = std::move(renderer).value();
  viewport->renderer_->set_flush_interval(FlushTriangles());
  viewport->camera_.SetAngles(20, 10);
  static std::atomic<uint64_t> made{0};
  viewport->id_ = ++made;
  return viewport;
}

void Viewport::Place(double pos_x, double pos_y, double width, double height) {
  x_ = pos_x;
  y_ = pos_y;
  width_ = std::max(width, 1.0);
  height_ = std::max(height, 1.0);
}

void Viewport::HandleInput(edit::Editor& editor, double pos_x, double pos_y, double width,
                           double height) {
  Place(pos_x, pos_y, width, height);
  const ImGuiIO& io = ImGui::GetIO();
  const double mx = io.MousePos.x - x_, my = io.MousePos.y - y_;
  const bool inside = mx >= 0 && my >= 0 && mx < width_ && my < height_;
  if (HandleGrabTool(editor, mx, my, inside && !io.WantCaptureMouse)) return;
  if (HandleRotateTool(editor, mx, my, inside && !io.WantCaptureMouse)) return;
  if (tool_ != Tool::kNone) {
    ContinueTool(editor, mx, my);
    return;
  }
  if (!inside || io.WantCaptureMouse) return;
  if (io.MouseWheel != 0) camera_.Zoom(io.MouseWheel);
  last_x_ = mx;
  last_y_ = my;
  const MousePress press{ImGui::IsMouseClicked(ImGuiMouseButton_Left),
                         ImGui::IsMouseClicked(ImGuiMouseButton_Middle), io.KeyShift, io.KeyAlt};
  if (camera_tool_.Begin(press)) {
    tool_ = Tool::kCamera;
  } else if (press.left) {
    BeginLeftPress(editor, mx, my, io.KeyShift);
  }
}

void Viewport::ContinueTool(edit::Editor& editor, double x, double y) {
  const bool cancel = DragCancelPressed();
  const bool held = tool_ == Tool::kBone     ? bone_tool_.Hold(editor, cancel)
                    : tool_ == Tool::kIkDrag ? ik_tool_.Hold(editor, cancel)
                                             : !cancel;
  if (!held) {
    EndTool(editor);
    last_ik_.reset();
    return;
  }
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
    EndTool(editor);
    return;
  }
  if (tool_ == Tool::kCamera) camera_tool_.Drag(&camera_, x - last_x_, y - last_y_, height_);
  if (tool_ == Tool::kBone) bone_tool_.Update(editor, camera_, x, y, width_, height_);
  if (tool_ == Tool::kIkDrag) {
    if (std::optional<ik::IkResult> ik = ik_tool_.Update(editor, camera_, x, y, width_, height_)) {
      last_ik_ = std::move(ik);
    }
  }
  last_x_ = x;
  last_y_ = y;
}

void Viewport::EndTool(edit::Editor& editor) {
  camera_tool_.End();
  bone_tool_.End(editor);
  ik_tool_.End(editor);
  tool_ = Tool::kNone;
}

bool Viewport::HandleGrabTool(edit::Editor& editor, double x, double y, bool inside) {
  RotateInput input = MouseInput(x, y);
  const std::vector<KeyPress>& keys = PressesThisFrame();
  if (!grab_.active()) {
    if (!grab_.refusal().empty() && ImGui::GetTime() < refusal_until_ && !rotate_.active()) {
      DrawViewNote(grab_.refusal(), IM_COL32(255, 217, 0, 255));
    }
    const auto g = PlainPress(keys, GLFW_KEY_G);  // G over the view
    if (tool_ != Tool::kNone || rotate_.active() || !inside || ImGui::GetIO().WantTextInput ||
        g == keys.end()) {
      return false;
    }
    if (!grab_.Begin(editor, x, y)) {
      refusal_until_ = ImGui::GetTime() + 3.0;
      return false;
    }
    StartingInput(keys, g, &input);
  } else {
    input.keys = keys;
  }
  grab_.Update(editor, RotateArea(), input);
  if (grab_.active()) DrawViewNote(grab_.Hint(editor), IM_COL32(235, 235, 235, 255));
  return true;
}

void Viewport::DrawViewNote(const std::string& text, unsigned color,
                            const std::string& below) const {
  const ImVec2 at(static_cast<float>(x_ + 10), static_cast<float>(y_ + 10));
  const float line = ImGui::GetTextLineHeightWithSpacing();
  const ImVec2 size = below.empty() ? ImGui::CalcTextSize(text.c_str())
                                    : ImVec2(std::max(ImGui::CalcTextSize(text.c_str()).x,
                                                      ImGui::CalcTextSize(below.c_str()).x),
                                             2 * line);
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  draw->AddRectFilled(ImVec2(at.x - 6, at.y - 4), ImVec2(at.x + size.x + 6, at.y + size.y + 4),
                      IM_COL32(20, 20, 24, 210), 3.0F);
  draw->AddText(at, color, text.c_str());
  if (!below.empty())
    draw->AddText(ImVec2(at.x, at.y + line), IM_COL32(170, 170, 170, 255), below.c_str());
}

bool Viewport::HandleRotateTool(edit::Editor& editor, double x, double y, bool inside) {
  RotateInput input = MouseInput(x, y);
  const std::vector<KeyPress>& keys = PressesThisFrame();
  if (!rotate_.active()) {
    const auto r = PlainPress(keys, GLFW_KEY_R);  // R over the view
    if (tool_ != Tool::kNone || !inside || ImGui::GetIO().WantTextInput || r == keys.end() ||
        !rotate_.BeginModal(editor, x, y)) {
      return false;
    }
    StartingInput(keys, r, &input);
  } else {
    input.keys = keys;
  }
  rotate_.Update(editor, RotateArea(), input);
  DrawRotateHint(editor);
  return true;
}

void Viewport::DrawRotateHint(const edit::Editor& editor) const {
  if (!rotate_.active()) return;
  // One line when it fits the view, else the key help on a second line.
  const std::string status = rotate_.Status(editor), help = "(" + rotate_.KeyHelp() + ")";
  const std::string hint = rotate_.Hint(editor);
  const bool one_line = ImGui::CalcTextSize(hint.c_str()).x + 20 <= width_;
  const ImU32 color =
      rotate_.at_limit() ? IM_COL32(255, 217, 0, 255) : IM_COL32(235, 235, 235, 255);
  if (one_line) {
    DrawViewNote(hint, color);
  } else {
    DrawViewNote(status, color, help);
  }
  if (!rotate_.modal()) return;
  // A dashed line from the joint to the mouse, as Blender draws it while rotating.
  const std::optional<Eigen::Vector3d> joint =
      camera_.WorldToScreen(rotate_.joint(), width_, height_);
  // No mouse (Dear ImGui sets it to -FLT_MAX when the window loses it): no line.
  if (!joint || !ImGui::IsMousePosValid()) return;
  DrawDashedLine(
      ImGui::GetBackgroundDrawList(), Eigen::Vector2d(x_ + joint->x(), y_ + joint->y()),
      Eigen::Vector2d(ImGui::GetIO().MousePos.x, ImGui::GetIO().MousePos.y),
      Eigen::AlignedBox2d(Eigen::Vector2d(x_, y_), Eigen::Vector2d(x_ + width_, y_ + height_)));
}

void Viewport::BeginLeftPress(edit::Editor& editor, double x, double y, bool shift) {
  if (rotate_.BeginRingDrag(editor, RotateArea(), x, y)) return;
  const PickHit hit = PickAt(editor, camera_, x, y, width_, height_);
  if (hit.kind == PickHit::Kind::kHandle) {
    editor.selection().bones = {hit.bone};
    if (!ik_tool_.Begin(editor, hit.bone, hit.point, x, y)) return;
    tool_ = Tool::kIkDrag;
    last_ik_.reset();
    return;
  }
  const int bone = hit.kind == PickHit::Kind::kBone ? hit.bone : -1;
  if (!SelectByClick(editor, bone, shift)) return;
  bone_tool_.Press(bone, x, y);
  tool_ = Tool::kBone;
}

render::SceneFrame Viewport::Scene(const edit::Editor& editor, const ViewOptions& options,
                                   double framebuffer_scale, int framebuffer_height) {
  const rig::Rig& rig = editor.document().rig();
  const frame::Frame posed = editor.CurrentFrame();
  render::SceneFrame frame;
  frame.transforms = posed.transforms;
  frame.width = static_cast<int>(width_ * framebuffer_scale);
  frame.height = static_cast<int>(height_ * framebuffer_scale);
  frame.x = static_cast<int>(x_ * framebuffer_scale);
  frame.y = framebuffer_height - static_cast<int>((y_ + height_) * framebuffer_scale);
  const double aspect = width_ / height_;
  frame.camera = {camera_.View(), camera_.Projection(aspect), camera_.Eye()};
  frame.grid = options.grid;
  frame.grid_image = true;  // the window is single-sampled
  frame.wireframe = options.wireframe;
  frame.textured = options.textures;
  const int active = editor.selection().active_bone();
  frame.heat_bone = options.heat_map ? active : -1;
  frame.skinning = editor.skinning;
  nonrigid_bones_ = 0;  // only DQS cares (its LBS fallback), so LBS frames skip the check
  for (size_t b = 0;
       editor.skinning == skinning::SkinningMethod::kDualQuaternion && b < frame.transforms.size();
       ++b) {
    nonrigid_bones_ += skinning::IsRigid(frame.transforms[b]) ? 0 : 1;
  }
  if (options.bones) {
    // While an IK handle is dragged, the bones its chain may move are highlighted.
    const std::vector<int> chain = editor.IkDragChain();
    frame.bones = render::BoneDrawings(rig.skeleton, frame.transforms,
                                       chain.empty() ? editor.selection().bones : chain, active);
  }
  AddHandles(editor, posed.tips, &frame);
  const edit::Document& document = editor.document();
  if (options.motion_trail && active >= 0 && !document.state().clip.tracks.empty()) {
    frame.trail = motion_trail_.Points(document, active);
  }
  if (options.onion_skin) frame.ghosts = Ghosts(document, editor.timeline().playhead());
  rotate_.AddDrawings(editor, RotateArea(), tool_ == Tool::kNone, &frame);
  return frame;
}

void Viewport::Draw(const render::SceneFrame& scene, const render::PixelRect* within) {
  renderer_->Draw(scene, within);
  // A tile-based software rasteriser (Mesa llvmpipe) starts on the 3D view now, on its own
  // threads, while this thread lays out the UI's draw calls; on a GPU a flush costs next to
  // nothing.
  glFlush();
}

void Viewport::AddHandles(const edit::Editor& editor, const std::vector<Vec3>& tips,
                          render::SceneFrame* frame) const {
  for (const rig::IkHandleSetup& handle : editor.document().state().handles) {
    render::PointDrawing point;
    point.position = tips[static_cast<size_t>(handle.bone)];
    const double depth = (point.position - camera_.Eye()).dot(camera_.Forward());
    point.size = kHandleSizePixels * camera_.MetresPerPixel(depth, height_);
    const bool dragged = ik_tool_.active() && handle.bone == ik_tool_.bone();
    point.color = dragged ? kDraggedHandle : handle.pinned ? kPinnedHandle : kFreeHandle;
    frame->handles.push_back(point);
  }
}

std::vector<render::Ghost> Viewport::Ghosts(const edit::Document& document, double playhead) {
  std::vector<render::Ghost> ghosts;
  for (const view::GhostPose& pose : onion_skin_.Ghosts(document, playhead)) {
    ghosts.push_back({pose.transforms, pose.time < playhead
                                           ? render::Color(1.0F, 0.45F, 0.35F, 0.22F)
                                           : render::Color(0.35F, 0.7F, 1.0F, 0.22F)});
  }
  return ghosts;
}

void Viewport::FrameSelection(const edit::Editor& editor) {
  const rig::Skeleton& skeleton = editor.document().rig().skeleton;
  const AffineList transforms = editor.CurrentTransforms();
  const std::vector<Vec3> tips = kinematics::TransformedTips(skeleton, transforms);
  const std::vector<Vec3> tails = kinematics::TransformedTails(skeleton, transforms);
  std::vector<int> bones = editor.selection().bones;
  if (bones.empty()) {
    for (int b = 0; b < skeleton.size(); ++b) bones.push_back(b);
  }
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (int b : bones) {
    for (const Vec3& p : {tips[static_cast<size_t>(b)], tails[static_cast<size_t>(b)]}) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  const Vec3 margin = Vec3::Constant(0.1 * std::max((hi - lo).norm(), 0.05));
  camera_.Frame(lo - margin, hi + margin, width_ / height_);
}

HandleOnScreen Viewport::OnScreen(int bone, const Vec3& world) const {
  HandleOnScreen h;
  h.bone = bone;
  const std::optional<Eigen::Vector3d> p = camera_.WorldToScreen(world, width_, height_);
  h.visible =
      p.has_value() && (*p)[0] >= 0 && (*p)[1] >= 0 && (*p)[0] < width_ && (*p)[1] < height_;
  if (p) {
    h.x = x_ + (*p)[0];
    h.y = y_ + (*p)[1];
  }
  return h;
}

std::vector<HandleOnScreen> Viewport::HandlesOnScreen(const edit::Editor& editor) const {
  const std::vector<Vec3> tips = editor.CurrentFrame().tips;
  std::vector<HandleOnScreen> out;
  for (const rig::IkHandleSetup& handle : editor.document().state().handles) {
    out.push_back(OnScreen(handle.bone, tips[static_cast<size_t>(handle.bone)]));
  }
  return out;
}

HandleOnScreen Viewport::ActiveJointOnScreen(const edit::Editor& editor) const {
  const int bone = editor.selection().active_bone();
  if (bone < 0) return HandleOnScreen();
  const rig::Bone& b = editor.document().rig().skeleton.bone(bone);
  const Affine frame = editor.CurrentTransforms()[static_cast<size_t>(bone)] * b.rest_T;
  return OnScreen(bone, frame.translation());
}

std::vector<RingOnScreen> Viewport::RingsOnScreen(const edit::Editor& editor) const {
  if (tool_ != Tool::kNone) return {};
  std::vector<RingOnScreen> rings = rotate_.RingsOnScreen(editor, RotateArea());
  for (RingOnScreen& ring : rings) {
    ring.grab_x += x_;
    ring.grab_y += y_;
  }
  return rings;
}

std::vector<HandleOnScreen> Viewport::BoneMiddlesOnScreen(const edit::Editor& editor) const {
  const rig::Skeleton& skeleton = editor.document().rig().skeleton;
  const AffineList transforms = editor.CurrentTransforms();
  const std::vector<Vec3> tips = kinematics::TransformedTips(skeleton, transforms);
  const std::vector<Vec3> tails = kinematics::TransformedTails(skeleton, transforms);
  std::vector<HandleOnScreen> out;
  for (int b = 0; b < skeleton.size(); ++b) {
    out.push_back(
        OnScreen(b, 0.5 * (tips[static_cast<size_t>(b)] + tails[static_cast<size_t>(b)])));
  }
  return out;
}

}  // namespace marionette::app
