#version 450
// A circle's stroke: coverage from the distance to the circle (ramp as overlay.frag).
layout(location = 0) in vec4 vColor;
layout(location = 1) in vec4 vEdge;  // offset from the centre (px), radius, half width
layout(location = 0) out vec4 outColor;
void main() {
  float across = clamp(vEdge.w - abs(length(vEdge.xy) - vEdge.z) + 0.5, 0.0, 1.0);
  outColor = vec4(vColor.rgb, vColor.a * across);
}
