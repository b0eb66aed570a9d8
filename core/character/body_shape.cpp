#include "core/character/body_shape.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>

namespace marionette::character {
namespace {

// Polynomial smooth minimum (radius k): min(a, b) where |a − b| ≥ k, rounded in between.
double SmoothMin(double a, double b, double k) {
  if (k <= 0) return std::min(a, b);
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

class PartBuilder {
 public:
  explicit PartBuilder(const rig::Skeleton& skeleton) : skeleton_(skeleton) {}

  Vec3 Tail(const std::string& name) const { return Bone(name).rest_T.translation(); }
  Vec3 Tip(const std::string& name) const {
    const rig::Bone& bone = Bone(name);
    return bone.rest_T * Vec3(bone.length, 0, 0);
  }
  // The bone's canonical z axis in rest space (across the palm for hands and fingers).
  Vec3 Across(const std::string& name) const { return Bone(name).rest_T.linear().col(2); }

  void Add(const Vec3& a, const Vec3& b, double ra, double rb, double blend) {
    parts_.push_back({a, b, ra, rb, blend});
  }
  void AlongBone(const std::string& name, double ra, double rb, double blend) {
    Add(Tail(name), Tip(name), ra, rb, blend);
  }
  // Two capsules side by side across the bone: a flat paddle (palm, fingers).
  void FlatAlongBone(const std::string& name, double half_width, double ra, double rb,
                     double blend) {
    const Vec3 w = half_width * Across("hand.L");
    Add(Tail(name) + w, Tip(name) + w, ra, rb, blend);
    Add(Tail(name) - w, Tip(name) - w, ra, rb, blend);
  }

  std::vector<Capsule> Take() { return std::move(parts_); }

 private:
  const rig::Bone& Bone(const std::string& name) const {
    const int index = skeleton_.FindBone(name);
    assert(index >= 0 && "BodyShape needs the humanoid skeleton's bone names");
    return skeleton_.bone(index);
  }

  const rig::Skeleton& skeleton_;
  std::vector<Capsule> parts_;
};

void AddTrunkAndHead(PartBuilder* b) {
  b->Add({-0.09, 0.98, 0}, {0.09, 0.98, 0}, 0.115, 0.115, 0);               // pelvis
  b->Add({-0.065, 1.15, 0.005}, {0.065, 1.15, 0.005}, 0.105, 0.105, 0.14);  // belly
  b->Add({-0.085, 1.32, 0}, {0.085, 1.32, 0}, 0.12, 0.12, 0.14);            // chest
  b->Add({-0.07, 1.40, -0.005}, {0.07, 1.40, -0.005}, 0.1, 0.1, 0.08);      // upper chest
  b->Add({0, 1.42, -0.005}, {0, 1.60, 0.01}, 0.052, 0.048, 0.04);           // neck
  b->Add({0, 1.665, 0.015}, {0, 1.74, 0.005}, 0.10, 0.095, 0.04);           // head
  b->Add({0, 1.70, 0.095}, {0, 1.685, 0.118}, 0.016, 0.014, 0.015);         // nose
}

void AddLeftArm(PartBuilder* b) {
  b->Add({0.07, 1.42, 0}, b->Tail("upper_arm.L"), 0.062, 0.055, 0.05);  // shoulder
  b->AlongBone("upper_arm.L", 0.052, 0.042, 0.04);
  b->AlongBone("forearm.L", 0.042, 0.032, 0.03);
  b->FlatAlongBone("hand.L", 0.018, 0.022, 0.02, 0.02);
  b->FlatAlongBone("finger.01.L", 0.014, 0.017, 0.016, 0.008);
  b->FlatAlongBone("finger.02.L", 0.014, 0.016, 0.015, 0.008);
  b->FlatAlongBone("finger.03.L", 0.014, 0.015, 0.013, 0.008);
  b->AlongBone("thumb.01.L", 0.019, 0.016, 0.012);
  b->AlongBone("thumb.02.L", 0.016, 0.013, 0.008);
}

void AddLeftLeg(PartBuilder* b) {
  b->Add({0.07, 0.95, -0.06}, {0.07, 0.95, -0.06}, 0.09, 0.09, 0.05);  // buttock
  b->AlongBone("thigh.L", 0.08, 0.058, 0.05);
  b->AlongBone("shin.L", 0.056, 0.04, 0.04);
  b->Add({0.115, 0.05, -0.045}, {0.12, 0.032, 0.12}, 0.045, 0.035, 0.03);  // foot, heel to ball
  b->Add({0.12, 0.03, 0.12}, b->Tip("toe.L") + Vec3(0, 0.007, 0), 0.032, 0.026, 0.02);
}

}  // namespace

double Capsule::Distance(const Vec3& p) const {
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (p - (a + t * ab)).norm() - (radius_a + t * (radius_b - radius_a));
}

BodyShape::BodyShape(const rig::Skeleton& skeleton) {
  PartBuilder centre(skeleton), left(skeleton);
  AddTrunkAndHead(&centre);
  AddLeftArm(&left);
  AddLeftLeg(&left);
  centre_parts_ = centre.Take();
  left_parts_ = left.Take();
}

double BodyShape::Field(const Vec3& p) const {
  // Mirror symmetric by construction: the left half's parts and their mirror images, at |x|.
  const Vec3 q(std::abs(p.x()), p.y(), p.z());
  const Vec3 mirrored(-q.x(), q.y(), q.z());
  double d = std::numeric_limits<double>::infinity();
  for (const Capsule& part : centre_parts_) d = SmoothMin(d, part.Distance(q), part.blend);
  for (const Capsule& part : left_parts_) {
    d = SmoothMin(d, part.Distance(q), part.blend);
    d = SmoothMin(d, part.Distance(mirrored), part.blend);
  }
  return d;
}

Vec3 BodyShape::Gradient(const Vec3& p) const {
  const double h = 1e-6;
  Vec3 g;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 step = Vec3::Zero();
    step[axis] = h;
    g[axis] = (Field(p + step) - Field(p - step)) / (2 * h);
  }
  return g;
}

Vec3 BodyShape::BoxMin() const {
  const Vec3 max = BoxMax();
  Vec3 box(-max.x(), std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity());
  for (const std::vector<Capsule>* parts : {&centre_parts_, &left_parts_}) {
    for (const Capsule& part : *parts) {
      const double r = std::max(part.radius_a, part.radius_b);
      box = box.cwiseMin(part.a - Vec3::Constant(r)).cwiseMin(part.b - Vec3::Constant(r));
    }
  }
  return box;
}

Vec3 BodyShape::BoxMax() const {
  Vec3 box = Vec3::Constant(-std::numeric_limits<double>::infinity());
  for (const std::vector<Capsule>* parts : {&centre_parts_, &left_parts_}) {
    for (const Capsule& part : *parts) {
      const double r = std::max(part.radius_a, part.radius_b);
      box = box.cwiseMax(part.a + Vec3::Constant(r)).cwiseMax(part.b + Vec3::Constant(r));
    }
  }
  return box;  // the right half is the left's mirror image: no further in x than the left
}

}  // namespace marionette::character
