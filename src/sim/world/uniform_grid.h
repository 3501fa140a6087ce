// Broad phase for static obstacles: a uniform grid of square cells over
// their bounding boxes, built once (Ericson 2005, "Real-Time Collision
// Detection", §7.1). Each item is stored in every cell its box touches
// (compressed rows: no per-cell vectors); a query visits the cells its own
// box touches and reports each item once: from the first cell that both
// boxes share. Queries are const, allocation-free and thread-safe.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sim/world/geometry.h"

namespace brisa {

class UniformGrid {
 public:
  /// cell_m <= 0: automatic (max(4 m, median item size)); the cell grows so
  /// that the grid has at most max(4096, 16 items) cells.
  void build(const std::vector<Aabb2>& items, double cell_m = 0.0);

  double cell_m() const { return cell_; }
  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }
  /// How many cells a query box would visit (clamped to the grid).
  long cells_touched(const Aabb2& q) const;

  /// Calls f(item) once for every item whose box overlaps q.
  template <class F>
  void for_each(const Aabb2& q, F&& f) const {
    if (items_ == 0 || !q.overlaps(bounds_)) return;
    const int i0 = cell_x(q.lo.x()), i1 = cell_x(q.hi.x());
    const int j0 = cell_y(q.lo.y()), j1 = cell_y(q.hi.y());
    for (int i = i0; i <= i1; ++i) {
      for (int j = j0; j <= j1; ++j) {
        const std::size_t c = static_cast<std::size_t>(i) * ny_ + j;
        for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
          const std::uint32_t it = cell_items_[k];
          if (i != std::max(first_[it].i, i0) || j != std::max(first_[it].j, j0)) continue;  // seen
          if (boxes_[it].overlaps(q)) f(static_cast<int>(it));
        }
      }
    }
  }

 private:
  struct CellIndex {
    int i = 0, j = 0;
  };
  // clamped in double first: a far-away query never overflows the int
  static int cell_of(double v, double lo, double inv, int n) {
    return static_cast<int>(std::clamp(std::floor((v - lo) * inv), 0.0, n - 1.0));
  }
  int cell_x(double x) const { return cell_of(x, bounds_.lo.x(), inv_cell_, nx_); }
  int cell_y(double y) const { return cell_of(y, bounds_.lo.y(), inv_cell_, ny_); }

  Aabb2 bounds_;
  double cell_ = 1.0, inv_cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::size_t items_ = 0;
  std::vector<Aabb2> boxes_;
  std::vector<CellIndex> first_;          ///< per item: its lowest cell
  std::vector<std::uint32_t> start_;      ///< per cell: first slot in cell_items_ (+1 sentinel)
  std::vector<std::uint32_t> cell_items_;
};

}  // namespace brisa
