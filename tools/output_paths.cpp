#include "output_paths.h"

#include <fmt/core.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "spectral/atomic_file.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

// Symbolic links and "." / ".." resolved as far as the path exists.
fs::path realPath(const fs::path& p) {
  std::error_code ec;
  fs::path absolute = fs::absolute(p, ec);
  if (ec) absolute = p;
  fs::path real = fs::weakly_canonical(absolute, ec);
  if (ec) real = absolute.lexically_normal();
  if (real.filename().empty() && real.has_relative_path()) real = real.parent_path();  // "dir/"
  return real;
}

struct Inode {
  dev_t device;
  ino_t inode;
  bool operator==(const Inode&) const = default;
};

std::optional<Inode> inodeOf(const fs::path& p) {
  struct stat s;
  if (::stat(p.c_str(), &s) != 0) return std::nullopt;
  return Inode{s.st_dev, s.st_ino};
}

bool sameFile(const fs::path& realA, const fs::path& realB) {
  if (realA == realB) return true;
  std::optional<Inode> a = inodeOf(realA), b = inodeOf(realB);
  return a && b && *a == *b;
}

}  // namespace

OutputFiles::~OutputFiles() {
  for (const Output& o : outputs_) {
    std::error_code ec;
    fs::remove(o.staging, ec);
  }
}

void OutputFiles::add(std::string flag, const fs::path& path) {
  Output o;
  o.flag = std::move(flag);
  o.given = path;
  o.target = realPath(path);
  o.staging = temporaryPathFor(o.target);
  outputs_.push_back(std::move(o));
}

void OutputFiles::protect(std::string what, const fs::path& path, std::string replacedBy) {
  if (path.empty()) return;
  inputs_.push_back(Input{std::move(what), std::move(replacedBy), path});
}

void OutputFiles::confineTo(const fs::path& dir) { root_ = dir; }

void OutputFiles::check() const {
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    const Output& o = outputs_[i];
    const std::string name = o.flag + " " + o.given.string();
    if (o.given.empty()) throw std::runtime_error(o.flag + ": no file named");
    fs::path file = o.given.filename();
    if (file.empty() || file == "." || file == "..")
      throw std::runtime_error(name + " names a folder; give a file name");
    std::error_code ec;
    fs::file_status status = fs::status(o.target, ec);
    if (fs::is_directory(status)) throw std::runtime_error(name + " is a folder, not a file");
    // Its temporary ".NAME.tmp-PID" must be a legal name too (255 bytes).
    if (o.staging.filename().string().size() > 255)
      throw std::runtime_error(fmt::format("{}: the file name is {} bytes; at most {} fit beside its temporary name",
                                           name, file.string().size(),
                                           255 - (o.staging.filename().string().size() - file.string().size())));
    if (fs::exists(status) && !fs::is_regular_file(status))
      throw std::runtime_error(name + " exists and is not a regular file (a device, FIFO or socket); "
                               "refusing to replace it");
    fs::path dir = o.target.parent_path();
    fs::path shownDir = fs::absolute(o.given, ec).parent_path();
    if (!fs::is_directory(dir, ec))
      throw std::runtime_error(o.given.string() + ": the folder " + shownDir.string() + " does not exist");
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
      throw std::runtime_error(o.given.string() + ": the folder " + shownDir.string() + " is not writable");
    if (!root_.empty() && !liesUnder(o.target, root_))
      throw std::runtime_error(name + " lies outside the output folder " + root_.string() + " (it resolves to " +
                               o.target.string() + ")");
    for (const Input& in : inputs_) {
      if (!in.replacedBy.empty() && in.replacedBy == o.flag) continue;
      if (sameFile(o.target, realPath(in.given)))
        throw std::runtime_error(name + " is " + in.what + " (" + in.given.string() +
                                 "): an output must not replace an input");
    }
    for (std::size_t j = 0; j < i; ++j)
      if (sameFile(o.target, outputs_[j].target))
        throw std::runtime_error(name + " and " + outputs_[j].flag + " " + outputs_[j].given.string() +
                                 " are the same file");
  }
}

fs::path OutputFiles::stagingPath(const fs::path& path) const {
  for (const Output& o : outputs_)
    if (o.given == path) return o.staging;
  throw std::logic_error("OutputFiles: " + path.string() + " was never added");
}

void OutputFiles::commit() {
  for (const Output& o : outputs_)
    if (!fs::exists(o.staging))
      throw std::logic_error("OutputFiles: " + o.given.string() + " (" + o.flag + ") was not written");
  for (const Output& o : outputs_) {
    std::error_code ec;
    fs::rename(o.staging, o.target, ec);
    if (ec) throw std::runtime_error(o.given.string() + ": cannot move the finished file into place: " + ec.message());
  }
}

void protectSceneFiles(OutputFiles& files, const fs::path& scene, const std::vector<fs::path>& inputs) {
  files.protect("the scene", scene);
  for (const fs::path& p : inputs) files.protect("a file the scene reads", p);
}

std::string safeFileName(std::string_view name, std::size_t maxBytes) {
  std::string out;
  for (char c : name) {
    unsigned char u = static_cast<unsigned char>(c);
    bool keep = u < 0x80 && (std::isalnum(u) || c == '.' || c == '_' || c == '-' || c == '+' || c == '=');
    char k = keep ? c : '-';
    if (k == '-' && !out.empty() && out.back() == '-') continue;  // one dash for a run
    if ((k == '.' || k == '-') && out.empty()) continue;         // no hidden or option-like name
    out += k;
  }
  if (out.size() > maxBytes) out.resize(maxBytes);
  if (out.empty()) out.push_back('_');  // not `= "_"`: GCC 12's false -Wrestrict, bugzilla 105329
  return out;
}

bool liesUnder(const fs::path& path, const fs::path& dir) {
  fs::path p = realPath(path), d = realPath(dir);
  auto [dEnd, pAt] = std::mismatch(d.begin(), d.end(), p.begin(), p.end());
  if (dEnd != d.end()) return false;
  return pAt != p.end();
}

}  // namespace phosphor
