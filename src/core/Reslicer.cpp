#include "core/Reslicer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/ResliceLattice.h"

namespace cardio {

namespace {

// One volume's voxels as the sampling kernels read them.
struct Grid {
  const int16_t* voxels;
  int n[3];
  std::ptrdiff_t step[3];  // index offset to the next voxel along i, j, k (0 on a 1-voxel axis)
  double border[3];        // n - 0.5: the physical extent's far face, in voxels

  explicit Grid(const Volume& v) : voxels(v.data()) {
    const auto& d = v.dimensions();
    const std::ptrdiff_t stride[3] = {1, d[0], std::ptrdiff_t(d[0]) * d[1]};
    for (int a = 0; a < 3; ++a) {
      n[a] = d[a];
      step[a] = d[a] > 1 ? stride[a] : 0;
      border[a] = d[a] - 0.5;
    }
  }
  bool inside(const double* p) const {
    return p[0] >= -0.5 && p[1] >= -0.5 && p[2] >= -0.5 && p[0] <= border[0] && p[1] <= border[1] &&
           p[2] <= border[2];
  }
  // Lower voxel of the cell holding p (clamped to the grid) and the fraction towards the next.
  void cell(const double* p, std::ptrdiff_t& offset, double* f) const {
    offset = 0;
    const std::ptrdiff_t stride[3] = {1, n[0], std::ptrdiff_t(n[0]) * n[1]};
    for (int a = 0; a < 3; ++a) {
      const double c = std::min(std::max(p[a], 0.0), double(n[a] - 1));
      int i = static_cast<int>(c);
      if (i > n[a] - 2) i = std::max(n[a] - 2, 0);
      f[a] = c - i;
      offset += i * stride[a];
    }
  }
  double linear(std::ptrdiff_t o, const double* f) const {
    const int16_t* v = voxels + o;
    const std::ptrdiff_t x = step[0], y = step[1], z = step[2];
    const double c00 = v[0] + f[0] * (v[x] - v[0]);
    const double c10 = v[y] + f[0] * (v[y + x] - v[y]);
    const double c01 = v[z] + f[0] * (v[z + x] - v[z]);
    const double c11 = v[z + y] + f[0] * (v[z + y + x] - v[z + y]);
    const double c0 = c00 + f[1] * (c10 - c00), c1 = c01 + f[1] * (c11 - c01);
    return c0 + f[2] * (c1 - c0);
  }
  std::ptrdiff_t nearest(const double* p) const {
    const std::ptrdiff_t stride[3] = {1, n[0], std::ptrdiff_t(n[0]) * n[1]};
    std::ptrdiff_t o = 0;
    for (int a = 0; a < 3; ++a)
      o += std::min(std::max(static_cast<int>(std::floor(p[a] + 0.5)), 0), n[a] - 1) * stride[a];
    return o;
  }
};

// HU at p of one volume, or of two blended ((1 - w) a + w b); p is inside.
struct Sampler {
  Grid a, b;
  double w;  // 0: a alone
  bool linear;

  double operator()(const double* p) const {
    if (!linear) {
      const std::ptrdiff_t o = a.nearest(p);
      return w == 0 ? a.voxels[o] : (1 - w) * a.voxels[o] + w * b.voxels[o];
    }
    std::ptrdiff_t o;
    double f[3];
    a.cell(p, o, f);
    return w == 0 ? a.linear(o, f) : (1 - w) * a.linear(o, f) + w * b.linear(o, f);
  }
};

// One pixel: the slab's samples folded by the mode; false when none is inside.
bool pixelValue(const Sampler& sample, const ResliceLattice& l, SlabMode mode, const double* p0,
                float& out) {
  double p[3] = {p0[0], p0[1], p0[2]};
  double acc = mode == SlabMode::MinIp  ? std::numeric_limits<double>::infinity()
               : mode == SlabMode::Mean ? 0.0
                                        : -std::numeric_limits<double>::infinity();
  int count = 0;
  for (int s = 0; s < l.samples; ++s) {
    if (s) {
      p[0] = p0[0] + s * l.stepSample[0];
      p[1] = p0[1] + s * l.stepSample[1];
      p[2] = p0[2] + s * l.stepSample[2];
    }
    if (!sample.a.inside(p)) continue;
    const double v = sample(p);
    if (mode == SlabMode::MinIp)
      acc = std::min(acc, v);
    else if (mode == SlabMode::Mean)
      acc += v;
    else
      acc = std::max(acc, v);
    ++count;
  }
  if (!count) return false;
  out = static_cast<float>(mode == SlabMode::Mean ? acc / count : acc);
  return true;
}

void resliceRows(const Sampler& sample, const ResliceLattice& l, SlabMode mode, int y0, int y1,
                 SliceImage& image) {
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < image.width(); ++x) {
      const double p[3] = {l.origin[0] + x * l.stepX[0] + y * l.stepY[0],
                           l.origin[1] + x * l.stepX[1] + y * l.stepY[1],
                           l.origin[2] + x * l.stepX[2] + y * l.stepY[2]};
      float v;
      if (pixelValue(sample, l, mode, p, v)) {
        image.at(x, y) = v;
        image.insideMask()[std::size_t(y) * image.width() + x] = 1;
      }
    }
}

SliceImage run(const Reslicer::Options& o, const Volume& a, const Volume& b, double w,
               const ReslicePlane& plane) {
  if (a.voxelCount() == 0) throw std::invalid_argument("reslice: the volume is empty");
  const ResliceLattice lattice = ResliceLattice::build(a.geometry(), plane, o.slabMm, o.mode);
  const Sampler sample{Grid(a), Grid(b), w, o.interpolation == ResliceInterpolation::Linear};
  SliceImage image(plane.width(), plane.height(), o.padding);
  const int threads =
      std::clamp(o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency()),
                 1, plane.height());
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t)
    workers.emplace_back(resliceRows, std::cref(sample), std::cref(lattice), o.mode,
                         plane.height() * t / threads, plane.height() * (t + 1) / threads,
                         std::ref(image));
  resliceRows(sample, lattice, o.mode, 0, plane.height() / threads, image);
  for (auto& worker : workers) worker.join();
  return image;
}

}  // namespace

SliceImage Reslicer::reslice(const Volume& volume, const ReslicePlane& plane) const {
  return run(options_, volume, volume, 0.0, plane);
}

SliceImage Reslicer::reslice(const Volume& a, const Volume& b, double w,
                             const ReslicePlane& plane) const {
  if (!a.geometry().sameAs(b.geometry()))
    throw std::invalid_argument("reslice: the two phases' geometries differ");
  if (!(w >= 0.0 && w <= 1.0))
    throw std::invalid_argument("reslice: blend weight " + std::to_string(w) +
                                " is outside [0, 1]");
  return run(options_, a, b, w, plane);
}

SliceImage Reslicer::reslice(const PhaseSeries& series, double fraction,
                             const ReslicePlane& plane) const {
  const PhaseSeries::Bracket br = series.bracket(fraction);
  return reslice(series.phase(br.first).volume, series.phase(br.second).volume, br.weight, plane);
}

}  // namespace cardio
