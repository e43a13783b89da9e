// Ray marching in the volume's box, shared by the full-resolution, the
// half-resolution and the upsampling fragment shaders: MIP through a grey
// window, direct volume rendering through a transfer function (a lookup table
// spread over a window of values), or an iso-surface with gradient shading.
// Early ray termination and empty-space skipping through the coarse min/max grid.
layout(set = 0, binding = 0) uniform sampler3D uVolume;  // R16 unorm
layout(set = 0, binding = 1) uniform sampler3D uBlocks;  // RG16 unorm: min, max per block (nearest)
// Direct volume rendering: straight colour and optical depth -log2(1 - opacity) per 1/128 of
// the box diagonal (RGBA32F), entry 0 at the window's low end, the last at its high end.
// Bound (unused) in the other modes too.
layout(set = 1, binding = 0) uniform sampler1D uTransfer;
layout(push_constant) uniform Push {
  mat4 cameraToBox;  // inverse of the box's pose, computed on the CPU
  vec4 intrinsics;   // fx, fy, cx, cy of the full-resolution target
  vec4 params;       // mode, steps, opacity, threshold (iso: the iso value; dvr: values below it are transparent)
  vec4 values;       // scale, offset, window low, window width (high - low)
  vec4 extra;        // unused, full viewport w, h; w: pixels per fragment (half pass) or agreement (upsampling)
} pc;

// The mode (0 MIP, 1 direct volume rendering, 2 iso-surface) is a
// specialization constant: each pipeline holds only its own mode's code.
layout(constant_id = 0) const int kMode = 0;
// Voxels per edge of a block of the min/max grid (the engine's kBlock).
layout(constant_id = 2) const int kBlockVoxels = 16;

float toValue(float s) { return s * pc.values.x + pc.values.y; }

// Trilinear sample at level 0: no implicit derivatives (undefined in the
// ray's non-uniform control flow, and costly on lavapipe).
float sampleVolume(vec3 uvw) { return textureLod(uVolume, uvw, 0.0).r; }

// Colour and optical depth of value v: its place in the window (0 at the low end, 1 at the high
// end, clamped) between the table's entries, interpolated here from two texel fetches (no
// filter-format requirement; a filtered sample costs as much on lavapipe).
vec4 transfer(float v, float invWidth, float lastEntry) {
  float x = clamp((v - pc.values.z) * invWidth, 0.0, 1.0) * lastEntry;
  float i0 = min(floor(x), lastEntry - 1.0);
  vec4 a = texelFetch(uTransfer, int(i0), 0), b = texelFetch(uTransfer, int(i0) + 1, 0);
  return mix(a, b, x - i0);
}

// The colour (straight, not premultiplied) and opacity of the ray through
// pixel `px` (pixel-centre convention, full-resolution pixels); alpha 0 where
// the ray misses the box or finds nothing.
vec4 marchRay(vec2 px) {
  vec3 dirCam = vec3((px.x - pc.intrinsics.z) / pc.intrinsics.x, (px.y - pc.intrinsics.w) / pc.intrinsics.y, 1.0);
  mat4 inv = pc.cameraToBox;
  vec3 o = (inv * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
  vec3 d = (inv * vec4(dirCam, 0.0)).xyz;
  // Slab test against [-0.5, 0.5]^3.
  vec3 invd = 1.0 / d;
  vec3 t0 = (vec3(-0.5) - o) * invd, t1 = (vec3(0.5) - o) * invd;
  vec3 tmin = min(t0, t1), tmax = max(t0, t1);
  float tn = max(max(tmin.x, tmin.y), max(tmin.z, 0.0));
  float tf = min(min(tmax.x, tmax.y), tmax.z);
  if (tf <= tn) return vec4(0.0);
  const int mode = kMode;
  int steps = max(int(pc.params.y), 1);
  float opacity = pc.params.z;
  float iso = pc.params.w;  // iso mode
  // Step: the box diagonal in `steps` samples (in box units along the ray).
  float dt = 1.7320508 / (float(steps) * length(d));
  vec3 blocks = vec3(textureSize(uBlocks, 0));
  // Box coordinates (uvw) to block coordinates: block b covers voxels b·kBlockVoxels onwards,
  // so the last block may reach past the volume when a size is not a multiple of it.
  vec3 blockScale = vec3(textureSize(uVolume, 0)) / float(kBlockVoxels);
  float threshold = pc.params.w;
  // MIP: values below the window's lower end all show black (transparent), so
  // blocks whose maximum lies below it are skipped like those below the best so far.
  float mipFloor = pc.values.z;
  float invWidth = 1.0 / max(pc.values.w, 1e-6);
  float lastEntry = float(textureSize(uTransfer, 0) - 1);
  float alphaExponent = 128.0 / float(steps);  // opacity per unit of 1/128 diagonal

  float best = -1e30;
  vec4 acc = vec4(0.0);
  float prevV = 0.0;
  bool hit = false;
  vec3 hitP = vec3(0.0);
  // Sample k lies at tn + (k + 1/2)·dt, computed from k (not accumulated), so skipping
  // changes how many samples are taken, never where: it is exact.
  float k = 0.0;
  float t = tn + 0.5 * dt;
  int guard = 0;
  // One flat loop: on lavapipe (SIMD over pixels) nested per-block loops cost
  // the slowest lane's trip count at both levels, which is slower than looking
  // the block up at every sample.
  while (t < tf && guard < 4096) {
    ++guard;
    vec3 p = o + d * t;  // box coordinates
    vec3 uvw = p + 0.5;
    // Empty-space skipping: jump over blocks that cannot contribute.
    vec3 bc = clamp(floor(uvw * blockScale), vec3(0.0), blocks - 1.0);
    vec2 mm = texelFetch(uBlocks, ivec3(bc), 0).rg;
    float bmin = toValue(mm.r), bmax = toValue(mm.g);
    bool skip = (mode == 0 && bmax <= max(best, mipFloor)) || (mode == 1 && bmax < threshold) ||
                (mode == 2 && (bmax < iso || (bmin > iso && prevV > iso)));
    if (skip) {
      vec3 lo = bc / blockScale - 0.5, hi = (bc + 1.0) / blockScale - 0.5;
      vec3 e0 = (lo - o) * invd, e1 = (hi - o) * invd;
      vec3 emax = max(e0, e1);
      float texit = min(min(emax.x, emax.y), emax.z);
      // To the first sample past the block.
      k = max(k + 1.0, ceil((texit - tn) / dt - 0.5));
      t = tn + (k + 0.5) * dt;
      if (mode == 2) prevV = bmax < iso ? bmin : prevV;
      continue;
    }
    float v = toValue(sampleVolume(uvw));
    if (mode == 0) {
      best = max(best, v);
    } else if (mode == 1) {
      vec4 s = transfer(v, invWidth, lastEntry);
      // Opacity for this step: 1 - (1 - a)^(128 / steps) = 1 - 2^(-depth · 128 / steps).
      s.a = 1.0 - exp2(-s.a * alphaExponent);
      acc.rgb += (1.0 - acc.a) * s.a * s.rgb;
      acc.a += (1.0 - acc.a) * s.a;
      if (acc.a > 0.985) break;  // early ray termination
    } else if (v >= iso) {
      hitP = p;
      hit = true;
      break;
    }
    prevV = v;
    k += 1.0;
    t = tn + (k + 0.5) * dt;
  }

  if (mode == 0) {
    if (best < -1e29) return vec4(0.0);
    float g = clamp((best - pc.values.z) / max(pc.values.w, 1e-6), 0.0, 1.0);
    return vec4(vec3(g), g * opacity);
  } else if (mode == 1) {
    if (acc.a <= 0.0) return vec4(0.0);
    return vec4(acc.rgb / acc.a, acc.a * opacity);
  }
  if (!hit) return vec4(0.0);
  // Refine the crossing between the previous sample and the hit, once per pixel and
  // outside the loop (lavapipe would run these fetches at every step under a mask).
  if (t > tn + dt) {
    float ta = t - dt, tb = t;
    for (int i = 0; i < 6; ++i) {
      float tm = 0.5 * (ta + tb);
      if (toValue(sampleVolume(o + d * tm + 0.5)) >= iso) tb = tm; else ta = tm;
    }
    hitP = o + d * tb;
  }
  vec3 uvw = hitP + 0.5;
  vec3 h = 1.0 / vec3(textureSize(uVolume, 0));
  vec3 grad = vec3(sampleVolume(uvw + vec3(h.x, 0, 0)) - sampleVolume(uvw - vec3(h.x, 0, 0)),
                   sampleVolume(uvw + vec3(0, h.y, 0)) - sampleVolume(uvw - vec3(0, h.y, 0)),
                   sampleVolume(uvw + vec3(0, 0, h.z)) - sampleVolume(uvw - vec3(0, 0, h.z)));
  // Normal in camera space (gradient transforms with the inverse transpose).
  vec3 n = normalize(transpose(mat3(inv)) * (-grad) + vec3(1e-9));
  vec3 pCam = (inverse(inv) * vec4(hitP, 1.0)).xyz;
  vec3 toEye = normalize(-pCam);
  if (dot(n, toEye) < 0.0) n = -n;
  float lambert = max(dot(n, toEye), 0.0);
  float spec = pow(lambert, 40.0);
  vec3 c = vec3(0.92, 0.86, 0.78) * (0.2 + 0.8 * lambert) + vec3(0.3 * spec);
  return vec4(min(c, vec3(1.0)), opacity);
}
