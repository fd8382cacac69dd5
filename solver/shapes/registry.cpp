// The shapes a case can name. A new shape: its header and .cpp in this folder, and one
// line here.
#include "shapes/box.hpp"
#include "shapes/channel.hpp"
#include "shapes/flume.hpp"
#include "shapes/polygon.hpp"
#include "shapes/shape.hpp"
#include "shapes/wall.hpp"

namespace df {

const std::vector<ShapeEntry>& shape_registry() {
  static const std::vector<ShapeEntry> table = {
      {"box", ShapeRole::Region, &BoxShape::read},         {"tank", ShapeRole::Wall, &TankShape::read},
      {"polygon", ShapeRole::Region, &PolygonShape::read}, {"channel", ShapeRole::Wall, &ChannelShape::read},
      {"wall", ShapeRole::Wall, &WallShape::read},         {"flume", ShapeRole::Wall, &FlumeShape::read},
  };
  return table;
}

}  // namespace df
