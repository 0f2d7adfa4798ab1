// Pre-integrated lookup on (front, back) pairs (paper 3.3 iii): the table holds the segment's
// mean colour and mean extinction tau, so alpha = 1 - exp(-tau L) is exact for any length L.
uniform sampler2D preIntegrated;  // column = front HU, row = back HU
uniform float tableSize;
uniform vec2 tableHuRange;        // HU of the first and the last node
uniform sampler2D classification;  // 1 x classificationSize: rgb colour, opacity per unit
uniform float classificationSize;

float tableCoordinate(float hu, float size) {
  float x = clamp((hu - tableHuRange.x) / (tableHuRange.y - tableHuRange.x), 0.0, 1.0);
  return (x * (size - 1.0) + 0.5) / size;
}

// -expm1(-x), stable for tiny x where 1 - exp(-x) would cancel.
float opacityOf(float opticalDepth) {
  return opticalDepth < 1e-3 ? opticalDepth - 0.5 * opticalDepth * opticalDepth
                             : 1.0 - exp(-opticalDepth);
}

// Premultiplied colour and opacity of one segment (eq. 6: I_i and alpha_i).
vec4 segmentContribution(float huFront, float huBack, float lengthMm) {
  vec4 mean = texture(preIntegrated, vec2(tableCoordinate(huFront, tableSize),
                                          tableCoordinate(huBack, tableSize)));
  float alpha = opacityOf(mean.a * lengthMm);
  return vec4(mean.rgb * alpha, alpha);
}

// Colour and per-unit opacity of one HU, for MIP / MinIP.
vec4 classify(float hu) {
  return texture(classification, vec2(tableCoordinate(hu, classificationSize), 0.5));
}
