#version 330 core
// The GPU backend's surface: the water's signed height and slope from the field, per texel,
// encoded as WaterField::surface() holds them (water_field.cpp's heightsBand and
// surfaceBand, line for line, and rounded to bytes the same way).
uniform sampler2D uField;   // the field and the field times the height (splat.frag)
uniform float uHeightCap;   // the height large drops flatten to, canvas units
uniform float uCanvasScale;  // field texels per canvas unit
out vec4 fragColor;

const float kThreshold = 0.1;
const float kContactSlope = 1.2;

ivec2 clampToField(ivec2 p) {
  return clamp(p, ivec2(0), textureSize(uField, 0) - 1);
}
float fieldAt(ivec2 p) {
  return texelFetch(uField, clampToField(p), 0).r;
}
float q8(float v) {  // as 8 bits, rounded as the CPU rounds
  return floor(clamp(v, 0.0, 1.0) * 255.0 + 0.5) / 255.0;
}

float waterHeight(float f, float fh, float edge, float cap) {
  float w = min((sqrt(sqrt(f)) - edge) / (1.0 - edge), 1.0);
  float h = fh / f * sqrt(max(w, 0.0)) / cap;
  return cap * h / sqrt(1.0 + h * h);
}

// The signed height at p: inside the water, its height, no steeper than kContactSlope
// from the edge; outside, the field's shortfall below the threshold.
float plain(ivec2 p) {
  vec2 v = texelFetch(uField, clampToField(p), 0).rg;
  float f = max(v.r, kThreshold);
  float gx = fieldAt(p + ivec2(1, 0)) - fieldAt(p - ivec2(1, 0));
  float gy = fieldAt(p + ivec2(0, 1)) - fieldAt(p - ivec2(0, 1));
  float fall = 0.5 * sqrt(gx * gx + gy * gy) * uCanvasScale;
  float toEdge = (f - kThreshold) / max(fall, 1e-12);
  float edge = sqrt(sqrt(kThreshold));
  float inside = min(waterHeight(f, v.g, edge, uHeightCap), kContactSlope * toEdge) + 1e-3;
  return v.r >= kThreshold ? inside : (v.r - kThreshold) * (uHeightCap / kThreshold);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(uField, 0);
  // The field's outermost texels are dry, flat: no slope can be taken there.
  if (p.x == 0 || p.y == 0 || p.x == size.x - 1 || p.y == size.y - 1) {
    fragColor = vec4(0.0, 0.0, 128.0 / 255.0, 128.0 / 255.0);
    return;
  }
  float perTexel = 0.5 * uCanvasScale;
  float perHeight = 0.5 / uHeightCap;
  float dx = max(plain(p + ivec2(1, 0)), 0.0) - max(plain(p - ivec2(1, 0)), 0.0);
  float dy = max(plain(p - ivec2(0, 1)), 0.0) - max(plain(p + ivec2(0, 1)), 0.0);
  fragColor = vec4(q8(0.5 + plain(p) * perHeight), 0.0, q8(0.5 + 0.25 * dx * perTexel),
                   q8(0.5 + 0.25 * dy * perTexel));
}
