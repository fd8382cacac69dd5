// Impermeable walls (physics/wall_surface.hpp): the faces the wall shapes give their first
// layer, and which positions lie inside a face cell. The whole-run check (debris kept out
// of the 3-D flume's floor) is tests/physics/wall_surface_test.cpp.
#include "physics/wall_surface.hpp"
#include "setup/geometry.hpp"
#include "shapes/box.hpp"
#include "shapes/flume.hpp"
#include "shapes/wall.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace df {
namespace {

using test::entry;

double length(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

TEST(WallFaces, TankFacesLieOnItsInsideBoundaryAndItsWallsTop) {
  TankShape t;
  t.min = {0, 0, 0};
  t.max = {0.5, 0.3, 0.2};  // 5 x 3 x 2 cells at dp 0.1, open top, 3 layers
  const auto seeds = generate(entry(t), 3, 0.1);
  int faces = 0, tops = 0;
  for (const auto& s : seeds) {
    if (!s.has_surface()) continue;
    EXPECT_NEAR(length(s.surface), 0.05, 1e-12);
    if (s.surface[2] > 0 && s.x[2] > 0) {  // the walls' top beyond their first layer: up, at z = 0.2
      ++tops;
      EXPECT_NEAR(s.surface[2], 0.05, 1e-12);
      EXPECT_NEAR(s.x[2] + s.surface[2], 0.2, 1e-12);
      EXPECT_TRUE(s.x[0] < -0.1 || s.x[0] > 0.6 || s.x[1] < -0.1 || s.x[1] > 0.4);
      continue;
    }
    ++faces;
    // the face point is on the interior's boundary, and half a spacing beyond it is inside
    int on = 0;
    for (int a = 0; a < 3; ++a) {
      const double f = s.x[a] + s.surface[a], in = s.x[a] + 2 * s.surface[a];
      if (std::abs(f - t.min[a]) < 1e-12 || std::abs(f - t.max[a]) < 1e-12) ++on;
      EXPECT_GT(in, t.min[a] - 1e-12);
      EXPECT_LT(in, t.max[a] + 1e-12);
    }
    EXPECT_EQ(on, 1) << "at " << s.x[0] << " " << s.x[1] << " " << s.x[2];
  }
  // the floor (5 x 3) and the four sides (2 x (5 + 3) x 2 layers high); no edge or corner
  EXPECT_EQ(faces, 15 + 2 * (5 + 3) * 2);
  // the top row of the walls beyond the first layer: 11 x 9 columns less the 7 x 5 inside it
  EXPECT_EQ(tops, 11 * 9 - 7 * 5);
}

TEST(WallFaces, FlumeFloorFacesFollowItsFrameAndItsArc) {
  FlumeShape f;
  f.upstream = 0;
  f.bend = 1.0;
  f.radius = 1.0;
  f.slope = 30;
  f.end_slope = 0;
  f.runout = 0.5;
  PrimitiveConfig p = entry(f);
  p.frame.angle_deg = 30;  // the straight part descends at 30 degrees
  const auto seeds = generate(p, 2, 0.1);
  int faces = 0;
  for (const auto& s : seeds) {
    if (!s.has_surface()) continue;
    ++faces;
    EXPECT_NEAR(length(s.surface), 0.05, 1e-12);
  }
  const double arc = M_PI / 6;  // radius 1, turning 30 degrees
  EXPECT_EQ(faces, static_cast<int>(std::lround((1.0 + arc + 0.5) / 0.1)));  // one a column of the floor
  // the first column: on the straight part, whose outward normal is the frame's up
  const Seed* first_face = nullptr;
  for (const auto& s : seeds)
    if (!first_face && s.has_surface()) first_face = &s;
  ASSERT_NE(first_face, nullptr);
  const Seed& first = *first_face;
  EXPECT_NEAR(first.surface[0], 0.05 * std::sin(M_PI / 6), 1e-12);
  EXPECT_NEAR(first.surface[1], 0.05 * std::cos(M_PI / 6), 1e-12);
  // past the arc the floor is level: its face points straight up
  const Seed* last = nullptr;
  for (const auto& s : seeds)
    if (s.has_surface()) last = &s;
  ASSERT_NE(last, nullptr);
  EXPECT_NEAR(last->surface[0], 0.0, 1e-12);
  EXPECT_NEAR(last->surface[1], 0.05, 1e-12);
}

TEST(WallFaces, WallFaceIsTheSegmentOnTheSideAwayFromItsLayers) {
  WallShape w;
  w.from = {0, 0};
  w.to = {0, 1};  // vertical; layers on its left looking up, i.e. at x < 0
  w.layers = 3;
  w.left = true;
  const auto seeds = generate(entry(w), 2, 0.1);
  int faces = 0;
  for (const auto& s : seeds) {
    if (!s.has_surface()) continue;
    ++faces;
    EXPECT_NEAR(s.x[0], -0.05, 1e-12);                // the first layer
    EXPECT_NEAR(s.x[0] + s.surface[0], 0.0, 1e-12);  // its face: the segment
    EXPECT_NEAR(s.surface[1], 0.0, 1e-12);
  }
  EXPECT_EQ(faces, 10);
}

TEST(WallFaces, FaceCellIsBetweenTheFaceAndTheFirstLayersCentres) {
  const Real dp = 0.1;
  const Vec<3> floor(0, 0, 0.05);  // a floor particle 0.05 below its face
  Real across2 = 0, depth = 0;
  Vec<3> n;
  EXPECT_TRUE(in_face_cell<3>(Vec<3>(0.03, 0.02, 0.02), floor, dp, across2, depth, n));
  EXPECT_NEAR(depth, 0.03, 1e-15);
  EXPECT_NEAR(across2, 0.03 * 0.03 + 0.02 * 0.02, 1e-15);
  EXPECT_NEAR(n[2], 1.0, 1e-15);
  EXPECT_FALSE(in_face_cell<3>(Vec<3>(0, 0, 0.06), floor, dp, across2, depth, n));    // above the face
  EXPECT_FALSE(in_face_cell<3>(Vec<3>(0, 0, -0.01), floor, dp, across2, depth, n));   // deeper than its centre
  EXPECT_FALSE(in_face_cell<3>(Vec<3>(0.06, 0, 0.02), floor, dp, across2, depth, n)); // the next column's
  EXPECT_FALSE(in_face_cell<3>(Vec<3>(0, 0.06, 0.02), floor, dp, across2, depth, n));
  // across a square cell: its corner is in, beyond its side is not (the y and n x y axes)
  EXPECT_TRUE(in_face_cell<3>(Vec<3>(0.05, 0.05, 0.02), floor, dp, across2, depth, n));
  // a face normal to y (a side wall): the circle round the cell
  const Vec<3> side(0, -0.05, 0);
  EXPECT_TRUE(in_face_cell<3>(Vec<3>(0.05, -0.02, 0.05), side, dp, across2, depth, n));
  EXPECT_NEAR(depth, 0.03, 1e-15);
  EXPECT_FALSE(in_face_cell<3>(Vec<3>(0.06, -0.02, 0.05), side, dp, across2, depth, n));
  // no face: never
  EXPECT_FALSE(in_face_cell<3>(Vec<3>(0, 0, 0.02), Vec<3>::Zero(), dp, across2, depth, n));
  // 2-D: the one tangent
  Vec<2> n2;
  EXPECT_TRUE(in_face_cell<2>(Vec<2>(0.05, 0.01), Vec<2>(0, 0.05), dp, across2, depth, n2));
  EXPECT_FALSE(in_face_cell<2>(Vec<2>(0.052, 0.01), Vec<2>(0, 0.05), dp, across2, depth, n2));
}

}  // namespace
}  // namespace df
