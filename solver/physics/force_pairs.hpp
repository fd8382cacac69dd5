// The force pass's pair arithmetic that every pair needs, done for a particle's whole
// batch of neighbours (core/neighbour_batch.hpp) in loops over arrays that the compiler
// vectorises: the kernel gradient, the relative velocity, the continuity term (1.1), the
// pair's viscous signal mu_ij, its density-diffusion term, the pressure factor of (1.2),
// Monaghan's and the physical viscous factors. Each is the very expression of
// physics/pair_terms.hpp, operation for operation (a dot product summed left to right,
// as Eigen sums it), so the values are those of a pair loop that computes one pair at a
// time; the force pass then takes them in order, with its branches.
#pragma once

#include "core/neighbour_batch.hpp"
#include "core/particles.hpp"
#include "core/types.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace df {

template <int D>
struct ForcePairs {
  // gathered from the neighbours, in the batch's order
  std::vector<Real> v[D];     // v_i - v_j
  std::vector<Real> rho, inv_rho, mass, p;
  std::vector<Real> visc_v[D];  // v_i - v_j with a wall's no-slip velocity (walls that show it)
  std::vector<Real> mu_sum;     // mu_i + mu_j (a wall mirrors mu_i)
  std::vector<Phase> phase;     // phase_j
  std::vector<std::uint8_t> same_material;  // material_j == material_i
  // computed
  std::vector<Real> grad[D];    // grad_i W_ij = F r
  std::vector<Real> continuity, mu, diffusion, pressure, artificial, viscous;
  // the velocity difference the viscous term takes, by component: visc_v where the walls
  // show their no-slip velocity, else v itself (the same values: no copy)
  const Real* visc[D] = {};
  Real grad_u[D][D] = {};  // grad u_i (3.3) over the batch, when in.gradient

  void reserve(std::size_t m) {
    if (rho.size() >= m) return;
    for (int a = 0; a < D; ++a) {
      v[a].resize(m);
      visc_v[a].resize(m);
      grad[a].resize(m);
    }
    phase.resize(m);
    same_material.resize(m);
    for (auto* f : {&rho, &inv_rho, &mass, &p, &mu_sum, &continuity, &mu, &diffusion, &pressure, &artificial, &viscous})
      f->resize(m);
  }
};

// What the pair arithmetic takes of the case (the same for every particle of a pass) and
// of particle i.
template <int D>
struct ForcePairInputs {
  // the pass's
  Real h = 0, eta2 = 0, eta2_visc = 0;
  bool fourtakas = false;
  Vec<D> g_hydro = Vec<D>::Zero();
  bool wall_velocity = false;     // walls show P.v_wall in the viscous term
  // particle i's
  Vec<D> vi;
  std::uint8_t material_i = 0;
  Real rho_i = 0, inv_rho_i = 0, p_i = 0, mu_i = 0;
  Real delta_h_c0 = 0;            // 0: no diffusion computed
  Real rho0_c2 = 0;               // rho_0 / c0^2 of i's material
  Real minus_alpha_c = 0;         // -alpha c_bar (one sound speed), 0: no artificial term computed
  bool viscous_velocity = false;  // gather the velocity difference the viscous term takes
  bool morris = false;            // mu_sum and the Morris factor
  const Real* mu_eff = nullptr;   // the viscosities the Morris factor takes (P.mu_eff, or the lagged ones)
  // gather V_j (u_j - u_i) for the velocity gradient (the lagged rheology), with u_j as the
  // rheology pass takes it: a moving i sees a wall's no-slip velocity, nothing of a
  // free-slip one (free_slip_walls); a static bed particle i the true velocities
  bool gradient = false;
  bool mobile_i = false;
  bool free_slip_walls = false;
  bool laminar = false;           // the laminar factor with one viscosity nu
  Real nu = 0;
};

namespace detail {
// The terms every pair needs, for n pairs; the arrays are parameters so that the
// compiler takes their __restrict (it does not for local pointers) and vectorises.
template <bool three>
inline void common_pair_terms(std::size_t n, const Real* __restrict F, const Real* __restrict rx,
                              const Real* __restrict ry, const Real* __restrict rz, const Real* __restrict vx,
                              const Real* __restrict vy, const Real* __restrict vz, const Real* __restrict m,
                              const Real* __restrict irho, const Real* __restrict p, const Real* __restrict r2,
                              Real* __restrict gx, Real* __restrict gy, Real* __restrict gz, Real* __restrict continuity,
                              Real* __restrict mu, Real* __restrict pressure, Real rho_i, Real inv_rho_i, Real p_i,
                              Real h, Real eta2) {
  for (std::size_t k = 0; k < n; ++k) {
    const Real g0 = F[k] * rx[k], g1 = F[k] * ry[k];
    Real v_g = vx[k] * g0 + vy[k] * g1, v_r = vx[k] * rx[k] + vy[k] * ry[k];  // left to right, as Eigen's dot
    gx[k] = g0;
    gy[k] = g1;
    if constexpr (three) {
      const Real g2 = F[k] * rz[k];
      v_g += vz[k] * g2;
      v_r += vz[k] * rz[k];
      gz[k] = g2;
    }
    const Real V_j = m[k] * irho[k];
    continuity[k] = rho_i * V_j * v_g;                         // terms::continuity
    mu[k] = h * v_r / (r2[k] + eta2);                          // terms::mu_ij
    pressure[k] = -m[k] * (p_i + p[k]) * inv_rho_i * irho[k];  // terms::pressure
  }
}

// Neighbour j's share of what (1.1) and the diffusion take, into entry k: v_i - v_j,
// rho_j, 1/rho_j, m_j, its phase, and whether it is of i's material. The arrays' addresses
// are taken once, into this local object: a byte stored through a pointer may alias any
// memory, so through the vectors themselves every address would be loaded again for each
// neighbour.
template <int D>
struct DensityGather {
  const Vec<D>* v;
  const Real *rho, *inv_rho, *mass;
  const Phase* phase;
  const std::uint8_t* material;
  Real* out_v[D];
  Real *out_rho, *out_inv_rho, *out_mass;
  Phase* out_phase;
  std::uint8_t* out_same;
  Vec<D> vi;
  std::uint8_t material_i;

  DensityGather(const Particles<D>& P, const ForcePairInputs<D>& in, ForcePairs<D>& out)
      : v(P.v.data()), rho(P.rho.data()), inv_rho(P.inv_rho.data()), mass(P.mass.data()), phase(P.phase.data()),
        material(P.material.data()), out_rho(out.rho.data()), out_inv_rho(out.inv_rho.data()),
        out_mass(out.mass.data()), out_phase(out.phase.data()), out_same(out.same_material.data()), vi(in.vi),
        material_i(in.material_i) {
    for (int a = 0; a < D; ++a) out_v[a] = out.v[a].data();
  }
  void operator()(std::uint32_t j, std::size_t k) const {
    const Vec<D>& vj = v[j];
    for (int a = 0; a < D; ++a) out_v[a][k] = vi[a] - vj[a];
    out_rho[k] = rho[j];
    out_inv_rho[k] = inv_rho[j];
    out_mass[k] = mass[j];
    out_phase[k] = phase[j];
    out_same[k] = material[j] == material_i;
  }
};

// terms::diffusion, less Fourtakas' rho^H_ji, for the n pairs of the batch (out.rho,
// out.mass and out.inv_rho gathered)
template <int D>
inline void diffusion_terms(std::size_t n, const NeighbourBatch<D>& b, const ForcePairInputs<D>& in,
                            ForcePairs<D>& out) {
  const Real* __restrict F = b.F.data();
  const Real* __restrict r2 = b.r2.data();
  const Real* rx = b.r[0].data();
  const Real* ry = b.r[1].data();
  const Real* rz = b.r[D - 1].data();
  const Real* __restrict m = out.mass.data();
  const Real* __restrict irho = out.inv_rho.data();
  const Real* __restrict rho = out.rho.data();
  const Real rho_i = in.rho_i, eta2 = in.eta2, dhc = in.delta_h_c0, rho0_c2 = in.rho0_c2;
  Real gh[D];
  for (int a = 0; a < D; ++a) gh[a] = in.fourtakas ? in.g_hydro[a] : 0.0;
  Real* __restrict diffusion = out.diffusion.data();
  for (std::size_t k = 0; k < n; ++k) {
    Real drho_ji = rho[k] - rho_i;
    if (in.fourtakas) {
      Real gr = gh[0] * -rx[k] + gh[1] * -ry[k];
      if constexpr (D == 3) gr += gh[2] * -rz[k];
      drho_ji -= rho0_c2 * gr;
    }
    diffusion[k] = 2.0 * dhc * drho_ji * (-F[k] * r2[k]) / (r2[k] + eta2) * (m[k] * irho[k]);
  }
}

// grad u_i = sum_j V_j (u_j - u_i) (x) grad_i W_ij over the batch, in its order, into
// out.grad_u (the lagged rheology's (3.3)), with u_j as the rheology pass takes it: a moving
// i sees a wall's no-slip velocity and nothing of a free-slip wall; a static bed particle i
// the true velocities. u_j - u_i is the gathered -(v_i - v_j), the same value (its sign of
// zero aside: a +-0 product added to a sum that starts at +0 leaves it as it is), so this is
// bit for bit velocity_gradient's sum (physics/operators.hpp), which passes over the pairs
// whose u_j - u_i is 0.
template <int D>
inline void velocity_gradient(std::size_t n, const std::uint32_t* js, const Particles<D>& P,
                              const ForcePairInputs<D>& in, ForcePairs<D>& out) {
  const Vec<D>* v_wall = P.v_wall.data();
  const Phase* phase = out.phase.data();
  const Real* mass = out.mass.data();
  const Real* inv_rho = out.inv_rho.data();
  const Real* dv[D];
  const Real* grad[D];
  for (int a = 0; a < D; ++a) {
    dv[a] = out.v[a].data();
    grad[a] = out.grad[a].data();
  }
  const Vec<D> vi = in.vi;
  const bool mobile_i = in.mobile_i, wall_velocity = in.wall_velocity, free_slip_walls = in.free_slip_walls;
  Real L[D][D] = {};
  for (std::size_t k = 0; k < n; ++k) {
    const bool own = !mobile_i || moves(phase[k]);  // else a wall or the static bed, seen by a moving i
    if (!own && free_slip_walls) continue;          // its V_j (u_j - u_i) is 0
    const Real V_j = mass[k] * inv_rho[k];
    Real u[D];
    if (own || !wall_velocity) {
      for (int a = 0; a < D; ++a) u[a] = V_j * -dv[a][k];
    } else {
      const Vec<D>& uj = v_wall[js[k]];
      for (int a = 0; a < D; ++a) u[a] = V_j * (uj[a] - vi[a]);
    }
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) L[a][b] += u[a] * grad[b][k];
  }
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) out.grad_u[a][b] = L[a][b];
}
}  // namespace detail

template <int D>
void force_pairs(const Particles<D>& P, const NeighbourBatch<D>& b, const ForcePairInputs<D>& in, ForcePairs<D>& out) {
  const std::size_t n = b.n;
  out.reserve(b.j.size());
  const detail::DensityGather<D> gather(P, in, out);
  const std::uint32_t* js = b.j.data();
  const Real* pj = P.p.data();
  Real* po = out.p.data();
  for (std::size_t k = 0; k < n; ++k) {  // the gather
    const std::uint32_t j = js[k];
    gather(j, k);
    po[k] = pj[j];
  }
  const Vec<D>* v_wall = P.v_wall.data();
  const Phase* phase = out.phase.data();
  const Vec<D> vi = in.vi;  // locals: a store into the arrays could alias `in`
  const bool wall_velocity = in.wall_velocity;
  for (int a = 0; a < D; ++a) out.visc[a] = wall_velocity ? out.visc_v[a].data() : out.v[a].data();
  if (in.viscous_velocity) {
    Real* mu_sum = out.mu_sum.data();
    const bool morris = in.morris;
    const Real mu_i = in.mu_i;
    const Real* mu_eff = in.mu_eff;
    if (wall_velocity) {  // v_i - v_j, the gathered difference, but v_i - v_wall,j for a wall
      Real* visc_v[D];
      const Real* dv[D];
      for (int a = 0; a < D; ++a) {
        visc_v[a] = out.visc_v[a].data();
        dv[a] = out.v[a].data();
      }
      for (std::size_t k = 0; k < n; ++k) {
        if (moves(phase[k])) {
          for (int a = 0; a < D; ++a) visc_v[a][k] = dv[a][k];
        } else {
          const Vec<D>& shown = v_wall[js[k]];
          for (int a = 0; a < D; ++a) visc_v[a][k] = vi[a] - shown[a];
        }
      }
    }
    if (morris)  // a wall's mu_i + mu_i is its 2 mu_i exactly
      for (std::size_t k = 0; k < n; ++k) mu_sum[k] = mu_i + (moves(phase[k]) ? mu_eff[js[k]] : mu_i);
  }
  // raw pointers, so that the compiler sees the arrays do not overlap and vectorises
  const Real* __restrict F = b.F.data();
  const Real* __restrict r2 = b.r2.data();
  const Real* __restrict m = out.mass.data();
  const Real* __restrict irho = out.inv_rho.data();
  const Real* __restrict rho = out.rho.data();
  const Real* __restrict p = out.p.data();
  // by component (the last is the second's in 2-D, never read there)
  const Real* rx = b.r[0].data();
  const Real* ry = b.r[1].data();
  const Real* rz = b.r[D - 1].data();
  if constexpr (D == 3)
    detail::common_pair_terms<true>(n, F, rx, ry, rz, out.v[0].data(), out.v[1].data(), out.v[2].data(), m, irho, p, r2,
                                    out.grad[0].data(), out.grad[1].data(), out.grad[2].data(), out.continuity.data(),
                                    out.mu.data(), out.pressure.data(), in.rho_i, in.inv_rho_i, in.p_i, in.h, in.eta2);
  else
    detail::common_pair_terms<false>(n, F, rx, ry, ry, out.v[0].data(), out.v[1].data(), out.v[1].data(), m, irho, p,
                                     r2, out.grad[0].data(), out.grad[1].data(), nullptr, out.continuity.data(),
                                     out.mu.data(), out.pressure.data(), in.rho_i, in.inv_rho_i, in.p_i, in.h, in.eta2);
  if (in.gradient) detail::velocity_gradient<D>(n, js, P, in, out);
  const Real* __restrict mu = out.mu.data();
  const Real rho_i = in.rho_i, inv_rho_i = in.inv_rho_i;
  if (in.delta_h_c0 != 0) detail::diffusion_terms<D>(n, b, in, out);
  if (in.minus_alpha_c != 0) {
    const Real mac = in.minus_alpha_c;
    Real* __restrict artificial = out.artificial.data();
    for (std::size_t k = 0; k < n; ++k) {
      // terms::artificial_viscosity's factor, approaching pairs only (a receding pair's
      // min(mu, 0) gives a zero factor)
      const Real pi_ij = mac * std::min(mu[k], 0.0) / (0.5 * (rho_i + rho[k]));
      artificial[k] = -m[k] * pi_ij;
    }
  }
  if (in.morris || in.laminar) {
    const Real e2 = in.eta2_visc, nu = in.nu;
    const Real* __restrict mu_sum = out.mu_sum.data();
    Real* __restrict viscous = out.viscous.data();
    if (in.morris)
      for (std::size_t k = 0; k < n; ++k)  // terms::morris_viscosity's factor
        viscous[k] = m[k] * mu_sum[k] * inv_rho_i * irho[k] * F[k] * r2[k] / (r2[k] + e2);
    else
      for (std::size_t k = 0; k < n; ++k)  // terms::laminar_viscosity's factor
        viscous[k] = m[k] * 4.0 * nu * F[k] * r2[k] / ((rho_i + rho[k]) * (r2[k] + e2));
  }
}

// What (1.1) and the density diffusion take of the batch, and nothing else: the gather of
// the neighbours' velocity, density, mass and phase, the kernel gradient, the continuity
// and the diffusion terms, each the very expression force_pairs computes (so a density
// pass summed from these is bit for bit one summed from force_pairs). The leapfrog's
// density rate after its kick (density_rate_pass) takes it.
template <int D>
void density_pairs(const Particles<D>& P, const NeighbourBatch<D>& b, const ForcePairInputs<D>& in,
                   ForcePairs<D>& out) {
  const std::size_t n = b.n;
  out.reserve(b.j.size());
  const detail::DensityGather<D> gather(P, in, out);
  for (std::size_t k = 0; k < n; ++k) gather(b.j[k], k);
  const Real* __restrict F = b.F.data();
  const Real* __restrict m = out.mass.data();
  const Real* __restrict irho = out.inv_rho.data();
  const Real* __restrict vx = out.v[0].data();
  const Real* __restrict vy = out.v[1].data();
  const Real* __restrict vz = out.v[D - 1].data();
  const Real* rx = b.r[0].data();
  const Real* ry = b.r[1].data();
  const Real* rz = b.r[D - 1].data();
  Real* __restrict continuity = out.continuity.data();
  const Real rho_i = in.rho_i;
  for (std::size_t k = 0; k < n; ++k) {  // terms::continuity, as common_pair_terms computes it
    const Real g0 = F[k] * rx[k], g1 = F[k] * ry[k];
    Real v_g = vx[k] * g0 + vy[k] * g1;
    if constexpr (D == 3) v_g += vz[k] * (F[k] * rz[k]);
    const Real V_j = m[k] * irho[k];
    continuity[k] = rho_i * V_j * v_g;
  }
  if (in.delta_h_c0 != 0) detail::diffusion_terms<D>(n, b, in, out);
}

// (1.1) and the density diffusion of pair k added to drho, in the force pass's order
// (a wall takes no diffusion from a wall, nor a particle from another material). Always
// inlined: g++ 12 stopped inlining it into the force pass's loop when code elsewhere in
// simulation.cpp grew (2026-12-25: the 2-D dam break took 1.12 times the instructions)
template <int D>
[[gnu::always_inline]] inline void add_density_rate(Real& drho, const ForcePairs<D>& pairs, std::size_t k,
                                                    bool diffuses) {
  drho += pairs.continuity[k];
  if (diffuses && pairs.phase[k] != Phase::Boundary && pairs.same_material[k]) drho += pairs.diffusion[k];
}

}  // namespace df
