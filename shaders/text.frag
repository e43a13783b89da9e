#version 450
// Glyph coverage from the FreeType atlas plus a dark outline (dilated
// coverage within ~1.5 px) so labels read over any video.
layout(set = 0, binding = 0) uniform sampler2D uAtlas;
layout(location = 0) in vec2 vUv;
layout(location = 1) in vec4 vColor;
layout(location = 0) out vec4 outColor;
float cov(vec2 texel) { return texelFetch(uAtlas, ivec2(floor(texel)), 0).r; }
void main() {
  float g = cov(vUv);
  float o = 0.0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      float r = length(vec2(dx, dy));
      if (r > 2.0) continue;
      o = max(o, cov(vUv + vec2(dx, dy)) * clamp(2.5 - r, 0.0, 1.0));
    }
  vec3 outline = vec3(0.0);
  float a = max(g, o * 0.85);
  vec3 c = mix(outline, vColor.rgb, a > 0.0 ? g / a : 0.0);
  outColor = vec4(c, a * vColor.a);
}
