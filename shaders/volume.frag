#version 450
#extension GL_GOOGLE_include_directive : require
// The volume marched at full resolution: one ray per pixel.
#include "volume_march.glsl"
layout(location = 0) out vec4 outColor;

void main() {
  vec4 c = marchRay(gl_FragCoord.xy - 0.5);
  if (c.a <= 0.0) discard;
  outColor = c;
}
