// A YAML document as the readers see it: parsed, checked for duplicate keys, with the
// command line's --set overrides applied (and remembered in the source, for messages).
#pragma once

#include "yaml/yaml_map.hpp"

#include <string>
#include <vector>

namespace df {

// Throws CaseError naming src.file for malformed or empty text and for bad overrides.
YAML::Node load_yaml_document(const std::string& text, YamlSource& src, const std::vector<std::string>& overrides);

// The text of a case file; throws CaseError if it is missing, a directory or unreadable.
std::string read_document_file(const std::string& path);

}  // namespace df
