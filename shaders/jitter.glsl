// Jittered ray start (RENDERING.md, Sampling): interleaved gradient noise of the pixel index.
uniform bool jitterEnabled;

float jitterOffset(vec2 fragCoord) {
  if (!jitterEnabled) return 0.0;
  vec2 pixel = floor(fragCoord - viewportOrigin);
  return fract(52.9829189 * fract(0.06711056 * pixel.x + 0.00583715 * pixel.y));
}
