#version 450
// The stroke's coverage from the pixel's position (the same ramps as overlay.frag:
// 1 to 0 across one pixel at each edge, |distance| == half extent gives 0.5), so it does
// not depend on how the rasteriser interpolates across a line.
layout(location = 0) flat in vec4 vColor;
layout(location = 1) flat in vec4 vFrame;
layout(location = 2) flat in vec2 vExtent;
layout(location = 0) out vec4 outColor;
void main() {
  vec2 p = gl_FragCoord.xy - 0.5 - vFrame.xy;  // pixel (0,0) is the centre of the top-left pixel
  vec2 n = vFrame.zw;
  float across = clamp(vExtent.x - abs(dot(p, n)) + 0.5, 0.0, 1.0);
  float along = clamp(vExtent.y - abs(dot(p, vec2(n.y, -n.x))) + 0.5, 0.0, 1.0);
  outColor = vec4(vColor.rgb, vColor.a * across * along);
}
