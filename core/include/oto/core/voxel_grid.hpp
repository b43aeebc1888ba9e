#pragma once
// Dense index of axis-aligned voxels over a box, aligned to multiples of the
// voxel size in W (so voxel boundaries do not depend on the box).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <optional>

namespace oto {

class VoxelGrid {
 public:
  VoxelGrid() = default;
  VoxelGrid(const Eigen::AlignedBox3d& box_W, double voxel_m) : voxel_m_(voxel_m) {
    for (int a = 0; a < 3; ++a) {
      first_[a] = static_cast<int64_t>(std::floor(box_W.min()[a] / voxel_m));
      const auto last = static_cast<int64_t>(std::floor(box_W.max()[a] / voxel_m));
      dims_[a] = last - first_[a] + 1;
    }
  }
  VoxelGrid(const Eigen::Matrix<int64_t, 3, 1>& first, const Eigen::Matrix<int64_t, 3, 1>& dims,
            double voxel_m)
      : voxel_m_(voxel_m), first_(first), dims_(dims) {}

  double voxel_m() const { return voxel_m_; }
  size_t size() const { return static_cast<size_t>(dims_.prod()); }
  const Eigen::Matrix<int64_t, 3, 1>& first() const { return first_; }
  const Eigen::Matrix<int64_t, 3, 1>& dims() const { return dims_; }

  // Global integer coordinates of the voxel holding p (not bounded by the grid).
  Eigen::Matrix<int64_t, 3, 1> key(const Eigen::Vector3f& p) const {
    return {static_cast<int64_t>(std::floor(p.x() / voxel_m_)),
            static_cast<int64_t>(std::floor(p.y() / voxel_m_)),
            static_cast<int64_t>(std::floor(p.z() / voxel_m_))};
  }
  std::optional<size_t> index(const Eigen::Vector3f& p) const { return index_of_key(key(p)); }
  std::optional<size_t> index_of_key(const Eigen::Matrix<int64_t, 3, 1>& k) const {
    const Eigen::Matrix<int64_t, 3, 1> l = k - first_;
    if ((l.array() < 0).any() || (l.array() >= dims_.array()).any()) return std::nullopt;
    return static_cast<size_t>((l.z() * dims_.y() + l.y()) * dims_.x() + l.x());
  }
  // Local (0-based) coordinates of a grid index, and back.
  Eigen::Matrix<int64_t, 3, 1> local(size_t index) const {
    const auto i = static_cast<int64_t>(index);
    return {i % dims_.x(), (i / dims_.x()) % dims_.y(), i / (dims_.x() * dims_.y())};
  }
  bool contains_local(int64_t x, int64_t y, int64_t z) const {
    return x >= 0 && y >= 0 && z >= 0 && x < dims_.x() && y < dims_.y() && z < dims_.z();
  }
  size_t index_of_local(int64_t x, int64_t y, int64_t z) const {
    return static_cast<size_t>((z * dims_.y() + y) * dims_.x() + x);
  }
  Eigen::Vector3d center(size_t index) const {
    const auto i = static_cast<int64_t>(index);
    return center_of_local(i % dims_.x(), (i / dims_.x()) % dims_.y(), i / (dims_.x() * dims_.y()));
  }
  Eigen::Vector3d center_of_local(int64_t x, int64_t y, int64_t z) const {
    return (Eigen::Vector3d(x + first_.x(), y + first_.y(), z + first_.z()).array() + 0.5) * voxel_m_;
  }

 private:
  double voxel_m_ = 0.5;
  Eigen::Matrix<int64_t, 3, 1> first_{0, 0, 0};
  Eigen::Matrix<int64_t, 3, 1> dims_{0, 0, 0};
};

}  // namespace oto
