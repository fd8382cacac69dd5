#include "setup/geometry.hpp"

#include "config/case_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

namespace df {

namespace {

struct AxisLattice {
  int n;     // points inside [lo, hi]
  Real s;    // spacing, (hi - lo) / n: within dp/4 of dp for n >= 2
};

const char* axis_name(int a, int dim) {
  if (dim == 2) return a == 0 ? "x" : "z";
  return a == 0 ? "x" : (a == 1 ? "y" : "z");
}

// Lattice points along one axis of [lo, hi], as a double (a mistaken dp can ask for more
// than an int holds); throws when the region holds none.
double lattice_points(Real lo, Real hi, Real dp, const PrimitiveConfig& p, int axis, int dim) {
  const Real L = hi - lo;
  const double n = std::round(L / dp);
  if (!(n >= 1)) {
    std::ostringstream msg;
    msg << p.where << ": dp = " << dp << " m is larger than the region, which is " << L << " m along "
        << axis_name(axis, dim) << " (needs dp <= " << 2 * L << ")";
    throw CaseError(msg.str());
  }
  return n;
}

AxisLattice lattice(Real lo, Real hi, Real dp, const PrimitiveConfig& p, int axis, int dim) {
  const int n = static_cast<int>(lattice_points(lo, hi, dp, p, axis, dim));
  return {n, (hi - lo) / n};
}

// Layers of a wall `height` high (at least one).
double wall_layers(Real height, Real dp) { return std::max(1.0, std::round(height / dp)); }

class Placer {
 public:
  Placer(const Frame& f, int dim) : f_(f), dim_(dim) {
    const Real a = f.angle_deg * std::numbers::pi_v<Real> / 180.0;
    c_ = std::cos(a);
    s_ = std::sin(a);
  }
  // local -> case coordinates
  Vec3 operator()(const Vec3& l) const {
    const int up = dim_ - 1;
    Vec3 g = f_.origin;
    g[0] += l[0] * c_ + l[up] * s_;
    g[up] += -l[0] * s_ + l[up] * c_;
    if (dim_ == 3) g[1] += l[1];
    return g;
  }

 private:
  Frame f_;
  int dim_;
  Real c_ = 1, s_ = 0;
};

std::vector<Seed> box(const PrimitiveConfig& p, int dim, Real dp, const Placer& place) {
  std::array<AxisLattice, 3> ax{};
  Real volume = 1;
  for (int a = 0; a < dim; ++a) {
    ax[a] = lattice(p.min[a], p.max[a], dp, p, a, dim);
    volume *= ax[a].s;
  }
  const int up = dim - 1;
  std::vector<Seed> out;
  const int ny = dim == 3 ? ax[1].n : 1;
  for (int k = 0; k < ax[up].n; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < ax[0].n; ++i) {
        Vec3 l{p.min[0] + (i + 0.5) * ax[0].s, 0, 0};
        if (dim == 3) l[1] = p.min[1] + (j + 0.5) * ax[1].s;
        l[up] = p.min[up] + (k + 0.5) * ax[up].s;
        out.push_back({place(l), volume, p.max[up] - l[up]});
      }
  return out;
}

std::vector<Seed> tank(const PrimitiveConfig& p, int dim, Real dp, const Placer& place) {
  std::array<AxisLattice, 3> ax{};
  Real volume = 1;
  for (int a = 0; a < dim; ++a) {
    ax[a] = lattice(p.min[a], p.max[a], dp, p, a, dim);
    volume *= ax[a].s;
  }
  const int up = dim - 1;
  const int L = p.layers;
  std::vector<Seed> out;
  const int y0 = dim == 3 ? -L : 0, y1 = dim == 3 ? ax[1].n + L : 1;
  const int ktop = p.open_top ? ax[up].n : ax[up].n + L;
  for (int k = -L; k < ktop; ++k)
    for (int j = y0; j < y1; ++j)
      for (int i = -L; i < ax[0].n + L; ++i) {
        const bool inside = i >= 0 && i < ax[0].n && k >= 0 && k < ax[up].n && (dim == 2 || (j >= 0 && j < ax[1].n));
        if (inside) continue;
        Vec3 l{p.min[0] + (i + 0.5) * ax[0].s, 0, 0};
        if (dim == 3) l[1] = p.min[1] + (j + 0.5) * ax[1].s;
        l[up] = p.min[up] + (k + 0.5) * ax[up].s;
        out.push_back({place(l), volume, 0});
      }
  return out;
}

std::vector<Seed> channel(const PrimitiveConfig& p, int dim, Real dp, const Placer& place) {
  const AxisLattice ax = lattice(0, p.length, dp, p, 0, dim);
  AxisLattice ay{1, 1};
  if (dim == 3) ay = lattice(-0.5 * p.width, 0.5 * p.width, dp, p, 1, dim);
  const int L = p.layers;
  const int nz = p.wall_height > 0 ? std::max(1, static_cast<int>(std::lround(p.wall_height / dp))) : 0;
  const int i0 = p.end_wall_upstream ? -L : 0;
  const int i1 = p.end_wall_downstream ? ax.n + L : ax.n;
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
        if (dim == 3) l[1] = -0.5 * p.width + (j + 0.5) * ay.s;
        l[up] = (k + 0.5) * dp;
        out.push_back({place(l), volume, 0});
      }
  return out;
}

std::vector<Seed> wall(const PrimitiveConfig& p, int dim, Real dp, const Placer& place) {
  const Real ax = p.to[0] - p.from[0], az = p.to[1] - p.from[1];
  const Real length = std::hypot(ax, az);
  const Real dx = ax / length, dz = az / length;
  const Real nx = p.left ? -dz : dz, nz = p.left ? dx : -dx;  // towards the wall's side
  const AxisLattice along = lattice(0, length, dp, p, 0, dim);
  AxisLattice ay{1, 1};
  if (dim == 3) ay = lattice(p.width_min, p.width_max, dp, p, 1, dim);
  const Real yc = 0.5 * (p.width_min + p.width_max), half = 0.5 * (p.width_max - p.width_min);
  const int up = dim - 1;
  std::vector<Seed> out;
  for (int k = 0; k < p.layers; ++k)
    for (int j = 0; j < (dim == 3 ? ay.n : 1); ++j)
      for (int i = 0; i < along.n; ++i) {
        const Real s_along = (i + 0.5) * along.s, s_out = (k + 0.5) * dp;
        Vec3 l{p.from[0] + s_along * dx + s_out * nx, 0, 0};
        l[up] = p.from[1] + s_along * dz + s_out * nz;
        if (dim == 3) l[1] = p.width_min + (j + 0.5) * ay.s;
        Seed seed{place(l), along.s * dp * (dim == 3 ? ay.s : 1.0), 0};
        if (p.gate) {
          const bool centre = p.gate->opening == GateOpening::CentreOut && dim == 3;
          const Real u = centre ? std::abs(l[1] - yc) / half : s_along / length;
          seed.release = gate_release_time(*p.gate, u);
        }
        out.push_back(seed);
      }
  return out;
}

// The flume's floor: a point on the bed and the bed's unit normal, at arc length s.
struct FloorPoint {
  Real x, z, nx, nz;
};

FloorPoint flume_floor(const PrimitiveConfig& p, Real s) {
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

std::vector<Seed> flume(const PrimitiveConfig& p, int dim, Real dp, const Placer& place) {
  const Real turn = (p.slope - p.end_slope) * std::numbers::pi_v<Real> / 180.0;
  const Real total = (p.bend - p.upstream) + p.radius * turn + p.runout;
  const AxisLattice along = lattice(0, total, dp, p, 0, dim);
  AxisLattice ay{1, 1};
  if (dim == 3) ay = lattice(-0.5 * p.width, 0.5 * p.width, dp, p, 1, dim);
  const int L = p.layers;
  const int nz = dim == 3 ? std::max(1, static_cast<int>(std::lround(p.wall_height / dp))) : 0;
  const int j0 = dim == 3 ? -L : 0, j1 = dim == 3 ? ay.n + L : 1;
  const int up = dim - 1;
  const Real volume = along.s * dp * (dim == 3 ? ay.s : 1.0);
  std::vector<Seed> out;
  for (int i = 0; i < along.n; ++i) {
    const FloorPoint f = flume_floor(p, p.upstream + (i + 0.5) * along.s);
    for (int k = -L; k < nz; ++k)
      for (int j = j0; j < j1; ++j) {
        const bool floor = k < 0;
        const bool side = dim == 3 && (j < 0 || j >= ay.n);
        if (!(floor || side)) continue;
        const Real offset = (k + 0.5) * dp;  // along the bed normal
        Vec3 l{f.x + offset * f.nx, 0, 0};
        l[up] = f.z + offset * f.nz;
        if (dim == 3) l[1] = -0.5 * p.width + (j + 0.5) * ay.s;
        out.push_back({place(l), volume, 0});
      }
  }
  return out;
}

bool inside_polygon(const std::vector<std::array<Real, 2>>& v, Real x, Real z) {
  bool in = false;
  for (std::size_t a = 0, b = v.size() - 1; a < v.size(); b = a++) {
    const Real xa = v[a][0], za = v[a][1], xb = v[b][0], zb = v[b][1];
    if ((za > z) != (zb > z) && x < (xb - xa) * (z - za) / (zb - za) + xa) in = !in;
  }
  return in;
}

std::vector<Seed> polygon(const PrimitiveConfig& p, int dim, Real dp, const Placer& place) {
  Real xmin = p.vertices[0][0], xmax = xmin, zmin = p.vertices[0][1], zmax = zmin;
  for (const auto& v : p.vertices) {
    xmin = std::min(xmin, v[0]);
    xmax = std::max(xmax, v[0]);
    zmin = std::min(zmin, v[1]);
    zmax = std::max(zmax, v[1]);
  }
  const int nx = static_cast<int>(std::ceil((xmax - xmin) / dp - 1e-9));
  const int nz = static_cast<int>(std::ceil((zmax - zmin) / dp - 1e-9));
  AxisLattice ay{1, 1};
  if (dim == 3) ay = lattice(p.width_min, p.width_max, dp, p, 1, dim);
  const Real volume = dp * dp * (dim == 3 ? ay.s : 1.0);
  const int up = dim - 1;
  // per lattice column: the top of the polygon, to measure depth below it
  std::vector<std::vector<Real>> cols(static_cast<std::size_t>(std::max(nx, 0)));
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < nz; ++k) {
      const Real x = xmin + (i + 0.5) * dp, z = zmin + (k + 0.5) * dp;
      if (inside_polygon(p.vertices, x, z)) cols[static_cast<std::size_t>(i)].push_back(z);
    }
  std::vector<Seed> out;
  for (int j = 0; j < (dim == 3 ? ay.n : 1); ++j)
    for (int i = 0; i < nx; ++i) {
      const auto& col = cols[static_cast<std::size_t>(i)];
      if (col.empty()) continue;
      const Real top = *std::max_element(col.begin(), col.end()) + 0.5 * dp;
      for (Real z : col) {
        Vec3 l{xmin + (i + 0.5) * dp, 0, 0};
        if (dim == 3) l[1] = p.width_min + (j + 0.5) * ay.s;
        l[up] = z;
        out.push_back({place(l), volume, top - z});
      }
    }
  if (out.empty()) {
    std::ostringstream msg;
    msg << p.where << ": the polygon holds no particle at dp = " << dp << " m (it is smaller than the spacing)";
    throw CaseError(msg.str());
  }
  return out;
}

// ---- particle counts without generating (the memory estimate) -----------------------
// Each mirrors the loops of its generator above.

double box_count(const PrimitiveConfig& p, int dim, Real dp) {
  double n = 1;
  for (int a = 0; a < dim; ++a) n *= lattice_points(p.min[a], p.max[a], dp, p, a, dim);
  return n;
}

double tank_count(const PrimitiveConfig& p, int dim, Real dp) {
  const double L = p.layers;
  const int up = dim - 1;
  double outer = 1, inner = 1;
  for (int a = 0; a < dim; ++a) {
    const double n = lattice_points(p.min[a], p.max[a], dp, p, a, dim);
    inner *= n;
    outer *= n + (a == up && p.open_top ? L : 2 * L);
  }
  return outer - inner;
}

double channel_count(const PrimitiveConfig& p, int dim, Real dp) {
  const double nx = lattice_points(0, p.length, dp, p, 0, dim);
  const double ny = dim == 3 ? lattice_points(-0.5 * p.width, 0.5 * p.width, dp, p, 1, dim) : 1;
  const double L = p.layers;
  const double nz = p.wall_height > 0 ? wall_layers(p.wall_height, dp) : 0;
  const double ni = nx + (p.end_wall_upstream ? L : 0) + (p.end_wall_downstream ? L : 0);
  const double nj = dim == 3 ? ny + 2 * L : 1;
  return ni * nj * (nz + L) - nx * ny * nz;
}

double wall_count(const PrimitiveConfig& p, int dim, Real dp) {
  const double along = lattice_points(0, std::hypot(p.to[0] - p.from[0], p.to[1] - p.from[1]), dp, p, 0, dim);
  const double ny = dim == 3 ? lattice_points(p.width_min, p.width_max, dp, p, 1, dim) : 1;
  return p.layers * ny * along;
}

double flume_count(const PrimitiveConfig& p, int dim, Real dp) {
  const Real turn = (p.slope - p.end_slope) * std::numbers::pi_v<Real> / 180.0;
  const Real total = (p.bend - p.upstream) + p.radius * turn + p.runout;
  const double along = lattice_points(0, total, dp, p, 0, dim);
  if (dim == 2) return along * p.layers;
  const double ny = lattice_points(-0.5 * p.width, 0.5 * p.width, dp, p, 1, dim);
  const double nz = wall_layers(p.wall_height, dp);
  return along * ((nz + p.layers) * (ny + 2.0 * p.layers) - ny * nz);
}

// Exact (the generator's scan, without storing) while the bounding lattice is small;
// the polygon's area over dp^2 beyond.
double polygon_count(const PrimitiveConfig& p, int dim, Real dp) {
  Real xmin = p.vertices[0][0], xmax = xmin, zmin = p.vertices[0][1], zmax = zmin;
  Real area2 = 0;  // shoelace
  for (std::size_t a = 0, b = p.vertices.size() - 1; a < p.vertices.size(); b = a++) {
    const auto& v = p.vertices[a];
    xmin = std::min(xmin, v[0]);
    xmax = std::max(xmax, v[0]);
    zmin = std::min(zmin, v[1]);
    zmax = std::max(zmax, v[1]);
    area2 += p.vertices[b][0] * v[1] - v[0] * p.vertices[b][1];
  }
  const double nx = std::ceil((xmax - xmin) / dp - 1e-9), nz = std::ceil((zmax - zmin) / dp - 1e-9);
  const double ny = dim == 3 ? lattice_points(p.width_min, p.width_max, dp, p, 1, dim) : 1;
  if (nx * nz > 4e6) return 0.5 * std::abs(area2) / (dp * dp) * ny;
  double in = 0;
  for (int i = 0; i < static_cast<int>(nx); ++i)
    for (int k = 0; k < static_cast<int>(nz); ++k)
      if (inside_polygon(p.vertices, xmin + (i + 0.5) * dp, zmin + (k + 0.5) * dp)) in += 1;
  return in * ny;
}

}  // namespace

Real gate_release_time(const GateConfig& gate, Real u) {
  const auto& s = gate.schedule;
  if (u <= s.front()[1]) return s.front()[0];
  for (std::size_t k = 1; k < s.size(); ++k)
    if (u <= s[k][1]) return s[k - 1][0] + (u - s[k - 1][1]) / (s[k][1] - s[k - 1][1]) * (s[k][0] - s[k - 1][0]);
  return std::numeric_limits<Real>::infinity();
}

Vec3 frame_up(const Frame& f, int dim) {
  const Real a = f.angle_deg * std::numbers::pi_v<Real> / 180.0;
  Vec3 up{0, 0, 0};
  up[0] = std::sin(a);
  up[static_cast<std::size_t>(dim - 1)] = std::cos(a);
  return up;
}

std::vector<Seed> generate(const PrimitiveConfig& p, int dim, Real dp) {
  const Placer place(p.frame, dim);
  switch (p.shape) {
    case Shape::Box: return box(p, dim, dp, place);
    case Shape::Tank: return tank(p, dim, dp, place);
    case Shape::Channel: return channel(p, dim, dp, place);
    case Shape::Polygon: return polygon(p, dim, dp, place);
    case Shape::Wall: return wall(p, dim, dp, place);
    case Shape::Flume: return flume(p, dim, dp, place);
  }
  return {};
}

double count_seeds(const PrimitiveConfig& p, int dim, Real dp) {
  switch (p.shape) {
    case Shape::Box: return box_count(p, dim, dp);
    case Shape::Tank: return tank_count(p, dim, dp);
    case Shape::Channel: return channel_count(p, dim, dp);
    case Shape::Polygon: return polygon_count(p, dim, dp);
    case Shape::Wall: return wall_count(p, dim, dp);
    case Shape::Flume: return flume_count(p, dim, dp);
  }
  return 0;
}

}  // namespace df
