// Geometry shapes: each its own small config struct with its reader, its generator and
// its particle count, registered in one table (shapes/registry.cpp) by its case key.
// Shapes work in 3 components for both dimensions (a 2-D case uses [x, z] in
// components 0, 1). A new shape is its header and .cpp here plus one registry line; a
// shape that needs data from a file (a terrain from a DEM) would receive it through a
// loader in ShapeReadContext, so that the core stays free of file formats.
#pragma once

#include "core/types.hpp"
#include "shapes/frame.hpp"
#include "yaml/yaml_map.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace df {

struct Seed {
  Vec3 x;       // position in the case's coordinates
  Real volume;  // the lattice cell this particle stands for (its mass is rho_0 volume)
  Real depth;   // distance below the region's top, along the frame's up axis
  Real release = std::numeric_limits<Real>::infinity();  // a gate particle leaves at this time
  // a wall particle of the layer next to the wall's wetted face: the vector from it to that
  // face, along the face's outward normal (zero for every other particle); what keeps
  // moving particles out of the wall (physics/wall_surface.hpp)
  Vec3 surface{0, 0, 0};
  // a wall particle of a smooth surface (a flume's or channel's side walls with side_walls:
  // smooth): with walls.slip: coulomb it takes no friction, only pressure (free slip)
  bool smooth = false;
  bool has_surface() const { return surface[0] != 0 || surface[1] != 0 || surface[2] != 0; }
};

struct ShapeContext {
  Placer place;  // the entry's frame
  int dimension = 2;
  Real dp = 0;
  std::string where;  // "case.yaml:40: geometry[2]", for messages
  // a Seed::surface along the local axis `axis`, `length` long (signed), in case coordinates
  Vec3 face_along(int axis, Real length) const {
    Vec3 l{0, 0, 0};
    l[static_cast<std::size_t>(axis)] = length;
    return place.direction(l);
  }
};

class Shape {
 public:
  virtual ~Shape() = default;
  // The particles. Throws CaseError naming the entry when the region holds no lattice
  // point (dp larger than the region).
  virtual std::vector<Seed> generate(const ShapeContext& c) const = 0;
  // How many particles generate() would make, without making them (a double: a mistaken
  // dp can ask for more than any integer holds). Throws as generate() does.
  virtual double count(const ShapeContext& c) const = 0;
  // How far a point (local coordinates, 3-D) between the shape's side walls stands above
  // their top; lowest() where no side walls stand on both sides of it. What the set-up
  // warns of: debris that starts at their top can spill over them.
  virtual Real above_side_walls(const Vec3& local) const {
    (void)local;
    return std::numeric_limits<Real>::lowest();
  }
};

// Shape::above_side_walls for side walls `height` high at |y| = width / 2 along local x in
// [x0, x1] (a flume's straight part, a channel): none (lowest()) without them.
inline Real above_side_walls_between(const Vec3& local, Real x0, Real x1, Real width, Real height) {
  if (width <= 0 || height <= 0 || local[0] < x0 || local[0] > x1 || std::abs(local[1]) >= 0.5 * width)
    return std::numeric_limits<Real>::lowest();
  return local[2] - height;
}

struct ShapeReadContext {
  int dimension = 2;
  bool coulomb_walls = false;  // walls.slip: coulomb (what a smooth wall's free slip needs)
};

// Whether a shape is a wall (boundary particles only: its entry's kind defaults to, and
// must be, boundary) or a region that any kind of particle may fill.
enum class ShapeRole { Wall, Region };

struct ShapeEntry {
  const char* key;  // the geometry entry's key: box, tank, ...
  ShapeRole role;
  std::shared_ptr<const Shape> (*read)(YamlMap& shape, const ShapeReadContext& c);
};

// Every shape a case can name, in the order messages list them.
const std::vector<ShapeEntry>& shape_registry();

}  // namespace df
