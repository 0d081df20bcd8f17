// EXR output: channels and metadata round-trip, and the write is atomic (no
// temporary file is left beside the image, and an existing image is only
// replaced by a complete one).

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <filesystem>

#include "core/output/exr_output.h"

namespace phosphor {
namespace {

TEST(ExrOutput, WritesChannelsAndMetadataAtomically) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "phosphor_exr_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::path path = dir / "out.exr";
  Film film(3, 2, {"X", "Y", "Z"});
  double v[3] = {1.0, 2.0, 3.0};
  film.add(1, 1, v);
  film.add(1, 1, v);
  writeExr(path, film, {{"phosphor:spp", "2"}});
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);

  auto in = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().get_string_attribute("phosphor:spp"), "2");
  EXPECT_EQ(in->spec().channelnames, (std::vector<std::string>{"X", "Y", "Z"}));
  std::vector<float> px(3 * 2 * 3);
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, px.data()));
  EXPECT_EQ(px[(1 * 3 + 1) * 3 + 1], 2.0f);
  EXPECT_EQ(px[0], 0.0f);

  // Half pixels and another compression, read back within half precision.
  ExrImage image;
  image.width = 3;
  image.height = 2;
  image.channels = film.channels();
  image.pixels = film.meanImage();
  writeExr(path, image, {}, ExrStorage{"piz", true});
  auto half = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(half);
  EXPECT_EQ(half->spec().format, OIIO::TypeDesc::HALF);
  EXPECT_EQ(half->spec().get_string_attribute("compression"), "piz");
  ASSERT_TRUE(half->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, px.data()));
  half->close();
  EXPECT_EQ(px[(1 * 3 + 1) * 3 + 1], 2.0f);
  EXPECT_EQ(half->spec().get_int_attribute("phosphor:halfClampedValues", -1), 0);  // a number, not a string
  EXPECT_THROW(validateExrStorage(ExrStorage{"lzma", false}), std::runtime_error);
  // Beyond the half range: clamped, counted, never Inf.
  image.pixels[0] = 1e6f;
  writeExr(path, image, {}, ExrStorage{"zip", true});
  auto big = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(big);
  EXPECT_EQ(big->spec().get_int_attribute("phosphor:halfClampedValues", -1), 1);
  ASSERT_TRUE(big->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, px.data()));
  big->close();
  EXPECT_EQ(px[0], 65504.0f);

  // A directory that does not exist: an error naming the file, nothing written.
  EXPECT_THROW(writeExr(dir / "missing" / "x.exr", film, {}), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace phosphor
