#version 450
// Light at the camera centre (the endoscope's lens): inverse-square fall-off,
// Lambert diffuse + Blinn-Phong specular + ambient; two-sided.
layout(push_constant) uniform Push {
  mat4 model;
  vec4 projA;
  vec4 projB;
  vec4 tint;
  vec4 light;
} pc;
layout(location = 0) in vec3 vPos;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec4 vColor;
layout(location = 0) out vec4 outColor;
void main() {
  float d = length(vPos);
  vec3 toEye = -vPos / max(d, 1e-6);  // light and eye coincide
  vec3 n = normalize(vNormal);
  if (dot(n, toEye) < 0.0) n = -n;
  float falloff = min((pc.light.x * pc.light.x) / max(d * d, 1e-6), 4.0);
  float lambert = max(dot(n, toEye), 0.0);
  float spec = pow(max(dot(n, toEye), 0.0), pc.light.w);  // half vector == toEye
  vec3 c = vColor.rgb * (pc.light.y + (1.0 - pc.light.y) * lambert * falloff) + vec3(pc.light.z * spec * falloff);
  outColor = vec4(min(c, vec3(1.0)), vColor.a);
}
