#include "atomic_file.h"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace phosphor {

std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
  std::filesystem::path name = "." + path.filename().string() + ".tmp-" + std::to_string(::getpid());
  return path.parent_path() / name;
}

void writeTextAtomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path tmp = temporaryPathFor(path);
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error(path.string() + ": cannot write the file");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": cannot move the file into place: " + why);
  }
}

}  // namespace phosphor
