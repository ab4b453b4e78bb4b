#include "yaml_tree.h"

#include <yaml-cpp/anchor.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <optional>
#include <sstream>
#include <string>

#include "fingergait/core/io.h"

namespace fingergait::record::internal {
namespace {

// The format nests five levels deep; anything much deeper is refused while parsing.
constexpr std::size_t kMaxDepth = 16;

int line_of(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 1; }

// Refusals raised while the parser runs (anchors, aliases, tags, depth, documents).
struct Refusal {
  int line;
  std::string what;
};

class TreeBuilder : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) throw Refusal{line_of(mark), "a second YAML document is not allowed"};
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    refuse_anchor(mark, anchor);
    add(YNode{YNode::Kind::null, line_of(mark), true, {}, {}});
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    throw Refusal{line_of(mark), "YAML aliases (*name) are not allowed"};
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    refuse_anchor(mark, anchor);
    // The parser tags an untagged plain scalar "?" and an untagged quoted one "!".
    if (tag != "?" && tag != "!") refuse_tag(mark, tag);
    add(YNode{YNode::Kind::scalar, line_of(mark), tag == "?", value, {}});
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, tag, anchor, YNode::Kind::sequence);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, tag, anchor, YNode::Kind::map);
  }
  void OnMapEnd() override { close(); }
  void OnAnchor(const YAML::Mark& mark, const std::string&) override {
    throw Refusal{line_of(mark), "YAML anchors (&name) are not allowed"};
  }

  const std::optional<YNode>& root() const { return root_; }

  // The field path of the place the parser has reached, for errors raised mid-parse.
  std::string path() const {
    std::string p;
    for (const YNode& open_node : stack_) {
      if (open_node.kind == YNode::Kind::sequence) {
        p = index_path(p, open_node.items.size());
      } else if (open_node.items.size() % 2 == 1) {
        p = join(p, escape_control(open_node.items.back().value));
      }
    }
    return p;
  }

 private:
  void refuse_anchor(const YAML::Mark& mark, YAML::anchor_t anchor) const {
    if (anchor != YAML::NullAnchor)
      throw Refusal{line_of(mark), "YAML anchors (&name) are not allowed"};
  }
  [[noreturn]] static void refuse_tag(const YAML::Mark& mark, const std::string& tag) {
    throw Refusal{line_of(mark), "YAML tags are not allowed (got " + shown(tag) + ")"};
  }
  void open(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
            YNode::Kind kind) {
    refuse_anchor(mark, anchor);
    if (tag != "?") refuse_tag(mark, tag);
    if (stack_.size() >= kMaxDepth) {
      throw Refusal{line_of(mark), "nested deeper than " + std::to_string(kMaxDepth) + " levels"};
    }
    stack_.push_back(YNode{kind, line_of(mark), true, {}, {}});
  }
  void close() {
    YNode done = std::move(stack_.back());
    stack_.pop_back();
    add(std::move(done));
  }
  void add(YNode node) {
    if (stack_.empty()) {
      root_ = std::move(node);
    } else {
      stack_.back().items.push_back(std::move(node));
    }
  }

  int documents_ = 0;
  std::vector<YNode> stack_;
  std::optional<YNode> root_;
};

// The first byte that makes `text` not a UTF-8 text file (a NUL or other control byte,
// a malformed UTF-8 sequence), or npos.
std::size_t first_binary_byte(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x80) {
      if ((byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r') || byte == 0x7f) return i;
      ++i;
      continue;
    }
    // A multi-byte sequence: its length from the lead byte, shortest forms only.
    std::size_t length = 0;
    unsigned char second_lo = 0x80;
    unsigned char second_hi = 0xbf;
    if (byte >= 0xc2 && byte <= 0xdf) {
      length = 2;
    } else if (byte >= 0xe0 && byte <= 0xef) {
      length = 3;
      if (byte == 0xe0) second_lo = 0xa0;
      if (byte == 0xed) second_hi = 0x9f;
    } else if (byte >= 0xf0 && byte <= 0xf4) {
      length = 4;
      if (byte == 0xf0) second_lo = 0x90;
      if (byte == 0xf4) second_hi = 0x8f;
    } else {
      return i;
    }
    if (i + length > text.size()) return i;
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      const unsigned char lo = k == 1 ? second_lo : 0x80;
      const unsigned char hi = k == 1 ? second_hi : 0xbf;
      if (next < lo || next > hi) return i;
    }
    i += length;
  }
  return std::string_view::npos;
}

}  // namespace

YNode parse_tree(const std::string& yaml_text) {
  // Text files only, and not huge ones.
  if (yaml_text.size() > kMaxBytes) {
    throw TreeRefusal{
        1, "",
        "the file is larger than " + std::to_string(kMaxBytes >> 20) + " MiB; not a scenario"};
  }
  if (const std::size_t bad = first_binary_byte(yaml_text); bad != std::string::npos) {
    const auto line =
        1 + std::count(yaml_text.begin(), yaml_text.begin() + static_cast<long>(bad), '\n');
    throw TreeRefusal{static_cast<int>(line), "",
                      "binary data (byte " + std::to_string(bad + 1) + "), not a YAML text file"};
  }

  // The YAML tree, with anchors, aliases, tags and extra documents refused as they come.
  std::istringstream in(yaml_text);
  TreeBuilder builder;
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(builder)) {
    }
  } catch (const Refusal& r) {
    throw TreeRefusal{r.line, builder.path(), r.what};
  } catch (const YAML::Exception& e) {
    throw TreeRefusal{line_of(e.mark), builder.path(), "YAML syntax error: " + e.msg};
  }
  if (!builder.root()) throw TreeRefusal{1, "", "the file is empty (no YAML document)"};
  return *builder.root();
}

}  // namespace fingergait::record::internal
