// TRANSFORM values compose in the documented order: within one object scale,
// then rotate, then translate, whatever order the keys are written in; in
// an array the first element is applied first; matrices are row-major.

#include <gtest/gtest.h>

#include "core/scene/params/param_set.h"
#include "core/scene/transform_value.h"

namespace phosphor {
namespace {

Mat4 transform(const std::string& json) {
  ParamDocument doc = ParamDocument::parse("{\"t\": " + json + "}", "test.json");
  ParamSet root = doc.rootObject();
  Mat4 m = parseTransform(root.require("t"));
  root.finish();
  return m;
}

void expectPoint(const Mat4& m, Vec3 p, Vec3 expected) {
  Vec4 q = m * Vec4(p, 1.0f);
  EXPECT_NEAR(q.x, expected.x, 1e-5f);
  EXPECT_NEAR(q.y, expected.y, 1e-5f);
  EXPECT_NEAR(q.z, expected.z, 1e-5f);
  EXPECT_FLOAT_EQ(q.w, 1.0f);
}

TEST(TransformValue, ScaleThenRotateThenTranslateWhateverTheKeyOrder) {
  // (1,0,0) → scale 2 → (2,0,0) → 90° about z → (0,2,0) → +(10,0,0) → (10,2,0).
  Mat4 m = transform(R"({"translate": [10, 0, 0], "rotate": {"axis": [0, 0, 1], "angle": 90}, "scale": 2})");
  expectPoint(m, {1, 0, 0}, {10, 2, 0});
  expectPoint(transform(R"({"scale": 2, "rotate": {"angle": 90, "axis": [0, 0, 3]}, "translate": [10, 0, 0]})"),
              {1, 0, 0}, {10, 2, 0});
}

TEST(TransformValue, NonUniformScaleAndAngleInDegrees) {
  expectPoint(transform(R"({"scale": [1, 2, 3]})"), {1, 1, 1}, {1, 2, 3});
  expectPoint(transform(R"({"rotate": {"axis": [0, 1, 0], "angle": 180}})"), {1, 0, 0}, {-1, 0, 0});
  expectPoint(transform(R"({"scale": [-1, 1, 1]})"), {1, 2, 3}, {-1, 2, 3});  // a mirror is allowed
}

TEST(TransformValue, ArrayAppliesItsFirstElementFirst) {
  expectPoint(transform(R"([{"translate": [1, 0, 0]}, {"scale": 2}])"), {0, 0, 0}, {2, 0, 0});
  expectPoint(transform(R"([{"scale": 2}, {"translate": [1, 0, 0]}])"), {0, 0, 0}, {1, 0, 0});
  expectPoint(transform(R"([{"rotate": {"axis": [0, 0, 1], "angle": 90}}, {"translate": [0, 0, 5]}])"),
              {1, 0, 0}, {0, 1, 5});
  expectPoint(transform("[]"), {1, 2, 3}, {1, 2, 3});
}

TEST(TransformValue, MatrixIsRowMajor) {
  expectPoint(transform(R"({"matrix": [1, 0, 0, 5,  0, 1, 0, 6,  0, 0, 1, 7,  0, 0, 0, 1]})"),
              {0, 0, 0}, {5, 6, 7});
  // Row-major 90° about z equals the rotate form.
  Mat4 rowMajor = transform(R"({"matrix": [0, -1, 0, 0,  1, 0, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]})");
  Mat4 rotate = transform(R"({"rotate": {"axis": [0, 0, 1], "angle": 90}})");
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(rowMajor[c][r], rotate[c][r], 1e-6f);
  expectPoint(rowMajor, {1, 0, 0}, {0, 1, 0});
}

}  // namespace
}  // namespace phosphor
