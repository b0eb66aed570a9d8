// Fixed, valid inputs that the reader harnesses of tests/fuzz combine with the fuzzed bytes: the
// files a seed rig names, and the skeleton a keyframe file is matched to.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/rig/mesh.h"
#include "core/rig/skeleton.h"

namespace marionette::fuzz {

// A tetrahedron: 4 vertices (rest space, unit edges along the axes), 4 triangles.
rig::Mesh FixtureMesh();

// Skin weights of FixtureMesh for FixtureChain: #V (4) by 3, rows summing to 1.
Eigen::MatrixXd FixtureWeights();

// A chain of 3 bones along +x of length 1 ("bone_0" .. "bone_2"), bone i using weight column i.
rig::Skeleton FixtureChain();

// A folder created once per process (removed at exit) holding "mesh.ply" (PlyBytes of
// FixtureMesh), "weights.dmat" (DmatText of FixtureWeights) and "buffer.bin" (64 zero bytes), so
// that fuzzed files naming them reach the checks after the referenced files are read. Absolute,
// without a trailing '/'.
const std::string& FixtureFolder();

}  // namespace marionette::fuzz
