#include "app/cli/render_verb.h"

#include <iostream>
#include <optional>
#include <sstream>

#include "app/cli/cli_args.h"
#include "app/cli/option_groups.h"
#include "app/render/bone_drawings.h"
#include "app/render/hidden_gl_context.h"
#include "app/render/offscreen_target.h"
#include "app/render/png_file.h"
#include "app/render/scene_renderer.h"
#include "core/edit/open_rig_file.h"
#include "core/frame/evaluate_frame.h"
#include "core/image/encode_png.h"
#include "core/kinematics/transformed_tips.h"
#include "core/skinning/skin_mesh.h"
#include "core/view/orbit_camera.h"

namespace marionette::cli {
namespace {

constexpr const char* kDescription =
    "Draws one frame offscreen and writes a PNG.\n"
    "Uses the editor's renderer (GPU skinning). Needs an OpenGL 3.3 display; on a headless "
    "machine run it under Xvfb (xvfb-run).";

struct RenderOptions {
  std::string input, output, anim_file;
  io::RigFileChoice choice;
  double time = 0;
  int width = 1280, height = 800;  // pixels
  double yaw = 25, pitch = 12;     // degrees (core/view/orbit_camera.h)
  std::optional<double> distance;  // metres; none: framed to fit
  bool bones = false, wireframe = false, grid = true, textures = true;
  std::string heat_bone;
  skinning::SkinningMethod skinning = skinning::SkinningMethod::kLinearBlend;
};

// "A,B" or "A,B,C" as numbers; false when malformed.
bool ParseNumbers(const std::string& text, char separator, std::vector<double>* numbers) {
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator)) {
    const std::optional<double> value = ParseDouble(part);
    if (!value) return false;
    numbers->push_back(*value);
  }
  return !numbers->empty();
}

bool ParseSize(const std::string& value, RenderOptions* options) {
  const size_t x = value.find('x');
  const std::optional<int> w = x == std::string::npos ? std::nullopt : ParseInt(value.substr(0, x));
  const std::optional<int> h =
      x == std::string::npos ? std::nullopt : ParseInt(value.substr(x + 1));
  if (!w || !h || *w < 16 || *h < 16 || *w > 8192 || *h > 8192) return false;
  options->width = *w;
  options->height = *h;
  return true;
}

bool ParseCamera(const std::string& value, RenderOptions* options) {
  std::vector<double> numbers;
  if (!ParseNumbers(value, ',', &numbers) || numbers.size() < 2 || numbers.size() > 3 ||
      (numbers.size() == 3 && numbers[2] <= 0)) {
    return false;
  }
  options->yaw = numbers[0];
  options->pitch = numbers[1];
  if (numbers.size() == 3) options->distance = numbers[2];
  return true;
}

// The box around what is drawn: skinned vertices, or bone tails and tips without a mesh.
void PosedBox(const rig::Rig& rig, const frame::Frame& posed, Vec3* lo, Vec3* hi) {
  MatX3d points;
  if (!posed.positions.empty()) {
    points = posed.positions.front();
    if (posed.dqs_fallbacks > 0) {
      Warn(skinning::DqsFallbackWarning(rig.name, posed.dqs_fallbacks));
    }
  } else {
    const std::vector<Vec3> tails = kinematics::TransformedTails(rig.skeleton, posed.transforms);
    points.resize(static_cast<Eigen::Index>(posed.tips.size() + tails.size()), 3);
    for (size_t i = 0; i < posed.tips.size(); ++i) {
      points.row(static_cast<Eigen::Index>(i)) = posed.tips[i].transpose();
      points.row(static_cast<Eigen::Index>(posed.tips.size() + i)) = tails[i].transpose();
    }
  }
  *lo = points.colwise().minCoeff().transpose();
  *hi = points.colwise().maxCoeff().transpose();
}

render::SceneFrame MakeFrame(const io::RigFile& input, const RenderOptions& options,
                             const frame::Frame& posed) {
  const AffineList& transforms = posed.transforms;
  render::SceneFrame frame;
  frame.width = options.width;
  frame.height = options.height;
  frame.transforms = transforms;
  frame.grid = options.grid;
  frame.wireframe = options.wireframe;
  frame.textured = options.textures;
  frame.heat_bone = options.heat_bone.empty() ? -1 : input.rig.skeleton.FindBone(options.heat_bone);
  frame.skinning = options.skinning;
  if (options.bones) frame.bones = render::BoneDrawings(input.rig.skeleton, transforms, {}, -1);
  view::OrbitCamera camera(Vec3::Zero(), 1.0, options.yaw, options.pitch);
  Vec3 lo, hi;
  PosedBox(input.rig, posed, &lo, &hi);
  const double aspect = static_cast<double>(options.width) / options.height;
  camera.Frame(lo, hi, aspect);
  if (options.distance) camera.SetDistance(*options.distance);
  frame.camera.view = camera.View();
  frame.camera.projection = camera.Projection(aspect);
  frame.camera.eye = camera.Eye();
  return frame;
}

int Draw(const io::RigFile& input, const RenderOptions& options) {
  const frame::Frame posed = frame::EvaluateFrame(input.rig, input.clip, options.time,
                                                  {.skin = true, .method = options.skinning});
  Result<std::unique_ptr<render::HiddenGlContext>> context = render::HiddenGlContext::Create();
  if (!context.ok()) {
    return ReportError("render", context.error().message, kExitFailure);
  }
  Result<std::unique_ptr<render::SceneRenderer>> renderer =
      render::SceneRenderer::Create(input.rig);
  render::OffscreenTarget target(options.width, options.height);
  if (!renderer.ok() || !target.ok()) {
    std::cerr << "marionette render: "
              << (renderer.ok() ? "the offscreen framebuffer is incomplete"
                                : renderer.error().message)
              << "\n";
    return kExitFailure;
  }
  target.Bind();
  (*renderer)->Draw(MakeFrame(input, options, posed));
  const std::string png = image::EncodePng(options.width, options.height, target.ReadRgba());
  if (png.empty()) return ReportError("render", "PNG encoding failed", kExitFailure);
  return WriteOutput("render", options.output, png);
}

int RunRender(const RenderOptions& options) {
  Result<io::RigFile> input =
      edit::OpenRigFile(options.input, {.automatic_weights = true, .choice = options.choice});
  if (input.ok() && !options.anim_file.empty()) {
    if (Status s = edit::ApplyKeyframeFile(options.anim_file, &*input); !s.ok()) input = s.error();
  }
  if (!input.ok()) return ReportError("render", input.error().message);
  for (const std::string& warning : input->warnings) Warn(warning);
  if (!options.heat_bone.empty() && input->rig.skeleton.FindBone(options.heat_bone) < 0) {
    return ReportError("render",
                       "--heat " + options.heat_bone + ": no such bone in " + options.input);
  }
  return Draw(*input, options);
}

void AddRenderOptions(CLI::App* verb, RenderOptions* options) {
  AddInput(verb, &options->input, "a seed rig, BVH, glTF or keyframe file");
  AddClipAndSkin(verb, &options->choice);
  AddTime(verb, &options->time, "the animation at T seconds (default 0)");
  AddAnim(verb, &options->anim_file,
          "a keyframe file whose keys are the animation instead of INPUT's own");
  AddOutput(verb, &options->output, "OUT.png|-", "the PNG file, or - for standard output");
  AddParsedOption(verb, "--size", "WxH", "image size in pixels (default 1280x800)",
                  "expected WxH with 16 ≤ W, H ≤ 8192 pixels (e.g. 1280x800)",
                  [options](const std::string& value) { return ParseSize(value, options); });
  AddParsedOption(verb, "--camera", "YAW,PITCH[,DISTANCE]",
                  "orbit camera: yaw and pitch in degrees (default 25,12; yaw 0 looks from\n"
                  "+z), distance in metres (default: framed to fit the character)",
                  "expected YAW,PITCH[,DISTANCE] (degrees, metres > 0)",
                  [options](const std::string& value) { return ParseCamera(value, options); });
  verb->add_flag("--bones", options->bones, "draw the bones over the mesh");
  verb->add_flag("--wireframe", options->wireframe, "draw the mesh's wires over its shading");
  verb->add_option("--heat", options->heat_bone,
                   "colour the mesh by BONE's skin weight (blue 0 .. red 1)")
      ->type_name("BONE");
  verb->add_flag_callback(
      "--plain", [options] { options->textures = false; },
      "shade the mesh plain, without its materials' colours and textures");
  verb->add_flag_callback(
      "--no-grid", [options] { options->grid = false; }, "leave out the ground grid");
  AddSkinning(verb, &options->skinning, "linear blend (default) or dual-quaternion skinning");
}

}  // namespace

Verb AddRenderVerb(CLI::App* root) {
  return MakeVerb<RenderOptions>(root, "render", kDescription, AddRenderOptions, nullptr,
                                 RunRender);
}

}  // namespace marionette::cli
