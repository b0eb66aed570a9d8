#include "core/rig/make_bone.h"

namespace marionette::rig {

Bone MakeBone(const std::string& name, int parent, const Vec3& tail, const Vec3& tip,
              const Vec3& bend_toward) {
  const Vec3 x = (tip - tail).normalized();
  const Vec3 y = (bend_toward - bend_toward.dot(x) * x).normalized();
  Bone bone;
  bone.name = name;
  bone.parent = parent;
  bone.rest_T = Affine::Identity();
  bone.rest_T.linear() << x, y, x.cross(y);
  bone.rest_T.translation() = tail;
  bone.length = (tip - tail).norm();
  return bone;
}

}  // namespace marionette::rig
