// The materials section of a case: one material's properties, its flow law and its
// yield law (a table of the criteria a case can name), and its sediment block.
#pragma once

#include "config/case_config.hpp"
#include "yaml/yaml_map.hpp"

#include <string>

namespace df {

// `path` is the material's key path ("materials.water"); `visc` the case's viscosity
// model (laminar needs every material's viscosity).
MaterialConfig read_material(const std::string& name, const YAML::Node& node, const YamlSource& src,
                             const std::string& path, ViscosityModel visc);

}  // namespace df
