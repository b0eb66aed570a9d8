// Shared Eigen aliases. All transforms are rigid or affine 3D maps stored as Eigen::Affine3d
// (4x4 storage, last row implicit 0 0 0 1); all lengths are in the rig's units (metres for
// seed rigs unless stated), all editable angles in degrees.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace marionette {

using Affine = Eigen::Affine3d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
// Four numbers without Eigen's 16/32-byte alignment, so that structs holding them can live in
// plain std::vector and be sorted (std::stable_sort's buffer is not over-aligned): a
// quaternion's (x, y, z, w) as stored.
using Vec4 = Eigen::Matrix<double, 4, 1, Eigen::DontAlign>;

// #rows by 3 arrays (vertex positions, normals, triangle indices), row-major like a vertex buffer.
using MatX3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using MatX3i = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;
using MatX3f = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;

// One transform per bone; Eigen's aligned allocator keeps the fixed-size storage aligned.
using AffineList = std::vector<Affine, Eigen::aligned_allocator<Affine>>;

}  // namespace marionette
