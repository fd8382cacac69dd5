#pragma once

#include "config/case_config.hpp"
#include "yaml/case_error.hpp"
#include "yaml/yaml_map.hpp"

#include <string>
#include <vector>

namespace df {

// Reads and validates a case file. `overrides` are "dotted.key=value" strings (the
// command line's --set) applied to the YAML tree before validation. Throws CaseError
// with a one-line message naming the file, line and key.
CaseConfig read_case_file(const std::string& path, const std::vector<std::string>& overrides = {});

// Same, from text (tests); `source` names it in messages.
CaseConfig read_case_text(const std::string& text, const std::string& source,
                          const std::vector<std::string>& overrides = {});

// The same from a document (yaml/document.hpp). `app_sections` are top-level keys the
// application reads itself from the same document (app/app_settings.cpp): left alone
// here, and not reported as unknown.
CaseConfig read_case(const YAML::Node& doc, const YamlSource& src, const std::vector<std::string>& app_sections);

}  // namespace df
