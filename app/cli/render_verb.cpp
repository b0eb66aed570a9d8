#include "app/cli/render_verb.h"

#include <iostream>
#include <optional>
#include <sstream>

#include "app/cli/cli_args.h"
#include "app/render/bone_drawings.h"
#include "app/render/hidden_gl_context.h"
#include "app/render/offscreen_target.h"
#include "app/render/png_file.h"
#include "app/render/scene_renderer.h"
#include "core/edit/open_rig_file.h"
#include "core/frame/evaluate_frame.h"
#include "core/kinematics/transformed_tips.h"
#include "core/skinning/skin_mesh.h"
#include "core/view/orbit_camera.h"

namespace marionette::cli {
namespace {

struct RenderOptions {
  std::string input, output, anim_file;
  double time = 0;
  int width = 1280, height = 800;  // pixels
  double yaw = 25, pitch = 12;     // degrees (core/view/orbit_camera.h)
  std::optional<double> distance;  // metres; none: framed to fit
  bool bones = false, wireframe = false, grid = true;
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

bool ParseSize(const std::string& value, RenderOptions* options, std::string* error) {
  const size_t x = value.find('x');
  const std::optional<int> w = x == std::string::npos ? std::nullopt : ParseInt(value.substr(0, x));
  const std::optional<int> h =
      x == std::string::npos ? std::nullopt : ParseInt(value.substr(x + 1));
  if (!w || !h || *w < 16 || *h < 16 || *w > 8192 || *h > 8192) {
    *error = "--size " + value + ": expected WxH with 16 ≤ W, H ≤ 8192 pixels (e.g. 1280x800)";
    return false;
  }
  options->width = *w;
  options->height = *h;
  return true;
}

bool ParseCamera(const std::string& value, RenderOptions* options, std::string* error) {
  std::vector<double> numbers;
  if (!ParseNumbers(value, ',', &numbers) || numbers.size() < 2 || numbers.size() > 3 ||
      (numbers.size() == 3 && numbers[2] <= 0)) {
    *error = "--camera " + value + ": expected YAW,PITCH[,DISTANCE] (degrees, metres > 0)";
    return false;
  }
  options->yaw = numbers[0];
  options->pitch = numbers[1];
  if (numbers.size() == 3) options->distance = numbers[2];
  return true;
}

bool ParseValueOption(const std::string& arg, const std::string& value, RenderOptions* options,
                      std::string* error) {
  if (arg == "-o") {
    options->output = value;
  } else if (arg == "--anim") {
    options->anim_file = value;
  } else if (arg == "--heat") {
    options->heat_bone = value;
  } else if (arg == "--time") {
    const std::optional<double> t = ParseDouble(value);
    if (!t) *error = "--time " + value + ": not a finite number of seconds";
    if (t) options->time = *t;
  } else if (arg == "--size") {
    return ParseSize(value, options, error);
  } else if (arg == "--skinning") {
    return ParseSkinningOption(value, &options->skinning, error);
  } else {
    return ParseCamera(value, options, error);
  }
  return error->empty();
}

bool ParseRenderArgs(const std::vector<std::string>& args, RenderOptions* options,
                     std::string* error) {
  ArgCursor cursor(args);
  while (!cursor.done()) {
    const std::string arg = cursor.Take();
    std::string value;
    if (arg == "--bones") {
      options->bones = true;
    } else if (arg == "--wireframe") {
      options->wireframe = true;
    } else if (arg == "--no-grid") {
      options->grid = false;
    } else if (arg == "-o" || arg == "--anim" || arg == "--heat" || arg == "--time" ||
               arg == "--size" || arg == "--camera" || arg == "--skinning") {
      if (!cursor.TakeValue(arg, &value, error)) return false;
      if (!ParseValueOption(arg, value, options, error)) return false;
    } else if (!arg.empty() && arg[0] == '-') {
      *error = "unknown option " + arg;
      return false;
    } else if (options->input.empty()) {
      options->input = arg;
    } else {
      *error = "unexpected argument " + arg;
      return false;
    }
  }
  if (options->input.empty()) *error = "missing INPUT";
  if (options->output.empty() && error->empty()) *error = "missing -o OUT.png";
  return error->empty();
}

const char* RenderHelp() {
  return "usage: marionette render INPUT [--time T] [--anim FILE] -o OUT.png [--size WxH]\n"
         "                         [--camera YAW,PITCH[,DISTANCE]] [--bones] [--wireframe]\n"
         "                         [--heat BONE] [--no-grid] [--skinning lbs|dqs]\n"
         "Draws one frame offscreen with the editor's renderer (GPU skinning) and writes a PNG.\n"
         "Needs an OpenGL 3.3 display; on a headless machine run it under Xvfb (xvfb-run).\n"
         "  --time T        the animation at T seconds (default 0)\n"
         "  --anim FILE     a keyframe file whose keys are the animation instead of INPUT's own\n"
         "  --size WxH      image size in pixels (default 1280x800)\n"
         "  --camera Y,P,D  orbit camera: yaw and pitch in degrees (default 25,12; yaw 0 looks\n"
         "                  from +z), distance in metres (default: framed to fit the character)\n"
         "  --bones         draw the bones over the mesh\n"
         "  --wireframe     draw the mesh's wires over its shading\n"
         "  --heat BONE     colour the mesh by BONE's skin weight (blue 0 .. red 1)\n"
         "  --no-grid       leave out the ground grid\n"
         "  --skinning lbs|dqs  linear blend (default) or dual-quaternion skinning\n";
}

// The box around what is drawn: skinned vertices, or bone tails and tips without a mesh.
void PosedBox(const rig::Rig& rig, const frame::Frame& posed, Vec3* lo, Vec3* hi) {
  MatX3d points;
  if (!posed.positions.empty()) {
    points = posed.positions.front();
    if (posed.dqs_fallbacks > 0) {
      std::cerr << "marionette render: warning: "
                << skinning::DqsFallbackWarning(rig.name, posed.dqs_fallbacks) << "\n";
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
  const Status written =
      render::WritePng(options.output, options.width, options.height, target.ReadRgba());
  if (!written.ok()) {
    return ReportError("render", written.error().message, kExitFailure);
  }
  return kExitOk;
}

}  // namespace

int RunRender(const std::vector<std::string>& args) {
  if (WantsHelp(args)) {
    std::cout << RenderHelp();
    return kExitOk;
  }
  RenderOptions options;
  std::string error;
  if (!ParseRenderArgs(args, &options, &error)) {
    return UsageError("render", error);
  }
  Result<io::RigFile> input = edit::OpenRigFile(options.input, {.automatic_weights = true});
  if (input.ok() && !options.anim_file.empty()) {
    if (Status s = edit::ApplyKeyframeFile(options.anim_file, &*input); !s.ok()) input = s.error();
  }
  if (!input.ok()) {
    return ReportError("render", input.error().message);
  }
  for (const std::string& warning : input->warnings) {
    std::cerr << "marionette render: warning: " << warning << "\n";
  }
  if (!options.heat_bone.empty() && input->rig.skeleton.FindBone(options.heat_bone) < 0) {
    std::cerr << "marionette render: --heat " << options.heat_bone << ": no such bone in "
              << options.input << "\n";
    return kExitBadInput;
  }
  return Draw(*input, options);
}

}  // namespace marionette::cli
