#include "spectral/input_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>

#include "spectral/input_error.h"

namespace phosphor {
namespace {

std::string sizeText(std::uintmax_t bytes) {
  if (bytes >= (std::uintmax_t(1) << 30) && bytes % (std::uintmax_t(1) << 30) == 0)
    return std::to_string(bytes >> 30) + " GiB";
  return std::to_string(bytes >> 20) + " MiB";
}

// Why a file of this mode is not an input, or nullptr for a regular file.
const char* notRegular(mode_t mode) {
  if (S_ISREG(mode)) return nullptr;
  if (S_ISDIR(mode)) return "is a directory, not a file";
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a regular file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why) {
  throw InputError(path.string(), 0, why);
}

[[noreturn]] void failErrno(const std::filesystem::path& path, int error) {
  if (error == ENOENT || error == ENOTDIR) throw InputError(path.string(), 0, "no such file");
  throw InputError(path.string(), 0, std::string("cannot be read: ") + std::strerror(error));
}

[[noreturn]] void tooLarge(const std::filesystem::path& path, std::string_view what, std::uintmax_t maxBytes) {
  throw InputError(path.string(), 0,
                   "is larger than the " + sizeText(maxBytes) + " limit for a " + std::string(what));
}

void checkStat(const std::filesystem::path& path, std::string_view what, std::uintmax_t maxBytes,
               const struct stat& st) {
  if (const char* why = notRegular(st.st_mode)) fail(path, why);
  if (std::uintmax_t(st.st_size) > maxBytes) tooLarge(path, what, maxBytes);
}

// Opens without blocking (a FIFO swapped in after stat() opens at once and
// fails the fstat() check), then feeds every chunk to `sink`.
void streamInputFile(const std::filesystem::path& path, std::string_view what, std::uintmax_t maxBytes,
                     const std::function<void(const char*, std::size_t)>& sink) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) failErrno(path, errno);
  checkStat(path, what, maxBytes, st);
  int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) failErrno(path, errno);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  if (::fstat(fd, &st) != 0) failErrno(path, errno);
  checkStat(path, what, maxBytes, st);
  char buffer[1 << 16];
  std::uintmax_t total = 0;
  for (;;) {
    ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      failErrno(path, errno);
    }
    if (n == 0) break;
    total += std::uintmax_t(n);
    if (total > maxBytes) tooLarge(path, what, maxBytes);  // it grew while read
    sink(buffer, std::size_t(n));
  }
}

}  // namespace

std::string readInputFile(const std::filesystem::path& path, std::string_view what, std::uintmax_t maxBytes) {
  std::string text;
  streamInputFile(path, what, maxBytes, [&text](const char* p, std::size_t n) { text.append(p, n); });
  return text;
}

void requireInputFile(const std::filesystem::path& path, std::string_view what, std::uintmax_t maxBytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) failErrno(path, errno);
  checkStat(path, what, maxBytes, st);
  if (::access(path.c_str(), R_OK) != 0) failErrno(path, errno);
}

void requireImageSize(const std::filesystem::path& path, long long width, long long height, long long channels,
                      std::uint64_t maxValues) {
  if (width < 1 || height < 1 || channels < 1)
    throw InputError(path.string(), 0, "the image has no pixels or no channels");
  unsigned long long values = 0;
  if (__builtin_umulll_overflow((unsigned long long)width, (unsigned long long)height, &values) ||
      __builtin_umulll_overflow(values, (unsigned long long)channels, &values) || values > maxValues)
    throw InputError(path.string(), 0,
                     std::to_string(width) + "x" + std::to_string(height) + " pixels of " + std::to_string(channels) +
                         " channels exceed the limit of " + std::to_string(maxValues) + " values for an input image");
}

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  for (char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

std::uint64_t hashInputFile(const std::filesystem::path& path, std::string_view what, std::uintmax_t maxBytes) {
  std::uint64_t h = kFnv1aBasis;
  streamInputFile(path, what, maxBytes, [&h](const char* p, std::size_t n) { h = fnv1a64({p, n}, h); });
  return h;
}

std::string hashHex(std::uint64_t h) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace phosphor
