// Opening a file as a Document (a failed open returns an error and touches nothing).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/edit/document.h"
#include "core/io/seed_rig_reader.h"

namespace marionette::edit {

struct OpenedDocument {
  std::unique_ptr<Document> document;
  std::vector<std::string> warnings;  // to show the user (e.g. a missing weight file)
};

// A document for a seed rig: its fk_animation becomes the clip, its ik_constraints the IK
// handles, 24 fps, and a range from frame 0 to the last key (rounded up; 48 frames without keys);
// a rig with its own range (BVH) keeps it.
std::unique_ptr<Document> DocumentFromSeedRig(io::SeedRig seed, const std::string& path);

// Opens a seed rig (.json with bones), BVH motion (.bvh, io::BvhRig), glTF (.gltf, .glb: its first
// skin's rig and first animation, gltf::GltfRig) or a keyframe file (with the rig it names; tracks
// are matched by bone name and the warnings say what did not match). Errors name the file and the
// place. Nothing else is touched: a failed open leaves the caller's document as it was.
Result<OpenedDocument> OpenDocument(const std::string& path);

// Saves the document's keys, range and IK handles as a keyframe file at `path` (atomically),
// naming its rig relative to the file's folder.
Status SaveDocument(const Document& document, const std::string& path);

// Exports the rig, its mesh and skin, and the clip baked at every frame of the range as glTF 2.0
// at `path` (.glb binary, else .gltf text; gltf::RigGltfScene), atomically.
Status ExportDocument(const Document& document, const std::string& path);

}  // namespace marionette::edit
