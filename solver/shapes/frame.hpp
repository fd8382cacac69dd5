// A rigid placement of a shape: local coordinates rotated by angle_deg in the x-z plane
// (positive tilts local +x downwards, i.e. a slope descending along +x), then shifted
// by origin.
#pragma once

#include "core/types.hpp"

#include <cmath>
#include <numbers>

namespace df {

struct Frame {
  Vec3 origin{0, 0, 0};
  Real angle_deg = 0;
};

// local -> case coordinates
class Placer {
 public:
  Placer(const Frame& f, int dim) : f_(f), dim_(dim) {
    const Real a = f.angle_deg * std::numbers::pi_v<Real> / 180.0;
    c_ = std::cos(a);
    s_ = std::sin(a);
  }
  Vec3 operator()(const Vec3& l) const {
    const int up = dim_ - 1;
    Vec3 g = f_.origin;
    g[0] += l[0] * c_ + l[up] * s_;
    g[up] += -l[0] * s_ + l[up] * c_;
    if (dim_ == 3) g[1] += l[1];
    return g;
  }
  // case -> local coordinates: the inverse of operator()
  Vec3 local(const Vec3& g) const {
    const int up = dim_ - 1;
    const Real dx = g[0] - f_.origin[0], dz = g[up] - f_.origin[up];
    Vec3 l{0, 0, 0};
    l[0] = dx * c_ - dz * s_;
    l[up] = dx * s_ + dz * c_;
    if (dim_ == 3) l[1] = g[1] - f_.origin[1];
    return l;
  }
  // a local direction (not a point) in case coordinates: the rotation alone
  Vec3 direction(const Vec3& l) const {
    const int up = dim_ - 1;
    Vec3 g{0, 0, 0};
    g[0] = l[0] * c_ + l[up] * s_;
    g[up] = -l[0] * s_ + l[up] * c_;
    if (dim_ == 3) g[1] = l[1];
    return g;
  }

 private:
  Frame f_;
  int dim_;
  Real c_ = 1, s_ = 0;
};

// The frame's unit "up" direction (its local last axis) in case coordinates.
inline Vec3 frame_up(const Frame& f, int dim) {
  const Real a = f.angle_deg * std::numbers::pi_v<Real> / 180.0;
  Vec3 up{0, 0, 0};
  up[0] = std::sin(a);
  up[static_cast<std::size_t>(dim - 1)] = std::cos(a);
  return up;
}

}  // namespace df
