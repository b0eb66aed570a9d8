#include "app/ui/app_report.h"

#include "app/ui/timeline_panel.h"
#include "core/base/format_number.h"
#include "core/io/eval_json_writer.h"

namespace marionette::app {

std::string ReportJson(long frame, std::string_view members) {
  return "{\"frame\": " + std::to_string(frame) + ", " + std::string(members) + "}\n";
}

namespace {

std::string Pixel(double x, double y) {
  return "\"x\": " + FormatNumber(x) + ", \"y\": " + FormatNumber(y);
}

// "joint", "rings" and "rotate": the active bone's joint and rotation rings, the running rotate.
std::string RotateMembers(EditorApp& app) {
  const edit::Editor& editor = app.editor();
  const HandleOnScreen joint = app.viewport().ActiveJointOnScreen(editor);
  std::string out = ", \"joint\": {" + Pixel(joint.x, joint.y) +
                    ", \"visible\": " + (joint.visible ? "true" : "false") + "}, \"rings\": [";
  bool first = true;
  for (const RingOnScreen& ring : app.viewport().RingsOnScreen(editor)) {
    out += first ? "{" : ", {";
    first = false;
    out += "\"axis\": \"" + std::string(1, static_cast<char>('X' + ring.axis)) + "\", " +
           Pixel(ring.grab_x, ring.grab_y) +
           ", \"radius\": " + FormatNumber(RotateTool::kRingRadiusPixels) +
           ", \"grabbable\": " + (ring.grabbable ? "true" : "false") + "}";
  }
  const RotateTool& rotate = app.viewport().rotate_tool();
  out += "], \"rotate\": {\"active\": " + std::string(rotate.active() ? "true" : "false") +
         ", \"modal\": " + (rotate.modal() ? "true" : "false") +
         ", \"axis\": " + io::JsonString(rotate.axis_name()) +
         ", \"degrees\": " + FormatNumber(rotate.degrees()) +
         ", \"at_limit\": " + (rotate.at_limit() ? "true" : "false") +
         ", \"hint\": " + io::JsonString(rotate.Hint(editor)) + "}";
  return out;
}

}  // namespace

std::string ReportMembers(EditorApp& app) {
  const edit::Editor& editor = app.editor();
  const edit::Document& document = editor.document();
  std::string out = "\"file\": " + io::JsonString(document.path());
  out += std::string(", \"dirty\": ") + (editor.dirty() ? "true" : "false");
  out += ", \"skinning\": " +
         io::JsonString(std::string(skinning::SkinningMethodName(editor.skinning)));
  out += ", \"modal\": " + io::JsonString(app.OpenModal());
  out += ", \"playhead\": " + FormatNumber(editor.timeline().playhead());
  out += ", \"frame_number\": " +
         std::to_string(editor.timeline().CurrentFrame(document.state().range));
  const Mat3 axes = app.viewport().camera().Orientation();  // columns: right, up, back (world)
  out += ", \"camera\": {\"right\": [" + FormatNumber(axes(0, 0)) + ", " +
         FormatNumber(axes(1, 0)) + ", " + FormatNumber(axes(2, 0)) + "], \"up\": [" +
         FormatNumber(axes(0, 1)) + ", " + FormatNumber(axes(1, 1)) + ", " +
         FormatNumber(axes(2, 1)) + "]}";
  const RulerOnScreen ruler = LastRulerOnScreen();
  out += ", \"ruler\": {\"y\": " + FormatNumber(ruler.y) +
         ", \"frame0_x\": " + FormatNumber(ruler.frame0_x) +
         ", \"pixels_per_frame\": " + FormatNumber(ruler.pixels_per_frame) + "}";
  out += ", \"handles\": [";
  bool first = true;
  for (const HandleOnScreen& h : app.viewport().HandlesOnScreen(editor)) {
    out += first ? "" : ", ";
    first = false;
    out += "{\"bone\": " + io::JsonString(document.rig().skeleton.bone(h.bone).name) +
           ", \"x\": " + FormatNumber(h.x) + ", \"y\": " + FormatNumber(h.y) +
           ", \"visible\": " + (h.visible ? "true" : "false") + "}";
  }
  out += "], \"bones\": [";
  first = true;
  for (const HandleOnScreen& b : app.viewport().BoneMiddlesOnScreen(editor)) {
    out += first ? "" : ", ";
    first = false;
    out += "{\"bone\": " + io::JsonString(document.rig().skeleton.bone(b.bone).name) +
           ", \"x\": " + FormatNumber(b.x) + ", \"y\": " + FormatNumber(b.y) + "}";
  }
  out += std::string("], \"active_bone\": ") +
         io::JsonString(editor.selection().active_bone() < 0
                            ? ""
                            : document.rig().skeleton.bone(editor.selection().active_bone()).name);
  return out + RotateMembers(app);
}

}  // namespace marionette::app
