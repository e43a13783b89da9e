#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
// A straight stroke: one wide line (or, without wide lines, its two triangles);
// everything but the position is constant over the stroke.
layout(location = 0) in vec3 inPos;     // x, y in pixels; z: depth (0..1, 0 = nearest)
layout(location = 1) in vec4 inColor;
layout(location = 2) in vec4 inFrame;   // centre (px), unit normal
layout(location = 3) in vec2 inExtent;  // half width, half length (px)
layout(push_constant) uniform Push {
  vec2 viewport;  // px
  vec2 origin;    // px of the target's pixel (0,0) in the viewport: lines are clipped at its edges
} pc;
layout(location = 0) flat out vec4 vColor;
layout(location = 1) flat out vec4 vFrame;
layout(location = 2) flat out vec2 vExtent;
void main() {
  vColor = inColor;
  vFrame = inFrame;
  vExtent = inExtent;
  gl_Position = vec4(pixelToNdc(inPos.xy + pc.origin, pc.viewport), inPos.z, 1.0);
}
