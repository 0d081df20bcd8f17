// JSON text to a ParamTree with a line for every node.
//
// nlohmann-json parses through its SAX interface, but does not tell a SAX
// handler where a token was. So the parser reads the text through
// CountingIterator, which counts newlines as characters are consumed and
// remembers the line of the last non-whitespace character. Each SAX event
// fires right after its token has been scanned, so that line is the token's
// line. The lexer may have read one character of lookahead after a number;
// that character is either whitespace (which never moves the remembered
// line) or a delimiter adjacent to the number, hence on the same line.

#include <cctype>
#include <cstddef>
#include <iterator>

#include <nlohmann/json.hpp>

#include "core/scene/params/param_node.h"
#include "spectral/input_error.h"

namespace phosphor {
namespace {

struct LineCounter {
  int line = 1;       // the line the next character is on
  int tokenLine = 1;  // the line of the last non-whitespace character consumed
};

class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* p, LineCounter* counter) : p_(p), counter_(counter) {}

  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    char c = *p_;
    if (c == '\n')
      ++counter_->line;
    else if (c != ' ' && c != '\t' && c != '\r')
      counter_->tokenLine = counter_->line;
    ++p_;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const CountingIterator& o) const { return p_ == o.p_; }
  bool operator!=(const CountingIterator& o) const { return p_ != o.p_; }

 private:
  const char* p_;
  LineCounter* counter_;
};

bool startsWith(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}
bool endsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// "[json.exception.parse_error.101] parse error at line 3, column 5: syntax
// error while parsing object - unexpected string literal; expected '}'"
// becomes "invalid JSON in an object: unexpected string literal; expected
// '}' (a missing comma?)". The line is reported by InputError itself.
std::string readableJsonError(std::string message) {
  if (startsWith(message, "[json.exception.")) {
    std::size_t close = message.find("] ");
    if (close != std::string::npos) message.erase(0, close + 2);
  }
  if (startsWith(message, "parse error")) {
    std::size_t colon = message.find(": ");
    if (colon != std::string::npos) message.erase(0, colon + 2);
  }
  std::string hint;
  if (startsWith(message, "syntax error while parsing ")) {
    message.erase(0, std::string_view("syntax error while parsing ").size());
    std::size_t dash = message.find(" - ");
    std::string context = message.substr(0, dash);
    std::string detail = dash == std::string::npos ? "" : message.substr(dash + 3);
    if (context == "object key" && startsWith(detail, "unexpected '}'"))
      hint = " (a trailing comma?)";
    else if (context == "value" && startsWith(detail, "unexpected ']'"))
      hint = " (a trailing comma?)";
    else if ((context == "object" || context == "array") &&
             (startsWith(detail, "unexpected string") || startsWith(detail, "unexpected number") ||
              startsWith(detail, "unexpected '{'") || startsWith(detail, "unexpected '['")))
      hint = " (a missing comma?)";
    else if (context == "object key" && startsWith(detail, "invalid literal"))
      hint = " (keys need double quotes)";
    if (endsWith(detail, "expected end of input")) context = "the text after the document's end";
    bool vowel = context == "object" || context == "array" || context == "object key" ||
                 context == "object separator";
    bool article = context.rfind("the ", 0) != 0;
    message = "invalid JSON in " + std::string(article ? (vowel ? "an " : "a ") : "") + context +
              ": " + detail;
  }
  // "; last read: '"a": tru<U+000A>'" becomes " near 'tru'": only the last
  // line of what the lexer read, without the escaped line break.
  std::size_t lastRead = message.find("; last read: '");
  if (lastRead != std::string::npos) {
    std::size_t start = lastRead + 14, end = message.find('\'', start);
    if (end == std::string::npos) end = message.size();
    std::string near = message.substr(start, end - start);
    for (std::string_view lineBreak : {"<U+000A>", "<U+000D>"}) {
      while (near.size() >= lineBreak.size() &&
             near.compare(near.size() - lineBreak.size(), lineBreak.size(), lineBreak) == 0)
        near.erase(near.size() - lineBreak.size());
      std::size_t at = near.rfind(lineBreak);
      if (at != std::string::npos) near.erase(0, at + lineBreak.size());
    }
    message.replace(lastRead, end + 1 - lastRead, " near '" + near + "'");
  }
  return message + hint;
}

// Builds the tree from SAX events; see nlohmann::json_sax for the contract.
class TreeBuilder {
 public:
  using Json = nlohmann::json;

  TreeBuilder(ParamTree& tree, const LineCounter& counter) : tree_(tree), counter_(counter) {}

  bool null() {
    place(ParamKind::kNull);
    return true;
  }
  bool boolean(bool v) {
    place(ParamKind::kBool).boolean = v;
    return true;
  }
  bool number_integer(Json::number_integer_t v) {
    number(static_cast<double>(v), true);
    last_->text = std::to_string(v);
    return true;
  }
  bool number_unsigned(Json::number_unsigned_t v) {
    number(static_cast<double>(v), true);
    last_->text = std::to_string(v);
    return true;
  }
  bool number_float(Json::number_float_t v, const Json::string_t& text) {
    number(v, false);
    last_->text = text;
    return true;
  }
  bool string(Json::string_t& v) {
    place(ParamKind::kString).text = std::move(v);
    return true;
  }
  bool binary(Json::binary_t&) { return true; }  // not produced by the JSON lexer

  bool start_object(std::size_t) {
    open(ParamKind::kObject);
    return true;
  }
  bool key(Json::string_t& k) {
    ParamNode& object = *stack_.back();
    for (const ParamMember& m : object.members)
      if (m.key == k)
        throw InputError(tree_.file, counter_.tokenLine,
                         "duplicate key '" + k + "' (first given on line " +
                             std::to_string(m.keyLine) + ")");
    pendingKey_ = std::move(k);
    pendingKeyLine_ = counter_.tokenLine;
    return true;
  }
  bool end_object() {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) {
    open(ParamKind::kArray);
    return true;
  }
  bool end_array() {
    stack_.pop_back();
    return true;
  }

  bool parse_error(std::size_t, const std::string&, const Json::exception& e) {
    throw InputError(tree_.file, counter_.tokenLine, readableJsonError(e.what()));
  }

 private:
  // Places a new node where the grammar says the next value goes.
  ParamNode& place(ParamKind kind) {
    ParamNode* node = nullptr;
    if (stack_.empty()) {
      node = &tree_.root;
    } else if (stack_.back()->kind == ParamKind::kArray) {
      node = &stack_.back()->elements.emplace_back();
    } else {
      ParamMember& m = stack_.back()->members.emplace_back();
      m.key = std::move(pendingKey_);
      m.keyLine = pendingKeyLine_;
      node = &m.value;
    }
    node->kind = kind;
    node->line = counter_.tokenLine;
    last_ = node;
    return *node;
  }
  void number(double v, bool integer) {
    ParamNode& n = place(ParamKind::kNumber);
    n.number = v;
    n.integerToken = integer;
  }
  // Containers stay on the stack while open. Only the innermost open
  // container gains children, so pointers to the ones below stay valid.
  void open(ParamKind kind) {
    if (stack_.size() >= std::size_t(kMaxParamDepth))
      throw InputError(tree_.file, counter_.tokenLine,
                       "objects and arrays nest deeper than " + std::to_string(kMaxParamDepth) + " levels");
    stack_.push_back(&place(kind));
  }

  ParamTree& tree_;
  const LineCounter& counter_;
  std::vector<ParamNode*> stack_;
  ParamNode* last_ = nullptr;
  std::string pendingKey_;
  int pendingKeyLine_ = 0;
};

}  // namespace

ParamNode::~ParamNode() {
  if (elements.empty() && members.empty()) return;
  // Children move to a work list and are emptied there before they die, so
  // no destructor below this one has children left to recurse into.
  std::vector<ParamNode> pending;
  auto adopt = [&pending](ParamNode& n) {
    for (ParamNode& e : n.elements) pending.push_back(std::move(e));
    for (ParamMember& m : n.members) pending.push_back(std::move(m.value));
    n.elements.clear();
    n.members.clear();
  };
  adopt(*this);
  while (!pending.empty()) {
    ParamNode n = std::move(pending.back());
    pending.pop_back();
    adopt(n);
  }
}

std::shared_ptr<const ParamTree> parseParamTree(std::string_view text, std::string file) {
  auto tree = std::make_shared<ParamTree>();
  tree->file = std::move(file);
  bool blank = true;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) blank = false;
  if (blank) throw InputError(tree->file, 0, "the file is empty (expected a JSON object)");

  LineCounter counter;
  TreeBuilder builder(*tree, counter);
  CountingIterator first(text.data(), &counter), last(text.data() + text.size(), &counter);
  nlohmann::json::sax_parse(first, last, &builder, nlohmann::json::input_format_t::json,
                            /*strict=*/true, /*ignore_comments=*/true);
  return tree;
}

}  // namespace phosphor
