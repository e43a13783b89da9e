#version 450
// The volume's box (36 vertices from gl_VertexIndex); back faces are drawn so
// the ray is found even when the camera is inside the box.
layout(push_constant) uniform Push {
  mat4 cameraToBox;   // camera (mm) -> unit box; inverted once per draw on the CPU
  vec4 intrinsics;    // fx, fy, cx, cy
  vec4 params;        // mode, steps, opacity, threshold (see volume_march.glsl)
  vec4 values;        // value scale (per unit of normalised texel), offset, window low, window width
  vec4 extra;         // unused, viewport w, viewport h (the mode is a specialization constant)
} pc;
const int kFaces[36] = int[36](0,1,3, 0,3,2, 4,6,7, 4,7,5, 0,4,5, 0,5,1, 2,3,7, 2,7,6, 0,2,6, 0,6,4, 1,5,7, 1,7,3);
void main() {
  int c = kFaces[gl_VertexIndex];
  vec3 p = vec3((c & 1) != 0 ? 0.5 : -0.5, (c & 2) != 0 ? 0.5 : -0.5, (c & 4) != 0 ? 0.5 : -0.5);
  vec4 cam = inverse(pc.cameraToBox) * vec4(p, 1.0);  // 36 vertices: cheap
  float w = pc.extra.y, h = pc.extra.z;
  // Same projection as the meshes (pixel centre convention), but depth fixed at the near plane side.
  // w = z: the clipper removes what lies behind the camera; depth 0 (no depth test on volumes).
  float z = cam.z;
  gl_Position = vec4((2.0 * pc.intrinsics.x / w) * cam.x + (2.0 * (pc.intrinsics.z + 0.5) / w - 1.0) * z,
                     (2.0 * pc.intrinsics.y / h) * cam.y + (2.0 * (pc.intrinsics.w + 0.5) / h - 1.0) * z,
                     0.0, z);
}
