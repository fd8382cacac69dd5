// The steps of Simulation that add, remove or change particles: the phase change of
// the bed (section 3.1), the gates' release and the removal of particles that left the
// domain (the rest of the class: simulation.cpp).
#include "simulation.hpp"

#include "core/parallel.hpp"
#include "physics/phase_change.hpp"

#include <limits>

namespace df {

// Phase change (section 3.1): a static bed particle that yields (or that its column's
// stress fails or erodes, phase_change.criterion: stress or rate) becomes mobile; a
// mobile one at rest and no longer yielded becomes static again.
template <int D>
void Simulation<D>::change_phase() {
  if (!viscoplastic_ || !P_.optional.bed_reference) return;  // (no sediment: nothing to change)
  const PhaseChange rule(cfg_.phase_change);
  const Real dt = info_.dt;
  std::vector<std::uint8_t>& changed = phase_changed_;  // 1 mobilised, 2 deposited
  changed.assign(P_.size(), 0);
  // with the stress or rate criterion a static particle fails by its column's stress or
  // its eroded surface (physics/erosion_by_stress.hpp), a mobile one deposits by its
  // rheology as before
  const bool by_stress = stress_erosion();
  if (rate_erosion())
    erosion_.erode(P_, materials_, bed_, bed_force_, gravity_, cfg_.dp, dt, cfg_.phase_change.failure_time,
                   P_.at_rest, failed_);
  else if (by_stress)
    erosion_.fail(P_, materials_, bed_, bed_force_, gravity_, cfg_.dp, dt, cfg_.phase_change.failure_time,
                  P_.at_rest, failed_);
  for_each_particle(P_.size(), [&](std::size_t i) {
    const Phase now = P_.phase[i];
    // by stress: a static particle yields when its column fails it; a mobile one outside
    // every column counts as yielded (no deposit where nothing could fail it again)
    bool yielded = P_.yielded[i];
    if (by_stress) yielded = now == Phase::SedimentStatic ? failed_[i] != 0 : yielded || !erosion_.judged(i);
    const Phase next = rule.next(now, yielded, P_.v[i].squaredNorm(), dt, P_.at_rest[i]);
    if (next == now) return;
    P_.phase[i] = next;
    P_.v[i].setZero();  // static particles hold still; mobile ones start from rest
    P_.v_prev[i].setZero();
    changed[i] = next == Phase::SedimentMobile ? 1 : 2;
  });
  info_.mobilised = reduce_sum<std::size_t>(P_.size(), 0, [&](std::size_t i) { return std::size_t{changed[i] == 1}; });
  info_.deposited = reduce_sum<std::size_t>(P_.size(), 0, [&](std::size_t i) { return std::size_t{changed[i] == 2}; });
  if (info_.mobilised + info_.deposited > 0) phases_changed_ = true;  // P_.active is found again
}

// Gate particles whose release time has come are removed (the gate opens).
template <int D>
bool Simulation<D>::release_gates() {
  const std::size_t n = P_.size();
  keep_.resize(n);
  const std::size_t out = reduce_sum<std::size_t>(n, 0, [&](std::size_t i) {
    keep_[i] = P_.release_time[i] > counters_.time ? 1 : 0;
    return std::size_t{keep_[i] ? 0u : 1u};
  });
  if (out == 0) return false;
  P_.compact(keep_);
  counters_.released += out;
  gates_ = reduce_min<Real>(P_.size(), std::numeric_limits<Real>::infinity(),
                            [&](std::size_t i) { return P_.release_time[i]; }) < std::numeric_limits<Real>::infinity();
  return true;
}

template <int D>
bool Simulation<D>::remove_escaped() {
  const Domain<D>& dom = grid_.domain();
  const std::size_t n = P_.size();
  keep_.resize(n);
  // walls and a static bed never move, so they never leave
  const auto leaves = [&](std::size_t i) { return moves(P_.phase[i]) && !dom.contains(P_.x[i]); };
  const std::size_t out =
      reduce_sum<std::size_t>(n, 0, [&](std::size_t i) { return leaves(i) ? std::size_t{1} : std::size_t{0}; });
  info_.removed = out;
  if (out == 0) return false;
  for_each_particle(n, [&](std::size_t i) { keep_[i] = leaves(i) ? 0 : 1; });
  P_.compact(keep_);
  counters_.removed += out;
  return true;
}

template void Simulation<2>::change_phase();
template void Simulation<3>::change_phase();
template bool Simulation<2>::release_gates();
template bool Simulation<3>::release_gates();
template bool Simulation<2>::remove_escaped();
template bool Simulation<3>::remove_escaped();

}  // namespace df
