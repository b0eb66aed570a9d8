#include "tests/support/random_ik_problem.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <tuple>
#include <utility>

#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"

namespace marionette::testing {
namespace {

constexpr std::uint64_t kSoakSeed = 0x5eed1c0ffee5eedULL;
constexpr int kMaxBones = 200;
constexpr int kMaxHandles = 8;
constexpr int kMaxPins = 3;

// splitmix64's finaliser: neighbouring indices get unrelated engine seeds.
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Draws from std::mt19937_64 (its output is fixed by the C++ standard); doubles come from its raw
// bits, so the problems are the same with every standard library.
class Random {
 public:
  explicit Random(std::uint64_t index) : engine_(Mix(index ^ kSoakSeed)) {}

  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  double LogUniform(double lo, double hi) { return lo * std::pow(hi / lo, Uniform()); }
  int Int(int lo, int hi) {  // [lo, hi]
    return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool Chance(double p) { return Uniform() < p; }
  double Sign() { return Chance(0.5) ? 1.0 : -1.0; }
  Vec3 InCube(double half) {
    return Vec3(Uniform(-half, half), Uniform(-half, half), Uniform(-half, half));
  }
  Vec3 Direction() {  // unit, uniform on the sphere
    for (;;) {
      const Vec3 v = InCube(1.0);
      if (v.squaredNorm() <= 1 && v.squaredNorm() > 1e-6) return v.normalized();
    }
  }
  Mat3 Rotation() {  // uniform over rotations: a unit quaternion uniform on the 3-sphere
    for (;;) {
      const Eigen::Vector4d q(Uniform(-1, 1), Uniform(-1, 1), Uniform(-1, 1), Uniform(-1, 1));
      if (q.squaredNorm() <= 1 && q.squaredNorm() > 1e-6) {
        return Quat(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
      }
    }
  }

 private:
  std::mt19937_64 engine_;
};

// What the whole rig shares.
struct RigStyle {
  double scale = 1;        // rig units per bone length
  bool stiffness = false;  // channels get random stiffness
  bool preferred = false;  // some bones get a preferred bend
};

// One channel's limits [lo, hi], degrees.
std::pair<double, double> RandomLimits(Random& r) {
  switch (r.Int(0, 9)) {
    case 0:
    case 1:
      return {-180.0, 180.0};
    case 2:
    case 3:
      return {-r.Uniform(0, 180), r.Uniform(0, 180)};
    case 4: {
      const double centre = r.Uniform(-170, 170), width = r.Uniform(0, 2);
      return {centre - width / 2, centre + width / 2};
    }
    case 5: {
      const double value = r.Chance(0.5) ? 0.0 : r.Uniform(-180, 180);
      return {value, value};
    }
    case 6:
      return r.Chance(0.5) ? std::pair{0.0, 150.0} : std::pair{-150.0, 0.0};
    case 7: {
      const double a = r.Uniform(10, 90), b = a + r.Uniform(0, 60);
      return r.Chance(0.5) ? std::pair{a, b} : std::pair{-b, -a};
    }
    case 8:
      return {-1e5, 1e5};
    default:
      return {0.0, 0.0};
  }
}

int RandomParent(Random& r, int i) {
  if (i == 0 || r.Chance(0.02)) return -1;
  return r.Chance(0.75) ? i - 1 : r.Int(0, i - 1);
}

Vec3 RestTip(const rig::Bone& b) { return b.rest_T * Vec3(b.length, 0, 0); }

// A tail at the parent's tip (4 in 5) or off it; a root at the origin or anywhere.
Vec3 RandomTail(Random& r, const std::vector<rig::Bone>& bones, int parent, double scale) {
  if (parent < 0) return bones.empty() && r.Chance(0.5) ? Vec3::Zero() : r.InCube(scale);
  const rig::Bone& p = bones[static_cast<size_t>(parent)];
  return r.Chance(0.8) ? RestTip(p) : Vec3(p.rest_T.translation() + r.InCube(scale));
}

rig::Bone RandomBone(Random& r, const std::vector<rig::Bone>& bones, const RigStyle& style) {
  static constexpr double kStiffness[] = {0.0, 0.0, 0.0, 0.3, 0.6, 0.95, 1.0};
  rig::Bone b;
  b.name = "bone_" + std::to_string(bones.size());
  b.parent = RandomParent(r, static_cast<int>(bones.size()));
  b.rest_T.linear() = r.Rotation();
  b.rest_T.translation() = RandomTail(r, bones, b.parent, style.scale);
  b.length = r.Chance(0.1) ? 0.0 : style.scale * r.LogUniform(0.02, 1.0);
  for (int c = 0; c < 3; ++c) std::tie(b.xzx_min[c], b.xzx_max[c]) = RandomLimits(r);
  if (style.stiffness) {
    for (int c = 0; c < 3; ++c) b.stiffness[c] = kStiffness[r.Int(0, 6)];
  }
  if (style.preferred && r.Chance(0.3)) b.preferred_xzx = Vec3(0, r.Sign() * 90, 0);
  return b;
}

// Locks `bone` and up to count − 1 of its ancestors: every channel min = max (0 or random).
void LockChain(Random& r, int bone, int count, std::vector<rig::Bone>* bones) {
  for (int b = bone; b >= 0 && count > 0; b = (*bones)[static_cast<size_t>(b)].parent, --count) {
    rig::Bone& locked = (*bones)[static_cast<size_t>(b)];
    for (int c = 0; c < 3; ++c) {
      locked.xzx_min[c] = locked.xzx_max[c] = r.Chance(0.5) ? 0.0 : r.Uniform(-180, 180);
    }
  }
}

int RandomBoneCount(Random& r) {
  const int n = static_cast<int>(std::floor(r.LogUniform(1.0, kMaxBones + 1.0)));
  return std::clamp(n, 1, kMaxBones);
}

rig::Skeleton RandomSkeleton(Random& r) {
  const int n = RandomBoneCount(r);
  RigStyle style;
  style.scale = r.LogUniform(0.01, 100);
  style.stiffness = r.Chance(0.25);
  style.preferred = r.Chance(0.25);
  std::vector<rig::Bone> bones;
  for (int i = 0; i < n; ++i) bones.push_back(RandomBone(r, bones, style));
  if (r.Chance(0.03)) {
    for (int i = 0; i < n; ++i) LockChain(r, i, 1, &bones);  // every channel of the rig
  } else if (r.Chance(0.25)) {
    for (int k = r.Int(1, 2); k > 0; --k) LockChain(r, r.Int(0, n - 1), r.Int(1, 10), &bones);
  }
  Result<rig::Skeleton> skeleton = rig::Skeleton::Create(std::move(bones), "soak");
  if (!skeleton.ok()) {  // a generator bug: every drawn bone is valid by construction
    std::fprintf(stderr, "random skeleton invalid: %s\n", skeleton.error().message.c_str());
    std::abort();
  }
  return std::move(skeleton).value();
}

// Uniform within [lo, hi] capped to ±180° (lo when the capped range is empty).
double InLimits(Random& r, double lo, double hi) {
  const double a = std::max(lo, -180.0), b = std::min(hi, 180.0);
  return a < b ? r.Uniform(a, b) : lo;
}

std::vector<Vec3> RandomInLimitPose(Random& r, const rig::Skeleton& s) {
  std::vector<Vec3> xzx(static_cast<size_t>(s.size()));
  for (int i = 0; i < s.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      xzx[static_cast<size_t>(i)][c] = InLimits(r, s.bone(i).xzx_min[c], s.bone(i).xzx_max[c]);
    }
  }
  return xzx;
}

// Rest clamped into the limits (3 in 10), else per channel: in the limits, rest, or on a limit.
std::vector<Vec3> RandomStartPose(Random& r, const rig::Skeleton& s) {
  const bool rest = r.Chance(0.3);
  std::vector<Vec3> xzx(static_cast<size_t>(s.size()));
  for (int i = 0; i < s.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double lo = s.bone(i).xzx_min[c], hi = s.bone(i).xzx_max[c], u = r.Uniform();
      double& v = xzx[static_cast<size_t>(i)][c];
      if (rest || (u >= 0.6 && u < 0.85)) {
        v = std::clamp(0.0, lo, hi);
      } else {
        v = u < 0.6 ? InLimits(r, lo, hi) : (r.Chance(0.5) ? lo : hi);
      }
    }
  }
  return xzx;
}

int RandomChain(Random& r) { return r.Chance(0.4) ? 0 : r.Int(1, 6); }

double RandomWeight(Random& r) {
  const double u = r.Uniform();
  if (u < 0.7) return 1.0;
  return u < 0.9 ? r.Uniform(0, 3) : 0.0;
}

TargetKind RandomTargetKind(Random& r) {
  const double u = r.Uniform();
  if (u < 0.35) return TargetKind::kReachable;
  if (u < 0.5) return TargetKind::kCoincident;
  if (u < 0.65) return TargetKind::kAtRoot;
  if (u < 0.85) return TargetKind::kFar;
  return TargetKind::kDenormal;
}

int RootOf(const rig::Skeleton& s, int bone) {
  while (s.bone(bone).parent >= 0) bone = s.bone(bone).parent;
  return bone;
}

// Per axis ±10^u with u uniform in [−320, −308]: subnormal doubles (below 2.2e-308).
Vec3 DenormalOffset(Random& r) {
  Vec3 offset;
  for (int k = 0; k < 3; ++k) offset[k] = r.Sign() * std::pow(10.0, r.Uniform(-320, -308));
  return offset;
}

// 1e6 rig sizes from `root` (3 in 4), farther (up to 1e300 rig sizes), or infinite per axis.
Vec3 FarTarget(Random& r, const Vec3& root, double size) {
  const double u = r.Uniform();
  if (u < 0.75) return root + r.Direction() * (1e6 * size);
  if (u < 0.95) return root + r.Direction() * (size * std::pow(10.0, r.Uniform(6, 300)));
  const double inf = std::numeric_limits<double>::infinity();
  Vec3 target = root;
  target[r.Int(0, 2)] = r.Sign() * inf;
  if (r.Chance(0.5)) target[r.Int(0, 2)] = r.Sign() * inf;
  return target;
}

// Bone tips and tails of a pose, posed space (#bones each).
struct PosedPoints {
  std::vector<Vec3> tips, tails;
};

PosedPoints PointsOf(const rig::Skeleton& s, const std::vector<Vec3>& xzx) {
  const AffineList transforms = kinematics::PosedTransforms(s, xzx);
  return {kinematics::TransformedTips(s, transforms), kinematics::TransformedTails(s, transforms)};
}

Vec3 RandomTarget(Random& r, const rig::Skeleton& s, const PosedPoints& start, int bone,
                  TargetKind kind) {
  const Vec3& tip = start.tips[static_cast<size_t>(bone)];
  const Vec3& root = start.tails[static_cast<size_t>(RootOf(s, bone))];
  switch (kind) {
    case TargetKind::kReachable:
      return PointsOf(s, RandomInLimitPose(r, s)).tips[static_cast<size_t>(bone)];
    case TargetKind::kCoincident:
      return tip;
    case TargetKind::kAtRoot:
      return root;
    case TargetKind::kFar:
      return FarTarget(r, root, s.RestSize());
    case TargetKind::kDenormal:
      return (r.Chance(0.7) ? tip : root) + DenormalOffset(r);
  }
  return tip;
}

void AddHandles(Random& r, const rig::Skeleton& s, const std::vector<Vec3>& start,
                RandomIkProblem* p) {
  const PosedPoints points = PointsOf(s, start);
  for (int k = r.Int(1, std::min(kMaxHandles, s.size())); k > 0; --k) {
    ik::IkHandle handle;
    handle.bone = r.Int(0, s.size() - 1);
    p->target_kinds.push_back(RandomTargetKind(r));
    handle.target = RandomTarget(r, s, points, handle.bone, p->target_kinds.back());
    handle.weight = RandomWeight(r);
    handle.chain = RandomChain(r);
    p->problem.handles.push_back(handle);
  }
}

void AddPinsAndLocks(Random& r, const rig::Skeleton& s, ik::IkProblem* problem) {
  const int pins = r.Chance(0.5) ? 0 : r.Int(1, std::min(kMaxPins, s.size()));
  for (int k = 0; k < pins; ++k) {
    problem->pins.push_back({r.Int(0, s.size() - 1), r.Chance(0.5), RandomChain(r)});
  }
  if (r.Chance(0.2)) {
    for (int k = r.Int(1, 3); k > 0; --k) problem->locked_bones.push_back(r.Int(0, s.size() - 1));
  }
  if (r.Chance(0.1)) problem->pin_pose = RandomInLimitPose(r, s);
  if (r.Chance(0.1)) {  // a reference pose, sometimes outside the limits (the solver clamps it)
    problem->reference = RandomInLimitPose(r, s);
    if (r.Chance(0.5)) {
      for (Vec3& xzx : problem->reference) xzx += r.InCube(360);
    }
  }
}

ik::FastSolverOptions RandomOptions(Random& r, double budget_microseconds) {
  ik::FastSolverOptions options;
  options.max_microseconds = budget_microseconds;
  if (r.Chance(0.2)) {
    options.max_restarts = 0;
    if (r.Chance(0.5)) {
      options.max_change_degrees = 10;
      options.reach_search_restarts = 0;
    }
  }
  return options;
}

}  // namespace

std::string_view TargetKindName(TargetKind kind) {
  switch (kind) {
    case TargetKind::kReachable:
      return "reachable";
    case TargetKind::kCoincident:
      return "coincident";
    case TargetKind::kAtRoot:
      return "root";
    case TargetKind::kFar:
      return "far";
    case TargetKind::kDenormal:
      return "denormal";
  }
  return "reachable";
}

RandomIkProblem MakeRandomIkProblem(std::uint64_t index, double budget_microseconds) {
  Random r(index);
  RandomIkProblem p;
  p.index = index;
  p.skeleton = RandomSkeleton(r);
  p.start = RandomStartPose(r, p.skeleton);
  AddHandles(r, p.skeleton, p.start, &p);
  AddPinsAndLocks(r, p.skeleton, &p.problem);
  p.options = RandomOptions(r, budget_microseconds);
  const Status valid = ik::ValidateIkProblem(p.skeleton, p.problem);
  if (!valid.ok()) {  // a generator bug: every drawn problem is valid by construction
    std::fprintf(stderr, "random IK problem %llu invalid: %s\n",
                 static_cast<unsigned long long>(index), valid.error().message.c_str());
    std::abort();
  }
  return p;
}

std::string DescribeRandomIkProblem(const RandomIkProblem& p) {
  std::string text = "problem " + std::to_string(p.index) + ": " +
                     std::to_string(p.skeleton.size()) + " bones, handles";
  for (TargetKind kind : p.target_kinds) text += " " + std::string(TargetKindName(kind));
  text += ", " + std::to_string(p.problem.pins.size()) + " pins, " +
          std::to_string(p.problem.locked_bones.size()) + " locked, restarts " +
          std::to_string(p.options.max_restarts);
  if (p.options.max_change_degrees > 0) text += ", change cap 10°";
  return text;
}

}  // namespace marionette::testing
