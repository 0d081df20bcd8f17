#include "sensor.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "spectrum_integral.h"

namespace phosphor {

Sensor::Sensor(std::string name, std::vector<SensorChannel> channels)
    : name_(std::move(name)), channels_(std::move(channels)) {
  if (channels_.empty()) throw std::invalid_argument("sensor '" + name_ + "' has no channels");
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    if (!(channels_[i].integral > 0.0))
      throw std::invalid_argument("sensor '" + name_ + "': channel '" + channels_[i].name +
                                  "' has no positive response");
    for (std::size_t j = 0; j < i; ++j)
      if (channels_[j].name == channels_[i].name)
        throw std::invalid_argument("sensor '" + name_ + "': channel '" + channels_[i].name +
                                    "' appears twice");
  }
  sharedGrid_ = std::all_of(channels_.begin(), channels_.end(), [&](const SensorChannel& c) {
    return std::ranges::equal(c.response.wavelengths(), channels_.front().response.wavelengths());
  });
}

int Sensor::find(const std::string& channel) const {
  for (std::size_t i = 0; i < channels_.size(); ++i)
    if (channels_[i].name == channel) return static_cast<int>(i);
  return -1;
}

double Sensor::envelope(double lambda) const {
  double s = 0.0;
  for (const SensorChannel& c : channels_)
    s += c.pdfWeight * c.response.eval(lambda) / c.integral;
  return s;
}

std::vector<double> Sensor::breakpoints() const {
  std::vector<double> x;
  for (const SensorChannel& c : channels_)
    x.insert(x.end(), c.response.wavelengths().begin(), c.response.wavelengths().end());
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
  return x;
}

double Sensor::minLambda() const {
  double lo = channels_.front().response.minLambda();
  for (const SensorChannel& c : channels_) lo = std::min(lo, c.response.minLambda());
  return lo;
}

double Sensor::maxLambda() const {
  double hi = channels_.front().response.maxLambda();
  for (const SensorChannel& c : channels_) hi = std::max(hi, c.response.maxLambda());
  return hi;
}

Sensor makeSensor(std::string name, const std::vector<std::string>& channelNames,
                  std::vector<SpectrumTable> responses) {
  if (channelNames.size() != responses.size())
    throw std::invalid_argument("sensor '" + name + "': channel names and tables differ in count");
  std::vector<SensorChannel> channels;
  for (std::size_t i = 0; i < responses.size(); ++i) {
    double integral = integrate(responses[i]);
    channels.push_back({channelNames[i], std::move(responses[i]), integral});
  }
  return Sensor(std::move(name), std::move(channels));
}

}  // namespace phosphor

namespace phosphor {

Sensor combineSensors(const std::vector<Sensor>& sensors) {
  if (sensors.empty()) throw std::invalid_argument("no sensors to combine");
  if (sensors.size() == 1) return sensors.front();
  std::vector<SensorChannel> channels;
  std::string name, units;
  for (const Sensor& s : sensors) {
    name += (name.empty() ? "" : "+") + s.name();
    units += (units.empty() ? "" : "; ") + s.name() + ": " + s.units();
    for (SensorChannel c : s.channels()) {
      if (s.size() == 1) c.name = s.name() == "V" ? "photopic" : s.name() == "V'" ? "scotopic" : s.name();
      c.scale *= s.scale();
      channels.push_back(std::move(c));
    }
  }
  Sensor combined(name, std::move(channels));
  combined.setUnits(1.0, units);
  return combined;
}

}  // namespace phosphor

namespace phosphor {

Sensor withSpectralBins(const Sensor& sensor, int bins, double lo, double hi) {
  if (bins < 1 || !(lo < hi) || !(lo > 0.0))
    throw std::invalid_argument("spectral bins need a count of at least 1 and a range 0 < lo < hi");
  std::vector<SensorChannel> channels = sensor.channels();
  for (SensorChannel& c : channels) c.scale *= sensor.scale();  // the bins carry no K_m
  double width = (hi - lo) / bins;
  for (int b = 0; b < bins; ++b) {
    double a = lo + b * width, z = lo + (b + 1) * width;
    char centre[64];
    std::snprintf(centre, sizeof centre, "%.6f", 0.5 * (a + z));
    std::string name = std::string("S0.") + centre + "nm";
    std::replace(name.begin() + 3, name.end(), '.', ',');  // the layout's decimal comma
    SensorChannel c{name, SpectrumTable({a, z}, {1.0 / width, 1.0 / width}, name), 1.0, 1.0, 1.0 / bins};
    channels.push_back(std::move(c));
  }
  Sensor out(sensor.name() + "+spectral", std::move(channels));
  out.setUnits(1.0, sensor.units() + "; S0.*: W.m^-2.sr^-1.nm^-1 (mean over the bin)");
  return out;
}

}  // namespace phosphor
