// The same case at 1 and 2 threads gives bitwise identical particle states; so does the
// same case with its neighbours found by the lists or by the cell walk.
#include "core/parallel.hpp"
#include "sim_support.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace df {
namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

template <int D>
void expect_same_state(const Particles<D>& one, const Particles<D>& two, const char* what) {
  ASSERT_GT(one.size(), 0u);
  int fields = 0;
  // compare every state field, by name
  one.visit_state([&](const char* name, auto& field) {
    bool same = false;
    two.visit_state([&](const char* other, auto& f2) {
      if constexpr (std::is_same_v<std::decay_t<decltype(field)>, std::decay_t<decltype(f2)>>)
        if (std::string(name) == other) same = same_bits(field, f2);
    });
    EXPECT_TRUE(same) << "field " << name << " differs between " << what;
    ++fields;
  });
  int expected = 0;
  two.visit_state([&](const char*, auto&) { ++expected; });
  EXPECT_EQ(fields, expected);
}

template <int D>
void expect_identical(const CaseConfig& cfg, int steps) {
  expect_same_state<D>(test::run_with_threads<D>(cfg, 1, steps), test::run_with_threads<D>(cfg, 2, steps),
                       "1 and 2 threads");
}

// lists against the cell walk over its masks, and, on half cells (the plain walk's
// default), lists against the plain walk, at 2 threads
template <int D>
void expect_same_with_cells(CaseConfig cfg, int steps) {
  cfg.numerics.neighbour_search = NeighbourSearch::Lists;
  const Particles<D> lists = test::run_with_threads<D>(cfg, 2, steps);
  cfg.numerics.neighbour_search = NeighbourSearch::Cells;
  expect_same_state<D>(lists, test::run_with_threads<D>(cfg, 2, steps), "the lists and the cell walk");
  cfg.numerics.cell_subdivision = 2;
  cfg.numerics.neighbour_search = NeighbourSearch::Lists;
  const Particles<D> half = test::run_with_threads<D>(cfg, 2, steps);
  cfg.numerics.neighbour_search = NeighbourSearch::Walk;
  expect_same_state<D>(half, test::run_with_threads<D>(cfg, 2, steps), "the lists and the plain walk on half cells");
}

TEST(ThreadDeterminism, DamBreak2D) {
  expect_identical<2>(test::load_case(test::source_path("cases/dam_break_2d.yaml"), {"dp=0.0073"}), 400);
}

TEST(ThreadDeterminism, ViscoplasticBedStrip2D) {
  // HBP debris over a wet bed: rheology, softening, phase change, symplectic steps
  expect_identical<2>(test::load_case(test::source_path("cases/bed_strip_entrainment_2d.yaml"),
                                      {"materials.bed.sediment.saturation=1"}),
                      1500);
}

TEST(ThreadDeterminism, LeapfrogGateRelease2D) {
  // the case's numerics, the leapfrog's density-rate pass and the lagged rheology: Coulomb
  // bed, evolving pore pressure, segregation, Voellmy's columns
  expect_identical<2>(test::load_case(test::source_path("cases/usgs_gate_release.yaml"), {"dp=0.2"}), 1500);
}

TEST(ThreadDeterminism, DamBreak3D) {
  expect_identical<3>(test::load_case(test::source_path("cases/dam_break_3d.yaml"), {"dp=0.04"}), 60);
}

TEST(NeighbourSearch, CellWalkGivesTheListsResultDamBreak3D) {
  expect_same_with_cells<3>(test::load_case(test::source_path("cases/dam_break_3d.yaml"), {"dp=0.04"}), 60);
}

TEST(NeighbourSearch, CellWalkGivesTheListsResultViscoplasticBedStrip2D) {
  expect_same_with_cells<2>(test::load_case(test::source_path("cases/bed_strip_entrainment_2d.yaml"),
                                            {"materials.bed.sediment.saturation=1"}),
                            1500);
}

TEST(NeighbourSearch, CellWalkGivesTheListsResultGateRelease2D) {
  // the flume: Coulomb bed, Voellmy columns, evolving pore pressure, a timed gate,
  // particles leaving the domain (list rebuilds on removal)
  expect_same_with_cells<2>(test::load_case(test::source_path("cases/usgs_gate_release.yaml"), {"dp=0.1"}), 3000);
}

}  // namespace
}  // namespace df
