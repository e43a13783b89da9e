#version 450
layout(location = 0) in vec3 inPos;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inColor;
layout(push_constant) uniform Push {
  mat4 model;   // object -> camera frame (mm)
  vec4 projA;   // clip.x = projA.x·x + projA.y·z ; clip.y = projA.z·y + projA.w·z
  vec4 projB;   // clip.z = projB.x·z + projB.y ; clip.w = z
  vec4 tint;        // multiplies the vertex colour
  vec4 light;       // x: reference distance (mm) of unit intensity, y: ambient, z: specular, w: shininess
} pc;
layout(location = 0) out vec3 vPos;
layout(location = 1) out vec3 vNormal;
layout(location = 2) out vec4 vColor;
void main() {
  vec4 p = pc.model * vec4(inPos, 1.0);
  vPos = p.xyz;
  vNormal = mat3(pc.model) * inNormal;  // rigid transforms (rotation + translation, uniform scale)
  vColor = inColor * pc.tint;
  gl_Position = vec4(pc.projA.x * p.x + pc.projA.y * p.z, pc.projA.z * p.y + pc.projA.w * p.z,
                     pc.projB.x * p.z + pc.projB.y, p.z);
}
