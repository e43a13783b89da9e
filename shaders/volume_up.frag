#version 450
#extension GL_GOOGLE_include_directive : require
// Edge-aware upsampling of the half-resolution march: a full-resolution pixel
// whose nearest half-resolution rays all lie in the box and agree (every
// premultiplied channel within the agreement threshold, pc.extra.w, over the
// 4x4 rays around it) takes the bilinear blend of the nearest 2x2; any other
// pixel (the box's silhouette, the edge of an organ or of an iso-surface, a
// vessel) marches its own ray. Smooth regions cost a quarter, edges stay sharp.
#include "volume_march.glsl"
layout(set = 2, binding = 0) uniform sampler2D uHalf;  // RGBA16F premultiplied, alpha -1 outside the box
layout(location = 0) out vec4 outColor;

void main() {
  vec2 px = gl_FragCoord.xy - 0.5;
  // Half-resolution sample (i, j) lies at full-resolution pixel (2i + 0.5, 2j + 0.5).
  vec2 q = (px - 0.5) * 0.5;
  ivec2 i0 = ivec2(floor(q));
  vec2 f = q - vec2(i0);
  ivec2 size = textureSize(uHalf, 0);
  // The blend uses the 2x2 nearest rays; agreement is checked over the 4x4 around
  // them, so a thin structure that crosses between the nearest rays but is caught
  // by rays a little further along it still makes this pixel march.
  bool march = any(lessThan(i0 - 1, ivec2(0))) || any(greaterThanEqual(i0 + 2, size));
  vec4 c = vec4(0.0);
  if (!march) {
    vec4 lo = vec4(1e9), hi = vec4(-1e9);
    for (int y = -1; y <= 2; ++y)
      for (int x = -1; x <= 2; ++x) {
        vec4 s = texelFetch(uHalf, i0 + ivec2(x, y), 0);
        lo = min(lo, s);
        hi = max(hi, s);
      }
    march = lo.a < 0.0 || any(greaterThan(hi - lo, vec4(pc.extra.w)));
    if (!march) {
      vec4 a = texelFetch(uHalf, i0, 0), b = texelFetch(uHalf, i0 + ivec2(1, 0), 0);
      vec4 e = texelFetch(uHalf, i0 + ivec2(0, 1), 0), g = texelFetch(uHalf, i0 + ivec2(1, 1), 0);
      vec4 premul = mix(mix(a, b, f.x), mix(e, g, f.x), f.y);
      if (premul.a <= 1.0 / 1024.0) discard;
      c = vec4(premul.rgb / premul.a, premul.a);
    }
  }
  if (march) c = marchRay(px);
  if (c.a <= 0.0) discard;
  outColor = c;
}
