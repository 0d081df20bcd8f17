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

 private:
  static std::string format(const std::string& file, int line, const std::string& message) {
    return line > 0 ? file + ":" + std::to_string(line) + ": " + message
                    : file + ": " + message;
  }
  std::string file_;
  int line_;
};

}  // namespace phosphor
