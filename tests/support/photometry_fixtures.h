#pragma once
// Photometric files written by the tests from a formula, so each test
// knows the distribution exactly.

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace phosphor::testing_support {

inline std::vector<double> angleRange(double from, double to, double step) {
  std::vector<double> out;
  for (int k = 0; from + k * step <= to + 1e-9; ++k) out.push_back(from + k * step);
  return out;
}

inline std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

inline std::string numbers(const std::vector<double>& values) {
  std::string out;
  char buffer[40];
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%.17g", values[i]);
    out += buffer;
    out += (i + 1) % 10 == 0 || i + 1 == values.size() ? "\n" : " ";
  }
  return out;
}

struct IesSpec {
  std::string editionLine = "IESNA:LM-63-2002";
  std::string keywords = "[TEST] phosphor unit test\n[MANUFAC] none\n";
  int type = 1;  // 1 C, 2 B, 3 A
  double lumensPerLamp = 1000.0;
  double multiplier = 1.0;
  std::vector<double> vertical, horizontal;
  std::function<double(double h, double v)> candela;
};

// An IES file: candela(h, v) at every angle pair, one horizontal plane at a time.
inline std::string iesText(const IesSpec& s) {
  std::vector<double> values;
  for (double h : s.horizontal)
    for (double v : s.vertical) values.push_back(s.candela(h, v));
  std::string out = s.editionLine.empty() ? "" : s.editionLine + "\n";
  out += s.keywords + "TILT=NONE\n";
  out += "1 " + number(s.lumensPerLamp) + " " + number(s.multiplier) + " " + std::to_string(s.vertical.size()) +
         " " + std::to_string(s.horizontal.size()) + " " + std::to_string(s.type) + " 2 0.1 0.2 0.05\n";
  out += "1.0 1.0 12.5\n";
  out += numbers(s.vertical) + numbers(s.horizontal) + numbers(values);
  return out;
}

struct LdtSpec {
  int isym = 0;
  int mc = 24;            // C-planes over the full circle
  double dg = 5.0;        // gamma step, 0..180
  double lampFlux = 2000.0;
  double factor = 1.0;
  int lamps = 1;
  std::function<double(double c, double g)> cdPerKlm;
};

// An EULUMDAT file storing the planes its Isym stores.
inline std::string ldtText(const LdtSpec& s) {
  double dc = 360.0 / s.mc;
  std::vector<double> c = angleRange(0.0, 360.0 - dc, dc), g = angleRange(0.0, 180.0, s.dg);
  std::vector<int> planes;
  switch (s.isym) {
    case 0: for (int i = 0; i < s.mc; ++i) planes.push_back(i); break;
    case 1: planes = {0}; break;
    case 2: for (int i = 0; i <= s.mc / 2; ++i) planes.push_back(i); break;
    case 3:
      for (int i = 3 * s.mc / 4; i < s.mc; ++i) planes.push_back(i);
      for (int i = 0; i <= s.mc / 4; ++i) planes.push_back(i);
      break;
    case 4: for (int i = 0; i <= s.mc / 4; ++i) planes.push_back(i); break;
  }
  auto line = [](double v) { return numbers({v}); };
  std::string out = "Phosphor tests\n1\n" + std::to_string(s.isym) + "\n" + std::to_string(s.mc) + "\n" + line(dc) +
                    std::to_string(g.size()) + "\n" + line(s.dg) +
                    "report\nformula luminaire\nPT-1\ntest.ldt\n2026-12-16 tests\n";
  for (double v : {600.0, 600.0, 80.0, 500.0, 500.0, 0.0, 0.0, 0.0, 0.0, 90.0, 85.0}) out += line(v);
  out += line(s.factor) + "0\n1\n" + std::to_string(s.lamps) + "\nLED\n" + line(s.lampFlux) + "3000\n80\n" +
         "21\n";
  for (int k = 0; k < 10; ++k) out += "0.5\n";
  for (double v : c) out += line(v);
  for (double v : g) out += line(v);
  for (int p : planes)
    for (double v : g) out += line(s.cdPerKlm(c[std::size_t(p)], v));
  return out;
}

}  // namespace phosphor::testing_support
