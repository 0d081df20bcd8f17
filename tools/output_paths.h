#pragma once
// Every file a command writes, resolved and checked once, before any work,
// and written through hidden temporary names that move into place only
// when every output is complete.
//
// The checks (each a one-line error naming the flag and the path):
//   - the output names a file: not empty, not a folder, not a device, FIFO
//     or socket (those are never replaced by a rename);
//   - its folder exists and is writable;
//   - it is no input of the command (the scene, its meshes and textures, a
//     part to merge, a manifest): compared by real path (symbolic links
//     and "..", resolved) and by device and inode (hard links);
//   - no two outputs are the same file (-o out.exr --preview out.exr);
//   - with confineTo(DIR), its real path lies under DIR (a batch job's
//     files stay under --output even where a symbolic link points away).
// A symbolic link as an output is followed: the file it points to is the
// one replaced.
//
// Writing: the command writes each output to stagingPath(output), a hidden
// name beside the target (atomic_file.h), and calls commit() once all are
// written; until then every existing output is untouched, and the
// destructor removes staged files that were never committed (a failed or
// interrupted run leaves no stray file).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace phosphor {

class OutputFiles {
 public:
  OutputFiles() = default;
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();

  // An output, named in messages by `flag` ("-o", "--preview", "-o's CSV").
  void add(std::string flag, const std::filesystem::path& path);
  // A file the command reads, which no output may replace; `what` names it
  // in messages ("the scene", "part 2"). `replacedBy` names the one output
  // flag allowed to be that file (render --resume replaces its -o).
  void protect(std::string what, const std::filesystem::path& path, std::string replacedBy = "");
  // Every output's real path must lie strictly under `dir`.
  void confineTo(const std::filesystem::path& dir);

  // Checks every output against the rules above; throws std::runtime_error.
  // Call again after adding inputs that were learned later (the scene's
  // meshes, once it is parsed).
  void check() const;

  // Where to write the output added as `path` (throws std::logic_error for
  // a path never added).
  std::filesystem::path stagingPath(const std::filesystem::path& path) const;
  // Moves every staged output into place, in the order added.
  void commit();

 private:
  struct Output {
    std::string flag;
    std::filesystem::path given, target, staging;
  };
  struct Input {
    std::string what, replacedBy;
    std::filesystem::path given;
  };
  std::vector<Output> outputs_;
  std::vector<Input> inputs_;
  std::filesystem::path root_;
};

// Protects the scene file and every file it reads (the parser's
// SceneDescription::inputFiles: meshes, spectrum CSVs, textures).
void protectSceneFiles(OutputFiles& files, const std::filesystem::path& scene,
                       const std::vector<std::filesystem::path>& inputs);

// `name` as one safe file or folder name: letters, digits and ". _ - + ="
// are kept, every other byte (a '/', a '\', a space, a control character,
// a quote, a non-ASCII byte) becomes '-', runs of '-' become one, leading
// '.' and '-' are dropped (no hidden or option-like names, never "." or
// ".."), and the result is cut to `maxBytes`. An empty result becomes "_".
std::string safeFileName(std::string_view name, std::size_t maxBytes = 200);

// Whether `path`'s real path (symbolic links resolved; the path need not
// exist) lies strictly under `dir`'s.
bool liesUnder(const std::filesystem::path& path, const std::filesystem::path& dir);

}  // namespace phosphor
