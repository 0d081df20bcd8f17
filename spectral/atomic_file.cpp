#include "atomic_file.h"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace phosphor {

std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
  // Appended, not `"." + ...`: GCC 12 reports a false -Wrestrict in
  // std::string's operator+ at -O3 (GCC bugzilla 105329 and duplicates).
  std::string name = ".";
  name += path.filename().string();
  name += ".tmp-";
  name += std::to_string(::getpid());
  return path.parent_path() / name;
}

void writeThroughTemporary(const std::filesystem::path& path,
                           const std::function<void(const std::filesystem::path& temporary)>& write) {
  const std::filesystem::path tmp = temporaryPathFor(path);
  std::error_code ec;
  try {
    write(tmp);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": cannot move the finished file into place: " + why);
  }
}

void writeTextAtomically(const std::filesystem::path& path, const std::string& text) {
  writeThroughTemporary(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(path.string() + ": cannot write the file");
  });
}

}  // namespace phosphor
