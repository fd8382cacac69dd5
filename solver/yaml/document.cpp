#include "yaml/document.hpp"

#include "yaml/case_error.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace df {

namespace {

// Applies "a.b.c=value" to the tree.
void apply_override(YAML::Node& root, const std::string& assignment, YamlSource& src) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw CaseError(src.file + ": --set " + assignment + ": expected key=value");
  const std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw CaseError(src.file + ": --set " + assignment + ": empty key in the path");
    parts.push_back(part);
  }
  YAML::Node value_node;
  try {
    value_node = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw CaseError(src.file + ": --set " + assignment + ": the value is not valid YAML (" + e.msg + ")");
  }
  YAML::Node cur = root;
  std::string walked;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    YAML::Node next;
    if (cur.IsSequence()) {
      std::size_t idx = 0;
      try {
        idx = std::stoul(parts[k]);
      } catch (const std::exception&) {
        throw CaseError(src.file + ": --set " + assignment + ": " + walked + " is a list: use an index");
      }
      if (idx >= cur.size()) throw CaseError(src.file + ": --set " + assignment + ": " + walked + " is out of range");
      next.reset(cur[idx]);
    } else {
      next.reset(cur[parts[k]]);
    }
    walked += (walked.empty() ? "" : ".") + parts[k];
    cur.reset(next);
  }
  if (cur.IsSequence()) {
    std::size_t idx = 0;
    try {
      idx = std::stoul(parts.back());
    } catch (const std::exception&) {
      throw CaseError(src.file + ": --set " + assignment + ": the parent is a list: use an index");
    }
    if (idx >= cur.size()) throw CaseError(src.file + ": --set " + assignment + ": index out of range");
    cur[idx] = value_node;
  } else {
    cur[parts.back()] = value_node;
  }
  // geometry[2] is written geometry.2 on the command line
  std::string display;
  for (const auto& part : parts) {
    const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
    display += index ? "[" + part + "]" : (display.empty() ? "" : ".") + part;
  }
  src.overridden.insert(display);
}

}  // namespace

YAML::Node load_yaml_document(const std::string& text, YamlSource& src, const std::vector<std::string>& overrides) {
  const std::string& source = src.file;
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw CaseError(source + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw CaseError(source + ": malformed YAML: " + e.msg);
  }
  if (!doc || doc.IsNull()) throw CaseError(source + ": the file is empty");
  check_duplicate_keys(doc, src);
  for (const auto& o : overrides) apply_override(doc, o, src);
  return doc;
}

std::string read_document_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw CaseError(path + ": no such case file");
  if (std::filesystem::is_directory(path, ec)) throw CaseError(path + ": is a directory, not a case file");
  std::ifstream in(path);
  if (!in) throw CaseError(path + ": cannot be read");
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

}  // namespace df
