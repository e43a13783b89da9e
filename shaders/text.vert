#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(location = 0) in vec2 inPos;  // pixels
layout(location = 1) in vec2 inUv;   // atlas texels
layout(location = 2) in vec4 inColor;
layout(push_constant) uniform Push { vec2 viewport; } pc;
layout(location = 0) out vec2 vUv;
layout(location = 1) out vec4 vColor;
void main() {
  vUv = inUv;
  vColor = inColor;
  gl_Position = vec4(pixelToNdc(inPos, pc.viewport), 0.0, 1.0);
}
