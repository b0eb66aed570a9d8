#include "tests/support/dense_rig.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "tests/support/rig_builders.h"

namespace marionette::testing {
namespace {

constexpr double kLength = 2.0, kRadius = 0.1, kSigma = 0.15, kNoise = 1e-4;

rig::Mesh Tube(int rings, int segments) {
  rig::Mesh mesh;
  mesh.vertices.resize(rings * segments, 3);
  mesh.normals.resize(rings * segments, 3);
  for (int r = 0; r < rings; ++r) {
    const double x = kLength * r / (rings - 1);
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * std::numbers::pi * s / segments;
      mesh.vertices.row(r * segments + s) << x, kRadius * std::cos(a), kRadius * std::sin(a);
      mesh.normals.row(r * segments + s) << 0, std::cos(a), std::sin(a);
    }
  }
  mesh.triangles.resize(2 * (rings - 1) * segments, 3);
  for (int r = 0; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const int a = r * segments + s, b = r * segments + (s + 1) % segments;
      const int f = 2 * (r * segments + s);
      mesh.triangles.row(f) << a, b, a + segments;
      mesh.triangles.row(f + 1) << b, b + segments, a + segments;
    }
  }
  return mesh;
}

// #V by `bones`: Gaussian weights minus noise, each row summing to 1.
Eigen::MatrixXd DenseWeights(const MatX3d& vertices, int bones, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(0, kNoise);
  Eigen::MatrixXd w(vertices.rows(), bones);
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    for (int b = 0; b < bones; ++b) {
      const double d = vertices(v, 0) - kLength * (b + 0.5) / bones;
      w(v, b) = std::exp(-(d * d) / (kSigma * kSigma));
    }
    w.row(v) /= w.row(v).sum();
    double taken = 0;
    for (int b = 0; b < bones; ++b) {
      const double n = noise(rng);
      w(v, b) -= n;
      taken += n;
    }
    Eigen::Index largest = 0;
    w.row(v).maxCoeff(&largest);
    w(v, largest) += taken;
  }
  return w;
}

rig::Skeleton Chain(int bones) {
  std::vector<rig::Bone> chain;
  for (int i = 0; i < bones; ++i) {
    chain.push_back(MakeBone(i - 1, Vec3(kLength * i / bones, 0, 0), kLength / bones));
    chain.back().weight_column = i;
  }
  return std::move(rig::Skeleton::Create(std::move(chain), "dense").value());
}

// #V by `influences` slots, row-major: the bones nearest each vertex along x, Gaussian weights.
rig::SkinWeights NearestWeights(const MatX3d& vertices, int bones, int influences) {
  const size_t slots = static_cast<size_t>(influences);
  std::vector<int32_t> ids(static_cast<size_t>(vertices.rows()) * slots);
  std::vector<double> weights(ids.size());
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    const double at = vertices(v, 0) / kLength * bones - 0.5;  // in bone middles
    const int first =
        std::clamp(static_cast<int>(std::ceil(at - 0.5 * influences)), 0, bones - influences);
    for (size_t k = 0; k < slots; ++k) {
      const int b = first + static_cast<int>(k);
      const double d = vertices(v, 0) - kLength * (b + 0.5) / bones;
      ids[static_cast<size_t>(v) * slots + k] = b;
      weights[static_cast<size_t>(v) * slots + k] = std::exp(-(d * d) / (kSigma * kSigma)) + 1e-9;
    }
  }
  return rig::SkinWeights::FromSparse(static_cast<int>(vertices.rows()), influences, ids, weights);
}

}  // namespace

rig::Rig MakeSparseTubeRig(int bones, int influences, int rings, int segments) {
  assert(influences >= 1 && influences <= bones);
  rig::Rig rig;
  rig.name = "sparse tube";
  rig.skeleton = Chain(bones);
  rig.mesh = Tube(rings, segments);
  rig.weights = NearestWeights(rig.mesh.vertices, bones, influences);
  return rig;
}

rig::Rig MakeDenseRig(int bones, int rings, int segments, unsigned seed) {
  rig::Rig rig;
  rig.name = "dense";
  rig.skeleton = Chain(bones);
  rig.mesh = Tube(rings, segments);
  Result<rig::SkinWeights> weights = rig::SkinWeights::FromDense(
      DenseWeights(rig.mesh.vertices, bones, seed), rig.skeleton, "dense");
  assert(weights.ok());
  rig.weights = std::move(weights).value();
  return rig;
}

}  // namespace marionette::testing
