#version 450
#extension GL_GOOGLE_include_directive : require
// The volume marched at half resolution: fragment (i, j) takes the ray through
// full-resolution pixel (2i + 0.5, 2j + 0.5), the centre of its 2x2 block.
// Written premultiplied into an image cleared to alpha -1, so the upsampling
// pass tells "covered, nothing visible" (alpha 0) from "outside the box" (-1).
#include "volume_march.glsl"
layout(location = 0) out vec4 outColor;

void main() {
  vec4 c = marchRay(pc.extra.w * gl_FragCoord.xy - 0.5);
  outColor = vec4(c.rgb * c.a, c.a);
}
