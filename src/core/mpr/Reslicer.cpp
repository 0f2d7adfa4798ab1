#include "core/mpr/Reslicer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/mpr/LineExtreme.h"
#include "core/mpr/ResliceLattice.h"

namespace cardio {

namespace {

// One volume's voxels as the sampling kernels read them.
struct Grid {
  const int16_t* voxels;
  int n[3];
  std::ptrdiff_t stride[3];  // index offset between neighbouring voxels along i, j, k
  std::ptrdiff_t step[3];    // the same, but 0 on a one-voxel axis (its cell repeats the voxel)
  double border[3];          // n - 0.5: the physical extent's far face, in voxels
  double last[3];            // n - 1: the last voxel centre
  int lastCell[3];           // the lowest voxel of the last cell, max(n - 2, 0)

  explicit Grid(const Volume& v) : voxels(v.data()) {
    const auto& d = v.dimensions();
    for (int a = 0; a < 3; ++a) {
      n[a] = d[a];
      stride[a] = a == 0 ? 1 : a == 1 ? d[0] : std::ptrdiff_t(d[0]) * d[1];
      step[a] = d[a] > 1 ? stride[a] : 0;
      border[a] = d[a] - 0.5;
      last[a] = d[a] - 1;
      lastCell[a] = std::max(d[a] - 2, 0);
    }
  }
  bool inside(const double* p) const {
    return p[0] >= -0.5 && p[1] >= -0.5 && p[2] >= -0.5 && p[0] <= border[0] && p[1] <= border[1] &&
           p[2] <= border[2];
  }
  // Lower voxel of the cell holding p (clamped to the grid) and the fraction towards the next.
  void cell(const double* p, std::ptrdiff_t& offset, double* f) const {
    offset = 0;
    for (int a = 0; a < 3; ++a) {
      const double c = std::min(std::max(p[a], 0.0), last[a]);
      const int i = std::min(static_cast<int>(c), lastCell[a]);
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
  // The voxel nearest p, which is inside: p + 0.5 >= 0, so truncation is floor.
  std::ptrdiff_t nearest(const double* p) const {
    std::ptrdiff_t o = 0;
    for (int a = 0; a < 3; ++a) o += std::min(static_cast<int>(p[a] + 0.5), n[a] - 1) * stride[a];
    return o;
  }
};

// HU at p (inside) of volume a, or of a and b blended as (1 - w) a + w b.
template <bool Linear, bool Blend>
double sampleAt(const Grid& a, const Grid& b, double w, const double* p) {
  if (!Linear) {
    const std::ptrdiff_t o = a.nearest(p);
    return Blend ? (1 - w) * a.voxels[o] + w * b.voxels[o] : double(a.voxels[o]);
  }
  std::ptrdiff_t o;
  double f[3];
  a.cell(p, o, f);
  return Blend ? (1 - w) * a.linear(o, f) + w * b.linear(o, f) : a.linear(o, f);
}

// The slab's fold: thin and MIP keep the maximum (thin has one sample), MinIP the minimum, mean
// the sum (divided by the count at the end).
template <SlabMode Mode>
struct Fold {
  static double start() {
    return Mode == SlabMode::MinIp  ? std::numeric_limits<double>::infinity()
           : Mode == SlabMode::Mean ? 0.0
                                    : -std::numeric_limits<double>::infinity();
  }
  static double add(double acc, double v) {
    return Mode == SlabMode::MinIp  ? std::min(acc, v)
           : Mode == SlabMode::Mean ? acc + v
                                    : std::max(acc, v);
  }
  static float result(double acc, int count) {
    return static_cast<float>(Mode == SlabMode::Mean ? acc / count : acc);
  }
};

struct Job {
  const Grid& a;
  const Grid& b;
  double w;
  const ResliceLattice& l;
  SliceImage& image;
  bool exactExtremes;  // MIP / MinIP: the field's extreme along the slab, not the samples'
};

// The samples of pixel (x, y) inside the volume are one run s0..s1 (the line meets the box in
// one interval, and p0 + s d rounds monotonically in s): found by solving the box's faces, then
// settled with the exact per-sample test so every sample agrees with Grid::inside.
bool insideRun(const Grid& g, const ResliceLattice& l, const double* inverseStep, const double* p0,
               int& s0, int& s1) {
  s0 = s1 = 0;
  if (l.samples == 1) return g.inside(p0);
  double lo = 0, hi = l.samples - 1;
  for (int a = 0; a < 3; ++a) {
    if (l.stepSample[a] == 0) {
      if (p0[a] < -0.5 || p0[a] > g.border[a]) return false;
      continue;
    }
    double t0 = (-0.5 - p0[a]) * inverseStep[a], t1 = (g.border[a] - p0[a]) * inverseStep[a];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  if (lo > hi + 1) return false;
  s0 = std::max(0, static_cast<int>(std::ceil(lo)) - 1);
  s1 = std::min(l.samples - 1, static_cast<int>(std::floor(hi)) + 1);
  auto at = [&](int s, double* p) {
    for (int a = 0; a < 3; ++a) p[a] = p0[a] + s * l.stepSample[a];
  };
  double p[3];
  for (; s0 <= s1; ++s0) {
    at(s0, p);
    if (g.inside(p)) break;
  }
  for (; s1 >= s0; --s1) {
    at(s1, p);
    if (g.inside(p)) break;
  }
  return s0 <= s1;
}

// The part [s0, s1] of the pixel's slab segment p0 + s stepSample, s in [0, samples - 1],
// that lies inside the volume; false when none does.
bool insideSpan(const Grid& g, const ResliceLattice& l, const double* p0, double& s0, double& s1) {
  s0 = 0;
  s1 = l.samples - 1;
  for (int a = 0; a < 3; ++a) {
    if (l.stepSample[a] == 0) {
      if (p0[a] < -0.5 || p0[a] > g.border[a]) return false;
      continue;
    }
    const double t0 = (-0.5 - p0[a]) / l.stepSample[a],
                 t1 = (g.border[a] - p0[a]) / l.stepSample[a];
    s0 = std::max(s0, std::min(t0, t1));
    s1 = std::min(s1, std::max(t0, t1));
  }
  return s0 <= s1;
}

// MIP / MinIP: the field's exact extreme along the inside part of the slab segment
// (core/mpr/LineExtreme), not the best of its samples.
template <bool Linear, bool Blend, bool Maximum>
bool slabExtreme(const Job& job, const double* p0, double& value) {
  double s0, s1;
  if (!insideSpan(job.a, job.l, p0, s0, s1)) return false;
  const Grid& a = job.a;
  const int16_t* va = a.voxels;
  const int16_t* vb = job.b.voxels;
  const double w = job.w;
  value = lineExtreme<double, Maximum, !Linear>(
      a.n, a.stride, p0, job.l.stepSample.data(), s0, s1,
      [&](std::ptrdiff_t o) { return Blend ? (1 - w) * va[o] + w * vb[o] : double(va[o]); });
  return true;
}

// Any plane: each pixel's run of samples inside, trilinear (or nearest) at each; MIP and MinIP
// the exact extreme along the slab.
template <bool Linear, bool Blend, SlabMode Mode>
void generalRows(const Job& job, int y0, int y1) {
  const ResliceLattice& l = job.l;
  double inverseStep[3];
  for (int a = 0; a < 3; ++a) inverseStep[a] = l.stepSample[a] ? 1.0 / l.stepSample[a] : 0.0;
  const bool extreme = job.exactExtremes && (Mode == SlabMode::Mip || Mode == SlabMode::MinIp);
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < job.image.width(); ++x) {
      const double p0[3] = {l.origin[0] + x * l.stepX[0] + y * l.stepY[0],
                            l.origin[1] + x * l.stepX[1] + y * l.stepY[1],
                            l.origin[2] + x * l.stepX[2] + y * l.stepY[2]};
      double value;
      if (extreme) {
        if (!slabExtreme<Linear, Blend, Mode == SlabMode::Mip>(job, p0, value)) continue;
      } else {
        int s0, s1;
        if (!insideRun(job.a, l, inverseStep, p0, s0, s1)) continue;
        double acc = Fold<Mode>::start();
        for (int s = s0; s <= s1; ++s) {
          const double p[3] = {p0[0] + s * l.stepSample[0], p0[1] + s * l.stepSample[1],
                               p0[2] + s * l.stepSample[2]};
          acc = Fold<Mode>::add(acc, sampleAt<Linear, Blend>(job.a, job.b, job.w, p));
        }
        value = Fold<Mode>::result(acc, s1 - s0 + 1);
      }
      job.image.at(x, y) = static_cast<float>(value);
      job.image.insideMask()[std::size_t(y) * job.image.width() + x] = 1;
    }
}

// Where one lattice coordinate falls on one voxel axis: inside or not, the lower voxel and the
// fraction towards the next (nearest: the voxel itself, fraction 0).
struct AxisSample {
  bool inside;
  int lower;
  double f;
};

AxisSample axisSample(double c, int n, bool linear) {
  AxisSample s{c >= -0.5 && c <= n - 0.5, 0, 0.0};
  if (!linear) {
    s.lower = std::min(std::max(static_cast<int>(std::floor(c + 0.5)), 0), n - 1);
    return s;
  }
  const double clamped = std::min(std::max(c, 0.0), double(n - 1));
  s.lower = static_cast<int>(clamped);
  if (s.lower > n - 2) s.lower = std::max(n - 2, 0);
  s.f = clamped - s.lower;
  return s;
}

// The depths (voxel coordinates along the slab's axis `az`) an aligned slab is taken at: the
// lattice's samples, or for MIP and MinIP where the field along the normal can peak: the inside
// part's two ends and every voxel plane between them (linear: the field is linear in between),
// or every voxel plane whose voxels the part meets (nearest).
std::vector<double> slabDepths(const ResliceLattice& l, int az, int n, SlabMode mode, bool linear,
                               bool exact) {
  std::vector<double> depths;
  if (!exact || (mode != SlabMode::Mip && mode != SlabMode::MinIp)) {
    for (int s = 0; s < l.samples; ++s) depths.push_back(l.origin[az] + s * l.stepSample[az]);
    return depths;
  }
  const double z0 = l.origin[az], z1 = z0 + (l.samples - 1) * l.stepSample[az];
  const double lo = std::max(std::min(z0, z1), -0.5), hi = std::min(std::max(z0, z1), n - 0.5);
  if (lo > hi) return depths;
  if (!linear) {
    const int first = std::clamp(static_cast<int>(std::floor(lo + 0.5)), 0, n - 1);
    const int last = std::clamp(static_cast<int>(std::floor(hi + 0.5)), 0, n - 1);
    for (int k = first; k <= last; ++k) depths.push_back(k);
    return depths;
  }
  depths.push_back(lo);
  for (int k = std::max(0, static_cast<int>(std::floor(lo)) + 1); k < hi && k <= n - 1; ++k)
    depths.push_back(k);
  depths.push_back(hi);
  return depths;
}

// A plane whose rows, columns and slab samples each run along one voxel axis (axis-aligned, any
// spacing): the interpolation separates. Per row and slab sample the voxel line along the
// columns' axis is interpolated once across the other two axes, then each pixel interpolates
// along that line: a few operations per pixel instead of eight voxels.
template <bool Linear, bool Blend, SlabMode Mode>
void alignedRows(const Job& job, const int axes[3], int y0, int y1) {
  const ResliceLattice& l = job.l;
  const Grid& g = job.a;
  const int width = job.image.width();
  const int ax = axes[0], ay = axes[1], az = axes[2];
  const std::ptrdiff_t* stride = g.stride;
  std::vector<AxisSample> columns(width);
  int first = g.n[ax], last = -1;
  for (int x = 0; x < width; ++x) {
    columns[x] = axisSample(l.origin[ax] + x * l.stepX[ax], g.n[ax], Linear);
    if (!columns[x].inside) continue;
    first = std::min(first, columns[x].lower);
    last = std::max(last, std::min(columns[x].lower + 1, g.n[ax] - 1));
  }
  if (last < first) return;
  std::vector<double> line(g.n[ax] + 1), acc(width);
  const std::vector<double> depths = slabDepths(l, az, g.n[az], Mode, Linear, job.exactExtremes);
  for (int y = y0; y < y1; ++y) {
    const AxisSample row = axisSample(l.origin[ay] + y * l.stepY[ay], g.n[ay], Linear);
    if (!row.inside) continue;
    std::fill(acc.begin(), acc.end(), Fold<Mode>::start());
    int count = 0;
    for (double z : depths) {
      const AxisSample depth = axisSample(z, g.n[az], Linear);
      if (!depth.inside) continue;
      ++count;
      const std::ptrdiff_t base = row.lower * stride[ay] + depth.lower * stride[az];
      const std::ptrdiff_t dy = g.step[ay], dz = g.step[az];
      for (int i = first; i <= last; ++i) {
        const std::ptrdiff_t o = base + i * stride[ax];
        auto across = [&](const int16_t* v) {
          if (!Linear) return double(v[o]);
          const double c0 = v[o] + row.f * (v[o + dy] - v[o]);
          const double c1 = v[o + dz] + row.f * (v[o + dz + dy] - v[o + dz]);
          return c0 + depth.f * (c1 - c0);
        };
        line[i] = Blend ? (1 - job.w) * across(g.voxels) + job.w * across(job.b.voxels)
                        : across(g.voxels);
      }
      const int next = g.step[ax] ? 1 : 0;
      for (int x = 0; x < width; ++x) {
        const AxisSample& c = columns[x];
        if (!c.inside) continue;
        const double v =
            Linear ? line[c.lower] + c.f * (line[c.lower + next] - line[c.lower]) : line[c.lower];
        acc[x] = Fold<Mode>::add(acc[x], v);
      }
    }
    if (!count) continue;
    for (int x = 0; x < width; ++x) {
      if (!columns[x].inside) continue;
      job.image.at(x, y) = Fold<Mode>::result(acc[x], count);
      job.image.insideMask()[std::size_t(y) * width + x] = 1;
    }
  }
}

// The voxel axes the columns, rows and slab samples run along, when each runs along one.
bool alignedAxes(const ResliceLattice& l, int axes[3]) {
  auto single = [](const Vec3& v) {
    int axis = -1;
    for (int a = 0; a < 3; ++a)
      if (v[a] != 0) {
        if (axis >= 0) return -2;
        axis = a;
      }
    return axis;
  };
  axes[0] = single(l.stepX);
  axes[1] = single(l.stepY);
  if (axes[0] < 0 || axes[1] < 0 || axes[0] == axes[1]) return false;
  axes[2] = 3 - axes[0] - axes[1];
  return l.samples == 1 || single(l.stepSample) == axes[2];
}

template <bool Linear, bool Blend, SlabMode Mode>
void rows(const Job& job, bool aligned, const int axes[3], int y0, int y1) {
  if (aligned)
    alignedRows<Linear, Blend, Mode>(job, axes, y0, y1);
  else
    generalRows<Linear, Blend, Mode>(job, y0, y1);
}

template <bool Linear, bool Blend>
void rowsFor(SlabMode mode, const Job& job, bool aligned, const int axes[3], int y0, int y1) {
  switch (mode) {
    case SlabMode::Thin:
      return rows<Linear, Blend, SlabMode::Thin>(job, aligned, axes, y0, y1);
    case SlabMode::Mip:
      return rows<Linear, Blend, SlabMode::Mip>(job, aligned, axes, y0, y1);
    case SlabMode::MinIp:
      return rows<Linear, Blend, SlabMode::MinIp>(job, aligned, axes, y0, y1);
    case SlabMode::Mean:
      return rows<Linear, Blend, SlabMode::Mean>(job, aligned, axes, y0, y1);
  }
}

void resliceRows(const Job& job, const Reslicer::Options& o, int y0, int y1) {
  int axes[3];
  const bool aligned = alignedAxes(job.l, axes);
  const bool linear = o.interpolation == ResliceInterpolation::Linear, blend = job.w != 0;
  if (linear && blend) rowsFor<true, true>(o.mode, job, aligned, axes, y0, y1);
  if (linear && !blend) rowsFor<true, false>(o.mode, job, aligned, axes, y0, y1);
  if (!linear && blend) rowsFor<false, true>(o.mode, job, aligned, axes, y0, y1);
  if (!linear && !blend) rowsFor<false, false>(o.mode, job, aligned, axes, y0, y1);
}

SliceImage run(const Reslicer::Options& o, const Volume& a, const Volume& b, double w,
               const ReslicePlane& plane) {
  if (a.voxelCount() == 0) throw std::invalid_argument("reslice: the volume is empty");
  const ResliceLattice lattice = ResliceLattice::build(a.geometry(), plane, o.slabMm, o.mode);
  const Grid ga(a), gb(b);
  SliceImage image(plane.width(), plane.height(), o.padding);
  const Job job{ga, gb, w, lattice, image, !o.sampledExtremes};
  const int threads =
      std::clamp(o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency()),
                 1, plane.height());
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t)
    workers.emplace_back(resliceRows, std::cref(job), std::cref(o), plane.height() * t / threads,
                         plane.height() * (t + 1) / threads);
  resliceRows(job, o, 0, plane.height() / threads);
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
  if (br.first == br.second) return reslice(series.phase(br.first).volume, plane);  // one phase
  return reslice(series.phase(br.first).volume, series.phase(br.second).volume, br.weight, plane);
}

}  // namespace cardio
