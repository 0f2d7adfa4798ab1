// The raycasting loop (paper 3.3 ii-v): one ray per pixel, composited front to back over
// pre-integrated segments, or the maximum / minimum HU for MIP / MinIP (line_extreme.glsl: the
// exact extreme of the trilinear field along the ray, not of its samples). Premultiplied output:
// the framebuffer blend (ONE, ONE_MINUS_SRC_ALPHA) adds (1 - A) * background.
// The mapper compiles one variant per BLEND_MODE (0 composite, 1 maximum, 2 minimum: the order
// of vtkVolumeMapper's enum), SKIP_EMPTY, SHADING, TWO_PHASES (sampling.glsl) and MULTIRES
// (multiresolution.glsl), defined after the #version line: a branch
// on a uniform is not free everywhere (llvmpipe runs both sides of it, masked).
#include "common.glsl"
#include "ray_setup.glsl"
#include "cropping.glsl"
#include "jitter.glsl"
#include "sampling.glsl"
#include "transfer_function.glsl"
#include "compositing.glsl"
#include "empty_space.glsl"
#include "shading.glsl"
#include "multiresolution.glsl"
#if BLEND_MODE != 0
#include "line_extreme.glsl"
#endif

uniform float stepMm;
uniform float earlyRayTermination;

out vec4 fragOutput0;

// Regular sample point i >= 1: p_i = tEnter + (i - 1 + j) stepMm (RENDERING.md, Sampling).
float regularPoint(Ray ray, int i, float j) { return ray.tEnter + (float(i - 1) + j) * stepMm; }

// Index of the last regular point not beyond t.
int lastPointBefore(Ray ray, float t, float j) {
  int k = int(floor((t - ray.tEnter) / stepMm + 1.0 - j));
  return regularPoint(ray, k, j) > t ? k - 1 : k;
}

// Composites [ray.tEnter, ray.tExit] behind what `accumulated` already holds.
void composite(Ray ray, float j, inout vec4 accumulated) {
  float tFront = ray.tEnter;
  float huFront = sampleHu(pointAt(ray, tFront));
#if MULTIRES
  vec2 voi = voiSpan(ray);
#endif
#if SKIP_EMPTY
  float tNextBlock = -1.0;  // the front is in a visible block until here
#endif
  for (int i = 1;; ++i) {
#if SKIP_EMPTY
    if (tFront >= tNextBlock) {
      vec2 block = blockExit(ray, tFront);
      if (block.y < 0.5) {
        tNextBlock = block.x;
      } else {
        // Segments with both ends in this empty block add nothing: leap to the last point k
        // before its exit, sampled at its true position.
        if (block.x >= ray.tExit) break;
        int k = lastPointBefore(ray, block.x, j);
        if (k >= i) {
          i = k + 1;
          tFront = regularPoint(ray, k, j);
          huFront = sampleHu(pointAt(ray, tFront));
        }
      }
    }
#endif
    float lengthFactor = 1.0;
#if MULTIRES
    int ahead = i - 1 + multiresN;  // the front is point i - 1
    if (!inVoi(voi, tFront) && !inVoi(voi, min(regularPoint(ray, ahead, j), ray.tExit))) {
      i = ahead;
      lengthFactor = multiresLengthFactor;
    }
#endif
    float tBack = regularPoint(ray, i, j);
    bool last = tBack >= ray.tExit;
    if (last) tBack = ray.tExit;  // the last point is tExit itself
    vec3 back = pointAt(ray, tBack);
    float huBack = sampleHu(back);
    vec4 segment = segmentContribution(huFront, huBack, (tBack - tFront) * lengthFactor);
#if SHADING
    if (segment.a > 0.0) segment.rgb = shade(segment.rgb / segment.a, back, ray) * segment.a;
#endif
    compositeFrontToBack(accumulated, segment);
    if (last || accumulated.a >= earlyRayTermination) break;
    tFront = tBack;
    huFront = huBack;
  }
}

void main() {
  Ray ray = pixelRay(gl_FragCoord.xy);
  // An empty or zero-length interval is a miss (so a one-voxel-thick box is never hit).
  if (!(ray.tExit > ray.tEnter)) discard;
  float j = jitterOffset(gl_FragCoord.xy);
  // Cropping keeps up to 4 pieces of the ray; each restarts the sample schedule at its entry.
  vec2 pieces[MAX_CROPPED_PIECES];
  int count = croppedIntervals(ray, pieces);
#if BLEND_MODE == 0
  vec4 pixel = vec4(0.0);
  for (int p = 0; p < count && pixel.a < earlyRayTermination; ++p) {
    ray.tEnter = pieces[p].x;
    ray.tExit = pieces[p].y;
    composite(ray, j, pixel);
  }
#else
  if (count == 0) discard;
  float hu = BLEND_MODE == 1 ? -3.4e38 : 3.4e38;
  for (int p = 0; p < count; ++p) {
    ray.tEnter = pieces[p].x;
    ray.tExit = pieces[p].y;
    // The exact extreme of the trilinear field along the piece, whatever the step.
    float piece = lineExtreme(ray.origin, ray.direction, ray.tEnter, ray.tExit, BLEND_MODE == 1,
                              false);
    hu = BLEND_MODE == 1 ? max(hu, piece) : min(hu, piece);
  }
  vec4 pixel = intensityProjectionPixel(hu);
#endif
  if (pixel.a == 0.0) discard;  // nothing seen: the background stays exactly as it is
  fragOutput0 = pixel;
}
