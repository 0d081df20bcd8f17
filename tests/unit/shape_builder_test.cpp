// Built-in shapes and OBJ meshes: areas against closed forms, outward
// winding, transforms, degenerate triangles dropped and counted, errors
// naming the scene line.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/render/shape_builder.h"
#include "spectral/input_error.h"

namespace phosphor {
namespace {

float area(const TriangleMesh& m) {
  float a = 0;
  for (std::size_t t = 0; t < m.triangleCount(); ++t) a += m.triangleArea(t);
  return a;
}

// Every triangle's geometric normal points away from `centre`.
void expectOutward(const TriangleMesh& m, const Vec3& centre) {
  for (std::size_t t = 0; t < m.triangleCount(); ++t) {
    const Vec3 &a = m.positions[m.indices[3 * t]], &b = m.positions[m.indices[3 * t + 1]],
               &c = m.positions[m.indices[3 * t + 2]];
    Vec3 n = glm::cross(b - a, c - a);
    EXPECT_GT(glm::dot(n, (a + b + c) / 3.0f - centre), 0.0f) << "triangle " << t;
  }
}

ShapeDesc shape(decltype(ShapeDesc::geometry) g) {
  ShapeDesc s;
  s.where = {"scene.json", 12};
  s.geometry = g;
  return s;
}

TEST(ShapeBuilder, BuiltInAreasMatchClosedForms) {
  EXPECT_FLOAT_EQ(area(buildShape(shape(RectangleShape{2, 3})).mesh), 6.0f);
  EXPECT_NEAR(area(buildShape(shape(BoxShape{{1, 2, 3}})).mesh), 22.0f, 1e-5f);
  // A regular n-gon inscribed in the circle: (n/2) r² sin(2π/n).
  float n = kDiskSegments;
  EXPECT_NEAR(area(buildShape(shape(DiskShape{2})).mesh), 0.5f * n * 4 * std::sin(2 * kPi / n), 1e-4f);
  // The tessellated sphere is within 0.1 % of 4πr².
  EXPECT_NEAR(area(buildShape(shape(SphereShape{1})).mesh), 4 * kPi, 4 * kPi * 1e-3f);
}

TEST(ShapeBuilder, ClosedShapesWindOutward) {
  expectOutward(buildShape(shape(BoxShape{{1, 2, 3}})).mesh, Vec3(0));
  BuiltShape s = buildShape(shape(SphereShape{1}));
  expectOutward(s.mesh, Vec3(0));
  EXPECT_EQ(s.droppedTriangles, 0u);  // the poles emit no zero-area triangles
}

TEST(ShapeBuilder, TransformsPositionsAndNormalsAndFlips) {
  ShapeDesc s = shape(SphereShape{1});
  s.toWorld = glm::translate(glm::scale(Mat4(1.0f), Vec3(2.0f)), Vec3(0.0f));
  s.toWorld = glm::translate(Mat4(1.0f), Vec3(10, 0, 0)) * glm::scale(Mat4(1.0f), Vec3(2.0f));
  TriangleMesh m = buildShape(s).mesh;
  EXPECT_NEAR(area(m), 16 * kPi, 16 * kPi * 1e-3f);
  expectOutward(m, Vec3(10, 0, 0));
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    EXPECT_NEAR(glm::dot(m.normals[i], glm::normalize(m.positions[i] - Vec3(10, 0, 0))), 1.0f, 1e-3f);
  // A mirroring transform keeps the winding outward; flip_normals turns it in.
  s.toWorld = glm::scale(Mat4(1.0f), Vec3(-1, 1, 1));
  expectOutward(buildShape(s).mesh, Vec3(0));
  s.toWorld = Mat4(1.0f);
  s.flipNormals = true;
  TriangleMesh inward = buildShape(s).mesh;
  Vec3 n = glm::cross(inward.positions[inward.indices[4]] - inward.positions[inward.indices[3]],
                      inward.positions[inward.indices[5]] - inward.positions[inward.indices[3]]);
  EXPECT_LT(glm::dot(n, inward.positions[inward.indices[3]]), 0.0f);
}

class ObjFile : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    path_ = std::filesystem::temp_directory_path() /
            ("phosphor_mesh_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".obj");
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::filesystem::path path_;
};

TEST_F(ObjFile, LoadsTrianglesAndDropsDegenerateOnes) {
  ShapeDesc s = shape(MeshFileShape{write(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 2 2\n"
      "f 1 2 3\n"
      "f 1 1 2\n"        // degenerate: repeated vertex
      "f 1 2 4\n")});
  BuiltShape b = buildShape(s);
  EXPECT_EQ(b.mesh.triangleCount(), 2u);
  EXPECT_EQ(b.droppedTriangles, 1u);
}

TEST_F(ObjFile, MalformedNumbersAreErrorsWithTheObjLine) {
  // tinyobjloader would read these as some finite number without a word.
  for (const char* bad : {"nan", "inf", "1e999", "1,5", "x"}) {
    std::filesystem::path p = write(std::string("v 0 0 0\nv 1 0 0\nv ") + bad + " 1 0\nf 1 2 3\n");
    try {
      buildShape(shape(MeshFileShape{p}));
      FAIL() << bad;
    } catch (const InputError& e) {
      std::string what = e.what();
      EXPECT_EQ(what.rfind(p.string() + ":3: ", 0), 0u) << what;
      EXPECT_NE(what.find(bad), std::string::npos) << what;
    }
  }
}

TEST_F(ObjFile, ErrorsNameTheSceneLine) {
  auto expectError = [&](const ShapeDesc& s, const std::string& fragment) {
    try {
      buildShape(s);
      FAIL() << "no error";
    } catch (const InputError& e) {
      std::string what = e.what();
      EXPECT_EQ(what.rfind("scene.json:12: ", 0), 0u) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  };
  expectError(shape(MeshFileShape{"/nonexistent/bunny.obj"}), "does not exist");
  expectError(shape(MeshFileShape{write("# nothing\n")}), "no triangles");
  expectError(shape(MeshFileShape{write("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n")}), "no non-degenerate");
  expectError(shape(MeshFileShape{write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")}), "out of range");
}

}  // namespace
}  // namespace phosphor
