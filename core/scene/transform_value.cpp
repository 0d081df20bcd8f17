#include "core/scene/transform_value.h"

#include <cmath>

#include "core/scene/params/param_range.h"
#include "spectral/text.h"

namespace phosphor {
namespace {

Mat4 parseStep(const ParamValue& value) {
  if (!value.isObject())
    value.failKind("a transform object (translate, rotate, scale or matrix)");
  ParamSet object = value.asObject();
  Mat4 m(1.0f);
  if (std::optional<ParamValue> matrix = object.find("matrix")) {
    if (std::optional<std::string> other = object.findOneOf({"translate", "rotate", "scale"}))
      object.require(*other).fail("key '" + *other +
                                  "' cannot be combined with 'matrix' in one transform object; "
                                  "use an array of transforms to compose them");
    std::vector<double> rowMajor = matrix->asNumbers(16);
    if (rowMajor[12] != 0.0 || rowMajor[13] != 0.0 || rowMajor[14] != 0.0 || rowMajor[15] != 1.0)
      matrix->fail(matrix->label() +
                   " must be affine: its last row (elements 12-15) must be 0, 0, 0, 1");
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 4; ++col) m[col][row] = static_cast<float>(rowMajor[4 * row + col]);
  } else {
    if (std::optional<ParamValue> s = object.find("scale")) {
      Vec3 factors = s->isNumber() ? Vec3(static_cast<float>(s->asNumber())) : s->asVec3();
      if (factors.x == 0.0f || factors.y == 0.0f || factors.z == 0.0f)
        s->fail(s->label() + " must not be zero (the transform would be singular)");
      m = glm::scale(Mat4(1.0f), factors);
    }
    if (std::optional<ParamSet> r = object.getObject("rotate")) {
      ParamValue axisValue = r->require("axis");
      Vec3 axis = axisValue.asVec3();
      if (glm::length(axis) == 0.0f) axisValue.fail(axisValue.label() + " must not be zero");
      float angle = glm::radians(static_cast<float>(r->requireFloat("angle")));
      m = glm::rotate(Mat4(1.0f), angle, glm::normalize(axis)) * m;
    }
    if (std::optional<ParamValue> t = object.find("translate"))
      m = glm::translate(Mat4(1.0f), t->asVec3()) * m;
  }
  object.finish();
  return m;
}

}  // namespace

Mat4 parseTransform(const ParamValue& value) {
  Mat4 m(1.0f);
  if (value.isArray()) {
    for (std::size_t i = 0; i < value.size(); ++i) m = parseStep(value.at(i)) * m;
  } else {
    m = parseStep(value);
  }
  // Singular if the linear part's determinant is negligible next to the
  // product of its column lengths (a scale-free test).
  glm::mat3 linear(m);
  double det = glm::determinant(linear);
  double size = glm::length(linear[0]) * glm::length(linear[1]) * glm::length(linear[2]);
  if (!std::isfinite(det) || !(std::abs(det) > 1e-6 * size))
    value.fail(value.label() + " is singular (determinant " + formatNumber(det) +
               "): it flattens the shape");
  return m;
}

}  // namespace phosphor
