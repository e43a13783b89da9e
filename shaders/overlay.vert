#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(location = 0) in vec3 inPos;   // x, y in pixels; z: depth (0..1, 0 = nearest)
layout(location = 1) in vec4 inColor;
layout(location = 2) in vec4 inEdge;  // across distance, half width, along distance, half length (px)
layout(push_constant) uniform Push { vec2 viewport; } pc;
layout(location = 0) out vec4 vColor;
layout(location = 1) out vec4 vEdge;
void main() {
  vColor = inColor;
  vEdge = inEdge;
  gl_Position = vec4(pixelToNdc(inPos.xy, pc.viewport), inPos.z, 1.0);
}
