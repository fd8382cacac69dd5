#include "shapes/wall.hpp"

#include "shapes/lattice.hpp"

#include <limits>

namespace df {

Real gate_release_time(const GateConfig& gate, Real u) {
  const auto& s = gate.schedule;
  if (u <= s.front()[1]) return s.front()[0];
  for (std::size_t k = 1; k < s.size(); ++k)
    if (u <= s[k][1]) return s[k - 1][0] + (u - s[k - 1][1]) / (s[k][1] - s[k - 1][1]) * (s[k][0] - s[k - 1][0]);
  return std::numeric_limits<Real>::infinity();
}

std::vector<Seed> WallShape::generate(const ShapeContext& c) const {
  const int dim = c.dimension;
  const Real dp = c.dp;
  const Real ax = to[0] - from[0], az = to[1] - from[1];
  const Real length = std::hypot(ax, az);
  const Real dx = ax / length, dz = az / length;
  const Real nx = left ? -dz : dz, nz = left ? dx : -dx;  // towards the wall's side
  const lattice::Axis along = lattice::axis(0, length, dp, c.where, 0, dim);
  lattice::Axis ay{1, 1};
  if (dim == 3) ay = lattice::axis(width_min, width_max, dp, c.where, 1, dim);
  const Real yc = 0.5 * (width_min + width_max), half = 0.5 * (width_max - width_min);
  const int up = dim - 1;
  std::vector<Seed> out;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < (dim == 3 ? ay.n : 1); ++j)
      for (int i = 0; i < along.n; ++i) {
        const Real s_along = (i + 0.5) * along.s, s_out = (k + 0.5) * dp;
        Vec3 l{from[0] + s_along * dx + s_out * nx, 0, 0};
        l[up] = from[1] + s_along * dz + s_out * nz;
        if (dim == 3) l[1] = width_min + (j + 0.5) * ay.s;
        Seed seed{c.place(l), along.s * dp * (dim == 3 ? ay.s : 1.0), 0};
        if (k == 0) {  // the wetted face is the segment itself, on the side away from the layers
          Vec3 to_face{-0.5 * dp * nx, 0, 0};
          to_face[up] = -0.5 * dp * nz;
          seed.surface = c.place.direction(to_face);
        }
        if (gate) {
          const bool centre = gate->opening == GateOpening::CentreOut && dim == 3;
          const Real u = centre ? std::abs(l[1] - yc) / half : s_along / length;
          seed.release = gate_release_time(*gate, u);
        }
        out.push_back(seed);
      }
  return out;
}

double WallShape::count(const ShapeContext& c) const {
  const int dim = c.dimension;
  const double along = lattice::points(0, std::hypot(to[0] - from[0], to[1] - from[1]), c.dp, c.where, 0, dim);
  const double ny = dim == 3 ? lattice::points(width_min, width_max, c.dp, c.where, 1, dim) : 1;
  return layers * ny * along;
}

std::shared_ptr<const Shape> WallShape::read(YamlMap& shape, const ShapeReadContext& c) {
  auto w = std::make_shared<WallShape>();
  const YamlSource& src = shape.source();
  w->from = shape.pair("from");
  w->to = shape.pair("to");
  if (std::hypot(w->to[0] - w->from[0], w->to[1] - w->from[1]) <= 0) shape.fail("to", "must differ from 'from'");
  w->layers = lattice::read_layers(shape);
  w->left = shape.choice<bool>("side", {{"left", true}, {"right", false}});
  lattice::read_span(shape, "width", c.dimension == 3, w->width_min, w->width_max);
  if (auto found = shape.optional_map("gate")) {
    YamlMap& g = *found;
    GateConfig gate;
    gate.opening =
        g.choice<GateOpening>("opening", {{"bottom_up", GateOpening::BottomUp}, {"centre_out", GateOpening::CentreOut}},
                              GateOpening::BottomUp);
    const YAML::Node sch = g.child("schedule");
    const std::string sp = g.key_path("schedule");
    if (!sch.IsSequence() || sch.size() == 0) src.fail(sch, sp, "expected a list of [t, opened fraction] pairs");
    for (std::size_t k = 0; k < sch.size(); ++k) {
      const std::string kp = sp + "[" + std::to_string(k) + "]";
      if (!sch[k].IsSequence() || sch[k].size() != 2) src.fail(sch[k], kp, "expected [t, opened fraction]");
      const Real t = yaml_real(sch[k][0], kp, src), f = yaml_real(sch[k][1], kp, src);
      if (f < 0 || f > 1) src.fail(sch[k], kp, "the opened fraction must be in [0, 1]");
      if (!gate.schedule.empty() && (t <= gate.schedule.back()[0] || f < gate.schedule.back()[1]))
        src.fail(sch[k], kp, "times must increase and the opened fraction must not decrease");
      gate.schedule.push_back({t, f});
    }
    g.finish();
    w->gate = gate;
  }
  return w;
}

}  // namespace df
