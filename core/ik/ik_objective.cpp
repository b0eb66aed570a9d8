#include "core/ik/ik_objective.h"

#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/tip_jacobian.h"

namespace marionette::ik {

IkObjective::IkObjective(const rig::Skeleton& skeleton, const IkSetup& setup)
    : skeleton_(skeleton), setup_(setup) {}

std::vector<Vec3> IkObjective::ResidualTips(const Eigen::VectorXd& theta) const {
  kinematics::ForwardKinematics(skeleton_, kinematics::PoseFromEulerAngles(UnflattenAngles(theta)),
                                &transforms_);
  std::vector<Vec3> tips;
  tips.reserve(setup_.bones.size());
  for (int b : setup_.bones) {
    const rig::Bone& bone = skeleton_.bone(b);
    tips.push_back(transforms_[static_cast<size_t>(b)] * (bone.rest_T * Vec3(bone.length, 0, 0)));
  }
  return tips;
}

double IkObjective::EnergyOfTips(const std::vector<Vec3>& tips) const {
  double energy = 0;
  for (size_t k = 0; k < tips.size(); ++k) {
    energy += setup_.weights[k] * (tips[k] - setup_.targets[k]).squaredNorm();
  }
  return energy;
}

double IkObjective::Energy(const Eigen::VectorXd& theta) const {
  return EnergyOfTips(ResidualTips(theta));
}

Eigen::MatrixXd IkObjective::Jacobian(const Eigen::VectorXd& theta) const {
  const std::vector<Vec3> xzx = UnflattenAngles(theta);
  kinematics::ForwardKinematics(skeleton_, kinematics::PoseFromEulerAngles(xzx), &transforms_);
  Eigen::MatrixXd jacobian;
  kinematics::TipJacobian(skeleton_, xzx, transforms_, setup_.bones, &jacobian);
  return jacobian;
}

Eigen::MatrixXd IkObjective::JacobianFrom(const Eigen::VectorXd& theta,
                                          const AffineList& transforms) const {
  Eigen::MatrixXd jacobian;
  kinematics::TipJacobian(skeleton_, UnflattenAngles(theta), transforms, setup_.bones, &jacobian);
  return jacobian;
}

Eigen::MatrixXd IkObjective::FiniteDifferenceJacobian(const Eigen::VectorXd& theta,
                                                      double h) const {
  const std::vector<Vec3> base = ResidualTips(theta);
  Eigen::MatrixXd jacobian(3 * static_cast<Eigen::Index>(base.size()), theta.size());
  Eigen::VectorXd shifted = theta;
  for (Eigen::Index j = 0; j < theta.size(); ++j) {
    shifted[j] = theta[j] + h;
    const std::vector<Vec3> tips = ResidualTips(shifted);
    for (size_t k = 0; k < tips.size(); ++k) {
      jacobian.block<3, 1>(3 * static_cast<Eigen::Index>(k), j) = (tips[k] - base[k]) / h;
    }
    shifted[j] = theta[j];
  }
  return jacobian;
}

Eigen::VectorXd IkObjective::Gradient(const Eigen::VectorXd& theta,
                                      const Eigen::MatrixXd& jacobian) const {
  const std::vector<Vec3> tips = ResidualTips(theta);
  Eigen::VectorXd weighted(3 * static_cast<Eigen::Index>(tips.size()));
  for (size_t k = 0; k < tips.size(); ++k) {
    weighted.segment<3>(3 * static_cast<Eigen::Index>(k)) =
        2.0 * setup_.weights[k] * (tips[k] - setup_.targets[k]);
  }
  return jacobian.transpose() * weighted;
}

}  // namespace marionette::ik
