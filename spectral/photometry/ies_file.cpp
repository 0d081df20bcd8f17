// IES LM-63 (1986 unlabelled, 1991, 1995, 2002, 2019): a header of
// [KEYWORD] lines, TILT=, then whitespace- or comma-separated numbers that
// may wrap lines freely: 10 header values, 3 more, the vertical angles, the
// horizontal angles and the candela table, one horizontal plane at a time.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "numbered_lines.h"
#include "photometric_file.h"
#include "spectral/input_error.h"
#include "spectral/text.h"

namespace phosphor {
namespace {

constexpr double kFeetToMetres = 0.3048;
constexpr long kMaxAngles = 100000;
constexpr long kMaxValues = 10000000;

struct Token {
  std::string_view text;
  int line = 0;
};

class IesParser {
 public:
  IesParser(std::string_view text, std::string origin) : origin_(std::move(origin)), lines_(splitNumberedLines(text)) {}

  PhotometricFile parse() {
    file_.path = origin_;
    if (lines_.empty()) fail(0, "the file is empty");
    std::size_t next = readHeader();
    tokenize(next);
    readNumbers();
    return std::move(file_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& message) const { throw InputError(origin_, line, message); }

  // The edition line, keywords and TILT; returns the index of the line after TILT.
  std::size_t readHeader() {
    std::string_view first = lines_[0].text;
    std::size_t i = 0;
    bool labelled = true;
    if (first == "IESNA:LM-63-1995") file_.format = "IES LM-63-1995";
    else if (first == "IESNA:LM-63-2002") file_.format = "IES LM-63-2002";
    else if (first == "IES:LM-63-2019") file_.format = "IES LM-63-2019";
    else if (first == "IESNA91") file_.format = "IES LM-63-1991";
    else if (first.rfind("IES", 0) == 0 && first.find("LM-63") != std::string_view::npos)
      fail(1, "unknown IES edition '" + std::string(first) +
                  "' (known: IESNA:LM-63-1995, IESNA:LM-63-2002, IES:LM-63-2019, IESNA91, or none for 1986)");
    else file_.format = "IES LM-63-1986 (unlabelled)", labelled = false;
    if (labelled) i = 1;
    for (; i < lines_.size(); ++i) {
      std::string_view line = lines_[i].text;
      if (line.rfind("TILT=", 0) == 0 || line.rfind("TILT =", 0) == 0) {
        std::string_view value = trimSpaces(line.substr(line.find('=') + 1));
        if (value != "NONE")
          fail(lines_[i].number, "TILT=" + std::string(value) +
                                     " is not supported: only TILT=NONE (tilt tables for lamps that change output "
                                     "with their angle are not read)");
        return i + 1;
      }
      if (!labelled) {
        file_.keywords.emplace_back("", std::string(line));  // 1986: free text
        continue;
      }
      if (line.empty()) continue;
      if (line.front() != '[' || line.find(']') == std::string_view::npos)
        fail(lines_[i].number, "expected a [KEYWORD] line or TILT=NONE, found '" + std::string(line) + "'");
      std::size_t close = line.find(']');
      std::string key(line.substr(1, close - 1));
      std::string value(trimSpaces(line.substr(close + 1)));
      if (key.empty()) fail(lines_[i].number, "an empty keyword '[]'");
      if (key == "MORE" && !file_.keywords.empty()) file_.keywords.back().second += " " + value;
      else file_.keywords.emplace_back(key, value);
    }
    fail(lines_.back().number, "no TILT= line: the header never ends (is this an IES file?)");
  }

  void tokenize(std::size_t from) {
    for (std::size_t i = from; i < lines_.size(); ++i) {
      std::string_view t = lines_[i].text;
      std::size_t pos = 0;
      while (pos < t.size()) {
        while (pos < t.size() && (t[pos] == ' ' || t[pos] == '\t' || t[pos] == ',')) ++pos;
        std::size_t end = pos;
        while (end < t.size() && t[end] != ' ' && t[end] != '\t' && t[end] != ',') ++end;
        if (end > pos) tokens_.push_back({t.substr(pos, end - pos), lines_[i].number});
        pos = end;
      }
    }
  }

  const Token& take(const std::string& field) {
    if (next_ >= tokens_.size())
      fail(lines_.back().number, "the file ends before " + field + " (truncated?)");
    return tokens_[next_++];
  }

  double number(const std::string& field) {
    const Token& t = take(field);
    std::string why;
    std::optional<double> v = parseFiniteNumber(t.text, why);
    if (!v) fail(t.line, field + ": '" + std::string(t.text) + "' " + why);
    line_ = t.line;
    return *v;
  }

  long whole(const std::string& field, long lo, long hi) {
    double v = number(field);
    if (v != std::floor(v) || v < double(lo) || v > double(hi))
      fail(line_, field + " must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                      "], found " + formatNumber(v));
    return long(v);
  }

  void require(bool ok, const std::string& message) const {
    if (!ok) fail(line_, message);
  }

  std::vector<double> angles(const std::string& what, long count, double lo, double hi) {
    std::vector<double> out;
    for (long k = 0; k < count; ++k) {
      std::string field = what + " angle " + std::to_string(k + 1) + " of " + std::to_string(count);
      double a = number(field);
      std::string why = nextAngleError(field, a, out, lo, hi, std::string(" for type ") + photometricTypeName(type_));
      require(why.empty(), why);
      out.push_back(a);
    }
    return out;
  }

  void readNumbers() {
    long lamps = whole("number of lamps", 1, 100000);
    double lumens = number("lumens per lamp");
    require(lumens > 0.0 || lumens == -1.0, "lumens per lamp must be positive, or -1 for absolute photometry, found " +
                                                formatNumber(lumens));
    double multiplier = number("candela multiplier");
    require(multiplier > 0.0, "candela multiplier must be positive, found " + formatNumber(multiplier));
    long nv = whole("number of vertical angles", 1, kMaxAngles);
    long nh = whole("number of horizontal angles", 1, kMaxAngles);
    require(nv * nh <= kMaxValues, "the table would hold " + std::to_string(nv * nh) + " values, more than " +
                                       std::to_string(kMaxValues));
    long type = whole("photometric type", 1, 3);
    type_ = type == 1 ? PhotometricType::C : type == 2 ? PhotometricType::B : PhotometricType::A;
    long units = whole("units type (1 feet, 2 metres)", 1, 2);
    double toMetres = units == 1 ? kFeetToMetres : 1.0;
    file_.openingWidthM = number("width of the luminous opening") * toMetres;
    file_.openingLengthM = number("length of the luminous opening") * toMetres;
    file_.openingHeightM = number("height of the luminous opening") * toMetres;
    file_.ballastFactor = number("ballast factor");
    require(file_.ballastFactor > 0.0, "ballast factor must be positive, found " + formatNumber(file_.ballastFactor));
    number(file_.format == "IES LM-63-2019" ? "file generation type" : "ballast-lamp photometric factor");
    file_.inputWatts = number("input watts");
    require(file_.inputWatts >= 0.0, "input watts must not be negative, found " + formatNumber(file_.inputWatts));
    file_.lamps = int(lamps);
    file_.horizontalAnglesInFile = std::size_t(nh), file_.verticalAnglesInFile = std::size_t(nv);
    if (lumens > 0.0) file_.ratedLumens = double(lamps) * lumens;

    bool typeC = type_ == PhotometricType::C;
    std::vector<double> vertical = angles("vertical", nv, typeC ? 0.0 : -90.0, typeC ? 180.0 : 90.0);
    std::vector<double> horizontal = angles("horizontal", nh, typeC ? 0.0 : -90.0, typeC ? 360.0 : 90.0);
    PhotometricSymmetry symmetry;
    try {
      symmetry = iesSymmetry(type_, horizontal);
    } catch (const std::invalid_argument& e) {
      fail(line_, e.what());
    }
    std::vector<double> candela;
    candela.reserve(std::min(std::size_t(nv * nh), tokens_.size() - next_));  // a header's claim is not trusted
    for (long h = 0; h < nh; ++h)
      for (long v = 0; v < nv; ++v) {
        std::string field = "candela value " + std::to_string(h * nv + v + 1) + " of " + std::to_string(nh * nv) +
                            " (horizontal " + formatNumber(horizontal[std::size_t(h)]) + ", vertical " +
                            formatNumber(vertical[std::size_t(v)]) + ")";
        double c = number(field);
        require(c >= 0.0, field + " is negative (" + formatNumber(c) + ")");
        require(c * multiplier <= kMaxCandela, field + " times the candela multiplier is " +
                                                   formatNumber(c * multiplier) + " cd, above the " +
                                                   formatNumber(kMaxCandela) + " cd of any luminaire");
        candela.push_back(c * multiplier);
      }
    if (next_ < tokens_.size())
      fail(tokens_[next_].line, "trailing data '" + std::string(tokens_[next_].text) + "' after the " +
                                    std::to_string(nh * nv) + " candela values (wrong angle counts?)");
    file_.table = expandSymmetry(type_, symmetry, horizontal, std::move(vertical), candela);
  }

  std::string origin_;
  std::vector<NumberedLine> lines_;
  std::vector<Token> tokens_;
  std::size_t next_ = 0;
  int line_ = 0;  // the line of the last number read
  PhotometricType type_ = PhotometricType::C;
  PhotometricFile file_;
};

}  // namespace

PhotometricFile parseIesFile(const std::string& text, const std::string& origin) {
  return IesParser(text, origin).parse();
}

}  // namespace phosphor
