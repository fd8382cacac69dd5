// Geometry primitives that fill regions with particles on a lattice of spacing dp.
// Works in 3 components for both dimensions (a 2-D case uses [x, z] in components 0, 1).
#pragma once

#include "config/case_config.hpp"

#include <limits>
#include <vector>

namespace df {

struct Seed {
  Vec3 x;          // position in the case's coordinates
  Real volume;     // the lattice cell this particle stands for (its mass is rho_0 volume)
  Real depth;      // distance below the region's top, along the frame's up axis
  Real release = std::numeric_limits<Real>::infinity();  // a gate particle leaves at this time
};

// The time at which a gate's opened fraction first reaches u (infinity if never).
Real gate_release_time(const GateConfig& gate, Real u);

// The particles of one primitive. Throws CaseError naming the primitive when the
// region holds no lattice point (dp larger than the region).
std::vector<Seed> generate(const PrimitiveConfig& p, int dimension, Real dp);

// How many particles generate() would make for this primitive, without making them:
// exact for every shape (the polygon's count is its area over dp^2 when its lattice
// exceeds 4 million points). A double, since a mistaken dp can ask for more particles
// than any integer holds. Throws CaseError as generate() does for a region smaller
// than dp.
double count_seeds(const PrimitiveConfig& p, int dimension, Real dp);

// The frame's unit "up" direction (its local last axis) in case coordinates.
Vec3 frame_up(const Frame& f, int dimension);

}  // namespace df
