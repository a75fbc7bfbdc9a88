#pragma once
// Field: one double per entry of a Layout (a cell field, or one component of a MAC face field
// stored at the low face of each cell), ghost layers included.
#include <algorithm>
#include <vector>

#include "grid/grid.hpp"

namespace ibdem::grid {

class Field {
 public:
  Field() = default;
  explicit Field(const Layout& layout, double value = 0.0)
      : layout_(layout), data_(layout.size, value) {}

  const Layout& layout() const { return layout_; }
  std::size_t size() const { return data_.size(); }
  double* data() { return data_.data(); }
  const double* data() const { return data_.data(); }
  double& operator[](std::ptrdiff_t idx) { return data_[static_cast<std::size_t>(idx)]; }
  double operator[](std::ptrdiff_t idx) const { return data_[static_cast<std::size_t>(idx)]; }
  double& operator()(int i, int j, int k) { return (*this)[layout_.index(i, j, k)]; }
  double operator()(int i, int j, int k) const { return (*this)[layout_.index(i, j, k)]; }
  void fill(double value) { std::fill(data_.begin(), data_.end(), value); }

 private:
  Layout layout_;
  std::vector<double> data_;
};

}  // namespace ibdem::grid
