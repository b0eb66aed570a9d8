// A glTF scene as a FrameSource, by the specification's evaluation (gltf_evaluation.h), for
// `marionette eval`:
// - bones: JointNodes (or, for a chosen skin, its joints ascending by node index), each with the
//   index (in that list) of its nearest ancestor that is also a
//   joint as parent (−1 for none);
// - meshes: every node with a mesh (for a chosen skin: every node that uses it), ascending by
//   node index, then its primitives in order (name =
//   the mesh's name, node and primitive set);
// - a frame: bone transforms = global(joint) · inverseBindMatrix of the first skin (by index)
//   listing the joint, or of the chosen skin; tips = the joints' world positions; positions = every
//   primitive's vertices in world space (PrimitivePositions). Frame::xzx stays empty, and skinning
//   is always glTF's linear blend.
#pragma once

#include <vector>

#include "core/frame/frame_source.h"
#include "core/io/gltf_scene.h"

namespace marionette::gltf {

// The nodes that are joints of some skin, ascending by node index.
std::vector<int> JointNodes(const io::GltfScene& scene);

class GltfFrameSource final : public frame::FrameSource {
 public:
  // `scene` must outlive the source; `animation` −1 = none (every frame is the rest frame);
  // `skin` an index into scene.skins, or −1 for every skin.
  GltfFrameSource(const io::GltfScene& scene, int animation, int skin = -1);

  std::vector<io::EvalBone> Bones() const override;
  std::vector<io::EvalMesh> Meshes() const override;
  frame::Frame Rest(const frame::FrameOptions& options) const override;
  frame::Frame At(double t, const frame::FrameOptions& options) const override;

 private:
  frame::Frame FromLocals(const AffineList& locals, const frame::FrameOptions& options) const;

  const io::GltfScene& scene_;
  int animation_;
  int skin_;
  std::vector<int> joints_;
  AffineList inverse_binds_;  // per node: as a joint of the first skin listing it, else identity
};

}  // namespace marionette::gltf
