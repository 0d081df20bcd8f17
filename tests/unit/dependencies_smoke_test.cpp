// The dependencies work for real on this machine: an Embree device traces a
// ray, OpenColorIO loads Phosphor's config and converts a colour, and
// OpenImageIO writes and reads back a float EXR.

#include <embree3/rtcore.h>
#include <gtest/gtest.h>

#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <limits>
#include <vector>

#include "core/output/version.h"
#include "core/render/embree_scene.h"

namespace OCIO = OCIO_NAMESPACE;

namespace phosphor {
namespace {

TEST(Dependencies, EmbreeTracesARayIntoATriangle) {
  EmbreeDevice device;
  RTCDevice dev = static_cast<RTCDevice>(device.handle());
  RTCScene scene = rtcNewScene(dev);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry tri = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(tri, RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3));
  const float verts[9] = {-1, -1, 5, 1, -1, 5, 0, 1, 5};
  std::copy(verts, verts + 9, v);
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      tri, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 1));
  idx[0] = 0, idx[1] = 1, idx[2] = 2;
  rtcCommitGeometry(tri);
  rtcAttachGeometry(scene, tri);
  rtcReleaseGeometry(tri);
  rtcCommitScene(scene);

  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = 0, rh.ray.org_y = 0, rh.ray.org_z = 0;
  rh.ray.dir_x = 0, rh.ray.dir_y = 0, rh.ray.dir_z = 1;
  rh.ray.tnear = 0, rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xFFFFFFFFu;  // a zero mask hits nothing (PITFALLS.md)
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context, &rh);
  EXPECT_EQ(rh.hit.geomID, 0u);
  EXPECT_FLOAT_EQ(rh.ray.tfar, 5.0f);
  rtcReleaseScene(scene);
}

TEST(Dependencies, OpenColorIOLoadsTheConfigAndMapsD65WhiteToRgbWhite) {
  std::filesystem::path config = std::filesystem::path(PHOSPHOR_SOURCE_DATA_DIR) / "ocio" / "config.ocio";
  OCIO::ConstConfigRcPtr cfg = OCIO::Config::CreateFromFile(config.c_str());
  ASSERT_NO_THROW(cfg->validate());
  auto cpu = cfg->getProcessor("CIE-XYZ-D65", "Linear Rec.709 (sRGB)")->getDefaultCPUProcessor();
  // The D65 white point (CIE 015:2018, Y = 1) is RGB (1, 1, 1) in any
  // D65-white RGB space.
  float px[3] = {0.95047f, 1.0f, 1.08883f};
  cpu->applyRGB(px);
  for (float c : px) EXPECT_NEAR(c, 1.0f, 2e-3f);
}

TEST(Dependencies, OpenImageIOWritesAndReadsAFloatExr) {
  std::filesystem::path path = std::filesystem::temp_directory_path() / "phosphor_smoke.exr";
  const int w = 4, h = 3;
  std::vector<float> pixels(w * h * 3);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = 0.25f * i + 1e-3f;
  OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"X", "Y", "Z"};
  spec.attribute("phosphor:version", version());
  {
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path.string(), spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
    ASSERT_TRUE(out->close());
  }
  auto in = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& got = in->spec();
  EXPECT_EQ(got.width, w);
  EXPECT_EQ(got.nchannels, 3);
  EXPECT_EQ(got.get_string_attribute("phosphor:version"), version());
  std::vector<float> back(pixels.size());
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, back.data()));
  in->close();
  EXPECT_EQ(back, pixels);
  std::filesystem::remove(path);
}

TEST(Dependencies, VersionNamesEveryLibrary) {
  std::string v = dependencyVersions();
  for (const char* lib : {"Embree 3.", "OpenImageIO 2.", "OpenColorIO 2.", "OpenEXR 3.", "oneTBB"})
    EXPECT_NE(v.find(lib), std::string::npos) << v;
}

}  // namespace
}  // namespace phosphor
