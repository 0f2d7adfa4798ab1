// 3DTM's slice polygons (world mm) through the camera's composite projection; each fragment
// gets its world position on its slice plane.
#include "common.glsl"
in vec3 vertexWorld;
uniform mat4 worldToClip;
out vec3 slicePoint;
void main() {
  slicePoint = vertexWorld;
  gl_Position = worldToClip * vec4(vertexWorld, 1.0);
}
