#pragma once
// Small 4D series for the DICOM tests: the analytic phantom (32^3, 4 phases) as generated, or
// moved onto an oblique, anisotropic, off-centre grid so that every direction-matrix element
// and origin component is exercised.
#include <cmath>
#include <cstring>

#include "core/phantom/HeartPhantom.h"
#include "core/PhaseSeries.h"

namespace cardio {

inline PhaseSeries phantomSeries(int phases = 4) {
  return HeartPhantom(PhantomOptions::parse("size=32,phases=" + std::to_string(phases))).generate();
}

// Rotation by `degrees` about the unit axis (1, 2, 2) / 3 (Rodrigues).
inline Mat3 obliqueDirection(double degrees) {
  const double a = degrees * 3.14159265358979323846 / 180.0, c = std::cos(a), s = std::sin(a);
  const double u[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3};
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) m[r][k] = (r == k ? c : 0.0) + (1 - c) * u[r] * u[k];
  m[0][1] -= s * u[2];
  m[0][2] += s * u[1];
  m[1][0] += s * u[2];
  m[1][2] -= s * u[0];
  m[2][0] -= s * u[1];
  m[2][1] += s * u[0];
  return m;
}

inline PhaseSeries obliqueSeries(int phases = 4) {
  const PhaseSeries source = phantomSeries(phases);
  VolumeGeometry g = source.geometry();
  g.spacing = {0.7, 0.8, 1.25};
  g.origin = {-101.3, 37.25, 512.125};
  g.direction = obliqueDirection(25.0);
  PhaseSeries out(source.rrIntervalMs());
  for (std::size_t k = 0; k < source.size(); ++k) {
    Volume v(g);
    std::memcpy(v.data(), source.phase(k).volume.data(), v.voxelCount() * sizeof(int16_t));
    out.add(std::move(v), source.phase(k).rrPercent);
  }
  return out;
}

}  // namespace cardio
