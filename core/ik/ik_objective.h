// The IK objective of DESIGN §2: E(θ) = Σ_k w_k ‖x_k(θ) − q_k‖² over the residual tips, with
// ∇E = Jᵀ · 2 W (x − q). θ is the flat 3·#bones vector of xzx angles in degrees; tips and
// targets are in posed space; J is 3·#residuals by 3·#bones, per degree.
#pragma once

#include <vector>

#include "core/ik/ik_problem.h"

namespace marionette::ik {

class IkObjective {
 public:
  // Keeps references: `skeleton` and `setup` must outlive the objective. Not thread-safe (it
  // reuses a scratch buffer for the bone transforms).
  IkObjective(const rig::Skeleton& skeleton, const IkSetup& setup);

  double Energy(const Eigen::VectorXd& theta) const;
  // The residual tips x_k(θ), posed space (#residuals).
  std::vector<Vec3> ResidualTips(const Eigen::VectorXd& theta) const;
  // E from tips already computed by ResidualTips.
  double EnergyOfTips(const std::vector<Vec3>& tips) const;

  // Analytic J (kinematics::TipJacobian) of the residual tips.
  Eigen::MatrixXd Jacobian(const Eigen::VectorXd& theta) const;
  // J by forward differences: column j = (x(θ + h e_j) − x(θ)) / h, h in degrees.
  Eigen::MatrixXd FiniteDifferenceJacobian(const Eigen::VectorXd& theta, double h) const;
  // ∇E = Jᵀ · 2 W (x − q) for a given J (analytic or finite-difference).
  Eigen::VectorXd Gradient(const Eigen::VectorXd& theta, const Eigen::MatrixXd& jacobian) const;

  // The bone transforms of the θ given to the most recent ResidualTips / Energy / Jacobian.
  const AffineList& last_transforms() const { return transforms_; }
  // J at θ from bone transforms already computed for it (no forward kinematics).
  Eigen::MatrixXd JacobianFrom(const Eigen::VectorXd& theta, const AffineList& transforms) const;

  const IkSetup& setup() const { return setup_; }
  const rig::Skeleton& skeleton() const { return skeleton_; }

 private:
  const rig::Skeleton& skeleton_;
  const IkSetup& setup_;
  mutable AffineList transforms_;
};

}  // namespace marionette::ik
