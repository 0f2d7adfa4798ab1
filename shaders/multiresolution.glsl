// Dynamic multiresolution (paper 3.4), as core/VoiStepPolicy defines it for SOFTRC: from sample
// point p the small step when p or the point n ahead (p + n·stepMm, cut at the exit) lies in the
// VOI box (world mm), else the large step to that point; a large segment's optical depth is
// scaled by multiresLengthFactor (exact 1, none 1/n, lambda λ/n). All uniforms: moving the VOI
// or changing n or the adjustment recompiles and uploads nothing.
uniform vec3 voiLow;  // world mm
uniform vec3 voiHigh;
uniform mat4 indexToWorld;
uniform int multiresN;
uniform float multiresLengthFactor;

// The ray's t with its point in the VOI, [x, y]; x > y when it misses the box or only touches
// it (VoiStepPolicy::span). One slab test per ray instead of a box test per point.
vec2 voiSpan(Ray ray) {
  vec3 origin = (indexToWorld * vec4(ray.origin, 1.0)).xyz;
  vec3 d = ray.directionWorld;
  vec3 safe = mix(d, vec3(1e-30), lessThan(abs(d), vec3(1e-30)));
  vec3 t0 = (voiLow - origin) / safe;
  vec3 t1 = (voiHigh - origin) / safe;
  vec3 tNear = min(t0, t1);
  vec3 tFar = max(t0, t1);
  vec2 span = vec2(max(max(tNear.x, tNear.y), tNear.z), min(min(tFar.x, tFar.y), tFar.z));
  return span.y > span.x ? span : vec2(3.4e38, -3.4e38);
}

bool inVoi(vec2 span, float t) { return t >= span.x && t <= span.y; }
