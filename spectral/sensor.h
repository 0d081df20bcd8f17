#pragma once
// A sensor: a set of named response channels s_c(λ) (DESIGN.md §1). The CIE
// observers are sensors with channels X, Y, Z; V(λ), the α-opic action
// spectra and camera sensitivities are sensors too, so every output channel
// is measured by the same machinery.

#include <string>
#include <vector>

#include "spectrum_table.h"

namespace phosphor {

struct SensorChannel {
  std::string name;
  SpectrumTable response;
  double integral = 0.0;  // ∫ s_c dλ, exact
  double scale = 1.0;     // this channel's unit factor, times Sensor::scale()
  double pdfWeight = 1.0; // its weight in the envelope S(λ); all spectral bins together weigh 1
};

class Sensor {
 public:
  Sensor() = default;  // empty; only as a placeholder before assignment
  // Throws std::invalid_argument for no channels, duplicate names or a
  // channel with no positive response.
  Sensor(std::string name, std::vector<SensorChannel> channels);

  const std::string& name() const { return name_; }
  const std::vector<SensorChannel>& channels() const { return channels_; }
  std::size_t size() const { return channels_.size(); }
  // Index of the named channel, or -1.
  int find(const std::string& channel) const;
  // Every channel's response is sampled at the same wavelengths, so one
  // SpectrumTable::locate serves them all.
  bool sharedGrid() const { return sharedGrid_; }

  // S(λ) = Σ_c w_c s_c(λ) / ∫ s_c: the envelope the wavelength pdf follows
  // (DESIGN.md §2), w_c = 1 for every channel but spectral bins, which share
  // one unit of weight so that they cover their range without drowning the
  // colour channels. Piecewise linear on breakpoints().
  double envelope(double lambda) const;
  // Sorted union of every channel's wavelengths.
  std::vector<double> breakpoints() const;
  double minLambda() const;
  double maxLambda() const;

  // What a channel value means: output = scale() · ∫ s_c(λ) L(λ) dλ. The
  // photometric observers carry K_m (683.002 lm/W; 1700.06 lm/W for the
  // scotopic V′) so that Y is luminance in cd/m²; other sensors carry 1 and
  // give response-weighted radiance in W·m⁻²·sr⁻¹.
  double scale() const { return scale_; }
  const std::string& units() const { return units_; }
  void setUnits(double scale, std::string units) {
    scale_ = scale;
    units_ = std::move(units);
  }

 private:
  std::string name_;
  std::vector<SensorChannel> channels_;
  bool sharedGrid_ = false;
  double scale_ = 1.0;
  std::string units_ = "W.m^-2.sr^-1 (response-weighted radiance)";
};

// One sensor measuring every channel of several: the first (normally a CIE
// observer, whose X, Y, Z feed the RGB output) and the extra ones (the
// α-opic set, V(λ), V′(λ), a camera), each channel keeping its sensor's
// unit factor. A one-channel sensor's channel is named after it ("V" is
// "photopic", "V'" is "scotopic"). The envelope, and so the cmis pdf, covers
// all of them. Throws std::invalid_argument when two channels share a name.
Sensor combineSensors(const std::vector<Sensor>& sensors);

// Adds `bins` channels that measure the mean spectral radiance over equal
// bins of [lo, hi] nm (a box response 1/Δ on each: the bin's density, in
// W·m⁻²·sr⁻¹·nm⁻¹), named in the spectral EXR layout of Fichet, Pacanowski
// and Wilkie (JCGT 10(3), 2021): "S0.<centre>nm" with a decimal comma, for
// example "S0.550,000000nm". Together they weigh as one channel in the
// envelope, so the cmis pdf samples every bin. Throws std::invalid_argument for
// bins < 1 or lo ≥ hi.
Sensor withSpectralBins(const Sensor& sensor, int bins, double lo, double hi);

// Builds channels from tables, computing each integral; channel names are
// given in the same order as the tables.
Sensor makeSensor(std::string name, const std::vector<std::string>& channelNames,
                  std::vector<SpectrumTable> responses);

}  // namespace phosphor
