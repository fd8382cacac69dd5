// flume: a floor along local x from `upstream` to `bend` at the frame's slope, then an
// arc of `radius` turning it up to `end_slope` (degrees, true), then `runout` straight;
// side walls `wall_height` high at |y| = width/2 in 3-D, rough (the walls' friction, as
// the floor) or smooth (`side_walls: smooth`: free slip, pressure only).
#pragma once

#include "shapes/shape.hpp"

namespace df {

struct FlumeShape final : Shape {
  Real upstream = 0;
  Real bend = 0;
  Real radius = 0;
  Real slope = 0;  // the straight part's slope (degrees, true): sets the arc's turn
  Real end_slope = 0;
  Real runout = 0;
  int layers = 3;
  Real width = 0;        // 3-D
  Real wall_height = 0;  // 3-D
  bool smooth_sides = false;  // side_walls: smooth (3-D): the side walls take no friction

  std::vector<Seed> generate(const ShapeContext& c) const override;
  double count(const ShapeContext& c) const override;
  Real above_side_walls(const Vec3& local) const override;  // over the straight part, x in [upstream, bend]
  static std::shared_ptr<const Shape> read(YamlMap& shape, const ShapeReadContext& c);
};

}  // namespace df
