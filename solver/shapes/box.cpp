#include "shapes/box.hpp"

#include "shapes/lattice.hpp"

namespace df {

namespace {

void read_min_max(YamlMap& shape, int dim, Vec3& min, Vec3& max) {
  min = shape.vector("min", dim);
  max = shape.vector("max", dim);
  for (int a = 0; a < dim; ++a)
    if (!(max[a] > min[a])) shape.fail("max", "must be greater than min along every axis");
}

// The lattice of [min, max] along each axis, and the volume of one of its cells.
std::array<lattice::Axis, 3> axes(const Vec3& min, const Vec3& max, const ShapeContext& c, Real& volume) {
  std::array<lattice::Axis, 3> ax{};
  volume = 1;
  for (int a = 0; a < c.dimension; ++a) {
    ax[a] = lattice::axis(min[a], max[a], c.dp, c.where, a, c.dimension);
    volume *= ax[a].s;
  }
  return ax;
}

}  // namespace

std::vector<Seed> BoxShape::generate(const ShapeContext& c) const {
  const int dim = c.dimension;
  Real volume = 1;
  const std::array<lattice::Axis, 3> ax = axes(min, max, c, volume);
  const int up = dim - 1;
  std::vector<Seed> out;
  const int ny = dim == 3 ? ax[1].n : 1;
  for (int k = 0; k < ax[up].n; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < ax[0].n; ++i) {
        Vec3 l{min[0] + (i + 0.5) * ax[0].s, 0, 0};
        if (dim == 3) l[1] = min[1] + (j + 0.5) * ax[1].s;
        l[up] = min[up] + (k + 0.5) * ax[up].s;
        out.push_back({c.place(l), volume, max[up] - l[up]});
      }
  return out;
}

double BoxShape::count(const ShapeContext& c) const {
  double n = 1;
  for (int a = 0; a < c.dimension; ++a) n *= lattice::points(min[a], max[a], c.dp, c.where, a, c.dimension);
  return n;
}

std::shared_ptr<const Shape> BoxShape::read(YamlMap& shape, const ShapeReadContext& c) {
  auto b = std::make_shared<BoxShape>();
  read_min_max(shape, c.dimension, b->min, b->max);
  return b;
}

std::vector<Seed> TankShape::generate(const ShapeContext& c) const {
  const int dim = c.dimension;
  Real volume = 1;
  const std::array<lattice::Axis, 3> ax = axes(min, max, c, volume);
  const int up = dim - 1;
  const int L = layers;
  std::vector<Seed> out;
  const int y0 = dim == 3 ? -L : 0, y1 = dim == 3 ? ax[1].n + L : 1;
  const int ktop = open_top ? ax[up].n : ax[up].n + L;
  for (int k = -L; k < ktop; ++k)
    for (int j = y0; j < y1; ++j)
      for (int i = -L; i < ax[0].n + L; ++i) {
        const bool inside = i >= 0 && i < ax[0].n && k >= 0 && k < ax[up].n && (dim == 2 || (j >= 0 && j < ax[1].n));
        if (inside) continue;
        Vec3 l{min[0] + (i + 0.5) * ax[0].s, 0, 0};
        if (dim == 3) l[1] = min[1] + (j + 0.5) * ax[1].s;
        l[up] = min[up] + (k + 0.5) * ax[up].s;
        Seed seed{c.place(l), volume, 0};
        // the layer next to the tank's inside (one index a step outside, the others inside):
        // the vector to its face
        const int index[3] = {i, j, k};  // along x, y, up (j is 0 in 2-D)
        const int axis_of[3] = {0, 1, up};
        int outside = 0, face = -1;
        for (int a = 0; a < 3; ++a) {
          if (dim == 2 && a == 1) continue;
          const int n = ax[axis_of[a]].n;
          if (index[a] >= 0 && index[a] < n) continue;
          ++outside;
          if (index[a] == -1 || index[a] == n) face = a;
        }
        const bool beyond = i < -1 || i > ax[0].n || (dim == 3 && (j < -1 || j > ax[1].n));  // the first layer
        if (open_top && k == ax[up].n - 1 && beyond) {  // a wall's top beyond its first layer, overtopped by a surge
          seed.surface = c.face_along(up, 0.5 * ax[up].s);
        } else if (outside == 1 && face >= 0) {
          const int la = axis_of[face];
          seed.surface = c.face_along(la, index[face] < 0 ? 0.5 * ax[la].s : -0.5 * ax[la].s);
        }
        out.push_back(seed);
      }
  return out;
}

double TankShape::count(const ShapeContext& c) const {
  const double L = layers;
  const int up = c.dimension - 1;
  double outer = 1, inner = 1;
  for (int a = 0; a < c.dimension; ++a) {
    const double n = lattice::points(min[a], max[a], c.dp, c.where, a, c.dimension);
    inner *= n;
    outer *= n + (a == up && open_top ? L : 2 * L);
  }
  return outer - inner;
}

std::shared_ptr<const Shape> TankShape::read(YamlMap& shape, const ShapeReadContext& c) {
  auto t = std::make_shared<TankShape>();
  read_min_max(shape, c.dimension, t->min, t->max);
  t->layers = lattice::read_layers(shape);
  t->open_top = shape.boolean("open_top", true);
  return t;
}

}  // namespace df
