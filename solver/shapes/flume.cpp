#include "shapes/flume.hpp"

#include "shapes/lattice.hpp"

#include <numbers>

namespace df {

namespace {

// The flume's floor: a point on the bed and the bed's unit normal, at arc length s.
struct FloorPoint {
  Real x, z, nx, nz;
};

FloorPoint flume_floor(const FlumeShape& p, Real s) {
  const Real turn = (p.slope - p.end_slope) * std::numbers::pi_v<Real> / 180.0;
  const Real arc = p.radius * turn;
  if (s <= p.bend) return {s, 0, 0, 1};
  if (s <= p.bend + arc) {
    const Real a = (s - p.bend) / p.radius;
    return {p.bend + p.radius * std::sin(a), p.radius * (1 - std::cos(a)), -std::sin(a), std::cos(a)};
  }
  const Real rest = s - p.bend - arc;
  const Real x1 = p.bend + p.radius * std::sin(turn), z1 = p.radius * (1 - std::cos(turn));
  return {x1 + rest * std::cos(turn), z1 + rest * std::sin(turn), -std::sin(turn), std::cos(turn)};
}

}  // namespace

std::vector<Seed> FlumeShape::generate(const ShapeContext& c) const {
  const int dim = c.dimension;
  const Real dp = c.dp;
  const Real turn = (slope - end_slope) * std::numbers::pi_v<Real> / 180.0;
  const Real total = (bend - upstream) + radius * turn + runout;
  const lattice::Axis along = lattice::axis(0, total, dp, c.where, 0, dim);
  lattice::Axis ay{1, 1};
  if (dim == 3) ay = lattice::axis(-0.5 * width, 0.5 * width, dp, c.where, 1, dim);
  const int L = layers;
  const int nz = dim == 3 ? std::max(1, static_cast<int>(std::lround(wall_height / dp))) : 0;
  const int j0 = dim == 3 ? -L : 0, j1 = dim == 3 ? ay.n + L : 1;
  const int up = dim - 1;
  const Real volume = along.s * dp * (dim == 3 ? ay.s : 1.0);
  std::vector<Seed> out;
  for (int i = 0; i < along.n; ++i) {
    const FloorPoint f = flume_floor(*this, upstream + (i + 0.5) * along.s);
    for (int k = -L; k < nz; ++k)
      for (int j = j0; j < j1; ++j) {
        const bool floor = k < 0;
        const bool side = dim == 3 && (j < 0 || j >= ay.n);
        if (!(floor || side)) continue;
        const Real offset = (k + 0.5) * dp;  // along the bed normal
        Vec3 l{f.x + offset * f.nx, 0, 0};
        l[up] = f.z + offset * f.nz;
        if (dim == 3) l[1] = -0.5 * width + (j + 0.5) * ay.s;
        Seed seed{c.place(l), volume, 0};
        // the layer next to the channel (the floor's top, a side wall's inner one) and the
        // side walls' top, which a surge can overtop
        Vec3 to_face{0, 0, 0};
        const bool inner = j == -1 || j == ay.n;
        if ((k == -1 && !side) || (side && !inner && k == nz - 1 && nz > 0)) {
          to_face[0] = 0.5 * dp * f.nx;
          to_face[up] = 0.5 * dp * f.nz;
        } else if (k >= 0 && inner) {
          to_face[1] = j < 0 ? 0.5 * ay.s : -0.5 * ay.s;
        }
        seed.surface = c.place.direction(to_face);
        seed.smooth = smooth_sides && side && !floor;
        out.push_back(seed);
      }
  }
  return out;
}

Real FlumeShape::above_side_walls(const Vec3& l) const {
  return above_side_walls_between(l, upstream, bend, width, wall_height);
}

double FlumeShape::count(const ShapeContext& c) const {
  const int dim = c.dimension;
  const Real turn = (slope - end_slope) * std::numbers::pi_v<Real> / 180.0;
  const Real total = (bend - upstream) + radius * turn + runout;
  const double along = lattice::points(0, total, c.dp, c.where, 0, dim);
  if (dim == 2) return along * layers;
  const double ny = lattice::points(-0.5 * width, 0.5 * width, c.dp, c.where, 1, dim);
  const double nz = lattice::wall_layers(wall_height, c.dp);
  return along * ((nz + layers) * (ny + 2.0 * layers) - ny * nz);
}

std::shared_ptr<const Shape> FlumeShape::read(YamlMap& shape, const ShapeReadContext& c) {
  auto p = std::make_shared<FlumeShape>();
  const int dim = c.dimension;
  p->upstream = shape.real("upstream", 0.0);
  p->bend = shape.real("bend", std::nullopt);
  if (p->bend <= p->upstream) shape.fail("bend", "must lie downstream of 'upstream'");
  p->radius = shape.real("radius", std::nullopt, Range::positive());
  p->slope = shape.real("slope", std::nullopt, Range::open(0, 90));
  p->end_slope = shape.real("end_slope", std::nullopt, Range::open(-90, 90));
  if (p->end_slope > p->slope) shape.fail("end_slope", "the runout must be less steep than the slope");
  p->runout = shape.real("runout", std::nullopt, Range::non_negative());
  p->layers = lattice::read_layers(shape);
  const Real width = shape.real("width", dim == 3 ? std::nullopt : std::optional<Real>(0.0), Range::positive());
  const Real height = shape.real("wall_height", dim == 3 ? std::nullopt : std::optional<Real>(0.0), Range::positive());
  p->width = dim == 3 ? width : 0.0;
  p->wall_height = dim == 3 ? height : 0.0;
  p->smooth_sides = lattice::read_side_walls(shape, c);
  return p;
}

}  // namespace df
