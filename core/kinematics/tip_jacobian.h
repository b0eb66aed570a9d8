// Analytic Jacobian of bone tips with respect to twist-bend-twist angles (DESIGN §2).
//
// With F_i = T_i · rest_T_i · R_iᵀ (the bone's rest frame carried by its parent, posed space),
// o_i = F_i · 0 the posed joint, and R_i = Rx(θ3) Rz(θ2) Rx(θ1), the world rotation axes are
//   θ3: F_i.linear · e_x,  θ2: F_i.linear · Rx(θ3) · e_z,  θ1: F_i.linear · Rx(θ3) · Rz(θ2) · e_x,
// and every tip x_b below bone i (or of i itself) moves as ∂x_b/∂θ = (π/180) · axis × (x_b − o_i).
#pragma once

#include <span>

#include "core/base/math_types.h"
#include "core/rig/skeleton.h"

namespace marionette::kinematics {

// F_i = T_i · rest_T_i · R_iᵀ: the frame bone i's channels act in (canonical -> posed space).
Affine ChannelFrame(const rig::Skeleton& skeleton, std::span<const Vec3> xzx_degrees,
                    const AffineList& transforms, int bone);

// The three world axes (posed space, unit) of bone i's channels θ1, θ2, θ3 as columns, and its
// posed joint position *joint. `transforms` are FK of `xzx_degrees` (#bones each).
Mat3 ChannelAxes(const rig::Skeleton& skeleton, std::span<const Vec3> xzx_degrees,
                 const AffineList& transforms, int bone, Vec3* joint);

// Output: *jacobian resized to (3 · tip_bones.size()) by (3 · #bones); rows 3k..3k+2 are the
// posed-space tip of tip_bones[k], column 3i + c is the derivative by channel θ_{c+1} of bone i,
// per degree. Columns of bones that are not an ancestor-or-self of a tip are zero.
void TipJacobian(const rig::Skeleton& skeleton, std::span<const Vec3> xzx_degrees,
                 const AffineList& transforms, std::span<const int> tip_bones,
                 Eigen::MatrixXd* jacobian);

}  // namespace marionette::kinematics
