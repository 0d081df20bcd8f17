#pragma once
// The one error type for bad user input (spectrum files, scenes, meshes,
// command lines). It lives in the bottom library so every parser shares it.
// what() is a single line: "FILE:LINE: MESSAGE" (or "FILE: MESSAGE" when the
// problem is the file as a whole), the form editors and terminals link to.

#include <stdexcept>
#include <string>

namespace phosphor {

class InputError : public std::runtime_error {
 public:
  // line == 0 means "the file as a whole" (missing, empty, unreadable).
  InputError(std::string file, int line, const std::string& message)
      : std::runtime_error(format(file, line, message)),
        file_(std::move(file)), line_(line) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }

  // Messages quote what the user wrote, and a JSON string may hold a
  // newline ("rect\ngle", found by the scene fuzzer): control characters
  // are written as escapes so the message stays one line.
  static std::string oneLine(const std::string& s) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
      auto u = static_cast<unsigned char>(c);
      if (c == '\n') out += "\\n";
      else if (c == '\t') out += "\\t";
      else if (c == '\r') out += "\\r";
      else if (u < 0x20 || u == 0x7f) out += {'\\', 'x', kHex[u >> 4], kHex[u & 15]};
      else out += c;
    }
    // A quoted cell or line can be a whole file (a megabyte of JSON read as
    // a CSV header): keep both ends, the file:line and the hint.
    constexpr std::size_t kLongest = 1000;
    if (out.size() > kLongest)
      out = out.substr(0, 700) + " [... " + std::to_string(out.size() - 950) + " characters ...] " +
            out.substr(out.size() - 250);
    return out;
  }

 private:
  static std::string format(const std::string& file, int line, const std::string& message) {
    return oneLine(line > 0 ? file + ":" + std::to_string(line) + ": " + message
                            : file + ": " + message);
  }
  std::string file_;
  int line_;
};

}  // namespace phosphor
