// Private to record. A YAML tree with a line for every node, built from the parser's events, so
// that keys keep their order and duplicates, and anchors, aliases and tags can be refused;
// the scenario loader (scenario_loader.h) reads scenarios and tasks from it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace fingergait::record::internal {

// Larger inputs are not scenarios; refusing them bounds the work of a bad input.
constexpr std::size_t kMaxBytes = std::size_t{16} << 20;

struct YNode {
  enum class Kind { null, scalar, sequence, map };
  Kind kind = Kind::null;
  int line = 1;       // 1-based
  bool plain = true;  // a scalar written without quotes or block indicators
  std::string value;
  std::vector<YNode> items;  // a sequence's items; a map's keys and values, alternating
};

// A value quoted in a message, shortened when long.
std::string shown(std::string_view text);

std::string join(const std::string& parent, std::string_view key);

std::string index_path(const std::string& parent, std::size_t i);

// What a node is, for "must be X, got Y".
std::string describe(const YNode& node);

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
