#include "batch_manifest.h"

#include <fmt/core.h>

#include <cctype>
#include <fstream>
#include <sstream>
#include <tuple>

#include "core/scene/emission_value.h"
#include "core/scene/params/param_range.h"
#include "core/scene/setting_ranges.h"
#include "core/scene/params/param_set.h"
#include "spectral/input_error.h"
#include "spectral/input_files.h"

namespace phosphor {
namespace {

// "shapes[7].emission.spectrum" → "/shapes/7/emission/spectrum".
nlohmann::json::json_pointer pointerOf(const std::string& key) {
  std::string p;
  std::string part;
  auto flush = [&] {
    if (part.empty()) return;
    p += "/";
    for (char c : part) p += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);  // RFC 6901 escapes
    part.clear();
  };
  for (char c : key) {
    if (c == '.' || c == '[') flush();
    else if (c == ']') flush();
    else part += c;
  }
  flush();
  return nlohmann::json::json_pointer(p);
}

// Whether the scene has the key. nlohmann::json::contains throws instead
// of answering for an array index beyond size_t (shapes[88888888888888888888]).
bool baseHas(const nlohmann::json& scene, const nlohmann::json::json_pointer& key) {
  try {
    return scene.contains(key);
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

std::string slug(const nlohmann::json& v) {
  std::string text = v.is_string() ? v.get<std::string>() : v.dump();
  if (v.is_string()) {
    std::filesystem::path p(text);
    if (p.has_extension() && p.extension() == ".csv") text = p.stem().string();
  }
  std::string out;
  for (char c : text) {
    // '+' is kept: 1e+300 must not read as 1e-300 in a folder name.
    char k = (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+') ? c : '-';
    if (k == '-' && !out.empty() && out.back() == '-') continue;  // one dash for a run
    out += k;
  }
  return out.substr(0, 40);
}

// Why `key` is not of the form name(.name|[index])*, or "" when it is: a
// doubled or trailing '.' would otherwise name the same key silently.
std::string keySyntaxError(const std::string& key) {
  std::size_t i = 0;
  bool expectName = true;
  while (i < key.size()) {
    if (expectName) {
      std::size_t end = key.find_first_of(".[]", i);
      if (end == i) return "an empty name at character " + std::to_string(i + 1);
      i = end == std::string::npos ? key.size() : end;
      expectName = false;
    } else if (key[i] == '.') {
      ++i;
      expectName = true;
      if (i == key.size()) return "it ends in '.'";
    } else if (key[i] == '[') {
      std::size_t close = key.find(']', i);
      if (close == std::string::npos || close == i + 1 ||
          key.find_first_not_of("0123456789", i + 1) != close)
        return "'[' must hold an index, like shapes[7]";
      i = close + 1;
    } else {
      return "an unexpected '" + std::string(1, key[i]) + "' at character " + std::to_string(i + 1);
    }
  }
  return "";
}

// Whether setting JSON pointer `outer` also sets `inner` ("/a/b" contains
// "/a/b/2/c").
bool keyContains(const std::string& outer, const std::string& inner) {
  return inner.compare(0, outer.size(), outer) == 0 && (inner.size() == outer.size() || inner[outer.size()] == '/');
}

std::string seenPointer(const std::string& key) { return pointerOf(key).to_string(); }

std::string label(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

}  // namespace

BatchManifest readBatchManifest(const std::filesystem::path& path) {
  const std::string manifestText = readInputFile(path, "manifest", kMaxJsonBytes);
  ParamDocument doc = ParamDocument::parse(manifestText, path.string());
  ParamSet root = doc.rootObject();
  BatchManifest m;
  m.file = std::filesystem::absolute(path);
  std::filesystem::path dir = m.file.parent_path();

  ParamValue sceneValue = root.require("scene");
  m.baseScene = (dir / sceneValue.asString()).lexically_normal();
  if (!std::filesystem::exists(m.baseScene)) sceneValue.fail("the base scene '" + m.baseScene.string() + "' does not exist");
  {
    // Through the scene reader first: its errors have lines, and it limits
    // the nesting that nlohmann's recursive dump() would overflow on.
    std::string text = readInputFile(m.baseScene, "scene file", kMaxJsonBytes);
    ParamDocument::parse(text, m.baseScene.string());
    try {
      m.base = nlohmann::json::parse(text, nullptr, true, true);
    } catch (const nlohmann::json::exception& e) {
      sceneValue.fail("the base scene is not valid JSON: " + std::string(e.what()));
    }
  }
  if (std::optional<ParamSet> render = root.getObject("render")) {
    m.renderSpp = getIntIn(*render, "spp", 64, atLeast(1));
    if (std::optional<ParamValue> res = render->find("resolution")) {
      std::vector<int> wh = res->asInts(2);
      if (wh[0] < 1 || wh[1] < 1) res->fail("key 'resolution' must be two positive sizes");
      m.width = wh[0];
      m.height = wh[1];
    }
    render->finish();
  }
  if (std::optional<ParamSet> sensors = root.getObject("sensors")) {
    m.sensorSpp = getIntIn(*sensors, "spp", 1024, atLeast(1));
    sensors->finish();
  }
  m.parts = getIntIn(root, "parts", 1, closedInterval(1, 1024));
  if (m.renderSpp == 0 && m.sensorSpp == 0 && !m.base.contains("sensors"))
    root.fail("the manifest asks for neither images (\"render\") nor sensors, and the base scene has none");

  // Parameters, with their values also read by nlohmann (any JSON value).
  nlohmann::json raw = nlohmann::json::parse(manifestText, nullptr, true, true);
  ParamValue vary = root.require("vary");
  if (vary.size() == 0) vary.fail("key 'vary' is empty: a batch needs at least one parameter");
  std::vector<std::pair<std::string, int>> keysSeen, namesSeen;  // with their lines
  for (std::size_t i = 0; i < vary.size(); ++i) {
    ParamSet p = vary.at(i).asObject();
    BatchParameter bp;
    bp.name = p.requireString("name");
    ParamValue key = p.require("key");
    bp.key = key.asString();
    // Two entries on one key (or one inside the other) would let the last
    // win while the report shows both; two names would make one column.
    // Compared as JSON pointers: "shapes.7" and "shapes[7]" are one key.
    const std::string pointer = pointerOf(bp.key).to_string();
    if (pointer.empty()) key.fail("key '" + bp.key + "' names no part of the scene (it would replace all of it)");
    if (std::string why = keySyntaxError(bp.key); !why.empty()) key.fail("key '" + bp.key + "': " + why);
    // The manifest's own blocks set these for every job, after the values.
    for (const auto& [prefix, block, set] :
         {std::tuple{"/render/spp", "render.spp", m.renderSpp > 0}, std::tuple{"/sensors/spp", "sensors.spp", m.sensorSpp > 0},
          std::tuple{"/camera/resolution", "render.resolution", m.width > 0}})
      if (set && (keyContains(prefix, pointer) || keyContains(pointer, prefix)))
        key.fail("key '" + bp.key + "' is set for every job by the manifest's " + block +
                 "; vary it there or drop it from the manifest");
    for (const auto& [seen, line] : keysSeen)
      if (keyContains(seenPointer(seen), pointer) || keyContains(pointer, seenPointer(seen)))
        key.fail("key '" + bp.key + "' is already varied on line " + std::to_string(line) +
                 (seen == bp.key ? "" : " (as '" + seen + "')") + "; give all its values in one entry");
    keysSeen.push_back({bp.key, key.line()});
    for (const auto& [seen, line] : namesSeen)
      if (seen == bp.name)
        p.require("name").fail("parameter name '" + bp.name + "' is already used on line " + std::to_string(line));
    namesSeen.push_back({bp.name, p.require("name").line()});
    if (!baseHas(m.base, pointerOf(bp.key)))
      key.fail("the base scene has no '" + bp.key + "' (" + m.baseScene.filename().string() + ")");
    ParamValue values = p.require("values");
    if (values.size() == 0) values.fail("parameter '" + bp.name + "' has no values (an empty sweep)");
    values.markAllUsed();  // each job's scene reader checks them
    for (const nlohmann::json& v : raw["vary"][i]["values"]) {
      nlohmann::json value = v;
      if (v.is_string() && std::filesystem::exists(dir / v.get<std::string>()))
        value = (dir / v.get<std::string>()).lexically_normal().string();
      bp.values.push_back(value);
      bp.labels.push_back(label(v));  // as the manifest wrote it
    }
    // Names for values that are objects ({"spectrum": "D65", "intensity_cd": 1000} as "D65").
    if (std::optional<ParamValue> labels = p.find("labels")) {
      if (labels->size() != bp.values.size())
        labels->fail(fmt::format("parameter '{}' has {} labels for {} values", bp.name, labels->size(), bp.values.size()));
      for (std::size_t k = 0; k < labels->size(); ++k) {
        const std::string& text = labels->at(k).asString();
        if (text.empty() || text.size() > 64 || text.find_first_of(",\"\n\r") != std::string::npos)
          labels->at(k).fail("a label must be 1 to 64 characters without commas, quotes or line breaks (the "
                             "report is a CSV), found '" + text + "'");
        for (std::size_t other = 0; other < k; ++other)
          if (bp.labels[other] == text) labels->at(k).fail("label '" + text + "' is given twice");
        bp.labels[k] = text;
      }
    }
    p.finish();
    m.parameters.push_back(std::move(bp));
  }
  // Every combination is a job, made before any runs: bound their number
  // (16 parameters of 16 values would be 2^64 jobs, wrapping to none).
  double jobs = 1.0;
  for (const BatchParameter& bp : m.parameters) jobs *= double(bp.values.size());
  if (jobs > double(kMaxBatchJobs))
    vary.fail(fmt::format("the sweep has {:.4g} jobs (every combination of the values), more than {}; split it "
                          "into several manifests",
                          jobs, kMaxBatchJobs));
  if (std::optional<ParamValue> lighting = root.find("lighting")) {
    if (!m.base.contains("sensors"))
      lighting->fail("key 'lighting' recombines the sensors' light groups, and the base scene has no sensors");
    for (std::size_t i = 0; i < lighting->size(); ++i) {
      ParamSet entry = lighting->at(i).asObject();
      LightingState state;
      ParamValue name = entry.require("name");
      state.name = name.asString();
      state.line = name.line();
      if (state.name.empty() || state.name.size() > 64)
        name.fail("a lighting state's name must be 1 to 64 characters, found " + std::to_string(state.name.size()));
      for (const LightingState& other : m.lighting)
        if (other.name == state.name)
          name.fail("lighting state '" + state.name + "' is already named on line " + std::to_string(other.line));
      ParamSet weights = entry.requireObject("weights");
      if (weights.keys().empty())
        entry.require("weights").fail("lighting state '" + state.name + "' weighs no group (every group at 1 is "
                                      "the report's \"all on\" row already)");
      for (const std::string& group : weights.keys()) {
        ParamValue w = weights.require(group);
        if (!isLightGroupName(group))
          w.fail("'" + group + "' is not a light group name (1 to 32 letters, digits, '_' or '-')");
        state.weights.push_back({group, numberIn(w, kGroupWeightRange)});
      }
      weights.finish();
      entry.finish();
      m.lighting.push_back(std::move(state));
    }
  }
  if (std::optional<ParamValue> swatches = root.find("swatches")) {
    if (m.renderSpp == 0) swatches->fail("key 'swatches' measures the jobs' images, and the manifest renders none (\"render\")");
    int whites = 0;
    for (std::size_t i = 0; i < swatches->size(); ++i) {
      ParamSet entry = swatches->at(i).asObject();
      Swatch s;
      ParamValue name = entry.require("name");
      s.name = name.asString();
      if (s.name.empty() || s.name.size() > 64 || s.name.find_first_of(",\"\n\r") != std::string::npos)
        name.fail("a swatch's name must be 1 to 64 characters without commas, quotes or line breaks (the "
                  "report is a CSV), found '" + s.name + "'");
      for (const Swatch& other : m.swatches)
        if (other.name == s.name) name.fail("swatch '" + s.name + "' is named twice");
      ParamValue pixels = entry.require("pixels");
      std::vector<int> r = pixels.asInts(4);
      s.x0 = r[0], s.y0 = r[1], s.x1 = r[2], s.y1 = r[3];
      if (s.x0 < 0 || s.y0 < 0 || s.x1 <= s.x0 || s.y1 <= s.y0 || (s.x1 - s.x0) * (s.y1 - s.y0) < 16)
        pixels.fail("key 'pixels' must be [x0, y0, x1, y1] with 0 <= x0 < x1, 0 <= y0 < y1 and at least 16 pixels");
      if (m.width > 0 && (s.x1 > m.width || s.y1 > m.height))
        pixels.fail(fmt::format("swatch '{}' reaches past the {}x{} image of \"render\"", s.name, m.width, m.height));
      s.white = entry.getBool("white", false);
      whites += s.white;
      s.versus = entry.getString("versus", "");
      if (s.white && !s.versus.empty())
        entry.require("versus").fail("the white reference is what the others are measured against; give "
                                     "'versus' to another swatch");
      entry.finish();
      m.swatches.push_back(std::move(s));
    }
    if (whites != 1)
      swatches->fail(fmt::format("the swatches need exactly one white reference (\"white\": true), found {}", whites));
    for (std::size_t i = 0; i < m.swatches.size(); ++i) {
      const Swatch& s = m.swatches[i];
      if (s.versus.empty()) continue;
      bool known = false;
      for (const Swatch& o : m.swatches) known = known || (o.name == s.versus && !o.white && o.name != s.name);
      if (!known)
        swatches->at(i).asObject().require("versus").fail("swatch '" + s.name + "' is compared with '" + s.versus +
                                                          "', which is not another swatch (nor the white reference)");
    }
  }
  if (m.renderSpp > 0 && m.parts > m.renderSpp)
    root.require("parts").fail(fmt::format("\"parts\": {} is more than the {} samples per pixel of \"render\"",
                                           m.parts, m.renderSpp));
  root.finish();
  return m;
}

std::vector<BatchJob> BatchManifest::jobs() const {
  std::size_t count = 1;
  for (const BatchParameter& p : parameters) count *= p.values.size();
  std::vector<BatchJob> out;
  for (std::size_t j = 0; j < count; ++j) {
    BatchJob job;
    job.index = int(j);
    job.scene = base;
    job.name = fmt::format("{:03}", j);
    std::size_t rest = j;
    std::vector<std::size_t> pick(parameters.size());
    for (std::size_t k = parameters.size(); k-- > 0;) {  // the last parameter varies fastest
      pick[k] = rest % parameters[k].values.size();
      rest /= parameters[k].values.size();
    }
    for (std::size_t k = 0; k < parameters.size(); ++k) {
      const nlohmann::json& v = parameters[k].values[pick[k]];
      job.scene[pointerOf(parameters[k].key)] = v;
      job.name += "_" + parameters[k].name + "-" + slug(nlohmann::json(parameters[k].labels[pick[k]]));
      job.valueLabels.push_back(parameters[k].labels[pick[k]]);
    }
    out.push_back(std::move(job));
  }
  return out;
}

}  // namespace phosphor
