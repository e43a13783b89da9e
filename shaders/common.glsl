// Shared helpers. Pixel (0,0) is the centre of the top-left pixel, so pixel
// coordinate p maps to NDC 2*(p+0.5)/size - 1 (Vulkan: y down, depth 0..1).
vec2 pixelToNdc(vec2 px, vec2 viewport) { return 2.0 * (px + 0.5) / viewport - 1.0; }
