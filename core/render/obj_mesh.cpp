#include "obj_mesh.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>
#include <vector>

#include "spectral/input_error.h"
#include "spectral/input_files.h"

namespace phosphor {
namespace {

// The line of every 'v', 'vn' and 'vt' record, in file order.
struct RecordLines {
  std::vector<int> v, vn, vt;
};

// The corners a face may have: tinyobjloader triangulates a polygon in
// quadratic time (a face of 10^5 corners took minutes); real meshes stay
// far below this.
constexpr int kMaxFaceCorners = 1024;

// tinyobjloader reads an index with atoi, so 4294967299 wraps to 3 and
// the face silently uses another vertex: each index must be a whole
// number in int range, not 0 (OBJ counts from 1, or back from -1).
void checkFaceIndices(std::istringstream& words, const std::string& file, int lineNo) {
  std::string corner;
  int corners = 0;
  while (words >> corner) {
    if (++corners > kMaxFaceCorners)
      throw InputError(file, lineNo, "'f' record has more than " + std::to_string(kMaxFaceCorners) +
                                         " corners; split the polygon");
    std::size_t start = 0;
    for (int field = 0; field < 3 && start <= corner.size(); ++field) {
      std::size_t end = std::min(corner.find('/', start), corner.size());
      std::string_view index(corner.data() + start, end - start);
      if (!index.empty() || field == 0) {
        long long v = 0;
        auto r = std::from_chars(index.data(), index.data() + index.size(), v);
        if (r.ec != std::errc() || r.ptr != index.data() + index.size() || v == 0 ||
            v > std::numeric_limits<int>::max() || v < -std::numeric_limits<int>::max())
          throw InputError(file, lineNo, "'f' record: '" + corner + "' is not a vertex index (a whole number, not 0, "
                                         "within ±2147483647)");
      }
      start = end + 1;
    }
  }
}

// tinyobjloader reads a malformed number ("nan", "1e999", "1,5") as some
// finite value without a word; a vertex silently moved is worse than an
// error, so the numeric records are checked first, with the OBJ line.
RecordLines checkObjNumbers(const std::string& text, const std::string& file) {
  RecordLines lines;
  std::istringstream in(text);
  std::string line;
  for (int lineNo = 1; std::getline(in, line); ++lineNo) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "f") {
      checkFaceIndices(words, file, lineNo);
      continue;
    }
    if (tag != "v" && tag != "vn" && tag != "vt") continue;
    std::string word;
    int count = 0;
    while (words >> word) {
      double v = 0.0;
      auto r = std::from_chars(word.data(), word.data() + word.size(), v);
      if (r.ec != std::errc() || r.ptr != word.data() + word.size() || !std::isfinite(v))
        throw InputError(file, lineNo, "'" + tag + "' record: '" + word + "' is not a finite number");
      // Vertices are stored as float: a larger number would become infinite.
      if (std::abs(v) > std::numeric_limits<float>::max())
        throw InputError(file, lineNo, "'" + tag + "' record: '" + word + "' is out of range (beyond 3.4e38)");
      ++count;
    }
    if (count < (tag == "vt" ? 2 : 3))
      throw InputError(file, lineNo, "'" + tag + "' record has " + std::to_string(count) + " numbers");
    (tag == "v" ? lines.v : tag == "vn" ? lines.vn : lines.vt).push_back(lineNo);
  }
  return lines;
}

// tinyobjloader's own number parser can still disagree: it reads "0.e5196"
// as 0 × 10^5196 = NaN (found by the OBJ fuzzer). What it read is checked
// too, and blamed on the record's line.
void checkParsedNumbers(const std::vector<tinyobj::real_t>& values, int perRecord, const std::vector<int>& lines,
                        const char* tag, const std::string& file) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (std::isfinite(values[k])) continue;
    std::size_t record = k / static_cast<std::size_t>(perRecord);
    int line = record < lines.size() ? lines[record] : 0;
    throw InputError(file, line, std::string("'") + tag +
                                     "' record: tinyobjloader reads one of its numbers as " +
                                     (std::isnan(values[k]) ? "NaN" : "infinite") +
                                     "; write it in plain decimal form");
  }
}

}  // namespace

TriangleMesh parseObjMesh(const std::string& text, const std::string& file, const SourceLocation& where) {
  // OBJ is text: a NUL byte means another kind of file (a sparse file of
  // zeros would otherwise be scanned as one line of gigabytes).
  if (std::size_t nul = text.find('\0'); nul != std::string::npos)
    throw InputError(file, int(std::count(text.begin(), text.begin() + std::ptrdiff_t(nul), '\n')) + 1,
                     "a NUL byte: this is not an OBJ text file");
  RecordLines lines = checkObjNumbers(text, file);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, std::string(), config)) {
    std::string why = reader.Error();
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    for (char& c : why)
      if (c == '\n') c = ' ';
    throw InputError(where.file, where.line, "cannot read mesh '" + file + "': " + why);
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  checkParsedNumbers(attrib.vertices, 3, lines.v, "v", file);
  checkParsedNumbers(attrib.normals, 3, lines.vn, "vn", file);
  checkParsedNumbers(attrib.texcoords, 2, lines.vt, "vt", file);
  TriangleMesh m;
  bool haveNormals = !attrib.normals.empty(), haveUvs = !attrib.texcoords.empty();
  for (const tinyobj::shape_t& s : reader.GetShapes()) {
    for (const tinyobj::index_t& idx : s.mesh.indices) {
      // Unrolled per corner: OBJ indexes positions, normals and uvs
      // separately; Embree wants one index per vertex.
      auto vi = static_cast<std::size_t>(idx.vertex_index);
      if (idx.vertex_index < 0 || 3 * vi + 2 >= attrib.vertices.size())
        throw InputError(where.file, where.line, "mesh '" + file + "' has a vertex index out of range");
      m.positions.push_back({attrib.vertices[3 * vi], attrib.vertices[3 * vi + 1], attrib.vertices[3 * vi + 2]});
      if (haveNormals) {
        auto ni = static_cast<std::size_t>(idx.normal_index);
        bool ok = idx.normal_index >= 0 && 3 * ni + 2 < attrib.normals.size();
        m.normals.push_back(ok ? Vec3(attrib.normals[3 * ni], attrib.normals[3 * ni + 1], attrib.normals[3 * ni + 2])
                               : Vec3(0.0f));
      }
      if (haveUvs) {
        auto ti = static_cast<std::size_t>(idx.texcoord_index);
        bool ok = idx.texcoord_index >= 0 && 2 * ti + 1 < attrib.texcoords.size();
        m.uvs.push_back(ok ? Vec2(attrib.texcoords[2 * ti], attrib.texcoords[2 * ti + 1]) : Vec2(0.0f));
      }
      m.indices.push_back(static_cast<std::uint32_t>(m.positions.size() - 1));
    }
  }
  // A normal missing at some corner voids the mesh's normals (geometric
  // normals are used instead) rather than mixing the two.
  for (const Vec3& n : m.normals)
    if (n == Vec3(0.0f)) { m.normals.clear(); break; }
  if (m.indices.empty())
    throw InputError(where.file, where.line, "mesh '" + file + "' has no triangles");
  return m;
}

TriangleMesh readObjMesh(const std::filesystem::path& file, const SourceLocation& where) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw InputError(where.file, where.line, "mesh file '" + file.string() + "' does not exist");
  std::string text;
  try {
    text = readInputFile(file, "mesh file", kMaxMeshBytes);
  } catch (const InputError& e) {
    throw InputError(where.file, where.line, "mesh file: " + std::string(e.what()));
  }
  return parseObjMesh(text, file.string(), where);
}

}  // namespace phosphor
