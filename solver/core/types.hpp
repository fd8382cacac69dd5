// Basic types shared by the whole core: the floating-point type, small fixed-size
// vectors and tensors, and the particle phase.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string_view>

namespace df {

// Every field of the core is stored in this precision (see docs/performance.md).
using Real = double;

// A point or vector of a case file: `dimension` meaningful components (2-D: [x, z]).
using Vec3 = std::array<Real, 3>;

template <int D>
using Vec = Eigen::Matrix<Real, D, 1>;

template <int D>
using Mat = Eigen::Matrix<Real, D, D>;

// What a particle is doing. Boundary particles never move; static sediment acts as
// boundary until it yields (docs/model.md, "Particle kinds").
enum class Phase : std::uint8_t {
  Boundary = 0,
  Fluid = 1,           // debris, water: always mobile
  SedimentStatic = 2,  // bed sediment, not yielded: held in place
  SedimentMobile = 3,  // bed sediment that has yielded and moves
};

// How neighbours are found (core/neighbour_list.hpp): Verlet lists, or a walk over the
// cells at each visit (no lists held; the same neighbours in the same order), over a bit
// mask of the candidates a list would hold (cells) or over every particle of the cells
// (walk: nothing held per particle but a byte).
enum class NeighbourSearch : std::uint8_t { Lists, Cells, Walk };

inline constexpr bool moves(Phase p) { return p == Phase::Fluid || p == Phase::SedimentMobile; }
inline constexpr bool is_sediment(Phase p) { return p == Phase::SedimentStatic || p == Phase::SedimentMobile; }

inline constexpr std::string_view phase_name(Phase p) {
  switch (p) {
    case Phase::Boundary: return "boundary";
    case Phase::Fluid: return "fluid";
    case Phase::SedimentStatic: return "static sediment";
    case Phase::SedimentMobile: return "mobile sediment";
  }
  return "unknown";
}

}  // namespace df
