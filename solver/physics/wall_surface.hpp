// Impermeable walls (walls.impermeable, docs/model.md "Walls"): after the drift, a
// moving particle that has crossed the wetted face of a wall is put back on the face and
// its velocity into the wall is removed.
//
// Why: the walls' pressure alone does not keep particles out of a wall made of a square
// lattice in 3-D: between the rows of its first layer are open channels 0.5 dp from the
// nearest wall particle, and a few metres of debris press particles into them (the USGS
// hopper's: docs/validation.md, "Debris leaks into the 3-D floor").
//
// What a wall knows: each particle of the layer next to a wall's wetted face carries the
// vector w_j from its centre to that face, along the face's outward normal n_j = w_j / |w_j|
// (Particles::wall_surface, from its shape; zero for every other particle). A moving
// particle i is inside wall particle j's face cell when, with r = x_i - x_j and
// a = r . n_j, it lies between j's centre plane and the face (0 <= a < |w_j|) and across the
// face within half a lattice spacing of j (each of the face's lattice axes: in 2-D the
// face's one tangent, in 3-D y and n_j x y for a face whose normal lies in the x-z plane,
// which every shape's frame keeps; a face normal to y, a side wall, by the distance
// across, within the circle round the square cell). Of the cells that hold it, the one
// whose centre is nearest across the face (ties: the first in the neighbour order) moves
// it by (|w_j| - a) n_j; a second sweep handles a concave corner, where two faces meet.
// A particle deeper than the centre plane of the first layer is left where it is: in one
// step no particle moves that far (v dt is a few hundredths of dp at the cases' Courant
// numbers).
//
// Gather: each particle reads the fixed wall particles' positions and writes only its
// own fields, so the result does not depend on the thread count.
#pragma once

#include "core/domain.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace df {

// The half width across a face cell, in dp: the shapes' lattice spacings along a face are
// L / round(L / dp), within 2 % of dp for faces 25 dp long or longer (a shorter face with
// a wider spacing leaves strips between its cells uncovered).
inline constexpr Real kFaceHalfWidth = 0.51;

// Whether r (from a face particle to a moving particle) lies inside the face cell of the
// face vector w, and if so its squared distance across the face (for the nearest cell)
// and the depth (|w| - a) to move it out along n. dp: the particle spacing.
template <int D>
inline bool in_face_cell(const Vec<D>& r, const Vec<D>& w, Real dp, Real& across2, Real& depth, Vec<D>& n) {
  const Real rw = r.dot(w), d2 = w.squaredNorm();  // a |w| and |w|^2
  if (!(rw >= 0 && rw < d2)) return false;         // also every particle without a face (w = 0)
  const Real d = std::sqrt(d2);
  n = w / d;
  const Real a = rw / d;
  const Vec<D> t = r - a * n;
  const Real half = kFaceHalfWidth * dp;
  if constexpr (D == 2) {
    if (t.squaredNorm() > half * half) return false;
  } else {
    if (std::abs(n[1]) < 1e-9) {  // the face's lattice axes are y and n x y
      if (std::abs(t[1]) > half) return false;
      const Real along = t[0] * n[2] - t[2] * n[0];  // (n x y) . t
      if (std::abs(along) > half) return false;
    } else if (t.squaredNorm() > 2 * half * half) {  // a face normal to y: the circle round the cell
      return false;
    }
  }
  across2 = t.squaredNorm();
  depth = d - a;
  return true;
}

// The face particles near each moving particle, found after each neighbour build, and
// the pass that puts back on its face every moving particle that has crossed one (above).
template <int D>
class WallFaces {
 public:
  // After a neighbour build: for each particle but the walls (moving particles, and the
  // static bed, which a phase change may mobilise before the next build, where it stands
  // now), the face particles within `reach` of it, in the neighbour order. A particle
  // inside a face cell is within 0.96 dp of its particle (|w| <= 0.625 dp, 0.51 dp
  // across), and no particle moves more than half the lists' skin between builds, so
  // reach = dp + skin finds every cell it can enter.
  // (The listed neighbours are looked at by their state first, and only the face
  // particles' distances computed: most of a moving particle's neighbours are not walls.)
  template <class Neighbours>
  void find(const Particles<D>& P, const Neighbours& nlist, const Domain<D>& dom, Real reach) {
    const std::size_t n = P.size();
    const Real reach2 = reach * reach;
    first_.assign(n + 1, 0);
    const auto near = [&](std::size_t i, auto&& take) {
      if (P.phase[i] == Phase::Boundary) return;
      const Vec<D> xi = P.x[i];
      nlist.any_listed(i, [&](std::size_t j) {
        if (P.phase[j] == Phase::Boundary && P.wall_surface[j].squaredNorm() > 0 &&
            dom.min_image(xi, P.x[j]).squaredNorm() < reach2)
          take(j);
        return false;  // on to the next: every listed one is looked at
      });
    };
    for_each_particle(n, [&](std::size_t i) {
      std::uint32_t count = 0;
      near(i, [&](std::size_t) { ++count; });
      first_[i + 1] = count;
    });
    held_.clear();  // the particles with candidates, the only ones hold() looks at
    for (std::size_t i = 0; i < n; ++i) {
      if (first_[i + 1] > 0) held_.push_back(static_cast<std::uint32_t>(i));
      first_[i + 1] += first_[i];
    }
    face_.resize(first_[n]);
    for_each_particle(n, [&](std::size_t i) {
      std::uint32_t k = first_[i];
      near(i, [&](std::size_t j) { face_[k++] = static_cast<std::uint32_t>(j); });
    });
  }

  // Puts every moving particle that has crossed a face back on it; returns how many were
  // moved. Valid until the particles are next sorted or removed (find() again).
  std::size_t hold(Particles<D>& P, const Domain<D>& dom, Real dp) const {
    const bool track = !P.disp.empty();  // the bed's displacements (OptionalFields::bed_reference)
    return reduce_sum<std::size_t>(held_.size(), 0, [&](std::size_t h) -> std::size_t {
      const std::size_t i = held_[h];
      const std::uint32_t begin = first_[i], end = first_[i + 1];
      if (!moves(P.phase[i])) return 0;  // (a particle deposited since the search)
      bool moved = false;
      for (int sweep = 0; sweep < 2; ++sweep) {  // the second: a concave corner's other face
        Real best = std::numeric_limits<Real>::infinity(), depth = 0;
        Vec<D> normal = Vec<D>::Zero();
        for (std::uint32_t k = begin; k < end; ++k) {
          const std::size_t j = face_[k];
          Real across2, dj;
          Vec<D> nj;
          if (in_face_cell<D>(dom.min_image(P.x[i], P.x[j]), P.wall_surface[j], dp, across2, dj, nj) &&
              across2 < best) {
            best = across2;
            depth = dj;
            normal = nj;
          }
        }
        if (!(best < std::numeric_limits<Real>::infinity())) break;
        const Vec<D> shift = depth * normal;
        P.x[i] += shift;
        if (track) P.disp[i] += shift;
        dom.wrap(P.x[i]);
        const Real vn = P.v[i].dot(normal);
        if (vn < 0) P.v[i] -= vn * normal;
        const Real vp = P.v_prev[i].dot(normal);  // Verlet's v^n, which its next step starts from
        if (vp < 0) P.v_prev[i] -= vp * normal;
        moved = true;
      }
      return moved ? 1 : 0;
    });
  }

 private:
  std::vector<std::uint32_t> first_;  // particle i's face particles: face_[first_[i] .. first_[i + 1])
  std::vector<std::uint32_t> face_;
  std::vector<std::uint32_t> held_;   // the particles with face particles near, by index
};

}  // namespace df
