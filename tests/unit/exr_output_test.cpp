// EXR output: channels and metadata round-trip, and the write is atomic (no
// temporary file is left beside the image, and an existing image is only
// replaced by a complete one).

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <filesystem>

#include "core/output/exr_layers.h"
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

// A crop is the EXR's data window and the image its display window (what
// compositors expect): every layer holds the crop's pixels only, at their
// image coordinates, and the sample counts are the crop's (no count channel
// when every pixel of the crop has the same count).
TEST(ExrOutput, CropIsTheDataWindow) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "phosphor_exr_crop_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const PixelWindow crop{2, 1, 5, 3};
  Film film(6, 4, crop, {"X", "Y", "Z", "melanopic"});
  for (int y = crop.y0; y < crop.y1; ++y)
    for (int x = crop.x0; x < crop.x1; ++x) {
      double v[4] = {double(x), double(y), 1.0, 10.0 * x + y};
      film.add(x, y, v);
      film.add(x, y, v);
    }
  ExrImage image = exrImageFromFilm(film, ExrColorOptions{});
  EXPECT_EQ(image.dataWindow(), crop);
  const std::filesystem::path path = dir / "crop.exr";
  writeExr(path, image, {});

  auto in = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.x, 2);
  EXPECT_EQ(spec.y, 1);
  EXPECT_EQ(spec.width, 3);
  EXPECT_EQ(spec.height, 2);
  EXPECT_EQ(spec.full_x, 0);
  EXPECT_EQ(spec.full_y, 0);
  EXPECT_EQ(spec.full_width, 6);
  EXPECT_EQ(spec.full_height, 4);
  // OpenEXR keeps channels sorted by name (after R, G, B, which OIIO puts first).
  auto channel = [&](const char* name) {
    auto it = std::find(spec.channelnames.begin(), spec.channelnames.end(), name);
    EXPECT_NE(it, spec.channelnames.end()) << name;
    return int(it - spec.channelnames.begin());
  };
  const int cx = channel("XYZ.X"), cy = channel("XYZ.Y"), cm = channel("melanopic");
  EXPECT_EQ(spec.nchannels, 7);
  std::vector<float> px(std::size_t(spec.width) * spec.height * spec.nchannels);
  ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
  for (int y = crop.y0; y < crop.y1; ++y)
    for (int x = crop.x0; x < crop.x1; ++x) {
      const float* p = &px[(std::size_t(y - spec.y) * spec.width + (x - spec.x)) * spec.nchannels];
      EXPECT_EQ(p[cx], float(x)) << x << ", " << y;
      EXPECT_EQ(p[cy], float(y)) << x << ", " << y;
      EXPECT_EQ(p[cm], float(10 * x + y)) << x << ", " << y;
    }
  in->close();

  // One pixel with a sample more: the count channel, in the data window too.
  double v[4] = {2.0, 1.0, 1.0, 21.0};
  film.add(2, 1, v);
  image = exrImageFromFilm(film, ExrColorOptions{});
  ASSERT_EQ(image.channels.back(), kSampleCountChannel);
  EXPECT_EQ(image.pixels[image.channels.size() - 1], 3.0f);  // pixel (2, 1), the window's first
  EXPECT_EQ(image.pixels[2 * image.channels.size() - 1], 2.0f);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace phosphor
