// Spectral EXR (Fichet, Pacanowski and Wilkie, JCGT 2021 layout): an emitter
// of known spectrum seen directly renders, in every bin, the mean of its
// spectral radiance over the bin (z-tests, kZTestSigmas); the file read back
// with OpenEXR has the layout's attributes and channels whose wavelengths
// parse as numbers, with the film's values; and the bins summed against the
// CIE ȳ reproduce the Y layer within the bins' discretisation error.

#include <gtest/gtest.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include "core/output/exr_output.h"
#include "integrators/wavelength_samplers.h"
#include "render/render_test_scenes.h"
#include "spectral/colorimetry.h"
#include "spectral/spectrum_integral.h"

namespace phosphor::test {
namespace {

TEST(SpectralExr, BinsHoldTheMeanSpectralRadianceAndReadBack) {
  const int bins = 16;
  const double lo = 380.0, hi = 780.0, scale = 0.02;
  SceneDescription d = emptyScene(8, Vec3(0, 0, 3), Vec3(0, 0, 0), 20.0f);
  d.sensor = withSpectralBins(catalog().loadSensor("CIE1931-2"), bins, lo, hi);
  ShapeDesc panel;
  panel.geometry = RectangleShape{4, 4};
  SpectrumTable d65 = catalog().loadSpectrum("D65");
  panel.emission = emission(d65, EmissionUnit::kRadiometric, scale);
  d.shapes.push_back(panel);
  Scene scene(d, catalog());
  WavelengthDistribution cmis{makeCmisDistribution(scene.sensor(), scene.lights(), 0.05)};
  PathRenderOptions o;
  o.budget.samplesPerPixel = 64;
  o.path.maxDepth = 1;
  Film film = renderPathTraced(scene, cmis, o).film;

  // Each bin against the closed form, the mean of scale · D65 over it.
  const double width = (hi - lo) / bins;
  for (int b = 0; b < bins; ++b) {
    SpectrumTable box({lo + b * width, lo + (b + 1) * width}, {1.0 / width, 1.0 / width}, "box");
    double expected = scale * integrateProduct(d65, box);
    MeanEstimate e = meanOf(pixels(film, 3 + std::size_t(b)));
    EXPECT_LT(std::abs(zScore(e, expected)), kZTestSigmas) << "bin " << b << ": " << describe(e, expected);
  }

  // Written and read back with OpenEXR.
  std::filesystem::path path = std::filesystem::temp_directory_path() / "phosphor_spectral_test.exr";
  writeExr(path, exrImageFromFilm(film, ExrColorOptions{}), {});
  Imf::InputFile in(path.c_str());
  const Imf::Header& h = in.header();
  ASSERT_NE(h.findTypedAttribute<Imf::StringAttribute>("spectralLayoutVersion"), nullptr);
  EXPECT_EQ(h.findTypedAttribute<Imf::StringAttribute>("spectralLayoutVersion")->value(), "1.0");
  EXPECT_EQ(h.findTypedAttribute<Imf::StringAttribute>("emissiveUnits")->value(), "W.m^-2.sr^-1");
  std::map<double, std::string> byWavelength;  // EXR sorts channels by name: sort by number
  for (auto it = h.channels().begin(); it != h.channels().end(); ++it) {
    std::string name = it.name();
    if (name.rfind("S0.", 0) != 0) continue;
    ASSERT_EQ(name.substr(name.size() - 2), "nm") << name;
    std::string number = name.substr(3, name.size() - 5);
    for (char& c : number)
      if (c == ',') c = '.';
    char* end = nullptr;
    double lambda = std::strtod(number.c_str(), &end);
    ASSERT_EQ(*end, '\0') << name;
    byWavelength[lambda] = name;
  }
  ASSERT_EQ(byWavelength.size(), std::size_t(bins));
  const int w = film.width(), hgt = film.height();
  std::vector<float> bin(std::size_t(w) * hgt), y(std::size_t(w) * hgt);
  Imf::FrameBuffer fb;
  fb.insert("XYZ.Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(y.data()), sizeof(float), sizeof(float) * w));
  in.setFrameBuffer(fb);
  in.readPixels(0, hgt - 1);
  double yFromBins = 0.0, yLayer = 0.0;
  int b = 0;
  for (const auto& [lambda, name] : byWavelength) {
    EXPECT_NEAR(lambda, lo + (b + 0.5) * width, 1e-6);
    Imf::FrameBuffer one;
    one.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(bin.data()), sizeof(float), sizeof(float) * w));
    in.setFrameBuffer(one);
    in.readPixels(0, hgt - 1);
    EXPECT_FLOAT_EQ(bin[5], float(film.mean(5, 0, 3 + std::size_t(b))));
    // K_m ∫_bin ȳ: the bin's share of Y per unit spectral radiance.
    SpectrumTable box({lo + b * width, lo + (b + 1) * width}, {1.0, 1.0}, "box");
    double ybar = kKm * integrateProduct(box, scene.sensor().channels()[1].response);
    for (float v : bin) yFromBins += v * ybar;
    ++b;
  }
  for (float v : y) yLayer += v;
  // 25 nm bins against the smooth D65: a discretisation error of a few
  // tenths of a percent, plus noise of the same order; 2 % bounds both, and
  // 380–780 nm holds all but 0.01 % of Y.
  EXPECT_NEAR(yFromBins / yLayer, 1.0, 0.02);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace phosphor::test
