// Draws the reduced-resolution volume image over the full viewport, linearly filtered (the
// resolution control of issue 9: a frame that the largest step cannot bring inside its budget).
// The colour is premultiplied; blending (premultiplied over) composites it on what is there.
#include "common.glsl"
uniform sampler2D reduced;
uniform vec2 viewportOrigin;
uniform vec2 viewportSize;
out vec4 fragOutput0;
void main() { fragOutput0 = texture(reduced, (gl_FragCoord.xy - viewportOrigin) / viewportSize); }
