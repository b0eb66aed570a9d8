// Automatic skin weights by bone heat diffusion (Baran & Popović 2007, "Automatic Rigging and
// Animation of 3D Characters", §4): for each bone j, solve
//   (−Δ + H) w_j = H p_j
// on the mesh, where Δ is the cotangent Laplacian (rest space), H is diagonal with
// H_ii = c / d_i² (d_i the distance from vertex i to its nearest bone segment, c = 1), and
// p_j(i) = 1 when bone j is vertex i's nearest bone (0 otherwise). Heat thus flows from each bone
// into the surface nearest to it and fades smoothly across joints.
//
// Differences from the paper, for robustness on real meshes:
// - Nearest bones are taken by distance alone (the paper also asks the segment to be visible
//   from the vertex); on self-touching regions a vertex may take heat from a bone on the other
//   side of a thin gap.
// - Cotangent weights are clamped to [0, 1e4] (sliver and obtuse triangles otherwise break the
//   maximum principle, giving weights outside [0, 1]); Δ is normalised by the lumped (barycentric)
//   vertex area, floored at 1e-12 × the mean area.
// - A connected part with no vertex near any bone still gets H > 0 everywhere (every vertex has
//   a nearest bone), so every part, however disconnected, is anchored. Unreferenced vertices (on
//   no triangle) get their nearest bone's weight 1.
#pragma once

#include "core/base/result.h"
#include "core/rig/mesh.h"
#include "core/rig/skeleton.h"
#include "core/rig/skin_weights.h"

namespace marionette::skinning {

// Weights for every bone with a weight column (weight_column ≥ 0; bones without one never get
// weight): #V vertices, at most `max_influences` per vertex (the largest, renormalised; weights
// tied with the largest one cut are cut too, so mirror-image bones fare alike), each in [0, 1] and
// summing to 1. Errors when the skeleton has no weighted bone or the system cannot be factorised.
Result<rig::SkinWeights> BoneHeatWeights(const rig::Mesh& mesh, const rig::Skeleton& skeleton,
                                         int max_influences = rig::kMaxInfluences);

}  // namespace marionette::skinning
