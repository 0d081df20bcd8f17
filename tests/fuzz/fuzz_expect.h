#pragma once
// What the fuzz targets hold the readers to, beyond "no sanitizer report":
// bad input is an InputError with a one-line message, never another
// exception; and what a reader accepts satisfies its documented invariants.
// A breach prints the reason and aborts, which libFuzzer records as a crash
// and saves the input.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "spectral/input_error.h"

namespace phosphor::fuzz {

[[noreturn]] inline void fail(const std::string& why) {
  std::fprintf(stderr, "fuzz target: %s\n", why.c_str());
  std::abort();
}

inline void expect(bool ok, const char* what) {
  if (!ok) fail(std::string("broken invariant: ") + what);
}

// Runs `read`; an InputError must be one line, anything else thrown is a bug.
template <class F>
void readExpectingOnlyInputErrors(F&& read) {
  try {
    read();
  } catch (const InputError& e) {
    std::string message = e.what();
    expect(!message.empty() && message.find('\n') == std::string::npos,
           "an InputError message is one non-empty line");
  } catch (const std::exception& e) {
    fail(std::string("not an InputError: ") + e.what());
  }
}

}  // namespace phosphor::fuzz
