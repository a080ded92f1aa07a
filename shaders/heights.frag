#version 330 core
// The GPU backend's signed height of the water from the field, per texel, as
// WaterField::heightsBand (water_field.cpp) works it out, line for line; field.frag takes
// the slope from it.
uniform sampler2D uField;   // the field and the field times the height (splat.frag)
uniform float uHeightCap;   // the height large drops flatten to, canvas units
uniform float uCanvasScale;  // field texels per canvas unit
out float fragHeight;

// WaterField's, defined by the renderer from water_field.h.
const float kThreshold = K_THRESHOLD;
const float kContactSlope = K_CONTACT_SLOPE;
const float kSpreadHeight = K_SPREAD_HEIGHT;
const float kPoolTop = K_POOL_TOP;

ivec2 clampToField(ivec2 p) {
  return clamp(p, ivec2(0), textureSize(uField, 0) - 1);
}
float fieldAt(ivec2 p) {
  return texelFetch(uField, clampToField(p), 0).r;
}

float waterHeight(float f, float fh, float edge, float cap) {
  float w = min((sqrt(sqrt(f)) - edge) / (1.0 - edge), 1.0);
  float mean = fh / f / cap;
  float h = mean * sqrt(max(w, 0.0));
  float top = 1.0 - (1.0 - kPoolTop) * clamp((mean - 1.0) * (1.0 / (kSpreadHeight - 1.0)), 0.0, 1.0);  // poolShare
  return cap * top * h / sqrt(1.0 + h * h);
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
  fragHeight = plain(ivec2(gl_FragCoord.xy));
}
