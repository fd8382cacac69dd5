#include "state/checkpoint_state.hpp"

#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace df {

namespace {

template <class T>
RawArray raw(const char* name, const std::vector<T>& v) {
  RawArray a;
  a.name = name;
  a.element_size = sizeof(T);
  a.count = v.size();
  a.bytes.resize(v.size() * sizeof(T));
  if (!v.empty()) std::memcpy(a.bytes.data(), v.data(), a.bytes.size());
  return a;
}

template <class T>
void unraw(const RawArray& a, std::vector<T>& v) {
  if (a.element_size != sizeof(T) || a.bytes.size() != a.count * sizeof(T))
    throw std::runtime_error("checkpoint array " + a.name + " has the wrong element size");
  v.resize(a.count);
  if (a.count) std::memcpy(static_cast<void*>(v.data()), a.bytes.data(), a.bytes.size());  // trivially copyable
}

const RawArray* find_array(const SolverState& s, const std::string& name) {
  for (const auto& a : s.arrays)
    if (a.name == name) return &a;
  return nullptr;
}

const RawArray& required_array(const SolverState& s, const std::string& name) {
  if (const RawArray* a = find_array(s, name)) return *a;
  throw std::runtime_error("the checkpoint has no array " + name);
}

// Arrays added after the format's first version, absent from older checkpoints: they
// are 0 for every case that does not use them (the evolving pore pressure's sigma', m, chi, g;
// the lagged rheology's, which a run that keeps them cannot take as 0: restore_state; the
// smooth walls' flags: an older checkpoint's walls are all rough, as its case's were).
bool optional_array(const std::string& name) {
  return name == "sigma_eff" || name == "solid_frac" || name == "coarse" || name == "sorting" ||
         name == "lagged_mu_eff" || name == "lagged_lambda" || name == "smooth_wall";
}

}  // namespace

template <int D>
SolverState save_state(const Particles<D>& P, const StepCounters& c, const NeighbourList<D>& nlist,
                       const BedGrid<D>& bed, const std::vector<Real>& bed_surface) {
  SolverState s;
  s.dimension = D;
  s.time = c.time;
  s.steps = c.steps;
  s.verlet_counter = c.verlet_counter;
  s.removed = c.removed;
  s.released = c.released;
  P.visit_state([&](const char* name, const auto& field) { s.arrays.push_back(raw(name, field)); });
  s.arrays.push_back(raw("neighbours_built_at", nlist.built_at()));
  if (bed.cells() > 0) s.arrays.push_back(raw("bed_initial", bed.initial_state()));
  if (!bed_surface.empty()) s.arrays.push_back(raw("bed_surface", bed_surface));
  s.arrays.push_back(raw("held_at_walls", std::vector<std::uint64_t>{c.held}));
  return s;
}

template <int D>
std::vector<Vec<D>> restore_state(const SolverState& s, Particles<D>& P, StepCounters& c, BedGrid<D>& bed,
                                  std::vector<Real>& bed_surface) {
  if (s.dimension != D)
    throw std::runtime_error("the checkpoint is " + std::to_string(s.dimension) + "-D, the case " + std::to_string(D) +
                             "-D");
  P.visit_state([&](const char* name, auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    if (const RawArray* a = find_array(s, name)) return unraw(*a, field);
    if constexpr (std::is_arithmetic_v<T>) {
      if (optional_array(name)) return field.assign(P.x.size(), T{0});  // an older checkpoint (x came first)
    } else if constexpr (std::is_same_v<T, Vec<D>>) {
      if (std::string(name) == "wall_surface")
        return field.assign(P.x.size(), T::Zero());  // older than walls.impermeable: the caller takes the set-up's
    }
    throw std::runtime_error("the checkpoint has no array " + std::string(name));
  });
  P.drop_unused_state();  // an older checkpoint holds every field
  if (P.optional.lagged_rheology) {  // the lagged mu_eff cannot start from 0
    const RawArray* a = find_array(s, "lagged_mu_eff");
    if (!a || a->count == 0)
      throw std::runtime_error(
          "the checkpoint has no array lagged_mu_eff: it was written by a run without numerics.rheology_update: lagged");
  }
  P.visit_state([&](const char* name, const auto& field) {
    if (field.size() != (P.keeps_state(name) ? P.x.size() : 0))
      throw std::runtime_error("the checkpoint's array " + std::string(name) + " has " + std::to_string(field.size()) +
                               " entries for " + std::to_string(P.x.size()) + " particles");
  });
  P.resize_derived();
  c.time = s.time;
  c.steps = s.steps;
  c.verlet_counter = static_cast<int>(s.verlet_counter);
  c.removed = s.removed;
  c.released = s.released;
  c.held = 0;  // absent from a checkpoint older than walls.impermeable
  if (const RawArray* a = find_array(s, "held_at_walls")) {
    std::vector<std::uint64_t> held;
    unraw(*a, held);
    if (held.size() == 1) c.held = held[0];
  }
  if (bed.cells() > 0) {
    std::vector<Real> initial;
    unraw(required_array(s, "bed_initial"), initial);
    bed.set_initial_state(initial);
  }
  bed_surface.clear();
  if (const RawArray* a = find_array(s, "bed_surface")) {
    unraw(*a, bed_surface);
    if (bed_surface.size() != bed.cells())
      throw std::runtime_error("the checkpoint's array bed_surface has " + std::to_string(bed_surface.size()) +
                               " entries for " + std::to_string(bed.cells()) + " bed cells");
  }
  std::vector<Vec<D>> built;
  unraw(required_array(s, "neighbours_built_at"), built);
  if (built.size() != P.size())
    throw std::runtime_error("the checkpoint's neighbour positions do not match its particles");
  return built;
}

template SolverState save_state<2>(const Particles<2>&, const StepCounters&, const NeighbourList<2>&,
                                   const BedGrid<2>&, const std::vector<Real>&);
template SolverState save_state<3>(const Particles<3>&, const StepCounters&, const NeighbourList<3>&,
                                   const BedGrid<3>&, const std::vector<Real>&);
template std::vector<Vec<2>> restore_state<2>(const SolverState&, Particles<2>&, StepCounters&, BedGrid<2>&,
                                              std::vector<Real>&);
template std::vector<Vec<3>> restore_state<3>(const SolverState&, Particles<3>&, StepCounters&, BedGrid<3>&,
                                              std::vector<Real>&);

}  // namespace df
