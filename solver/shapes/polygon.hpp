// polygon: vertices in the local x-z plane, filled on the dp lattice, extruded over
// [width_min, width_max] in y in 3-D.
#pragma once

#include "shapes/shape.hpp"

#include <array>

namespace df {

struct PolygonShape final : Shape {
  std::vector<std::array<Real, 2>> vertices;
  Real width_min = 0, width_max = 0;

  std::vector<Seed> generate(const ShapeContext& c) const override;
  // exact (the generator's scan, without storing) while the bounding lattice is small;
  // the polygon's area over dp^2 beyond 4 million points
  double count(const ShapeContext& c) const override;
  static std::shared_ptr<const Shape> read(YamlMap& shape, const ShapeReadContext& c);
};

}  // namespace df
