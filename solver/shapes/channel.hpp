// channel: a floor along local x in [0, length], `layers` thick, with side walls
// `wall_height` high at |y| = width/2 in 3-D and optional end walls.
#pragma once

#include "shapes/shape.hpp"

namespace df {

struct ChannelShape final : Shape {
  Real length = 0;
  Real width = 0;        // 3-D
  Real wall_height = 0;  // 3-D, or with an end wall
  int layers = 3;
  bool end_wall_upstream = false;
  bool end_wall_downstream = false;
  bool smooth_sides = false;  // side_walls: smooth (3-D): the side walls take no friction

  std::vector<Seed> generate(const ShapeContext& c) const override;
  double count(const ShapeContext& c) const override;
  Real above_side_walls(const Vec3& local) const override;  // over the straight part, x in [0, length]
  static std::shared_ptr<const Shape> read(YamlMap& shape, const ShapeReadContext& c);
};

}  // namespace df
