// The GLSL reslice (docs/MPR.md): the same lattice, inside test, interpolation and slab folding
// as the CPU Reslicer, through the resident R16_SNORM phase textures. Voxels are read with
// texelFetch and decoded exactly (round(texel * 32767) is the stored int16), and the trilinear
// weights are computed here in float: hardware filtering keeps only 8 fractional bits of the
// weights on most GPUs, far from float rounding. With TWO_PHASES the HU is blended in time per
// sample, mix(hu_k, hu_k+1, phaseWeight), as sampling.glsl does. MIP and MinIP take the field's
// exact extreme along the slab (line_extreme.glsl) unless sampledExtremes asks for the fold of
// the lattice's samples (the benchmark's baseline).
#include "common.glsl"

uniform sampler3D volumeHu;
#ifdef TWO_PHASES
uniform sampler3D volumeHuNext;
uniform float phaseWeight;
#endif
uniform vec3 volumeDimensions;  // voxels along i, j, k (whole numbers)
// Sample s of pixel (x, y) is at latticeOrigin + x latticeStepX + y latticeStepY + s latticeStepSample
// (continuous voxel index, ResliceLattice).
uniform vec3 latticeOrigin;
uniform vec3 latticeStepX;
uniform vec3 latticeStepY;
uniform vec3 latticeStepSample;
uniform int samples;
uniform int slabMode;  // 0 thin, 1 MIP, 2 MinIP, 3 mean (SlabMode)
uniform int nearestVoxel;
uniform int sampledExtremes;
uniform float padding;

#include "line_extreme.glsl"

out vec4 fragOutput0;  // r: HU, g: 1 inside the volume, 0 padding

float huOf(sampler3D volume, vec3 p) {
  ivec3 last = ivec3(volumeDimensions) - 1;
  if (nearestVoxel == 1) return exactVoxel(volume, clamp(ivec3(floor(p + 0.5)), ivec3(0), last));
  vec3 c = clamp(p, vec3(0.0), vec3(last));
  ivec3 lo = min(ivec3(c), max(last - 1, ivec3(0)));
  vec3 f = c - vec3(lo);
  ivec3 hi = min(lo + 1, last);
  float c00 = mix(exactVoxel(volume, lo), exactVoxel(volume, ivec3(hi.x, lo.y, lo.z)), f.x);
  float c10 = mix(exactVoxel(volume, ivec3(lo.x, hi.y, lo.z)), exactVoxel(volume, ivec3(hi.x, hi.y, lo.z)), f.x);
  float c01 = mix(exactVoxel(volume, ivec3(lo.x, lo.y, hi.z)), exactVoxel(volume, ivec3(hi.x, lo.y, hi.z)), f.x);
  float c11 = mix(exactVoxel(volume, ivec3(lo.x, hi.y, hi.z)), exactVoxel(volume, hi), f.x);
  return mix(mix(c00, c10, f.y), mix(c01, c11, f.y), f.z);
}

float sampleAt(vec3 p) {
#ifdef TWO_PHASES
  return mix(huOf(volumeHu, p), huOf(volumeHuNext, p), phaseWeight);
#else
  return huOf(volumeHu, p);
#endif
}

bool inside(vec3 p) {
  return all(greaterThanEqual(p, vec3(-0.5))) && all(lessThanEqual(p, vec3(volumeDimensions) - 0.5));
}

// The part [s0, s1] of the pixel's slab segment p0 + s latticeStepSample, s in [0, samples - 1],
// inside the volume; s0 > s1 when none is.
vec2 insideSpan(vec3 p0) {
  vec2 span = vec2(0.0, float(samples - 1));
  vec3 far = volumeDimensions - 0.5;
  for (int a = 0; a < 3; ++a) {
    float step = latticeStepSample[a];
    if (step == 0.0) {
      if (p0[a] < -0.5 || p0[a] > far[a]) span = vec2(1.0, 0.0);
      continue;
    }
    float t0 = (-0.5 - p0[a]) / step, t1 = (far[a] - p0[a]) / step;
    span = vec2(max(span.x, min(t0, t1)), min(span.y, max(t0, t1)));
  }
  return span;
}

void main() {
  vec2 pixel = floor(gl_FragCoord.xy);
  vec3 p0 = latticeOrigin + pixel.x * latticeStepX + pixel.y * latticeStepY;
  if ((slabMode == 1 || slabMode == 2) && sampledExtremes == 0) {
    vec2 span = insideSpan(p0);
    if (span.x > span.y)
      fragOutput0 = vec4(padding, 0.0, 0.0, 1.0);
    else
      fragOutput0 = vec4(lineExtreme(p0, latticeStepSample, span.x, span.y, slabMode == 1,
                                     nearestVoxel == 1),
                         1.0, 0.0, 1.0);
    return;
  }
  float acc = slabMode == 2 ? 3.4e38 : (slabMode == 3 ? 0.0 : -3.4e38);
  int count = 0;
  for (int s = 0; s < samples; ++s) {
    vec3 p = p0 + float(s) * latticeStepSample;
    if (!inside(p)) continue;
    float v = sampleAt(p);
    acc = slabMode == 2 ? min(acc, v) : (slabMode == 3 ? acc + v : max(acc, v));
    ++count;
  }
  if (count == 0)
    fragOutput0 = vec4(padding, 0.0, 0.0, 1.0);
  else
    fragOutput0 = vec4(slabMode == 3 ? acc / float(count) : acc, 1.0, 0.0, 1.0);
}
