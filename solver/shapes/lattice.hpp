// Helpers the shapes share: lattices along an axis, wall layers, reading a y span.
#pragma once

#include "core/types.hpp"
#include "shapes/shape.hpp"
#include "yaml/case_error.hpp"
#include "yaml/yaml_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

namespace df::lattice {

struct Axis {
  int n;   // points inside [lo, hi]
  Real s;  // spacing, (hi - lo) / n: within dp/4 of dp for n >= 2
};

inline const char* axis_name(int a, int dim) {
  if (dim == 2) return a == 0 ? "x" : "z";
  return a == 0 ? "x" : (a == 1 ? "y" : "z");
}

// Lattice points along one axis of [lo, hi], as a double (a mistaken dp can ask for more
// than an int holds); throws when the region holds none.
inline double points(Real lo, Real hi, Real dp, const std::string& where, int axis, int dim) {
  const Real L = hi - lo;
  const double n = std::round(L / dp);
  if (!(n >= 1)) {
    std::ostringstream msg;
    msg << where << ": dp = " << dp << " m is larger than the region, which is " << L << " m along "
        << axis_name(axis, dim) << " (needs dp <= " << 2 * L << ")";
    throw CaseError(msg.str());
  }
  return n;
}

inline Axis axis(Real lo, Real hi, Real dp, const std::string& where, int a, int dim) {
  const int n = static_cast<int>(points(lo, hi, dp, where, a, dim));
  return {n, (hi - lo) / n};
}

// Layers of a wall `height` high (at least one).
inline double wall_layers(Real height, Real dp) { return std::max(1.0, std::round(height / dp)); }

// A [y_min, y_max] span; keys that only matter in 3-D are read, and ignored, in 2-D, so
// one case serves both.
inline void read_span(YamlMap& shape, const char* key, bool required, Real& lo, Real& hi) {
  if (!shape.has(key) && !required) {
    shape.child(key, false);
    return;
  }
  const auto w = shape.pair(key);
  if (!(w[1] > w[0])) shape.fail(key, "expected [y_min, y_max] with y_max > y_min");
  lo = w[0];
  hi = w[1];
}

inline int read_layers(YamlMap& shape) { return shape.integer("layers", 3, Range::between(1, 20)); }

// side_walls: rough (the default: the walls' friction, as the floor's) or smooth (free
// slip: no friction with walls.slip: coulomb); true for smooth
inline bool read_side_walls(YamlMap& shape, const ShapeReadContext& c) {
  const bool smooth = shape.choice<bool>("side_walls", {{"rough", false}, {"smooth", true}}, false);
  if (smooth && !c.coulomb_walls)
    shape.fail("side_walls", "smooth needs walls.slip: coulomb (a no-slip wall has no friction to take away)");
  return smooth;
}

}  // namespace df::lattice
