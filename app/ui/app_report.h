// A machine-readable account of the window's state, for end-to-end tests that drive the real
// window with real X input: where the IK handles, bones and rotation rings are on screen, the
// playhead, the dirty flag, the open modal and the running rotate. Written (atomically) after every
// frame whose content changed, to the file named by $MARIONETTE_REPORT_FILE; nothing is written
// when it is unset.
#pragma once

#include <string>
#include <string_view>

#include "app/ui/editor_app.h"

namespace marionette::app {

// The report's JSON: {"frame": N, "file": "...", "dirty": bool, "skinning": "lbs" | "dqs",
// "modal": "...",
// "playhead": seconds, "frame_number": k,
// "camera": {"right": [x, y, z], "up": [x, y, z]} (the image's axes in world space),
// "ruler": {"y": px, "frame0_x": px, "pixels_per_frame": px} (timeline_panel.h),
// "handles": [{"bone": "hand.L", "x": px, "y": px, "visible": bool}, ...],
// "bones": [{"bone": "hips", "x": px, "y": px}, ...] (each bone's middle), "active_bone": "...",
// "joint": {"x": px, "y": px, "visible": bool} (the active bone's joint, its posed tail),
// "rings": [{"axis": "X", "x": px, "y": px, "radius": px, "grabbable": bool}, ...] (the active
// bone's rotation rings about the joint when shown: a point of each to grab, and their radius),
// "rotate": {"active": bool, "modal": bool (R key; else a ring drag), "axis": "local X",
// "degrees": d, "at_limit": bool, "hint": "..."} (rotate_tool.h),
// "grab": {"active": bool, "offset": [x, y, z] (world units), "hint": "...", "refusal": "..."}
// (grab_tool.h),
// "timeline": "dope-sheet" | "graph", "steps": undo steps recorded,
// "breakdown": {"active": bool, "factor": f} (breakdown_tool.h),
// "graph" (in the graph editor only): [{"bone": "...", "t": seconds, "channel": 0..2,
// "part": "key" | "in" | "out", "x": px, "y": px, "selected": bool}, ...],
// "autosave": {"writes": n, "last_stall_ms": ms, "max_stall_ms": ms, "path": "...", "error": ""}
// (autosave.h), and while the recovery modal is open "recovery": {"file": "...", "document":
// "...", "buttons": {"Recover": {"x": px, "y": px}, "Open Saved File": ..., "Discard": ...}}}
// — x, y in window pixels from the top-left corner. Written by io::JsonWriter, on one line.
std::string ReportJson(long frame, EditorApp& app);

// The report's members without "frame" (from "file" to "rotate", as an object): what is
// compared from frame to frame to decide whether to write.
std::string ReportMembers(EditorApp& app);

}  // namespace marionette::app
