// Opening a file as a Document (a failed open returns an error and touches nothing).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/edit/document.h"
#include "core/io/rig_file.h"

namespace marionette::edit {

struct OpenedDocument {
  std::unique_ptr<Document> document;
  std::vector<std::string> warnings;  // to show the user (e.g. a missing weight file)
};

// A document for an opened file: its clip, its IK handles, and its own range (BVH, keyframe
// files) or else 24 fps from frame 0 to the last key (rounded up; 48 frames without keys). A
// keyframe file's document keeps the path of the rig it names. `pose_override` is its unkeyed pose
// edit (#bones xzx degrees, or empty: the clip's pose).
std::unique_ptr<Document> DocumentFromRigFile(io::RigFile file,
                                              std::vector<Vec3> pose_override = {});

// The range of `clip` at `fps`: frame 0 to its last key (rounded up; 48 frames without keys).
animation::TimeRange ClipRange(const animation::Clip& clip, double fps);

// Opens `path` as OpenRigFile does (any kind; automatic weights for a mesh without any; the skin
// and clip of `choice`) and makes its document, which holds every clip of the file
// (DocumentState::clips). Errors name the file and the place. Nothing else is touched: a failed
// open leaves the caller's document as it was.
Result<OpenedDocument> OpenDocument(const std::string& path, const io::RigFileChoice& choice = {});

// Saves the document's keys, range and IK handles as a keyframe file at `path` (atomically),
// naming its rig relative to the file's folder.
Status SaveDocument(const Document& document, const std::string& path);

// Exports the rig, its mesh and skin, and every clip of the document as glTF 2.0 at `path` (.glb
// binary, else .gltf text; gltf::RigGltfScene), atomically: one animation per clip with keys, in
// the document's order, each written key for key or baked (the edited clip over the document's
// range, the others from frame 0 to their last key).
// With `tolerance` (rest-space units; nothing: 1e-5 × the rig's rest size; at least 1e-7 × it,
// float32's resolution), tracks glTF cannot hold key for key are baked adaptively
// (gltf::BakeOptions); a tolerance of 0 bakes every frame.
// *report (when not null) gets the keys written, the keys a bake at every frame would write, and
// the worst distance of a bone's head or tip from Marionette's evaluation found at 8 times in
// every frame of each clip.
struct ExportReport {
  int keys = 0;
  int frame_keys = 0;
  double worst = 0;
  double tolerance = 0;
};
// "10780 keys (a bake at every frame: 725), worst error 1.45e-06 (tolerance 7.36e-06)".
std::string DescribeExport(const ExportReport& report);
Status ExportDocument(const Document& document, const std::string& path,
                      std::optional<double> tolerance = std::nullopt,
                      ExportReport* report = nullptr);

}  // namespace marionette::edit
