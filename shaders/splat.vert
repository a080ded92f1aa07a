#version 330 core
// The GPU backend's field: one quad per splat (instanced), covering the kernel's support in
// the field's texels, as WaterField::splat does on the CPU (water_field.cpp).
layout(location = 0) in vec2 aCorner;  // the quad's corner, -1 or 1 each way
layout(location = 1) in vec4 aSplat;   // canvas x, y, support radius, weight (FieldSplat)
layout(location = 2) in float aHeight;  // the water's height there
#ifdef INK
layout(location = 3) in vec3 aInk;  // the splat's ink (InkSplat)
flat out vec3 vInk;
#endif
uniform vec3 uMap;         // canvas to field texels: scale, offset x, offset y (FieldMapping)
uniform vec2 uFieldSize;   // texels
flat out vec4 vKernel;     // 0.5 − centre x, centre y (texels, rows bottom-up), 1 / r², weight
flat out float vHeight;

void main() {
  float cx = aSplat.x * uMap.x + uMap.y;
  float cy = uFieldSize.y - (aSplat.y * uMap.x + uMap.z);
  // At least a texel wide, so that a drop smaller than a texel still shows.
  float r = max(aSplat.z * uMap.x, 1.0);
  vec2 corner = vec2(cx, cy) + aCorner * r;
  gl_Position = vec4(corner / uFieldSize * 2.0 - 1.0, 0.0, 1.0);
  vKernel = vec4(0.5 - cx, cy, 1.0 / (r * r), aSplat.w);
  vHeight = aHeight;
#ifdef INK
  vInk = aInk;
#endif
}
