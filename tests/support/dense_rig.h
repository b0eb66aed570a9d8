// A generated rig whose skin weights look like bounded biharmonic weights: every bone has a
// weight on every vertex, some slightly negative (down to about −1e-4), rows summing to 1. For
// tests and benchmarks of exact skinning with many influences per vertex.
#pragma once

#include "core/rig/rig.h"

namespace marionette::testing {

// A chain of `bones` bones along +x (2 units long in all, ±180° per channel, bone i with weight
// column i), skinning a closed-ring tube of radius 0.1 around it: `rings` rings of `segments`
// vertices (#V = rings · segments), radial normals, two triangles per quad. Weights: a Gaussian
// of the distance to each bone's middle (σ = 0.15), normalised, minus up to 1e-4 of
// deterministic noise from `seed` on every entry, the difference added to the row's largest
// weight so each row sums to 1 (to rounding). Every vertex has `bones` nonzero influences.
rig::Rig MakeDenseRig(int bones, int rings, int segments, unsigned seed);

// The same chain and tube, each vertex weighted to the `influences` (≤ bones) bones whose middles
// are nearest along x (the same Gaussian, renormalised to sum 1), as a game rig's fixed slots:
// for big meshes with many bones (1M vertices, 200 bones, 4 influences: 16 bytes of weights per
// vertex instead of 200 × 12).
rig::Rig MakeSparseTubeRig(int bones, int influences, int rings, int segments);

}  // namespace marionette::testing
