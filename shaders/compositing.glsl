// Front-to-back compositing (paper eq. 7-8) and the MIP / MinIP pixel.
void compositeFrontToBack(inout vec4 accumulated, vec4 segment) {
  accumulated.rgb += (1.0 - accumulated.a) * segment.rgb;
  accumulated.a += (1.0 - accumulated.a) * segment.a;
}

vec4 intensityProjectionPixel(float hu) {
  vec4 c = classify(hu);
  return vec4(c.rgb * c.a, c.a);
}
