#include "setup/run_estimate.hpp"

#include "core/kernel.hpp"
#include "core/particles.hpp"
#include "setup/geometry.hpp"
#include "setup/initial_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>

namespace df {

namespace {

template <class Field>
constexpr double element_bytes(const Field&) {
  return static_cast<double>(sizeof(typename std::decay_t<Field>::value_type));
}

// Bytes per particle of the particle arrays, from the field types themselves; the
// optional fields (OptionalFields) where the case needs them (gate times always: which
// particles have one is known only once the seeds are made).
template <int D>
struct FieldBytes {
  double state = 0, derived = 0;
  bool tau = false;  // the stress tensor is kept
  bool faces = false;  // walls.impermeable: the wall faces' vectors, and each particle's first candidate
  explicit FieldBytes(const CaseConfig& cfg) {
    Particles<D> p;
    p.optional = optional_fields(cfg);
    p.visit_state([&](const char* name, const auto& f) {
      if (p.keeps_state(name)) state += element_bytes(f);
    });
    p.visit_derived([&](const char* name, const auto& f) {
      if (p.keeps_derived(name)) derived += element_bytes(f);
    });
    tau = p.optional.tau;
    faces = p.optional.wall_surface;
  }
};

// Lattice points within r (in spacings) of a lattice point, itself excluded.
double lattice_neighbours(int dim, double r) {
  const int m = static_cast<int>(std::ceil(r));
  double n = 0;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = (dim == 3 ? -m : 0); k <= (dim == 3 ? m : 0); ++k)
        if (i * i + j * j + k * k < r * r) n += 1;
  return n - 1;
}

// Share of a wall particle's lattice neighbours that are moving particles, on average
// over a wall: its first layer sees about half a support of flow, deeper layers less,
// and walls bear flow over part of their area only. An upper estimate (measured shares:
// docs/running.md).
constexpr double kWallNeighbourShare = 0.25;

template <int D>
RunEstimate estimate(const CaseConfig& cfg, bool vtk_output) {
  RunEstimate e;
  for (const auto& p : cfg.geometry) {
    const double n = count_seeds(p, D, cfg.dp);
    (p.kind == ParticleKind::Boundary ? e.boundary : p.kind == ParticleKind::Fluid ? e.fluid : e.sediment) += n;
  }
  const double n = e.particles();
  const double moving = e.fluid + e.sediment;
  const Real h = smoothing_length(D, cfg.numerics.coefh, cfg.dp);
  const Real reach = 2 * h * (1 + cfg.numerics.neighbour_skin);  // support + skin
  e.neighbours = lattice_neighbours(D, reach / cfg.dp);
  e.list_entries = e.neighbours * (moving + kWallNeighbourShare * e.boundary);

  const FieldBytes<D> fb(cfg);
  constexpr double vec = sizeof(Vec<D>), real = sizeof(Real);
  // Particles::permute's transient: one array of the largest element type sorted
  const double sort_scratch = fb.tau ? sizeof(Mat<D>) : vec;
  // the simulation's order_ (sort) and keep_ (removal, phase change) scratch; with
  // walls.impermeable the offset of each particle's wall faces (the faces themselves, a
  // few for each moving particle next to a wall, are left out)
  const double sim_scratch = sizeof(std::uint32_t) + sizeof(std::uint8_t) + (fb.faces ? sizeof(std::uint32_t) : 0);
  e.fields = n * (fb.state + fb.derived + sort_scratch + sim_scratch);
  // lists: the index and the offsets, the positions at the build; the cell grid's key and
  // cursor per particle. With neighbour_search: cells, no lists: a mask of one bit per
  // particle of the walk over the 3^D cells (support + skin wide), in 64-bit words, and
  // its offset and cell slot, for the particles with something to walk (the moving ones
  // and the walls next to them: the share above), nothing for a wall among walls. With
  // walk, no mask either: a byte and a count of the non-walls before each particle (the
  // grid's own arrays, per cell, are left out: a few bytes a particle, 8 times more with
  // half cells).
  e.lists = n * (vec + 2 * sizeof(std::uint32_t));
  if (cfg.numerics.neighbour_search == NeighbourSearch::Walk) {
    e.list_entries = 0;
    e.lists += n * (sizeof(std::uint32_t) + sizeof(std::uint8_t));
  } else if (cfg.numerics.neighbour_search == NeighbourSearch::Cells) {
    const double walk = std::pow(3 * reach / cfg.dp, D);
    e.list_entries = 0;
    e.lists += (moving + kWallNeighbourShare * e.boundary) * std::ceil(walk / 64) * sizeof(std::uint64_t) +
               n * 2 * sizeof(std::uint32_t);
  } else {
    e.lists += e.list_entries * sizeof(std::uint32_t) + n * sizeof(std::uint32_t);
  }
  // set-up: every primitive's seeds at once, the region index and the overlap check's
  // sorted copy of the positions and its order; the lists do not exist yet
  e.setup = n * (sizeof(Seed) + sizeof(std::uint16_t) + vec + sizeof(std::uint32_t));
  // outputs: the VTK sink's vertex cells (offsets and connectivity, 8-byte ids) and, in
  // 2-D, the vectors it widens to 3 components (position, velocity, displacement), which
  // VTK's allocator keeps after the write; a checkpoint copies the state once (the file
  // is streamed from that copy)
  const double vtk = vtk_output ? n * (16 + (D == 2 ? 3 * 3 * real : 0)) : 0;
  const double checkpoint = n * (fb.state + vec);
  e.output = vtk + checkpoint;
  return e;
}

}  // namespace

double RunEstimate::peak_bytes() const { return fields + std::max(setup, lists) + output + insitu; }

RunEstimate estimate_run(const CaseConfig& cfg, bool vtk_output) {
  return cfg.dimension == 3 ? estimate<3>(cfg, vtk_output) : estimate<2>(cfg, vtk_output);
}

std::string format_bytes(double b) {
  char buf[64];
  const double kib = 1024.0, mib = kib * kib, gib = mib * kib, tib = gib * kib;
  if (b >= 1024 * tib)
    std::snprintf(buf, sizeof buf, "%.2g B", b);
  else if (b >= tib)
    std::snprintf(buf, sizeof buf, "%.3g TiB", b / tib);
  else if (b >= gib)
    std::snprintf(buf, sizeof buf, "%.3g GiB", b / gib);
  else if (b >= mib)
    std::snprintf(buf, sizeof buf, "%.3g MiB", b / mib);
  else
    std::snprintf(buf, sizeof buf, "%.3g KiB", b / kib);
  return buf;
}

}  // namespace df
