// Benchmark program: the raycast loop's rays and sample points with the trilinear fetch only (no
// transfer function, compositing or early termination), to measure the raw sampling rate.
// Drawn by vtkCardiacRaycastMapper::SetFragmentShader("fetch_only.frag"); the pixel it writes is
// a negligible opacity so that the fetches cannot be optimised away.
#include "common.glsl"
#include "ray_setup.glsl"
#include "jitter.glsl"
#include "sampling.glsl"

uniform float stepMm;

out vec4 fragOutput0;

void main() {
  Ray ray = pixelRay(gl_FragCoord.xy);
  if (!(ray.tExit > ray.tEnter)) discard;
  float j = jitterOffset(gl_FragCoord.xy);
  float sum = sampleHu(pointAt(ray, ray.tEnter));
  for (int i = 1;; ++i) {
    float t = min(ray.tEnter + (float(i - 1) + j) * stepMm, ray.tExit);
    sum += sampleHu(pointAt(ray, t));
    if (t >= ray.tExit) break;
  }
  fragOutput0 = vec4(0.0, 0.0, 0.0, clamp(abs(sum) * 1e-30, 0.0, 1e-6));
}
