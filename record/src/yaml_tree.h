// Private to record. A YAML tree (yaml_fields.h: YNode) with a line for every node, built from
// the parser's events, so that keys keep their order and duplicates, and anchors, aliases and
// tags can be refused; the scenario loader (scenario_loader.h) reads scenarios from it, and
// documents that extend a scenario's (yaml_fields.h: read_document) too.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fingergait/record/yaml_fields.h"

namespace fingergait::record::internal {

// Larger inputs are not scenarios; refusing them bounds the work of a bad input.
constexpr std::size_t kMaxBytes = std::size_t{16} << 20;

// The tree's nodes and what messages say of them (yaml_fields.h).
using yaml::describe;
using yaml::index_path;
using yaml::join;
using yaml::shown;
using yaml::YNode;

// Why a text is not a tree: the line, the field path reached and what is wrong.
struct TreeRefusal {
  int line;
  std::string path;
  std::string what;
};

// The YAML tree of a scenario or task file, with its text checks: not huge, not binary, one
// document, no anchors, aliases or tags. Throws TreeRefusal.
YNode parse_tree(const std::string& yaml_text);

}  // namespace fingergait::record::internal
