#version 450
// Analytic anti-aliasing: coverage falls from 1 to 0 across one pixel at each
// edge of the stroke (|distance| == half extent gives 0.5), across and along.
layout(location = 0) in vec4 vColor;
layout(location = 1) in vec4 vEdge;
layout(location = 0) out vec4 outColor;
void main() {
  float across = clamp(vEdge.y - abs(vEdge.x) + 0.5, 0.0, 1.0);
  float along = clamp(vEdge.w - abs(vEdge.z) + 0.5, 0.0, 1.0);
  outColor = vec4(vColor.rgb, vColor.a * across * along);
}
