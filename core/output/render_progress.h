#pragma once
// Progress of a long render on stderr: percentage, samples per second and
// time left, redrawn at most twice a second on one line. Quiet when stderr
// is not a terminal (batch jobs, CI), as users of batch renders expect.
//
// Interruption: installInterruptHandlers() turns SIGINT and SIGTERM into a
// flag that the render loop polls between tiles, so that the passes already
// finished are written before the program exits.

#include <atomic>
#include <chrono>
#include <cstdint>

namespace phosphor {

class RenderProgress {
 public:
  explicit RenderProgress(bool enabled);
  // fraction in [0, 1]; samples = camera paths so far.
  void update(double fraction, std::uint64_t samples);
  void finish();
  double elapsedSeconds() const;

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point start_, lastDraw_;
  bool drawn_ = false;
};

// True when stderr is a terminal.
bool stderrIsTerminal();

void installInterruptHandlers();
// Set by SIGINT or SIGTERM; tests may set it too.
std::atomic<bool>& interruptRequested();

}  // namespace phosphor
