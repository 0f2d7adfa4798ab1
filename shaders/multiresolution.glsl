// Dynamic multiresolution (paper 3.4), as core/VoiStepPolicy defines it for SOFTRC: from sample
// point p the small step when p or the point n ahead (p + n·stepMm, cut at the exit) lies in the
// VOI box (world mm), else the large step to that point; a large segment's optical depth is
// scaled by multiresLengthFactor (exact 1, none 1/n, lambda λ/n). All uniforms: moving the VOI
// or changing n or the adjustment recompiles and uploads nothing.
uniform vec3 voiLow;   // world mm
uniform vec3 voiHigh;
uniform mat4 indexToWorld;
uniform int multiresN;
uniform float multiresLengthFactor;

bool inVoi(vec3 index) {
  vec3 w = (indexToWorld * vec4(index, 1.0)).xyz;
  return all(greaterThanEqual(w, voiLow)) && all(lessThanEqual(w, voiHigh));
}

// Whether the step from the index-space point `front` to `ahead` (n points on) may be the large one.
bool largeStep(vec3 front, vec3 ahead) { return !inVoi(front) && !inVoi(ahead); }
