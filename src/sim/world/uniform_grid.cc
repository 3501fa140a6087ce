#include "sim/world/uniform_grid.h"

namespace brisa {

void UniformGrid::build(const std::vector<Aabb2>& items, double cell_m) {
  *this = UniformGrid();
  items_ = items.size();
  if (items_ == 0) return;
  boxes_ = items;
  std::vector<double> sizes;
  sizes.reserve(items_);
  for (const Aabb2& b : items) {
    bounds_.add(b.lo);
    bounds_.add(b.hi);
    sizes.push_back((b.hi - b.lo).maxCoeff());
  }
  if (!(cell_m > 0.0)) {  // automatic: at least a hull's size, about one item per cell
    std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
    cell_m = std::max(4.0, sizes[sizes.size() / 2]);
  }
  const Vec2 extent = (bounds_.hi - bounds_.lo).cwiseMax(1e-9);
  const double max_cells = std::max(4096.0, 16.0 * static_cast<double>(items_));
  cell_m = std::max(cell_m, std::sqrt(extent.x() * extent.y() / max_cells));
  cell_m = std::max({cell_m, extent.x() / max_cells, extent.y() / max_cells});
  cell_ = cell_m;
  inv_cell_ = 1.0 / cell_m;
  nx_ = static_cast<int>(std::floor(extent.x() * inv_cell_)) + 1;
  ny_ = static_cast<int>(std::floor(extent.y() * inv_cell_)) + 1;

  // counting pass, then fill (compressed rows)
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_;
  start_.assign(cells + 1, 0);
  first_.resize(items_);
  for (std::size_t it = 0; it < items_; ++it) {
    const Aabb2& b = boxes_[it];
    first_[it] = {cell_x(b.lo.x()), cell_y(b.lo.y())};
    for (int i = first_[it].i; i <= cell_x(b.hi.x()); ++i)
      for (int j = first_[it].j; j <= cell_y(b.hi.y()); ++j) ++start_[static_cast<std::size_t>(i) * ny_ + j + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  cell_items_.resize(start_[cells]);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t it = 0; it < items_; ++it) {
    const Aabb2& b = boxes_[it];
    for (int i = first_[it].i; i <= cell_x(b.hi.x()); ++i)
      for (int j = first_[it].j; j <= cell_y(b.hi.y()); ++j)
        cell_items_[fill[static_cast<std::size_t>(i) * ny_ + j]++] = static_cast<std::uint32_t>(it);
  }
}

long UniformGrid::cells_touched(const Aabb2& q) const {
  if (items_ == 0 || !q.overlaps(bounds_)) return 0;
  return static_cast<long>(cell_x(q.hi.x()) - cell_x(q.lo.x()) + 1) *
         (cell_y(q.hi.y()) - cell_y(q.lo.y()) + 1);
}

}  // namespace brisa
