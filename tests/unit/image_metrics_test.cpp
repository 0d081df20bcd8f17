// Image metrics: CIEDE2000 reproduces the 34 test pairs of Sharma, Wu and
// Dalal (Color Res. Appl. 30(1), 2005, Table 1; published to 4 decimals,
// so 5e-5 is the rounding), CIELAB matches colour-science 0.4.7 on both
// sides of the cube-root knee, and the per-channel metrics equal their
// closed forms on images built to give them.

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "color_difference.h"
#include "image_metrics.h"

namespace phosphor {
namespace {

struct Pair {
  Lab a, b;
  double deltaE;
};

// Sharma, Wu and Dalal 2005, Table 1: L1 a1 b1, L2 a2 b2, ΔE00.
const Pair kSharmaPairs[] = {
    {{50.0000, 2.6772, -79.7751}, {50.0000, 0.0000, -82.7485}, 2.0425},
    {{50.0000, 3.1571, -77.2803}, {50.0000, 0.0000, -82.7485}, 2.8615},
    {{50.0000, 2.8361, -74.0200}, {50.0000, 0.0000, -82.7485}, 3.4412},
    {{50.0000, -1.3802, -84.2814}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -1.1848, -84.8006}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -0.9009, -85.5211}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, 0.0000, 0.0000}, {50.0000, -1.0000, 2.0000}, 2.3669},
    {{50.0000, -1.0000, 2.0000}, {50.0000, 0.0000, 0.0000}, 2.3669},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0009}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0010}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0011}, 7.2195},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0012}, 7.2195},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0009, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0010, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0011, -2.4900}, 4.7461},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 0.0000, -2.5000}, 4.3065},
    {{50.0000, 2.5000, 0.0000}, {73.0000, 25.0000, -18.0000}, 27.1492},
    {{50.0000, 2.5000, 0.0000}, {61.0000, -5.0000, 29.0000}, 22.8977},
    {{50.0000, 2.5000, 0.0000}, {56.0000, -27.0000, -3.0000}, 31.9030},
    {{50.0000, 2.5000, 0.0000}, {58.0000, 24.0000, 15.0000}, 19.4535},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.1736, 0.5854}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2972, 0.0000}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 1.8634, 0.5757}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2592, 0.3350}, 1.0000},
    {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
    {{63.0109, -31.0961, -5.8663}, {62.8187, -29.7946, -4.0864}, 1.2630},
    {{61.2901, 3.7196, -5.3901}, {61.4292, 2.2480, -4.9620}, 1.8731},
    {{35.0831, -44.1164, 3.7933}, {35.0232, -40.0716, 1.5901}, 1.8645},
    {{22.7233, 20.0904, -46.6940}, {23.0331, 14.9730, -42.5619}, 2.0373},
    {{36.4612, 47.8580, 18.3852}, {36.2715, 50.5065, 21.2231}, 1.4146},
    {{90.8027, -2.0831, 1.4410}, {91.1528, -1.6435, 0.0447}, 1.4441},
    {{90.9257, -0.5406, -0.9208}, {88.6381, -0.8985, -0.7239}, 1.5381},
    {{6.7747, -0.2908, -2.4247}, {5.8714, -0.0985, -2.2286}, 0.6377},
    {{2.0776, 0.0795, -1.1350}, {0.9033, -0.0636, -0.5514}, 0.9082},
};

TEST(Ciede2000, ReproducesSharmaWuDalalTestData) {
  int i = 1;
  for (const Pair& p : kSharmaPairs) {
    EXPECT_NEAR(ciede2000(p.a, p.b), p.deltaE, 5e-5) << "pair " << i;
    EXPECT_NEAR(ciede2000(p.b, p.a), p.deltaE, 5e-5) << "pair " << i << " swapped";
    ++i;
  }
  EXPECT_EQ(ciede2000({50, 10, -20}, {50, 10, -20}), 0.0);
}

TEST(Cielab, MatchesColourScience) {
  // colour.XYZ_to_Lab with the D65 white (0.95047, 1, 1.08883).
  Lab lab = labFromXyz(0.2, 0.15, 0.4, 0.95047, 1.0, 1.08883);
  EXPECT_NEAR(lab.L, 45.63419701, 1e-6);
  EXPECT_NEAR(lab.a, 31.73049631, 1e-6);
  EXPECT_NEAR(lab.b, -36.9738092, 1e-6);
  lab = labFromXyz(0.004, 0.005, 0.003, 0.95047, 1.0, 1.08883);  // the linear segment
  EXPECT_NEAR(lab.L, 4.51648148, 1e-6);
  EXPECT_NEAR(lab.a, -3.081937, 1e-6);
  EXPECT_NEAR(lab.b, 3.49598864, 1e-6);
  lab = labFromXyz(95.047, 100.0, 108.883, 95.047, 100.0, 108.883);  // white on an absolute scale
  EXPECT_NEAR(lab.L, 100.0, 1e-9);
  EXPECT_NEAR(lab.a, 0.0, 1e-9);
  EXPECT_NEAR(lab.b, 0.0, 1e-9);
}

FloatImage oneChannel(const std::vector<float>& v) {
  FloatImage img;
  img.width = int(v.size());
  img.height = 1;
  img.channels = {"Y"};
  img.pixels = v;
  return img;
}

TEST(ImageMetrics, ChannelErrorsAreTheirClosedForms) {
  FloatImage ref = oneChannel({10.0f, 20.0f, 0.0f, 5.0f});
  FloatImage img = oneChannel({11.0f, 18.0f, 0.1f, NAN});
  ChannelErrors m = channelErrors(img, 0, ref, 0);
  EXPECT_EQ(m.nonFinite, 1);
  // Over the three finite pixels, d = (1, −2, 0.1).
  EXPECT_NEAR(m.mse, (1.0 + 4.0 + 0.01) / 3.0, 1e-6);
  EXPECT_NEAR(m.relMse, (1.0 / 100.01 + 4.0 / 400.01 + 0.01 / 0.01) / 3.0, 1e-6);
  EXPECT_NEAR(m.smape, (1.0 / 21.01 + 2.0 / 38.01 + 0.1 / 0.11) / 3.0, 1e-6);
  EXPECT_NEAR(m.mape, (1.0 / 10.01 + 2.0 / 20.01 + 0.1 / 0.01) / 3.0, 1e-5);
}

FloatImage xyzImage(const std::vector<std::array<float, 3>>& xyz) {
  FloatImage img;
  img.width = int(xyz.size());
  img.height = 1;
  img.channels = {"R", "XYZ.X", "XYZ.Y", "XYZ.Z"};
  for (const auto& c : xyz) img.pixels.insert(img.pixels.end(), {0.0f, c[0], c[1], c[2]});
  return img;
}

TEST(ImageMetrics, ColourErrorIsTheMeanCiede2000AgainstTheWhite) {
  FloatImage ref = xyzImage({{20.0f, 15.0f, 40.0f}, {95.047f, 100.0f, 108.883f}});
  FloatImage img = xyzImage({{21.0f, 15.0f, 38.0f}, {95.047f, 100.0f, 108.883f}});
  std::optional<ColourErrors> e = colourErrors(img, ref, 100.0);
  ASSERT_TRUE(e);
  double expected = ciede2000(labFromXyz(20, 15, 40, 95.047, 100, 108.883),
                              labFromXyz(21, 15, 38, 95.047, 100, 108.883)) / 2.0;
  EXPECT_NEAR(e->meanDeltaE2000, expected, 1e-5);
  EXPECT_GT(e->meanDeltaE2000, 0.1);

  // Without a white: the reference's 99th-percentile luminance.
  e = colourErrors(img, ref);
  EXPECT_NEAR(e->whiteLuminance, 15.0, 1e-9);  // of two pixels, index 0.99·1 = 0: the lower
  EXPECT_EQ(colourErrors(ref, ref)->meanDeltaE2000, 0.0);
  EXPECT_FALSE(colourErrors(oneChannel({1.0f, 2.0f}), oneChannel({1.0f, 2.0f})));
}

}  // namespace
}  // namespace phosphor
