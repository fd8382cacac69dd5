// The particles of a geometry entry: its shape (shapes/) placed by its frame, on a
// lattice of spacing dp.
#pragma once

#include "config/case_config.hpp"
#include "shapes/frame.hpp"
#include "shapes/shape.hpp"
#include "shapes/wall.hpp"

#include <vector>

namespace df {

// The particles of one primitive. Throws CaseError naming the primitive when the
// region holds no lattice point (dp larger than the region).
std::vector<Seed> generate(const PrimitiveConfig& p, int dimension, Real dp);

// How many particles generate() would make for this primitive, without making them:
// exact for every shape (the polygon's count is its area over dp^2 when its lattice
// exceeds 4 million points). A double, since a mistaken dp can ask for more particles
// than any integer holds. Throws CaseError as generate() does for a region smaller
// than dp.
double count_seeds(const PrimitiveConfig& p, int dimension, Real dp);

}  // namespace df
