// Anything that gives frames of a character over time, behind one interface: a Marionette rig
// with its clip (RigFrameSource) or a glTF scene by the specification's own evaluation
// (gltf::GltfFrameSource). `eval` writes either through EvalDocumentOf.
#pragma once

#include <vector>

#include "core/frame/frame.h"
#include "core/io/eval_json_writer.h"

namespace marionette::frame {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The bones (names, parent indices into this list) and meshes the frames hold, in the order
  // of Frame::transforms and Frame::positions.
  virtual std::vector<io::EvalBone> Bones() const = 0;
  virtual std::vector<io::EvalMesh> Meshes() const = 0;
  // The frame with no animation: the rest pose (glTF: the nodes' own transforms).
  virtual Frame Rest(const FrameOptions& options) const = 0;
  // The animation at `t` seconds.
  virtual Frame At(double t, const FrameOptions& options) const = 0;
};

}  // namespace marionette::frame
