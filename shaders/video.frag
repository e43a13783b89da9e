#version 450
// Video background. When the frame has the target's size and no undistortion
// is requested, pixels are copied exactly (texelFetch); otherwise bilinear.
layout(set = 0, binding = 0) uniform sampler2D uVideo;
layout(set = 0, binding = 1) uniform sampler2D uRemap;  // RG32F: source pixel per output pixel
layout(push_constant) uniform Push {
  vec4 clearColor;
  vec2 viewport;
  int mode;  // 0: clear colour only, 1: video, 2: video through the remap table
} pc;
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 outColor;
void main() {
  if (pc.mode == 0) { outColor = pc.clearColor; return; }
  ivec2 vsize = textureSize(uVideo, 0);
  if (pc.mode == 2) {
    vec2 src = texture(uRemap, vUv).xy;  // source pixel coordinates (centre convention)
    if (any(lessThan(src, vec2(-0.5))) || any(greaterThan(src, vec2(vsize) - 0.5))) { outColor = vec4(0, 0, 0, 1); return; }
    outColor = vec4(texture(uVideo, (src + 0.5) / vec2(vsize)).rgb, 1.0);
    return;
  }
  if (vsize == ivec2(pc.viewport)) {
    outColor = vec4(texelFetch(uVideo, ivec2(gl_FragCoord.xy), 0).rgb, 1.0);
  } else {
    outColor = vec4(texture(uVideo, vUv).rgb, 1.0);
  }
}
