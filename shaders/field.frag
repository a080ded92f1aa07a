#version 330 core
// The GPU backend's surface: the water's signed height (heights.frag) and its slope,
// smoothed over a texel either way, per texel, encoded as WaterField::surface() holds them
// (water_field.cpp's surfaceBand, line for line, and rounded to bytes the same way).
uniform sampler2D uPlain;    // the signed height (heights.frag)
uniform float uHeightCap;    // the height large drops flatten to, canvas units
uniform float uCanvasScale;  // field texels per canvas unit
out vec4 fragColor;

float q8(float v) {  // as 8 bits, rounded as the CPU rounds
  return floor(clamp(v, 0.0, 1.0) * 255.0 + 0.5) / 255.0;
}

float signed8(float s) {  // 128 + 127·s, as water_field.cpp's signed8
  return floor(128.0 + 127.0 * clamp(s, -1.0, 1.0) + 0.5) / 255.0;
}

ivec2 at;  // this texel
// The height above the sheet at (i, j − 2) texels from this one (0 outside the water).
float p(int j, int i) {
  return max(texelFetch(uPlain, at + ivec2(i, j - 2), 0).r, 0.0);
}
// Down the rows at column i: [1 2 1] (for the slope along x), [1 2 0 −2 −1] (along y).
float blurred(int i) {
  return p(1, i) + 2.0 * p(2, i) + p(3, i);
}
float across(int i) {
  return p(0, i) + 2.0 * p(1, i) - 2.0 * p(3, i) - p(4, i);
}

void main() {
  at = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(uPlain, 0);
  // The field's outermost two texels are dry, flat: the stencil does not fit there.
  if (at.x < 2 || at.y < 2 || at.x > size.x - 3 || at.y > size.y - 3) {
    fragColor = vec4(0.0, 0.0, 128.0 / 255.0, 128.0 / 255.0);
    return;
  }
  float perTexel = 0.5 * uCanvasScale;
  float perHeight = 0.5 / uHeightCap;
  float dx = (blurred(2) + 2.0 * blurred(1) - 2.0 * blurred(-1) - blurred(-2)) * (1.0 / 16.0);
  float dy = (across(-1) + 2.0 * across(0) + across(1)) * (1.0 / 16.0);
  float h = texelFetch(uPlain, at, 0).r;
  fragColor = vec4(q8(0.5 + h * perHeight), 0.0, signed8(0.5 * dx * perTexel),
                   signed8(0.5 * dy * perTexel));
}
