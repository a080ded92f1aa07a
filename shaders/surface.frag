#version 330 core
// The water's surface at the field's (reduced) resolution, so that the costly part runs on
// a quarter of the pixels. Red: a signed height (canvas units) whose zero is the water's
// edge (the height inside, the field's shortfall outside, scaled), so that interpolating
// it finds the edge between texels; green: the contact shadow's darkness (0 to 1);
// blue, alpha: the height's slope (dh/dx, dh/dy, canvas axes with y down; 1/4 a unit). The
// SHADOW_ONLY variant, for tiles that only a shadow reaches, writes the shadow alone.
uniform sampler2D uField;  // red: water field, green: field x height; mipmapped
uniform float uThreshold;  // field value at the water's edge
uniform float uHeightCap;  // the height large drops flatten to, canvas units
uniform float uTexelSize;  // canvas units per field texel
uniform vec2 uShadowShift; // texture units from a point to the water that shades it
uniform float uShadow;     // darkness of the shadow, 0 to 1
out vec4 fragSurface;

// The water's height from a field sample. For one kernel (1 − r²/R²)³ cut at T,
// w = (f^¼ − T^¼) / (1 − T^¼) falls from 1 at the centre to 0 at the edge, close to
// 1 − (r / edge)²; h = H·√w is a drop with a contact angle at its rim and a round top
// (the highlight sits about halfway out). Where kernels add up (pools, merged drops) w
// passes 1 and the top is flat. Drops taller than the cap flatten to it: large drops are
// flatter than small ones. (Square roots only: pow() costs a CPU rasterizer ten times more.)
float height(vec2 f, float edge) {
  float w = clamp((sqrt(sqrt(max(f.r, 0.0))) - edge) / (1.0 - edge), 0.0, 1.0);
  float h = f.g / max(f.r, 1e-4) * sqrt(w) / uHeightCap;
  return uHeightCap * h * inversesqrt(1.0 + h * h);  // a cheap tanh-like knee
}

void main() {
  // Water towards the light shades the sheet here, softened by a blurred (mipmap) level.
  vec2 uv = gl_FragCoord.xy / vec2(textureSize(uField, 0));
  float shade = textureLod(uField, uv + uShadowShift, 2.0).r;
  float shadow = uShadow * 0.45 * smoothstep(0.3 * uThreshold, 2.5 * uThreshold, shade);
#ifdef SHADOW_ONLY
  fragSurface = vec4(0.0, shadow, 0.5, 0.5);
#else
  ivec2 p = ivec2(gl_FragCoord.xy);
  float edge = sqrt(sqrt(uThreshold));
  vec2 f = texelFetch(uField, p, 0).rg;
  // Texture rows run bottom-up, canvas y down: the row above is the smaller y.
  float hL = height(texelFetch(uField, p + ivec2(-1, 0), 0).rg, edge);
  float hR = height(texelFetch(uField, p + ivec2(1, 0), 0).rg, edge);
  float hUp = height(texelFetch(uField, p + ivec2(0, 1), 0).rg, edge);
  float hDown = height(texelFetch(uField, p + ivec2(0, -1), 0).rg, edge);
  vec2 slope = vec2(hR - hL, hDown - hUp) / (2.0 * uTexelSize);
  float signedHeight = f.r >= uThreshold ? height(f, edge) + 1e-3
                                         : (f.r - uThreshold) * (uHeightCap / uThreshold);
  fragSurface = vec4(0.5 + 0.5 * signedHeight / uHeightCap, shadow, 0.5 + slope * 0.25);
#endif
}
