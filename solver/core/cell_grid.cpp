#include "core/cell_grid.hpp"

#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace df {

template <int D>
CellGrid<D>::CellGrid(const Domain<D>& domain, Real support, int subdivision)
    : domain_(domain), support_(support), support2_(support * support), k_(subdivision) {
  static const char* axis_name[] = {"x", "y", "z"};
  if (k_ != 1 && k_ != 2) throw std::invalid_argument("cell subdivision must be 1 or 2");
  std::size_t total = 1;
  for (int a = 0; a < D; ++a) {
    const Real L = domain.hi[a] - domain.lo[a];
    if (!(L > 0)) throw std::invalid_argument("domain has zero or negative extent along an axis");
    int n = static_cast<int>(std::floor(L * k_ / support));
    if (n < 1) n = 1;
    if (domain.periodic[a] && n < 2 * k_ + 1) {
      std::ostringstream msg;
      msg << "periodic axis " << (D == 2 && a == 1 ? "z" : axis_name[a]) << " of length " << L << " m is shorter than "
          << (k_ == 1 ? "three" : "two and a half") << " kernel supports (" << (k_ == 1 ? "3" : "2.5") << " x " << support
          << " m)";
      throw std::invalid_argument(msg.str());
    }
    n_[a] = n;
    inv_size_[a] = n / L;
    total *= static_cast<std::size_t>(n);
  }
  if (total > 200'000'000) throw std::invalid_argument("the domain needs more than 2e8 cells: make it smaller");
  // rank of every cell along the Morton curve (bits of the cell coordinates interleaved)
  std::vector<std::uint64_t> code(total);
  std::array<int, D> c{};
  for (std::size_t lin = 0; lin < total; ++lin) {
    std::size_t rest = lin;
    for (int a = 0; a < D; ++a) {
      c[a] = static_cast<int>(rest % static_cast<std::size_t>(n_[a]));
      rest /= static_cast<std::size_t>(n_[a]);
    }
    std::uint64_t m = 0;
    for (int bit = 0; bit < 21; ++bit)
      for (int a = 0; a < D; ++a) m |= static_cast<std::uint64_t>((c[a] >> bit) & 1) << (bit * D + a);
    code[lin] = m;
  }
  std::vector<std::uint32_t> by_code(total);
  for (std::size_t lin = 0; lin < total; ++lin) by_code[lin] = static_cast<std::uint32_t>(lin);
  std::sort(by_code.begin(), by_code.end(), [&](std::uint32_t a, std::uint32_t b) { return code[a] < code[b]; });
  rank_.resize(total);
  for (std::size_t r = 0; r < total; ++r) rank_[by_code[r]] = static_cast<std::uint32_t>(r);
  cell_start_.assign(total + 1, 0);
}

template <int D>
void CellGrid<D>::sort_order(const std::vector<Vec<D>>& x, std::vector<std::uint32_t>& order) {
  const std::size_t n = x.size();
  key_.resize(n);
  for_each_particle(n, [&](std::size_t i) { key_[i] = rank_[linear(cell_of(x[i]))]; });
  // counting sort by rank: cell_start_[r+1] counts cell r, then prefix sums
  std::fill(cell_start_.begin(), cell_start_.end(), 0u);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[key_[i] + 1];
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  order.resize(n);
  cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order[cursor_[key_[i]]++] = static_cast<std::uint32_t>(i);
}

template class CellGrid<2>;
template class CellGrid<3>;

}  // namespace df
