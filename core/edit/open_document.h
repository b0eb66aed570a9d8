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
// handles, 24 fps, and a range from frame 0 to the last key (rounded up; 48 frames without keys).
std::unique_ptr<Document> DocumentFromSeedRig(io::SeedRig seed, const std::string& path);

// Opens a seed rig (.json with bones). Errors name the file and the place.
Result<OpenedDocument> OpenDocument(const std::string& path);

}  // namespace marionette::edit
