#include "core/output/image_metadata.h"

#include <fmt/core.h>

#include <climits>

namespace phosphor {

MetadataValue countValue(std::uint64_t count) {
  if (count <= std::uint64_t(INT_MAX)) return int(count);
  return double(count);
}

std::string metadataText(const MetadataValue& value) {
  struct Text {
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(int v) const { return fmt::format("{}", v); }
    std::string operator()(float v) const { return fmt::format("{}", v); }
    std::string operator()(double v) const {
      // Counts beyond an int are written as doubles: print them whole.
      if (v == double(std::uint64_t(v)) && v < 9007199254740992.0) return fmt::format("{}", std::uint64_t(v));
      return fmt::format("{}", v);
    }
    std::string operator()(const Matrix44& m) const {
      std::string s;
      for (float v : m) s += (s.empty() ? "" : " ") + fmt::format("{}", v);
      return s;
    }
  };
  return std::visit(Text{}, value);
}

void setAttribute(OIIO::ImageSpec& spec, const std::string& key, const MetadataValue& value) {
  struct Set {
    OIIO::ImageSpec& spec;
    const std::string& key;
    void operator()(const std::string& s) const { spec.attribute(key, s); }
    void operator()(int v) const { spec.attribute(key, v); }
    void operator()(float v) const { spec.attribute(key, v); }
    void operator()(double v) const { spec.attribute(key, OIIO::TypeDesc::DOUBLE, &v); }
    void operator()(const Matrix44& m) const { spec.attribute(key, OIIO::TypeMatrix44, m.data()); }
  };
  std::visit(Set{spec, key}, value);
}

std::optional<MetadataValue> headerValue(const OIIO::ImageSpec& spec, const std::string& key) {
  const OIIO::ParamValue* p = spec.find_attribute(key);
  if (!p) return std::nullopt;
  const OIIO::TypeDesc t = p->type();
  if (t == OIIO::TypeString) return std::string(p->get_string());
  if (t == OIIO::TypeInt) return p->get_int();
  if (t == OIIO::TypeFloat) return p->get_float();
  if (t == OIIO::TypeDesc::DOUBLE) return *static_cast<const double*>(p->data());
  if (t == OIIO::TypeMatrix44) {
    Matrix44 m;
    const float* f = static_cast<const float*>(p->data());
    for (int i = 0; i < 16; ++i) m[i] = f[i];
    return m;
  }
  return std::string(p->get_string());
}

std::string headerText(const OIIO::ImageSpec& spec, const std::string& key) {
  std::optional<MetadataValue> v = headerValue(spec, key);
  return v ? metadataText(*v) : std::string();
}

}  // namespace phosphor
