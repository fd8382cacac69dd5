// box: a block [min, max] filled with particles of any kind. tank: the walls around such
// a block, `layers` thick, its top open unless open_top: false.
#pragma once

#include "shapes/shape.hpp"

namespace df {

struct BoxShape final : Shape {
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};

  std::vector<Seed> generate(const ShapeContext& c) const override;
  double count(const ShapeContext& c) const override;
  static std::shared_ptr<const Shape> read(YamlMap& shape, const ShapeReadContext& c);
};

struct TankShape final : Shape {
  Vec3 min{0, 0, 0};  // the interior
  Vec3 max{0, 0, 0};
  int layers = 3;
  bool open_top = true;

  std::vector<Seed> generate(const ShapeContext& c) const override;
  double count(const ShapeContext& c) const override;
  static std::shared_ptr<const Shape> read(YamlMap& shape, const ShapeReadContext& c);
};

}  // namespace df
