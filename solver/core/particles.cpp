#include "core/particles.hpp"

#include "core/parallel.hpp"

namespace df {

namespace {

template <class T>
void compact_field(std::vector<T>& field, const std::vector<std::uint8_t>& keep) {
  std::size_t w = 0;
  for (std::size_t r = 0; r < field.size(); ++r) {
    if (keep[r]) field[w++] = field[r];
  }
  field.resize(w);
}

}  // namespace

template <int D>
template <class T>
void Particles<D>::permute_field(std::vector<T>& field, const std::vector<std::uint32_t>& order) {
  // a new array for each field, the old one freed at once: the transient is one array
  // of the largest element type, not a persistent buffer per type
  std::vector<T> out(order.size());
  for_each_particle(order.size(), [&](std::size_t k) { out[k] = field[order[k]]; });
  field.swap(out);
}

template <int D>
void Particles<D>::permute(const std::vector<std::uint32_t>& order, bool all_derived) {
  visit_state([&](const char*, auto& field) {
    if (field.size() == order.size()) permute_field(field, order);  // a field the run keeps
  });
  if (all_derived)
    visit_derived([&](const char*, auto& field) {
      if (field.size() == order.size()) permute_field(field, order);
    });
  else if (p.size() == order.size())
    permute_field(p, order);
}

template <int D>
std::size_t Particles<D>::compact(const std::vector<std::uint8_t>& keep) {
  const std::size_t before = size();
  visit_state([&](const char*, auto& field) {
    if (field.size() == before) compact_field(field, keep);  // a field the run keeps
  });
  resize_derived();
  return before - size();
}

template struct Particles<2>;
template struct Particles<3>;

}  // namespace df
