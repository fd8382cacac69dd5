#include "setup/initial_state.hpp"

#include "core/cell_grid.hpp"
#include "core/format.hpp"
#include "core/kernel.hpp"
#include "setup/geometry.hpp"
#include "yaml/case_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace df {

namespace {

Phase phase_of(ParticleKind k) {
  switch (k) {
    case ParticleKind::Boundary: return Phase::Boundary;
    case ParticleKind::Fluid: return Phase::Fluid;
    case ParticleKind::Sediment: return Phase::SedimentStatic;
  }
  return Phase::Fluid;
}

// Particles of different regions closer than half a spacing: the case overlaps itself.
template <int D>
void check_overlap(const Particles<D>& parts, const std::vector<std::uint16_t>& region, const Domain<D>& domain,
                   Real dp, Real support, const CaseConfig& cfg) {
  CellGrid<D> grid = make_cell_grid(domain, support, cfg);
  std::vector<std::uint32_t> order;
  grid.sort_order(parts.x, order);
  std::vector<Vec<D>> xs(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) xs[k] = parts.x[order[k]];
  const Real limit2 = 0.25 * dp * dp;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    grid.for_each_neighbour(i, xs, [&](std::size_t j, const Vec<D>&, Real r2) {
      if (r2 >= limit2) return;
      // walls may meet and overlap at corners; moving material may not overlap anything
      if (parts.phase[order[i]] == Phase::Boundary && parts.phase[order[j]] == Phase::Boundary) return;
      const auto a = region[order[i]], b = region[order[j]];
      std::ostringstream msg;
      const auto& first = cfg.geometry[std::min(a, b)];
      const auto& second = cfg.geometry[std::max(a, b)];
      if (a == b) {
        msg << first.where << ": particles closer than dp/2 inside one region";
      } else {
        msg << first.where << ": overlaps geometry[" << std::max(a, b) << "] (line " << second.line << "): particles "
            << std::sqrt(r2) / dp << " dp apart near (";
        for (int c = 0; c < D; ++c) msg << (c ? ", " : "") << xs[i][c];
        msg << ")";
      }
      throw CaseError(msg.str());
    });
  }
}

// SplitMix64 (Steele, Lea & Flood 2014): the same sequence on every platform and
// compiler, unlike the standard library's distributions.
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The case's perturbation: each coordinate of each moving particle moved by a uniform
// amount in [-a dp, a dp), drawn from the seed and the particle's place in the set-up
// order (walls stay on their lattice).
template <int D>
void perturb(Particles<D>& parts, const PerturbationConfig& pc, Real dp) {
  if (pc.amplitude <= 0) return;
  std::uint64_t state = 0x5DEECE66Dull ^ (static_cast<std::uint64_t>(pc.seed) * 0xD1B54A32D192ED03ull);
  const Real scale = 2.0 * pc.amplitude * dp / 9007199254740992.0;  // 2^53
  for (std::size_t i = 0; i < parts.size(); ++i) {
    for (int a = 0; a < D; ++a) {
      const Real u = static_cast<Real>(splitmix64(state) >> 11);  // [0, 2^53)
      if (parts.phase[i] != Phase::Boundary) parts.x[i][a] += scale * u - pc.amplitude * dp;
    }
  }
}

// Moving particles that start at or above the top of a shape's side walls (3-D): they can
// spill over them and, outside, run down and along inside the walls' lattice, whose outer
// faces keep nothing out (what the USGS hopper's debris did over 1.6 m walls:
// docs/validation.md, "The gate release in 3-D"). One warning line per pair of entries.
void warn_over_side_walls(const CaseConfig& cfg, const std::vector<std::vector<Seed>>& seeds, int dim, Real dp,
                          std::vector<std::string>& notes) {
  if (dim != 3) return;
  for (std::size_t w = 0; w < seeds.size(); ++w) {
    const PrimitiveConfig& wall = cfg.geometry[w];
    if (wall.kind != ParticleKind::Boundary) continue;
    const Placer local(wall.frame, dim);
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      if (cfg.geometry[k].kind == ParticleKind::Boundary) continue;
      std::size_t n = 0;
      Real most = std::numeric_limits<Real>::lowest();
      for (const auto& s : seeds[k]) {
        const Real over = wall.shape->above_side_walls(local.local(s.x)) + 0.5 * dp;  // the particle's top
        if (over < -1e-9 * dp) continue;
        ++n;
        most = std::max(most, over);
      }
      if (n > 0)
        notes.push_back("warning: " + std::to_string(n) + " particles of " + cfg.geometry[k].where +
                        " start at or above the top of the side walls of " + wall.where + " (" +
                        (most > 1e-9 * dp ? "up to " + format_number(most) + " m above it" : "at it") +
                        "): they can spill over; raise wall_height");
    }
  }
}

}  // namespace

template <int D>
CellGrid<D> make_cell_grid(const Domain<D>& domain, Real support, const CaseConfig& cfg, int subdivision) {
  try {
    return CellGrid<D>(domain, support, subdivision);
  } catch (const std::invalid_argument& e) {
    throw CaseError(cfg.source + ": domain: " + e.what());
  }
}

template <int D>
InitialState<D> build_initial_state(const CaseConfig& cfg) {
  InitialState<D> st;
  const Real dp = cfg.dp;
  const Vec<D> g = to_vec<D>(cfg.gravity);
  const Real gnorm = g.norm();

  std::vector<std::vector<Seed>> seeds;
  seeds.reserve(cfg.geometry.size());
  for (const auto& prim : cfg.geometry) seeds.push_back(generate(prim, D, dp));

  // Expected maximum speed: the free-fall speed over the height of the moving material.
  Real hmin = std::numeric_limits<Real>::max(), hmax = std::numeric_limits<Real>::lowest();
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    if (cfg.geometry[k].kind == ParticleKind::Boundary) continue;
    for (const auto& s : seeds[k]) {
      const Real up = gnorm > 0 ? -to_vec<D>(s.x).dot(g) / gnorm : to_vec<D>(s.x)[D - 1];
      hmin = std::min(hmin, up);
      hmax = std::max(hmax, up);
    }
  }
  const Real height = std::max(hmax - hmin + dp, dp);
  st.expected_max_speed =
      cfg.numerics.expected_max_speed > 0 ? cfg.numerics.expected_max_speed : std::sqrt(2.0 * gnorm * height);
  if (st.expected_max_speed <= 0) st.expected_max_speed = 1.0;
  if (cfg.numerics.expected_max_speed <= 0)
    st.notes.push_back("expected maximum speed sqrt(2 g H) = " + format_number(st.expected_max_speed) +
                       " m/s (H = " + format_number(height) + " m)");

  for (const auto& mc : cfg.materials) {
    const Real c0 = mc.sound_speed > 0 ? mc.sound_speed : cfg.numerics.sound_speed_factor * st.expected_max_speed;
    if (mc.sound_speed <= 0)
      st.notes.push_back("material " + mc.name + ": sound speed " + format_number(c0) + " m/s (" +
                         format_number(cfg.numerics.sound_speed_factor) + " x expected maximum speed)");
    st.materials.push_back(Material::from_config(mc, c0));
  }

  // only the state fields the run keeps are made, each allocated once, and each region's
  // seeds freed once its particles are made (the set-up's peak is then about the fields')
  st.particles.optional = optional_fields(cfg);
  std::size_t total = 0;
  bool gates = false;
  for (const auto& region_seeds : seeds) {
    total += region_seeds.size();
    for (const auto& s : region_seeds) gates = gates || s.release < std::numeric_limits<Real>::infinity();
  }
  st.particles.optional.release_time = gates;  // some gate
  // some wall particle knows its face (walls.impermeable); is of a smooth surface
  bool faces = false, smooth = false;
  for (std::size_t k = 0; k < seeds.size(); ++k)
    if (cfg.geometry[k].kind == ParticleKind::Boundary)
      for (const auto& s : seeds[k]) {
        faces = faces || s.has_surface();
        smooth = smooth || s.smooth;
      }
  warn_over_side_walls(cfg, seeds, D, dp, st.notes);
  faces = faces && cfg.walls.impermeable;
  st.particles.optional.wall_surface = faces;
  st.particles.optional.smooth_wall = smooth;
  st.particles.reserve(total);
  std::vector<std::uint16_t> region;
  region.reserve(total);
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    const PrimitiveConfig& prim = cfg.geometry[k];
    const Material& mat = st.materials[static_cast<std::size_t>(prim.material)];
    const Phase ph = phase_of(prim.kind);
    const Vec<D> vel = to_vec<D>(prim.velocity);
    const Vec<D> up = to_vec<D>(frame_up(prim.frame, D));
    const Real g_up = -g.dot(up);  // gravity along the region's depth direction
    for (const auto& s : seeds[k]) {
      Real rho = mat.eos.rho0();
      if (ph != Phase::Boundary && prim.pressure == InitialPressure::Hydrostatic && g_up > 0)
        rho = mat.eos.density(mat.eos.rho0() * g_up * s.depth);
      st.particles.push_back(to_vec<D>(s.x), vel, rho, mat.eos.rho0() * s.volume,
                             static_cast<std::uint8_t>(prim.material), ph);
      if (gates) st.particles.release_time.back() = s.release;
      if (faces && ph == Phase::Boundary) st.particles.wall_surface.back() = to_vec<D>(s.surface);
      if (smooth && ph == Phase::Boundary) st.particles.smooth_wall.back() = s.smooth ? 1 : 0;
      region.push_back(static_cast<std::uint16_t>(k));
    }
    std::vector<Seed>().swap(seeds[k]);
  }
  st.particles.resize_derived();
  perturb(st.particles, cfg.perturbation, dp);

  // Domain: as given, or the particles' bounding box grown on every side.
  const Real h = smoothing_length(D, cfg.numerics.coefh, dp);
  if (cfg.domain.given) {
    st.domain.lo = to_vec<D>(cfg.domain.min);
    st.domain.hi = to_vec<D>(cfg.domain.max);
  } else {
    Vec<D> lo = st.particles.x[0], hi = st.particles.x[0];
    for (const auto& x : st.particles.x) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    const Real margin = 0.1 * (hi - lo).maxCoeff() + 2.0 * h;
    st.domain.lo = lo.array() - margin;
    st.domain.hi = hi.array() + margin;
  }
  for (int a = 0; a < D; ++a)
    st.domain.periodic[static_cast<std::size_t>(a)] = cfg.domain.periodic[static_cast<std::size_t>(a)];

  for (std::size_t i = 0; i < st.particles.size(); ++i) {
    Vec<D> x = st.particles.x[i];
    st.domain.wrap(x);
    if (!st.domain.contains(x) || (x - st.particles.x[i]).norm() > 0) {
      std::ostringstream msg;
      msg << cfg.geometry[region[i]].where << ": places particles outside the domain, e.g. at (";
      for (int a = 0; a < D; ++a) msg << (a ? ", " : "") << st.particles.x[i][a];
      msg << ")";
      throw CaseError(msg.str());
    }
  }
  check_overlap(st.particles, region, st.domain, dp, 2.0 * h, cfg);
  return st;
}

OptionalFields optional_fields(const CaseConfig& cfg) {
  bool viscoplastic = false;
  for (const auto& m : cfg.materials) viscoplastic = viscoplastic || df::viscoplastic(m.flow);
  OptionalFields f;
  f.tau = viscoplastic && cfg.numerics.viscous_operator == ViscousOperator::StressTensor;
  f.x_start = cfg.numerics.integrator == Integrator::Symplectic;
  f.v_wall = (viscoplastic || cfg.numerics.viscosity == ViscosityModel::Laminar) && cfg.walls.slip != WallSlip::Coulomb;
  f.at_rest = cfg.phase_change.enabled && viscoplastic;  // Simulation::change_phase works only then
  f.pore = std::any_of(cfg.materials.begin(), cfg.materials.end(),
                       [](const MaterialConfig& m) { return m.pore_pressure.has_value(); });
  f.rheology = viscoplastic;  // Simulation::compute_rheology runs only then
  f.lagged_rheology = viscoplastic && cfg.numerics.rheology_update == RheologyUpdate::Lagged;
  f.bed_reference = std::any_of(cfg.geometry.begin(), cfg.geometry.end(),
                                [](const PrimitiveConfig& g) { return g.kind == ParticleKind::Sediment; });
  f.wall_surface = cfg.walls.impermeable;  // and some wall knows its face (known once the seeds are made)
  f.smooth_wall = cfg.walls.slip == WallSlip::Coulomb;  // and some wall is smooth (known once the seeds are made)
  // release_time: kept where some particle has a gate's time (known once the seeds are
  // made; an estimate counts it)
  return f;
}

template CellGrid<2> make_cell_grid<2>(const Domain<2>&, Real, const CaseConfig&, int);
template CellGrid<3> make_cell_grid<3>(const Domain<3>&, Real, const CaseConfig&, int);
template InitialState<2> build_initial_state<2>(const CaseConfig&);
template InitialState<3> build_initial_state<3>(const CaseConfig&);

}  // namespace df
