#include "core/character/humanoid_skeleton.h"

#include <cassert>
#include <optional>
#include <string>
#include <vector>

#include "core/rig/make_bone.h"

namespace marionette::character {
namespace {

// One bone of the table: positions in rest space (metres), limits in degrees.
struct BoneSpec {
  std::string name;
  std::string parent;  // "" for the root
  Vec3 tail, tip;
  Vec3 bend_towards;  // the tip's direction of motion for a positive bend (made orthogonal)
  Vec3 min, max;      // xzx limits
};

const Vec3 kUp(0, 1, 0), kForward(0, 0, 1), kBack(0, 0, -1);
// The arm hangs 40° below horizontal; the palm faces down and in, perpendicular to it.
const Vec3 kArm(0.76604444311897801, -0.64278760968653925, 0);
const Vec3 kPalm(-0.64278760968653925, -0.76604444311897801, 0);

Vec3 Along(const Vec3& from, double length) { return from + length * kArm; }

std::vector<BoneSpec> CentreBones() {
  return {
      {"hips", "", {0, 0.98, 0}, {0, 1.08, 0}, kForward, {-180, -90, -180}, {180, 90, 180}},
      {"spine.001", "hips", {0, 1.08, 0}, {0, 1.20, 0}, kForward, {-30, -25, -30}, {30, 40, 30}},
      {"spine.002",
       "spine.001",
       {0, 1.20, 0},
       {0, 1.32, 0},
       kForward,
       {-30, -25, -30},
       {30, 40, 30}},
      {"spine.003",
       "spine.002",
       {0, 1.32, 0},
       {0, 1.45, 0},
       kForward,
       {-30, -25, -30},
       {30, 40, 30}},
      {"neck", "spine.003", {0, 1.45, 0}, {0, 1.56, 0.01}, kForward, {-40, -40, -40}, {40, 50, 40}},
      {"head", "neck", {0, 1.56, 0.01}, {0, 1.80, 0.01}, kForward, {-45, -40, -45}, {45, 40, 45}},
  };
}

// The left side; the right side is its mirror image.
std::vector<BoneSpec> LeftBones() {
  const Vec3 shoulder(0.18, 1.43, -0.01), elbow = Along(shoulder, 0.29) + Vec3(0, 0, 0.012);
  const Vec3 wrist = Along(elbow, 0.26), knuckle = Along(wrist, 0.085);
  const Vec3 finger2 = Along(knuckle, 0.04), finger3 = Along(finger2, 0.03);
  const Vec3 thumb1(0.62, 1.06, 0.03), thumb2(0.64, 1.035, 0.07), thumb3(0.655, 1.02, 0.10);
  const Vec3 hip(0.105, 0.95, 0), knee(0.11, 0.52, 0), ankle(0.115, 0.09, -0.02);
  const Vec3 ball(0.12, 0.025, 0.12), toe_tip(0.12, 0.02, 0.19);
  return {
      {"clavicle.L", "spine.003", {0.03, 1.43, 0.02}, shoulder, kUp, {-15, -15, -15}, {15, 30, 15}},
      {"upper_arm.L", "clavicle.L", shoulder, elbow, kForward, {-100, -90, -100}, {100, 135, 100}},
      {"forearm.L", "upper_arm.L", elbow, wrist, kForward, {0, 0, -80}, {0, 145, 80}},
      {"hand.L", "forearm.L", wrist, knuckle, kPalm, {-20, -70, -30}, {20, 80, 30}},
      {"thumb.01.L", "hand.L", thumb1, thumb2, kPalm, {-30, -20, -30}, {30, 60, 30}},
      {"thumb.02.L", "thumb.01.L", thumb2, thumb3, kPalm, {0, 0, 0}, {0, 80, 0}},
      {"finger.01.L", "hand.L", knuckle, finger2, kPalm, {0, -10, -10}, {0, 90, 10}},
      {"finger.02.L", "finger.01.L", finger2, finger3, kPalm, {0, 0, 0}, {0, 100, 0}},
      {"finger.03.L", "finger.02.L", finger3, Along(finger3, 0.025), kPalm, {0, 0, 0}, {0, 100, 0}},
      {"thigh.L", "hips", hip, knee, kForward, {-90, -30, -60}, {90, 120, 60}},
      {"shin.L", "thigh.L", knee, ankle, kBack, {0, 0, -15}, {0, 150, 15}},
      {"foot.L", "shin.L", ankle, ball, kUp, {0, -45, -25}, {0, 35, 25}},
      {"toe.L", "foot.L", ball, toe_tip, kUp, {0, -30, 0}, {0, 60, 0}},
  };
}

std::string MirroredName(const std::string& name) { return name.substr(0, name.size() - 2) + ".R"; }

BoneSpec Mirrored(const BoneSpec& left) {
  const Vec3 m(-1, 1, 1);
  BoneSpec right = left;
  right.name = MirroredName(left.name);
  if (left.parent.ends_with(".L")) right.parent = MirroredName(left.parent);
  right.tail = left.tail.cwiseProduct(m);
  right.tip = left.tip.cwiseProduct(m);
  right.bend_towards = left.bend_towards.cwiseProduct(m);
  right.min = Vec3(-left.max.x(), left.min.y(), -left.max.z());
  right.max = Vec3(-left.min.x(), left.max.y(), -left.min.z());
  return right;
}

rig::Bone MakeBone(const BoneSpec& spec, int parent, int index) {
  rig::Bone bone = rig::MakeBone(spec.name, parent, spec.tail, spec.tip, spec.bend_towards);
  bone.xzx_min = spec.min;
  bone.xzx_max = spec.max;
  bone.weight_column = index;
  return bone;
}

// How the fast IK solver treats the body (rig::Bone::stiffness, preferred_xzx): the hips and
// the spine move only when the limbs cannot reach, the clavicles a little more readily; elbows
// and knees fold forward and backward from straight.
struct IkTuning {
  std::string prefix;  // bones whose name starts with it
  Vec3 stiffness;
  std::optional<Vec3> preferred_xzx;
};

const std::vector<IkTuning>& IkTunings() {
  static const std::vector<IkTuning> tunings = {
      {"hips", Vec3::Constant(0.95), std::nullopt},
      {"spine.", Vec3::Constant(0.85), std::nullopt},
      {"neck", Vec3::Constant(0.7), std::nullopt},
      {"clavicle.", Vec3::Constant(0.5), std::nullopt},
      {"forearm.", Vec3(0, 0, 0.8), Vec3(0, 90, 0)},
      {"shin.", Vec3(0, 0, 0.8), Vec3(0, 90, 0)},
      {"foot.", Vec3(0, 0.6, 0.6), std::nullopt},
      {"hand.", Vec3(0.3, 0.3, 0.3), std::nullopt},
  };
  return tunings;
}

void Tune(rig::Bone* bone) {
  for (const IkTuning& tuning : IkTunings()) {
    if (!bone->name.starts_with(tuning.prefix)) continue;
    bone->stiffness = tuning.stiffness;
    bone->preferred_xzx = tuning.preferred_xzx;
  }
}

}  // namespace

rig::Skeleton HumanoidSkeleton() {
  std::vector<BoneSpec> specs = CentreBones();
  const std::vector<BoneSpec> left = LeftBones();
  specs.insert(specs.end(), left.begin(), left.end());
  for (const BoneSpec& spec : left) specs.push_back(Mirrored(spec));
  std::vector<rig::Bone> bones;
  for (size_t b = 0; b < specs.size(); ++b) {
    int parent = -1;
    for (size_t p = 0; p < b; ++p) {
      if (specs[p].name == specs[b].parent) parent = static_cast<int>(p);
    }
    bones.push_back(MakeBone(specs[b], parent, static_cast<int>(b)));
    Tune(&bones.back());
  }
  auto skeleton = rig::Skeleton::Create(std::move(bones), "humanoid");
  assert(skeleton.ok());
  return std::move(skeleton).value();
}

}  // namespace marionette::character
