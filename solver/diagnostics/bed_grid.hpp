// Erosion on a grid over the bed plane. Cases use bed-aligned coordinates (x along the
// bed, y across it in 3-D, z normal to it), so the grid lies in x (and y) and heights are
// along z. Per cell:
//   initial_height      top of the bed at the start (highest initial sediment + dp/2)
//   static_height       top of the static bed now (the bed's base where none is left)
//   erosion_depth       initial_height - static_height (negative where material deposits)
//   entrained_fraction  share of the cell's initial bed particles displaced by more than dp
//   surface_erosion_depth  with phase_change.criterion: rate, initial_height minus the
//                       column's eroded surface (the rate integrated, not in whole layers)
// Cells that never held sediment carry NaN.
#pragma once

#include "core/particles.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace df {

// The grid's fields now, computed from the particles (BedGrid::current).
struct BedFields {
  std::vector<Real> static_height;
  std::vector<Real> erosion_depth;
  std::vector<Real> entrained_fraction;
  // with the rate criterion: initial_height minus the eroded surface, not rounded to
  // particle layers (empty without it; NaN where there is no bed)
  std::vector<Real> surface_erosion_depth;
};

template <int D>
class BedGrid {
 public:
  // Empty (cells() == 0) when there is no sediment.
  BedGrid(const Particles<D>& initial, Real dp, Real cell);

  std::size_t cells() const { return initial_.size(); }
  std::array<int, 2> dims() const { return {nx_, ny_}; }
  std::array<Real, 2> origin() const { return {x0_, y0_}; }
  Real cell() const { return cell_; }

  // The initial state (for checkpoints): base, initial height, initial count per cell.
  std::vector<Real> initial_state() const;
  void set_initial_state(const std::vector<Real>& state);

  // The current fields, computed from the particles (the grid itself does not change).
  BedFields current(const Particles<D>& P) const;

  const std::vector<Real>& initial_height() const { return initial_; }

  // The cell holding x, or -1 outside the grid or in a cell that never held sediment.
  int cell_of(const Vec<D>& x) const;
  // The bed's initial footprint in cell k (m^2 in 3-D, m in 2-D): its initial volume over
  // its initial thickness, less than the cell's where the bed ends inside it.
  Real footprint(int k) const;

  // Centre-line erosion depth profile along x (the middle row in 3-D).
  std::vector<Real> centre_line(const BedFields& f) const;

  // Length along x of the centre row's cells eroded by more than half their initial
  // thickness (m).
  Real eroded_length(const BedFields& f) const;

 private:
  int index_of(const Vec<D>& x) const;

  Real dp_, cell_;
  int nx_ = 0, ny_ = 1;
  Real x0_ = 0, y0_ = 0;
  std::vector<Real> base_;  // bottom of the bed per cell
  std::vector<Real> initial_;
  std::vector<int> initial_count_;
};

}  // namespace df
