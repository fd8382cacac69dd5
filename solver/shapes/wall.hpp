// wall: a segment from `from` to `to` in the local x-z plane, `layers` thick on its
// left (or right) side looking from `from` to `to`, across [width_min, width_max] in 3-D;
// optionally a gate that opens on a schedule.
#pragma once

#include "shapes/shape.hpp"

#include <array>
#include <optional>

namespace df {

enum class GateOpening { BottomUp, CentreOut };

// A wall that opens: its particles are removed as the opened fraction f(t) (piecewise
// linear through `schedule`, non-decreasing, 0 closed to 1 open) passes their place along
// the opening (from the wall's start for bottom_up, from the channel centre outwards for
// centre_out, which is bottom_up in 2-D).
struct GateConfig {
  GateOpening opening = GateOpening::BottomUp;
  std::vector<std::array<Real, 2>> schedule;  // [t, f]
};

// The time at which a gate's opened fraction first reaches u (infinity if never).
Real gate_release_time(const GateConfig& gate, Real u);

struct WallShape final : Shape {
  std::array<Real, 2> from{0, 0}, to{0, 0};
  int layers = 3;
  bool left = true;
  Real width_min = 0, width_max = 0;
  std::optional<GateConfig> gate;

  std::vector<Seed> generate(const ShapeContext& c) const override;
  double count(const ShapeContext& c) const override;
  static std::shared_ptr<const Shape> read(YamlMap& shape, const ShapeReadContext& c);
};

}  // namespace df
