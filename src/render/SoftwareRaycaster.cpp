#include "render/SoftwareRaycaster.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "core/mpr/LineExtreme.h"

namespace cardio {

namespace {

constexpr int kTile = 16;  // pixels per tile side: tiles are the unit of work of one thread

// RENDERING.md's jitter: interleaved gradient noise, in float like the GLSL of HWRC.
float jitterOffset(int px, int py) {
  auto fract = [](float x) { return x - std::floor(x); };
  return fract(52.9829189f *
               fract(0.06711056f * static_cast<float>(px) + 0.00583715f * static_cast<float>(py)));
}

// The multiresolution rule on one piece of a ray: where it is in the VOI, in mm from its entry.
struct MultiresRay {
  const VoiStepPolicy* policy;
  RayInterval span;

  bool inVoi(double s) const { return VoiStepPolicy::inside(span, s); }
};

// Everything one ray needs, in the working precision, set up once per image.
template <typename Real>
struct RayKernel {
  const int16_t* voxels;
  int dims[3];               // voxels per axis
  Real last[3];              // n - 1: the box in index space
  int maxLow[3];             // largest lower corner of a trilinear cell
  std::ptrdiff_t stride[3];  // voxel strides
  std::ptrdiff_t next[3];    // stride to the upper corner (0 on a one-voxel axis)
  const float* tau;          // table extinction, size x size (row = back)
  const float* colour;       // table mean colour, 3 per texel
  int size;
  Real huMin, huScale, tableLast;
  Real invisibleBelow;        // segments with both table coordinates below this are invisible
  const std::uint8_t* empty;  // null when not skipping
  int blocks[3];

  struct TableCoord {
    Real x;
    int lo;
    Real w;
  };

  // Trilinear in index space, clamped to the grid like Volume::sample.
  Real sample(const Real* p) const {
    std::ptrdiff_t base = 0;
    Real f[3];
    for (int a = 0; a < 3; ++a) {
      const Real x = std::clamp(p[a], Real(0), last[a]);
      const int lo = std::min(static_cast<int>(x), maxLow[a]);
      f[a] = x - lo;
      base += lo * stride[a];
    }
    const int16_t* v = voxels + base;
    const std::ptrdiff_t dx = next[0], dy = next[1], dz = next[2];
    const Real c00 = v[0] + f[0] * (Real(v[dx]) - v[0]);
    const Real c10 = v[dy] + f[0] * (Real(v[dy + dx]) - v[dy]);
    const Real c01 = v[dz] + f[0] * (Real(v[dz + dx]) - v[dz]);
    const Real c11 = v[dz + dy] + f[0] * (Real(v[dz + dy + dx]) - v[dz + dy]);
    const Real c0 = c00 + f[1] * (c10 - c00);
    const Real c1 = c01 + f[1] * (c11 - c01);
    return c0 + f[2] * (c1 - c0);
  }

  // Same texel addressing as PreIntegrationTable::segment.
  TableCoord coord(Real hu) const {
    const Real x = std::clamp((hu - huMin) * huScale, Real(0), tableLast);
    const int lo = std::min(static_cast<int>(x), size - 2);
    return {x, lo, x - lo};
  }

  bool emptyAt(const Real* p) const {
    std::size_t b[3];
    for (int a = 0; a < 3; ++a)
      b[a] = std::min(static_cast<int>(std::max(p[a], Real(0)) * Real(0.125)), blocks[a] - 1);
    return empty[(b[2] * blocks[1] + b[1]) * blocks[0] + b[0]];
  }

  // Ray distance from p to where it leaves p's block.
  Real blockExit(const Real* p, const Real* invDir) const {
    Real s = std::numeric_limits<Real>::infinity();
    for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(invDir[a])) continue;
      const int b =
          std::min(static_cast<int>(std::max(p[a], Real(0)) * Real(0.125)), blocks[a] - 1);
      const Real face = Real(8) * (invDir[a] > 0 ? b + 1 : b);
      s = std::min(s, (face - p[a]) * invDir[a]);
    }
    return s;
  }

  // Front-to-back compositing of pre-integrated segments (eq. 7-8) behind the C and A that
  // `acc` holds; returns them there. With `multires` the step from each point is section 3.4's.
  void composite(const Real* entry, const Real* dir, const Real* invDir, Real length, Real step,
                 Real jitter, Real threshold, const MultiresRay* multires, Real acc[4]) const {
    auto pointAt = [&](long i) { return i == 0 ? Real(0) : (Real(i - 1) + jitter) * step; };
    auto place = [&](Real s, Real* p) {
      for (int a = 0; a < 3; ++a) p[a] = entry[a] + dir[a] * s;
    };
    // The block the ray is in and where it leaves it (a DDA over the block grid), so that points
    // are classified by one comparison until the ray crosses into the next block.
    Real blockEnd = -1;
    bool blockEmpty = false;
    auto classify = [&](Real s, const Real* p) {
      if (!empty) return false;
      if (!(s < blockEnd)) {
        blockEmpty = emptyAt(p);
        blockEnd = s + blockExit(p, invDir);
      }
      return blockEmpty;
    };
    Real r = acc[0], g = acc[1], b = acc[2], A = acc[3];
    long i = 0;
    Real sFront = 0, front[3] = {entry[0], entry[1], entry[2]};
    TableCoord cFront{0, 0, 0};
    bool haveFront = false;
    bool emptyFront = classify(0, front);
    for (;;) {
      if (emptyFront) {
        // Leap to the last point inside this empty block: the segments up to it are invisible.
        if (!(blockEnd < length)) break;
        const long m = static_cast<long>(std::ceil(blockEnd / step - jitter));
        if (m > i) {
          i = m;
          sFront = pointAt(m);
          place(sFront, front);
          haveFront = false;
        }
      }
      long iBack = i + 1;
      Real lengthFactor = 1;
      if (multires) {
        const Real sAhead = std::min(pointAt(i + multires->policy->n()), length);
        const int points =
            multires->policy->advance(multires->inVoi(sFront), multires->inVoi(sAhead));
        iBack = i + points;
        lengthFactor = Real(multires->policy->lengthFactor(points));
      }
      Real sBack = pointAt(iBack);
      const bool lastPoint = !(sBack < length);
      if (lastPoint) sBack = length;
      Real back[3];
      place(sBack, back);
      const bool emptyBack = classify(sBack, back);
      if (emptyFront && emptyBack) {
        haveFront = false;
      } else if (sBack > sFront) {
        if (!haveFront) cFront = coord(sample(front));
        const TableCoord cBack = coord(sample(back));
        if (cFront.x >= invisibleBelow || cBack.x >= invisibleBelow) {
          const std::size_t t00 = static_cast<std::size_t>(cBack.lo) * size + cFront.lo;
          const std::size_t t10 = t00 + size;
          const Real wf = cFront.w, wb = cBack.w;
          auto bilinear = [&](const float* t, int n, int ch) {
            const Real lo = t[n * t00 + ch] + wf * (Real(t[n * (t00 + 1) + ch]) - t[n * t00 + ch]);
            const Real hi = t[n * t10 + ch] + wf * (Real(t[n * (t10 + 1) + ch]) - t[n * t10 + ch]);
            return lo + wb * (hi - lo);
          };
          const Real extinction = bilinear(tau, 1, 0);
          if (extinction > 0) {
            const Real alpha = -std::expm1(-extinction * (sBack - sFront) * lengthFactor);
            const Real weight = (1 - A) * alpha;
            r += weight * bilinear(colour, 3, 0);
            g += weight * bilinear(colour, 3, 1);
            b += weight * bilinear(colour, 3, 2);
            A += weight;
            if (A >= threshold) break;
          }
        }
        cFront = cBack;
        haveFront = true;
      }
      if (lastPoint) break;
      i = iBack;
      sFront = sBack;
      std::copy(back, back + 3, front);
      emptyFront = emptyBack;
    }
    acc[0] = r;
    acc[1] = g;
    acc[2] = b;
    acc[3] = A;
  }

  // The largest (or smallest) trilinear HU along the ray's piece, exactly: at the cell faces and
  // where the cubic along each cell peaks (core/mpr/LineExtreme), whatever the step.
  Real extremum(const Real* entry, const Real* dir, Real length, bool maximum) const {
    const auto voxel = [this](std::ptrdiff_t o) { return Real(voxels[o]); };
    return maximum
               ? lineExtreme<Real, true, false>(dims, stride, entry, dir, Real(0), length, voxel)
               : lineExtreme<Real, false, false>(dims, stride, entry, dir, Real(0), length, voxel);
  }
};

void validate(const RaycastSettings& s, const RayCamera& camera) {
  if (!(s.stepVoxels > 0) || !std::isfinite(s.stepVoxels))
    throw std::invalid_argument("raycaster: step must be a positive number of voxels");
  if (!(s.earlyTermination > 0 && s.earlyTermination <= 1))
    throw std::invalid_argument("raycaster: early termination opacity must be in (0, 1]");
  for (double c : s.background)
    if (!std::isfinite(c)) throw std::invalid_argument("raycaster: background is not finite");
  if (!s.depth.empty() &&
      s.depth.size() != static_cast<std::size_t>(camera.width()) * camera.height())
    throw std::invalid_argument("raycaster: depth image size does not match the camera");
}

}  // namespace

BlendMode parseBlendMode(const std::string& name) {
  if (name == "composite") return BlendMode::Composite;
  if (name == "mip") return BlendMode::Mip;
  if (name == "minip") return BlendMode::MinIp;
  throw std::invalid_argument("unknown blend mode '" + name + "' (known: composite, mip, minip)");
}

std::string blendModeName(BlendMode mode) {
  switch (mode) {
    case BlendMode::Mip:
      return "mip";
    case BlendMode::MinIp:
      return "minip";
    default:
      return "composite";
  }
}

RaycastSettings RaycastSettings::reference() {
  RaycastSettings s;
  s.stepVoxels = 1.0 / 16.0;
  s.precision = Precision::Double;
  s.earlyTermination = 1.0;  // opacity 1 leaves nothing to add: never terminates early
  s.jitter = false;
  s.emptySpaceSkipping = false;
  return s;
}

SoftwareRaycaster::SoftwareRaycaster(const Volume& volume, const TransferFunction& tf,
                                     const PreIntegrationRange& range)
    : volume_(volume),
      tf_(tf),
      table_(tf, range.size, range.huMin, range.huMax),
      grid_((volume.geometry().validate("raycaster volume"), volume)) {
  // Bilinear table filtering spreads opacity by one bin: classify with that margin so skipping
  // stays invisible.
  grid_.classify(tf_, (range.huMax - range.huMin) / (range.size - 1));
  // Extinction apart from colour: most segments read only extinction, from a 4x smaller array.
  const int n = table_.size();
  const std::vector<float>& texels = table_.texels();
  tau_.resize(static_cast<std::size_t>(n) * n);
  colour_.resize(3 * tau_.size());
  int lowestVisible = n + 1;  // smallest max(front, back) bin of a texel with extinction
  for (int bin = 0; bin < n; ++bin)
    for (int f = 0; f < n; ++f) {
      const std::size_t t = static_cast<std::size_t>(bin) * n + f;
      tau_[t] = texels[4 * t + 3];
      for (int ch = 0; ch < 3; ++ch) colour_[3 * t + ch] = texels[4 * t + ch];
      if (tau_[t] > 0) lowestVisible = std::min(lowestVisible, std::max(bin, f));
    }
  // Both coordinates below lowestVisible - 1: all four texels read have max bin < lowestVisible.
  invisibleBelow_ = lowestVisible - 1.0;
}

RgbaImage SoftwareRaycaster::render(const RayCamera& camera,
                                    const RaycastSettings& settings) const {
  validate(settings, camera);
  RgbaImage image(camera.width(), camera.height());
  if (settings.precision == Precision::Double)
    renderTiles<double>(camera, settings, image);
  else
    renderTiles<float>(camera, settings, image);
  return image;
}

template <typename Real>
void SoftwareRaycaster::renderTiles(const RayCamera& camera, const RaycastSettings& settings,
                                    RgbaImage& image) const {
  const VolumeGeometry& g = volume_.geometry();
  RayKernel<Real> k;
  k.voxels = volume_.data();
  const std::ptrdiff_t strides[3] = {
      1, g.dimensions[0], static_cast<std::ptrdiff_t>(g.dimensions[0]) * g.dimensions[1]};
  for (int a = 0; a < 3; ++a) {
    k.dims[a] = g.dimensions[a];
    k.last[a] = Real(g.dimensions[a] - 1);
    k.maxLow[a] = std::max(g.dimensions[a] - 2, 0);
    k.stride[a] = strides[a];
    k.next[a] = g.dimensions[a] > 1 ? strides[a] : 0;
    k.blocks[a] = grid_.blockCounts()[a];
  }
  k.tau = tau_.data();
  k.colour = colour_.data();
  k.invisibleBelow = Real(invisibleBelow_);
  k.size = table_.size();
  k.huMin = Real(table_.huMin());
  k.huScale = Real((table_.size() - 1) / (table_.huMax() - table_.huMin()));
  k.tableLast = Real(table_.size() - 1);
  const bool skip = settings.emptySpaceSkipping && settings.blend == BlendMode::Composite;
  k.empty = skip ? grid_.emptyFlags().data() : nullptr;

  const double stepMm = settings.stepVoxels * std::min({g.spacing[0], g.spacing[1], g.spacing[2]});
  const int W = camera.width(), H = camera.height();
  const int tilesX = (W + kTile - 1) / kTile, tilesY = (H + kTile - 1) / kTile;
  std::atomic<int> nextTile{0};

  auto shadePixel = [&](int px, int py) {
    float* out = image.pixel(px, py);
    const Rgb& bg = settings.background;
    const Ray ray = camera.pixelRay(px, py);
    RayInterval span = RayCamera::clipToVolume(ray, g);
    if (!settings.depth.empty()) {
      const float d = settings.depth[static_cast<std::size_t>(py) * W + px];
      if (d < 1.0f) span.exit = std::min(span.exit, camera.depthDistance(px, py, d));
    }
    CroppingRegions::Intervals pieces;
    int count = 0;
    if (!span.empty() && settings.cropping)
      count = settings.cropping->keptIntervals(ray.origin, ray.direction, span.enter, span.exit,
                                               pieces);
    else if (!span.empty())
      pieces[count++] = {span.enter, span.exit};
    if (count == 0) {
      out[0] = float(bg[0]), out[1] = float(bg[1]), out[2] = float(bg[2]), out[3] = 0.0f;
      return;
    }
    // The ray in index space, once: its origin and the index-space step per world mm.
    const Vec3 o = g.worldToVoxel(ray.origin);
    double step[3];
    Real dir[3], invDir[3];
    for (int a = 0; a < 3; ++a) {
      double d = 0;
      for (int r = 0; r < 3; ++r) d += g.direction[r][a] * ray.direction[r];
      d /= g.spacing[a];
      step[a] = d;
      dir[a] = Real(d);
      invDir[a] = dir[a] != 0 ? Real(1) / dir[a] : std::numeric_limits<Real>::infinity();
    }
    auto entryOf = [&](const CroppingRegions::Interval& piece, Real entry[3]) {
      for (int a = 0; a < 3; ++a) entry[a] = Real(o[a] + step[a] * piece.enter);
      return Real(piece.exit - piece.enter);
    };
    const Real jitter = settings.jitter ? Real(jitterOffset(px, py)) : Real(0);
    Real entry[3];
    if (settings.blend == BlendMode::Composite) {
      Real c[4] = {0, 0, 0, 0};
      const Real threshold = Real(settings.earlyTermination);
      for (int p = 0; p < count && c[3] < threshold; ++p) {
        const Real length = entryOf(pieces[p], entry);
        std::optional<MultiresRay> multires;
        if (settings.multires) {
          const RayInterval voi = settings.multires->span(ray.origin, ray.direction);
          multires = MultiresRay{&*settings.multires,
                                 {voi.enter - pieces[p].enter, voi.exit - pieces[p].enter}};
        }
        k.composite(entry, dir, invDir, length, Real(stepMm), jitter, threshold,
                    multires ? &*multires : nullptr, c);
      }
      for (int ch = 0; ch < 3; ++ch) out[ch] = float(c[ch] + (1 - c[3]) * Real(bg[ch]));
      out[3] = float(c[3]);
    } else {
      const bool maximum = settings.blend == BlendMode::Mip;
      double m = maximum ? -std::numeric_limits<double>::infinity()
                         : std::numeric_limits<double>::infinity();
      for (int p = 0; p < count; ++p) {
        const Real length = entryOf(pieces[p], entry);
        const double piece = k.extremum(entry, dir, length, maximum);
        m = maximum ? std::max(m, piece) : std::min(m, piece);
      }
      const double a = tf_.opacity(m);
      const Rgb c = tf_.color(m);
      for (int ch = 0; ch < 3; ++ch) out[ch] = float(c[ch] * a + (1 - a) * bg[ch]);
      out[3] = float(a);
    }
  };

  auto worker = [&] {
    for (int t = nextTile++; t < tilesX * tilesY; t = nextTile++) {
      const int x0 = (t % tilesX) * kTile, y0 = (t / tilesX) * kTile;
      for (int py = y0; py < std::min(y0 + kTile, H); ++py)
        for (int px = x0; px < std::min(x0 + kTile, W); ++px) shadePixel(px, py);
    }
  };
  int threads = settings.threads > 0 ? settings.threads
                                     : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, tilesX * tilesY);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
}

}  // namespace cardio
