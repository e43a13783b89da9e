#version 450
// Glyph coverage from the FreeType atlas plus a dark outline (dilated
// coverage within ~1.5 px) so labels read over any video. The atlas holds the
// coverage (R) and its dilation, precomputed by FontAtlas: the maximum within
// r <= sqrt(2) (G, weight 1) and on the ring r = 2 (B, weight 0.5).
layout(set = 0, binding = 0) uniform sampler2D uAtlas;
layout(location = 0) in vec2 vUv;
layout(location = 1) in vec4 vColor;
layout(location = 0) out vec4 outColor;
void main() {
  vec3 t = texelFetch(uAtlas, ivec2(floor(vUv)), 0).rgb;
  float g = t.r;
  float o = max(t.g, t.b * 0.5);
  vec3 outline = vec3(0.0);
  float a = max(g, o * 0.85);
  vec3 c = mix(outline, vColor.rgb, a > 0.0 ? g / a : 0.0);
  outColor = vec4(c, a * vColor.a);
}
