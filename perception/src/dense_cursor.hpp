#pragma once
// A cell walked through the dense grid one axis step at a time (a 3D DDA):
// its dense index and whether it lies in the grid follow each step, which is
// cheaper than converting its coordinates at every cell. Used by the map
// fusion's ray walk and by line of sight.

#include <cstdint>

namespace oto::perception::detail {

class DenseCursor {
 public:
  // local: the cell's grid coordinates (it may lie outside the grid);
  // dims: the grid's size in cells, x fastest.
  DenseCursor(const int64_t (&local)[3], const int64_t (&dims)[3]) {
    int64_t stride = 1;
    for (int k = 0; k < 3; ++k) {
      local_[k] = local[k];
      dims_[k] = dims[k];
      stride_[k] = stride;
      stride *= dims[k];
      inside_[k] = in_grid(k);
      outside_axes_ += inside_[k] ? 0 : 1;
      index_ += local[k] * stride_[k];
    }
  }
  bool inside() const { return outside_axes_ == 0; }
  // The dense index; meaningful only while inside().
  int64_t index() const { return index_; }
  int64_t local(int k) const { return local_[k]; }
  // One cell along axis k, toward +1 or -1.
  void step(int k, int direction) {
    local_[k] += direction;
    index_ += direction * stride_[k];
    const bool now_inside = in_grid(k);
    outside_axes_ += (inside_[k] ? 1 : 0) - (now_inside ? 1 : 0);
    inside_[k] = now_inside;
  }

 private:
  bool in_grid(int k) const { return local_[k] >= 0 && local_[k] < dims_[k]; }

  int64_t local_[3], dims_[3], stride_[3];
  int64_t index_ = 0;
  bool inside_[3];
  int outside_axes_ = 0;
};

}  // namespace oto::perception::detail
