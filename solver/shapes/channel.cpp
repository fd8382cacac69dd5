#include "shapes/channel.hpp"

#include "shapes/lattice.hpp"

namespace df {

std::vector<Seed> ChannelShape::generate(const ShapeContext& c) const {
  const int dim = c.dimension;
  const Real dp = c.dp;
  const lattice::Axis ax = lattice::axis(0, length, dp, c.where, 0, dim);
  lattice::Axis ay{1, 1};
  if (dim == 3) ay = lattice::axis(-0.5 * width, 0.5 * width, dp, c.where, 1, dim);
  const int L = layers;
  const int nz = wall_height > 0 ? std::max(1, static_cast<int>(std::lround(wall_height / dp))) : 0;
  const int i0 = end_wall_upstream ? -L : 0;
  const int i1 = end_wall_downstream ? ax.n + L : ax.n;
  const int j0 = dim == 3 ? -L : 0, j1 = dim == 3 ? ay.n + L : 1;
  const Real volume = ax.s * dp * (dim == 3 ? ay.s : 1.0);
  const int up = dim - 1;
  std::vector<Seed> out;
  for (int k = -L; k < nz; ++k)
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i) {
        const bool floor = k < 0;
        const bool side = dim == 3 && (j < 0 || j >= ay.n);
        const bool end = i < 0 || i >= ax.n;
        if (!(floor || side || end)) continue;
        Vec3 l{(i + 0.5) * ax.s, 0, 0};
        if (dim == 3) l[1] = -0.5 * width + (j + 0.5) * ay.s;
        l[up] = (k + 0.5) * dp;
        Seed seed{c.place(l), volume, 0};
        // the layer next to the channel (one outside index, one step out): the vector to its face
        const int outside = int(floor) + int(side) + int(end);
        const bool beyond = i < -1 || i > ax.n || (dim == 3 && (j < -1 || j > ay.n));  // the first layer
        if (k == nz - 1 && nz > 0 && beyond) {  // the top of a side or end wall, which a surge can overtop
          seed.surface = c.face_along(up, 0.5 * dp);
        } else if (outside == 1) {
          if (k == -1) seed.surface = c.face_along(up, 0.5 * dp);
          if (end && (i == -1 || i == ax.n)) seed.surface = c.face_along(0, i < 0 ? 0.5 * ax.s : -0.5 * ax.s);
          if (side && (j == -1 || j == ay.n)) seed.surface = c.face_along(1, j < 0 ? 0.5 * ay.s : -0.5 * ay.s);
        }
        seed.smooth = smooth_sides && side && !floor && !end;
        out.push_back(seed);
      }
  return out;
}

Real ChannelShape::above_side_walls(const Vec3& l) const {
  return above_side_walls_between(l, 0, length, width, wall_height);
}

double ChannelShape::count(const ShapeContext& c) const {
  const int dim = c.dimension;
  const double nx = lattice::points(0, length, c.dp, c.where, 0, dim);
  const double ny = dim == 3 ? lattice::points(-0.5 * width, 0.5 * width, c.dp, c.where, 1, dim) : 1;
  const double L = layers;
  const double nz = wall_height > 0 ? lattice::wall_layers(wall_height, c.dp) : 0;
  const double ni = nx + (end_wall_upstream ? L : 0) + (end_wall_downstream ? L : 0);
  const double nj = dim == 3 ? ny + 2 * L : 1;
  return ni * nj * (nz + L) - nx * ny * nz;
}

std::shared_ptr<const Shape> ChannelShape::read(YamlMap& shape, const ShapeReadContext& c) {
  auto ch = std::make_shared<ChannelShape>();
  const int dim = c.dimension;
  const YamlSource& src = shape.source();
  ch->length = shape.real("length", std::nullopt, Range::positive());
  ch->layers = lattice::read_layers(shape);
  const YAML::Node ends = shape.child("end_walls", false);
  if (ends) {
    const std::string ep = shape.key_path("end_walls");
    if (!ends.IsSequence() || ends.size() != 2) src.fail(ends, ep, "expected [upstream, downstream] booleans");
    try {
      ch->end_wall_upstream = ends[0].as<bool>();
      ch->end_wall_downstream = ends[1].as<bool>();
    } catch (const YAML::Exception&) {
      src.fail(ends, ep, "expected [upstream, downstream] booleans");
    }
  }
  const bool any_end = ch->end_wall_upstream || ch->end_wall_downstream;
  const Real width = shape.real("width", dim == 3 ? std::nullopt : std::optional<Real>(0.0), Range::positive());
  const Real height =
      shape.real("wall_height", dim == 3 || any_end ? std::nullopt : std::optional<Real>(0.0), Range::positive());
  ch->width = dim == 3 ? width : 0.0;
  ch->wall_height = dim == 3 || any_end ? height : 0.0;
  ch->smooth_sides = lattice::read_side_walls(shape, c);
  return ch;
}

}  // namespace df
