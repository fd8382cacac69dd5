#include "state/output_view.hpp"

#include "diagnostics/flow_diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

namespace df {

template <int D>
StateView output_view(const OutputSources<D>& in) {
  const Particles<D>& P = in.particles;
  StateView s;
  s.diagnostics = flow_diagnostics<D>(in.diagnostics, P, in.neighbours, in.materials, in.gravity, in.dp,
                                           in.counters.removed, in.counters.held);
  if (in.bed.cells() > 0) {
    BedFields current = in.bed.current(P);
    const bool by_rate = in.bed_surface != nullptr;
    if (by_rate) {  // the eroded surfaces' depth, and its volume (m^2 per m in 2-D, m^3 in 3-D)
      Real volume = 0;
      current.surface_erosion_depth.resize(in.bed.cells());
      const bool started = in.bed_surface->size() == in.bed.cells();  // not before the first step
      for (std::size_t k = 0; k < in.bed.cells(); ++k) {
        const Real z0 = in.bed.initial_height()[k];
        const Real s_k = started ? (*in.bed_surface)[k] : std::numeric_limits<Real>::quiet_NaN();
        const Real d = std::isnan(s_k) ? (std::isnan(z0) ? z0 : 0.0) : z0 - s_k;
        current.surface_erosion_depth[k] = d;
        if (!std::isnan(d)) volume += std::max<Real>(d, 0.0) * in.bed.footprint(static_cast<int>(k));
      }
      s.diagnostics.names.emplace_back("surface_eroded_volume");
      s.diagnostics.values.push_back(volume);
    }
    std::shared_ptr<const BedFields> fields = std::make_shared<const BedFields>(std::move(current));
    s.diagnostics.names.emplace_back("eroded_length");
    s.diagnostics.values.push_back(in.bed.eroded_length(*fields));
    s.bed.dims = in.bed.dims();
    s.bed.origin = in.bed.origin();
    s.bed.cell = in.bed.cell();
    for (const auto& [name, field] :
         {std::pair{"initial_height", &in.bed.initial_height()}, std::pair{"static_height", &fields->static_height},
          std::pair{"erosion_depth", &fields->erosion_depth},
          std::pair{"entrained_fraction", &fields->entrained_fraction}})
      s.bed.fields.push_back({name, FieldType::Float64, 1, field->data()});
    if (by_rate) s.bed.fields.push_back({"surface_erosion_depth", FieldType::Float64, 1, fields->surface_erosion_depth.data()});
    s.owned = std::move(fields);
  }
  s.dimension = D;
  s.dp = in.dp;
  s.count = P.size();
  s.time = in.counters.time;
  s.step = in.counters.steps;
  s.dt = in.dt;
  auto add = [&](const char* name, FieldType t, int comps, const void* data) {
    s.fields.push_back({name, t, comps, data});
  };
  add("position", FieldType::Float64, D, P.x.data());
  add("velocity", FieldType::Float64, D, P.v.data());
  add("density", FieldType::Float64, 1, P.rho.data());
  add("pressure", FieldType::Float64, 1, P.p.data());
  add("material", FieldType::UInt8, 1, P.material.data());
  add("state", FieldType::UInt8, 1, P.phase.data());
  add("id", FieldType::UInt32, 1, P.id.data());
  if (!P.disp.empty()) add("displacement", FieldType::Float64, D, P.disp.data());  // runs with a bed
  if (!P.lambda.empty()) {  // runs with a viscoplastic material
    add("lambda", FieldType::Float64, 1, P.lambda.data());
    add("mu_eff", FieldType::Float64, 1, P.mu_eff.data());
    add("tau_y", FieldType::Float64, 1, P.tau_y.data());
    add("shear_rate", FieldType::Float64, 1, P.shear_rate.data());
  }
  if (std::any_of(in.materials.begin(), in.materials.end(), [](const Material& m) { return m.pore.has_value(); })) {
    // the evolving pore pressure's state: sigma' (Pa) and the solid fraction m
    add("effective_pressure", FieldType::Float64, 1, P.sigma_eff.data());
    add("solid_fraction", FieldType::Float64, 1, P.solid_frac.data());
  }
  if (std::any_of(in.materials.begin(), in.materials.end(), [](const Material& m) { return m.segregates(); }))
    add("coarse", FieldType::Float64, 1, P.coarse.data());  // the coarse fraction, where it evolves
  if (std::any_of(in.materials.begin(), in.materials.end(),
                  [](const Material& m) { return m.pore && m.pore->sorts(); }))
    add("sorting", FieldType::Float64, 1, P.sorting.data());  // how far the columns have sorted vertically
  return s;
}

template StateView output_view<2>(const OutputSources<2>&);
template StateView output_view<3>(const OutputSources<3>&);

}  // namespace df
