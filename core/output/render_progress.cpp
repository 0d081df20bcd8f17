#include "render_progress.h"

#include <unistd.h>

#include <csignal>
#include <cstdio>

namespace phosphor {

RenderProgress::RenderProgress(bool enabled)
    : enabled_(enabled), start_(std::chrono::steady_clock::now()), lastDraw_(start_) {}

double RenderProgress::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void RenderProgress::update(double fraction, std::uint64_t samples) {
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - lastDraw_ < std::chrono::milliseconds(500)) return;
  lastDraw_ = now;
  drawn_ = true;
  double elapsed = elapsedSeconds();
  double rate = elapsed > 0.0 ? samples / elapsed : 0.0;
  double left = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  int m = static_cast<int>(left) / 60, s = static_cast<int>(left) % 60;
  std::fprintf(stderr, "\r[%5.1f%%] %7.3f Msamples/s  elapsed %6.1f s  left %d:%02d   ",
               100.0 * fraction, rate * 1e-6, elapsed, m, s);
  std::fflush(stderr);
}

void RenderProgress::finish() {
  if (enabled_ && drawn_) std::fprintf(stderr, "\n");
}

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

std::atomic<bool>& interruptRequested() {
  static std::atomic<bool> flag{false};
  return flag;
}

namespace {
extern "C" void onInterrupt(int) { interruptRequested().store(true); }
}  // namespace

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace phosphor
