#pragma once
// A 1D distribution whose density is quadratic on each interval between
// breakpoints, sampled by exact inversion of its (piecewise-cubic) CDF.
//
// Quadratic covers what wavelength sampling needs exactly: one table is
// piecewise linear, the product of two tables (a lamp times a sensor
// response) is piecewise quadratic on the union of their breakpoints, and so
// is any sum of such products. Nothing is resampled: a line 0.05 nm wide is
// represented by its own breakpoints, wherever it sits.

#include <array>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "spectrum_table.h"

namespace phosphor {

class PiecewiseQuadraticDistribution {
 public:
  // f must be a non-negative function that is exactly quadratic (or linear)
  // on each open interval between consecutive breakpoints. It is evaluated at
  // three interior points per interval only, so values exactly at a
  // breakpoint (where a table's support may end) never matter.
  // Throws std::invalid_argument if fewer than two breakpoints, if they do
  // not increase, or if f has no positive mass.
  PiecewiseQuadraticDistribution(std::vector<double> breakpoints,
                                 const std::function<double(double)>& f);

  // Normalised density of one table, or of the product of two.
  static PiecewiseQuadraticDistribution fromTable(const SpectrumTable& a);
  static PiecewiseQuadraticDistribution fromProduct(const SpectrumTable& a, const SpectrumTable& b);

  // Inverse CDF; u in [0, 1). Always returns a point of positive density.
  double sample(double u) const;
  double pdf(double x) const;
  // sample(u) and pdf() there, bit for bit, reusing the sampled segment
  // instead of searching for it again.
  struct Sample {
    double x, pdf;
  };
  Sample sampleWithPdf(double u) const;
  // The same for N values at once (N = 1 or the path's lanes, PHOSPHOR_LANES),
  // each out[j] bit for bit sampleWithPdf(u[j]).
  // Four lanes take AVX2 vectors where the processor has it; with baseline
  // they take the code for processors without it (each lane's search, the
  // cubics solved in SSE2 pairs) even there, so that tests see both.
  template <std::size_t N>
  void sampleWithPdf(const std::array<double, N>& u, std::array<Sample, N>& out, bool baseline = false) const {
    sampleIn<N>(u.data(), out.data(), baseline);
  }
  double cdf(double x) const;
  double minValue() const { return x_.front(); }
  double maxValue() const { return x_.back(); }
  // ∫ f over the domain before normalisation.
  double integral() const { return integral_; }

 private:
  // Density on interval i, local coordinate t = (x - x_i)/h_i in [0, 1]:
  // f = c0 + c1 t + c2 t², normalised by integral_.
  // The CDF's coefficients c1 / 2 and c2 / 3 and the width h are kept as
  // well: the inversion evaluates the CDF two or three times per sample, and
  // the division by 3 was on its critical path. They are the same doubles
  // the expression would compute, so every result is unchanged.
  struct Segment {
    double c0, c1, c2;
    double halfC1 = 0.0, thirdC2 = 0.0, h = 0.0;
  };
  std::size_t segmentIndex(double x) const;
  double segmentCdf(std::size_t i, double t) const;  // unnormalised, from x_i
  double density(std::size_t i, double x) const;     // pdf(x) for x in segment i
  // The segment sample(u) inverts in, and the point in it with its pdf.
  std::size_t sampledSegment(double u) const;
  double targetMass(double u) const;  // the unnormalised CDF value u asks for
  template <std::size_t N>
  void sampleIn(const double* u, Sample* out, bool baseline) const;  // N values' segments, inverted in lockstep
  // Four values in AVX2 vectors, from the segment search to the pdf
  // (piecewise_quadratic_four_lanes.cpp); a lane the vector code does not
  // cover is handed to sampleIn<1>. Taken where fourLanesAvx2_.
  void sampleFourAvx2(const double* u, Sample* out) const;
  static const bool fourLanesAvx2_;
  Sample pointIn(std::size_t i, double t) const;      // the point at t in segment i, with its pdf

  // guide_[k] is the segment search's answer for u = k / guide size (and the
  // last entry for u = 1): the answer for any u lies between the entries
  // around it, so a search there finds exactly what one over all of cdf_
  // would, in a few steps however many breakpoints a line lamp has.
  void buildGuide();
  std::size_t upperBoundIndex(double target, std::size_t lo, std::size_t hi) const;

  std::vector<double> x_;
  std::vector<Segment> segment_;
  std::vector<double> cdf_;  // unnormalised cumulative integral at each breakpoint
  double integral_ = 0.0;
  std::vector<std::size_t> guide_;
};

}  // namespace phosphor
