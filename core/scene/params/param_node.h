#pragma once
// The tree a JSON document is read into. Every node keeps the line it starts
// on; every object member keeps the line of its key and whether a reader has
// used it. param_set.h is the interface scene code reads it through; this
// header is shared by the JSON reader (param_json.cpp) and those views.
//
// Objects keep their members in file order. The reading state (`used`,
// `askedKeys`) is mutable: a tree is parsed once and then only read, and
// reading records what was read so that unread keys can be reported.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace phosphor {

enum class ParamKind { kNull, kBool, kNumber, kString, kArray, kObject };

struct ParamMember;

// The parser refuses deeper nesting (objects and arrays), so that nothing
// recursive over a tree (a copy, nlohmann's dump of a batch scene) can
// overflow the stack; real scenes nest under 10.
inline constexpr int kMaxParamDepth = 64;

struct ParamNode {
  ParamNode() = default;
  ParamNode(const ParamNode&) = default;
  ParamNode(ParamNode&&) noexcept = default;
  ParamNode& operator=(const ParamNode&) = default;
  ParamNode& operator=(ParamNode&&) noexcept = default;
  // Iterative: a tree built by hand can be deeper than the parser allows.
  ~ParamNode();

  ParamKind kind = ParamKind::kNull;
  int line = 0;  // the line of the value's first token ('{' and '[' for containers)
  bool boolean = false;
  double number = 0.0;
  bool integerToken = false;  // written as an integer (no fraction, no exponent)
  std::string text;           // a string's value; a number as written
  std::vector<ParamNode> elements;   // kArray
  std::vector<ParamMember> members;  // kObject, in file order
  // Keys a reader asked for on this object, present or not, in first-asked
  // order: the "expected one of" list of an unknown-key message.
  mutable std::vector<std::string> askedKeys;
};

struct ParamMember {
  std::string key;
  int keyLine = 0;
  ParamNode value;
  mutable bool used = false;
};

struct ParamTree {
  std::string file;  // as error messages name it
  ParamNode root;
};

// Parses strict JSON (plus // and /* */ comments). Throws InputError(file,
// line, message) for a syntax error (the line of the last token read when it
// was detected), a duplicate key (its line), nesting deeper than
// kMaxParamDepth (the line of the '{' or '[' too many), or an empty document
// (line 0).
std::shared_ptr<const ParamTree> parseParamTree(std::string_view text, std::string file);

}  // namespace phosphor
