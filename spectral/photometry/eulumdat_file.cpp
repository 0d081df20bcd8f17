// EULUMDAT (LiTG, 1990): a fixed sequence of lines, one field each.
//   1 company, 2 Ityp, 3 Isym, 4 Mc, 5 Dc, 6 Ng, 7 Dg, 8-12 texts,
//   13-15 luminaire size (mm), 16-17 luminous area length and width,
//   18-21 luminous area height at C0/C90/C180/C270, 22 DFF %, 23 LORL %,
//   24 intensity conversion factor, 25 tilt, 26 number of lamp sets n,
//   then per set: lamps, lamp type, flux (lm), colour temperature, CRI,
//   watts; 10 direct ratios; Mc C-angles; Ng gamma angles; the stored
//   planes' intensities in cd/klm, Ng per plane.
// Stored planes by Isym: 0 all Mc; 1 one; 2 C0..C180; 3 C270..C360..C90
// (the indices 3Mc/4 .. Mc-1 then 0 .. Mc/4, as LiTG's Mc1/Mc2 define);
// 4 C0..C90.
#include <cmath>
#include <stdexcept>

#include "numbered_lines.h"
#include "photometric_file.h"
#include "spectral/input_error.h"
#include "spectral/text.h"

namespace phosphor {
namespace {

constexpr long kMaxAngles = 100000;

class EulumdatParser {
 public:
  EulumdatParser(std::string_view text, std::string origin)
      : origin_(std::move(origin)), lines_(splitNumberedLines(text)) {}

  PhotometricFile parse() {
    file_.path = origin_;
    file_.format = "EULUMDAT";
    if (lines_.empty()) fail(0, "the file is empty");
    text("company");
    long ityp = whole("Ityp (type indicator)", 0, 3);
    long isym = whole("Isym (symmetry indicator)", 0, 4);
    long mc = whole("Mc (number of C-planes)", 1, kMaxAngles);
    number("Dc (distance between C-planes)");
    long ng = whole("Ng (number of gamma angles)", 1, kMaxAngles);
    number("Dg (distance between gamma angles)");
    for (const char* name : {"report number", "luminaire name", "luminaire number", "file name", "date/user"}) text(name);
    file_.keywords.emplace_back("Ityp", std::to_string(ityp));
    for (const char* name : {"luminaire length/diameter (mm)", "luminaire width (mm)", "luminaire height (mm)"})
      nonNegative(name);
    file_.openingLengthM = nonNegative("luminous area length/diameter (mm)") / 1000.0;
    file_.openingWidthM = nonNegative("luminous area width (mm)") / 1000.0;
    file_.openingHeightM = nonNegative("luminous area height at C0 (mm)") / 1000.0;
    for (const char* name : {"luminous area height at C90 (mm)", "luminous area height at C180 (mm)",
                             "luminous area height at C270 (mm)", "DFF (downward flux fraction, %)",
                             "LORL (light output ratio, %)"})
      nonNegative(name);
    double factor = number("conversion factor for luminous intensities");
    require(factor > 0.0, "the conversion factor must be positive, found " + formatNumber(factor));
    number("tilt of the luminaire during measurement");
    long sets = whole("number of lamp sets", 1, 20);
    require(sets == 1, "only one lamp set is supported, found " + std::to_string(sets) +
                           " (the order of several sets' lines is read differently by different tools)");
    long lamps = whole("number of lamps", -100000, 100000);
    require(lamps != 0, "number of lamps must not be 0 (negative means absolute photometry)");
    text("lamp type");
    double flux = number("total luminous flux of the lamps (lm)");
    require(flux > 0.0, "total luminous flux of the lamps must be positive, found " + formatNumber(flux));
    text("colour temperature");
    text("colour rendering index");
    file_.inputWatts = nonNegative("wattage including ballast (W)");
    file_.lamps = int(lamps);
    file_.horizontalAnglesInFile = std::size_t(mc), file_.verticalAnglesInFile = std::size_t(ng);
    if (lamps > 0) file_.ratedLumens = flux;
    for (int k = 1; k <= 10; ++k) number("direct ratio " + std::to_string(k) + " of 10");

    std::vector<double> c = angles("C-plane", mc, 0.0, 360.0);
    require(c.front() == 0.0, "the first C-plane angle must be 0, found " + formatNumber(c.front()));
    require(c.back() < 360.0, "the last C-plane angle must be below 360 (C0 is C360), found " + formatNumber(c.back()));
    std::vector<double> gamma = angles("gamma", ng, 0.0, 180.0);

    // The stored planes, as indices into c.
    std::vector<long> stored;
    PhotometricSymmetry symmetry = PhotometricSymmetry::None;
    auto needPlane = [&](long index, double angle) {
      require(index < mc && std::abs(c[std::size_t(index)] - angle) < 1e-6,
              "Isym " + std::to_string(isym) + " needs a C-plane at " + formatNumber(angle) + " degrees (index " +
                  std::to_string(index + 1) + " of the " + std::to_string(mc) + " C-angles)");
    };
    switch (isym) {
      case 0: for (long i = 0; i < mc; ++i) stored.push_back(i); break;
      case 1: stored = {0}, symmetry = PhotometricSymmetry::Axial; break;
      case 2:
        require(mc % 2 == 0, "Isym 2 needs an even Mc, found " + std::to_string(mc));
        needPlane(mc / 2, 180.0);
        for (long i = 0; i <= mc / 2; ++i) stored.push_back(i);
        symmetry = PhotometricSymmetry::Bilateral0_180;
        break;
      case 3:
        require(mc % 4 == 0, "Isym 3 needs Mc divisible by 4, found " + std::to_string(mc));
        needPlane(3 * mc / 4, 270.0), needPlane(mc / 4, 90.0);
        for (long i = 3 * mc / 4; i < mc; ++i) stored.push_back(i);
        for (long i = 0; i <= mc / 4; ++i) stored.push_back(i);
        symmetry = PhotometricSymmetry::Bilateral90_270;
        break;
      case 4:
        require(mc % 4 == 0, "Isym 4 needs Mc divisible by 4, found " + std::to_string(mc));
        needPlane(mc / 4, 90.0);
        for (long i = 0; i <= mc / 4; ++i) stored.push_back(i);
        symmetry = PhotometricSymmetry::Quadrant;
        break;
    }
    double scale = factor * flux / 1000.0;  // cd/klm of the lamps' flux -> cd
    std::vector<double> horizontal, candela;
    for (long plane : stored) {
      horizontal.push_back(c[std::size_t(plane)]);
      for (long g = 0; g < ng; ++g) {
        std::string field = "intensity at C " + formatNumber(c[std::size_t(plane)]) + ", gamma " +
                            formatNumber(gamma[std::size_t(g)]) + " (cd/klm)";
        double v = number(field);
        require(v >= 0.0, field + " is negative (" + formatNumber(v) + ")");
        require(v * scale <= kMaxCandela, field + " is " + formatNumber(v * scale) + " cd for the lamps' flux, above the " +
                                              formatNumber(kMaxCandela) + " cd of any luminaire");
        candela.push_back(v * scale);
      }
    }
    for (; next_ < lines_.size(); ++next_)
      if (!lines_[next_].text.empty())
        fail(lines_[next_].number, "trailing data '" + std::string(lines_[next_].text) + "' after the " +
                                       std::to_string(stored.size() * std::size_t(ng)) +
                                       " intensities (wrong Mc, Ng or Isym?)");
    // Isym 3 stores 270..360 then 0..90: as angles for the mirror, 270..450
    // is the same half-circle; expandSymmetry maps each a to 180 - a.
    try {
      file_.table = expandSymmetry(PhotometricType::C, symmetry, horizontal, std::move(gamma), candela);
    } catch (const std::invalid_argument& e) {
      fail(0, e.what());
    }
    return std::move(file_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& message) const { throw InputError(origin_, line, message); }
  void require(bool ok, const std::string& message) const {
    if (!ok) fail(line_, message);
  }

  const NumberedLine& take(const std::string& field) {
    if (next_ >= lines_.size()) fail(lines_.back().number, "the file ends before " + field + " (truncated?)");
    line_ = lines_[next_].number;
    return lines_[next_++];
  }

  std::string text(const std::string& field) {
    std::string value(take(field).text);
    file_.keywords.emplace_back(field, value);
    return value;
  }

  double number(const std::string& field) {
    std::string_view t = take(field).text;
    std::string why;
    std::optional<double> v = parseFiniteNumber(t, why);
    if (!v)
      fail(line_, field + ": '" + std::string(t) + "' " + why +
                      (t.find(',') != std::string_view::npos ? " (a decimal comma? use '.')" : ""));
    return *v;
  }

  double nonNegative(const std::string& field) {
    double v = number(field);
    require(v >= 0.0, field + " must not be negative, found " + formatNumber(v));
    return v;
  }

  long whole(const std::string& field, long lo, long hi) {
    double v = number(field);
    require(v == std::floor(v) && v >= double(lo) && v <= double(hi),
            field + " must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " +
                formatNumber(v));
    return long(v);
  }

  std::vector<double> angles(const std::string& what, long count, double lo, double hi) {
    std::vector<double> out;
    for (long k = 0; k < count; ++k) {
      std::string field = what + " angle " + std::to_string(k + 1) + " of " + std::to_string(count);
      double a = number(field);
      std::string why = nextAngleError(field, a, out, lo, hi, "");
      require(why.empty(), why);
      out.push_back(a);
    }
    return out;
  }

  std::string origin_;
  std::vector<NumberedLine> lines_;
  std::size_t next_ = 0;
  int line_ = 0;
  PhotometricFile file_;
};

}  // namespace

PhotometricFile parseEulumdatFile(const std::string& text, const std::string& origin) {
  return EulumdatParser(text, origin).parse();
}

}  // namespace phosphor
