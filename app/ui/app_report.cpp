#include "app/ui/app_report.h"

#include "app/ui/graph_editor_widget.h"
#include "app/ui/timeline_panel.h"
#include "core/io/json_writer.h"

namespace marionette::app {

namespace {

void WritePixel(double x, double y, io::JsonWriter* json) {
  json->Key("x").Number(x).Key("y").Number(y);
}

// "joint", "rings" and "rotate": the active bone's joint and rotation rings, the running rotate.
void WriteRotateMembers(EditorApp& app, io::JsonWriter* json) {
  const edit::Editor& editor = app.editor();
  const HandleOnScreen joint = app.viewport().ActiveJointOnScreen(editor);
  json->Key("joint").BeginObject();
  WritePixel(joint.x, joint.y, json);
  json->Key("visible").Bool(joint.visible).EndObject().Key("rings").BeginArray();
  for (const RingOnScreen& ring : app.viewport().RingsOnScreen(editor)) {
    json->BeginObject().Key("axis").String(std::string(1, static_cast<char>('X' + ring.axis)));
    WritePixel(ring.grab_x, ring.grab_y, json);
    json->Key("radius").Number(RotateTool::kRingRadiusPixels);
    json->Key("grabbable").Bool(ring.grabbable).EndObject();
  }
  const RotateTool& rotate = app.viewport().rotate_tool();
  json->EndArray().Key("rotate").BeginObject().Key("active").Bool(rotate.active());
  json->Key("modal").Bool(rotate.modal()).Key("axis").String(rotate.axis_name());
  json->Key("degrees").Number(rotate.degrees()).Key("at_limit").Bool(rotate.at_limit());
  json->Key("hint").String(rotate.Hint(editor)).EndObject();
  const GrabTool& grab = app.viewport().grab_tool();
  json->Key("grab").BeginObject().Key("active").Bool(grab.active());
  json->Key("offset").Vec3(grab.offset()).Key("hint").String(grab.Hint(editor));
  json->Key("refusal").String(grab.refusal()).EndObject();
}

// "handles" and "bones": where the IK handles and the bones' middles are on screen.
void WriteOnScreenMembers(EditorApp& app, io::JsonWriter* json) {
  const edit::Editor& editor = app.editor();
  const rig::Skeleton& skeleton = editor.document().rig().skeleton;
  json->Key("handles").BeginArray();
  for (const HandleOnScreen& h : app.viewport().HandlesOnScreen(editor)) {
    json->BeginObject().Key("bone").String(skeleton.bone(h.bone).name);
    WritePixel(h.x, h.y, json);
    json->Key("visible").Bool(h.visible).EndObject();
  }
  json->EndArray().Key("bones").BeginArray();
  for (const HandleOnScreen& b : app.viewport().BoneMiddlesOnScreen(editor)) {
    json->BeginObject().Key("bone").String(skeleton.bone(b.bone).name);
    WritePixel(b.x, b.y, json);
    json->EndObject();
  }
  json->EndArray();
}

const char* PartName(animation::GraphPart part) {
  switch (part) {
    case animation::GraphPart::kKey:
      return "key";
    case animation::GraphPart::kInHandle:
      return "in";
    case animation::GraphPart::kOutHandle:
      return "out";
  }
  return "key";
}

// "timeline", "steps", "breakdown" and, in the graph editor, "graph": where its points are.
void WriteTimelineMembers(EditorApp& app, io::JsonWriter* json) {
  const edit::Editor& editor = app.editor();
  const rig::Skeleton& skeleton = editor.document().rig().skeleton;
  json->Key("timeline").String(app.view().graph_editor ? "graph" : "dope-sheet");
  json->Key("steps").Int(static_cast<int64_t>(editor.history().Labels().size()));
  json->Key("breakdown").BeginObject().Key("active").Bool(app.breakdown().active());
  json->Key("factor").Number(app.breakdown().factor()).EndObject();
  if (!app.view().graph_editor) return;
  json->Key("graph").BeginArray();
  for (const GraphPointOnScreen& p : LastGraphOnScreen()) {
    json->BeginObject().Key("bone").String(skeleton.bone(p.point.bone).name);
    json->Key("t").Number(p.point.time).Key("channel").Int(p.point.channel);
    json->Key("part").String(PartName(p.point.part));
    WritePixel(p.x, p.y, json);
    json->Key("selected").Bool(p.selected).EndObject();
  }
  json->EndArray();
}

// "autosave" and, while the start's recovery modal is open, "recovery".
void WriteRecoveryMembers(EditorApp& app, io::JsonWriter* json) {
  const edit::AutosaveStats stats = app.autosave().stats();
  json->Key("autosave").BeginObject().Key("writes").Int(stats.writes);
  json->Key("last_stall_ms").Number(stats.last_stall_ms);
  json->Key("max_stall_ms").Number(stats.max_stall_ms).Key("path").String(stats.last_path);
  json->Key("error").String(stats.last_error).EndObject();
  if (!app.pending_recovery()) return;
  json->Key("recovery").BeginObject().Key("file").String(app.pending_recovery()->path);
  json->Key("document").String(app.pending_recovery()->document).Key("buttons").BeginObject();
  for (const auto& [label, centre] : app.recovery_buttons()) {
    json->Key(label).BeginObject();
    WritePixel(centre.x, centre.y, json);
    json->EndObject();
  }
  json->EndObject().EndObject();
}

// The members from "file" to "rotate" into the open object of *json.
void WriteMembers(EditorApp& app, io::JsonWriter* json) {
  const edit::Editor& editor = app.editor();
  const edit::Document& document = editor.document();
  json->Key("file").String(document.path()).Key("dirty").Bool(editor.dirty());
  json->Key("skinning").String(skinning::SkinningMethodName(editor.skinning));
  json->Key("modal").String(app.OpenModal()).Key("playhead").Number(editor.timeline().playhead());
  json->Key("frames_drawn").Int(app.frames_drawn());
  json->Key("frames_partial").Int(app.frames_partial());
  json->Key("frame_number").Int(editor.timeline().CurrentFrame(document.state().range));
  const Mat3 axes = app.viewport().camera().Orientation();  // columns: right, up, back (world)
  json->Key("camera").BeginObject().Key("right").Vec3(axes.col(0)).Key("up").Vec3(axes.col(1));
  json->EndObject();
  const RulerOnScreen ruler = LastRulerOnScreen();
  json->Key("ruler").BeginObject().Key("y").Number(ruler.y).Key("frame0_x").Number(ruler.frame0_x);
  json->Key("pixels_per_frame").Number(ruler.pixels_per_frame).EndObject();
  WriteOnScreenMembers(app, json);
  const int active = editor.selection().active_bone();
  json->Key("active_bone").String(active < 0 ? "" : document.rig().skeleton.bone(active).name);
  WriteRotateMembers(app, json);
  WriteTimelineMembers(app, json);
  WriteRecoveryMembers(app, json);
}

}  // namespace

std::string ReportJson(long frame, EditorApp& app) {
  io::JsonWriter json;
  json.BeginObject().Key("frame").Int(frame);
  WriteMembers(app, &json);
  json.EndObject();
  return json.Finish();
}

std::string ReportMembers(EditorApp& app) {
  io::JsonWriter json;
  json.BeginObject();
  WriteMembers(app, &json);
  json.EndObject();
  return json.Finish();
}

}  // namespace marionette::app
