#include "shapes/polygon.hpp"

#include "shapes/lattice.hpp"

namespace df {

namespace {

bool inside_polygon(const std::vector<std::array<Real, 2>>& v, Real x, Real z) {
  bool in = false;
  for (std::size_t a = 0, b = v.size() - 1; a < v.size(); b = a++) {
    const Real xa = v[a][0], za = v[a][1], xb = v[b][0], zb = v[b][1];
    if ((za > z) != (zb > z) && x < (xb - xa) * (z - za) / (zb - za) + xa) in = !in;
  }
  return in;
}

}  // namespace

std::vector<Seed> PolygonShape::generate(const ShapeContext& c) const {
  const int dim = c.dimension;
  const Real dp = c.dp;
  Real xmin = vertices[0][0], xmax = xmin, zmin = vertices[0][1], zmax = zmin;
  for (const auto& v : vertices) {
    xmin = std::min(xmin, v[0]);
    xmax = std::max(xmax, v[0]);
    zmin = std::min(zmin, v[1]);
    zmax = std::max(zmax, v[1]);
  }
  const int nx = static_cast<int>(std::ceil((xmax - xmin) / dp - 1e-9));
  const int nz = static_cast<int>(std::ceil((zmax - zmin) / dp - 1e-9));
  lattice::Axis ay{1, 1};
  if (dim == 3) ay = lattice::axis(width_min, width_max, dp, c.where, 1, dim);
  const Real volume = dp * dp * (dim == 3 ? ay.s : 1.0);
  const int up = dim - 1;
  // per lattice column: the top of the polygon, to measure depth below it
  std::vector<std::vector<Real>> cols(static_cast<std::size_t>(std::max(nx, 0)));
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < nz; ++k) {
      const Real x = xmin + (i + 0.5) * dp, z = zmin + (k + 0.5) * dp;
      if (inside_polygon(vertices, x, z)) cols[static_cast<std::size_t>(i)].push_back(z);
    }
  std::vector<Seed> out;
  for (int j = 0; j < (dim == 3 ? ay.n : 1); ++j)
    for (int i = 0; i < nx; ++i) {
      const auto& col = cols[static_cast<std::size_t>(i)];
      if (col.empty()) continue;
      const Real top = *std::max_element(col.begin(), col.end()) + 0.5 * dp;
      for (Real z : col) {
        Vec3 l{xmin + (i + 0.5) * dp, 0, 0};
        if (dim == 3) l[1] = width_min + (j + 0.5) * ay.s;
        l[up] = z;
        out.push_back({c.place(l), volume, top - z});
      }
    }
  if (out.empty()) {
    std::ostringstream msg;
    msg << c.where << ": the polygon holds no particle at dp = " << dp << " m (it is smaller than the spacing)";
    throw CaseError(msg.str());
  }
  return out;
}

double PolygonShape::count(const ShapeContext& c) const {
  const int dim = c.dimension;
  const Real dp = c.dp;
  Real xmin = vertices[0][0], xmax = xmin, zmin = vertices[0][1], zmax = zmin;
  Real area2 = 0;  // shoelace
  for (std::size_t a = 0, b = vertices.size() - 1; a < vertices.size(); b = a++) {
    const auto& v = vertices[a];
    xmin = std::min(xmin, v[0]);
    xmax = std::max(xmax, v[0]);
    zmin = std::min(zmin, v[1]);
    zmax = std::max(zmax, v[1]);
    area2 += vertices[b][0] * v[1] - v[0] * vertices[b][1];
  }
  const double nx = std::ceil((xmax - xmin) / dp - 1e-9), nz = std::ceil((zmax - zmin) / dp - 1e-9);
  const double ny = dim == 3 ? lattice::points(width_min, width_max, dp, c.where, 1, dim) : 1;
  if (nx * nz > 4e6) return 0.5 * std::abs(area2) / (dp * dp) * ny;
  double in = 0;
  for (int i = 0; i < static_cast<int>(nx); ++i)
    for (int k = 0; k < static_cast<int>(nz); ++k)
      if (inside_polygon(vertices, xmin + (i + 0.5) * dp, zmin + (k + 0.5) * dp)) in += 1;
  return in * ny;
}

std::shared_ptr<const Shape> PolygonShape::read(YamlMap& shape, const ShapeReadContext& c) {
  auto p = std::make_shared<PolygonShape>();
  const YamlSource& src = shape.source();
  const YAML::Node v = shape.child("vertices");
  const std::string vp = shape.key_path("vertices");
  if (!v.IsSequence() || v.size() < 3) src.fail(v, vp, "expected a list of at least 3 [x, z] points");
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::string kp = vp + "[" + std::to_string(k) + "]";
    if (!v[k].IsSequence() || v[k].size() != 2) src.fail(v[k], kp, "expected a point [x, z]");
    p->vertices.push_back({yaml_real(v[k][0], kp, src), yaml_real(v[k][1], kp, src)});
  }
  lattice::read_span(shape, "width", c.dimension == 3, p->width_min, p->width_max);
  return p;
}

}  // namespace df
