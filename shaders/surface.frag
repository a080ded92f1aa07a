#version 330 core
// The water's surface at the field's (reduced) resolution, so that the costly part runs on
// a quarter of the pixels. Red: a signed height (canvas units) whose zero is the water's
// edge (the height inside, the field's shortfall outside, scaled), so that interpolating
// it finds the edge between texels; green: the contact shadow's darkness (0 to 1);
// blue, alpha: the height's slope (dh/dx, dh/dy, canvas axes with y down).
uniform sampler2D uField;  // red: water field, green: field x height; mipmapped
uniform float uThreshold;  // field value at the water's edge
uniform float uHeightCap;  // the height large drops flatten to, canvas units
uniform float uTexelSize;  // canvas units per field texel
uniform vec2 uShadowShift; // texture units from a point to the water that shades it
uniform float uShadow;     // darkness of the shadow, 0 to 1
out vec4 fragSurface;

// 0 at the edge, rising steeply (like a drop's contact angle), then rounding off; drops
// taller than the cap flatten to it, so large drops have flat tops.
float height(vec2 f) {
  float u = clamp((f.r - uThreshold) / (1.0 - uThreshold), 0.0, 1.0);
  float h = f.g / max(f.r, 1e-4) * sqrt(u) / uHeightCap;
  return uHeightCap * h / sqrt(1.0 + h * h);  // a cheap tanh-like knee
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec2 f = texelFetch(uField, p, 0).rg;
  // Texture rows run bottom-up, canvas y down: the row above is the smaller y.
  float hL = height(texelFetch(uField, p + ivec2(-1, 0), 0).rg);
  float hR = height(texelFetch(uField, p + ivec2(1, 0), 0).rg);
  float hUp = height(texelFetch(uField, p + ivec2(0, 1), 0).rg);
  float hDown = height(texelFetch(uField, p + ivec2(0, -1), 0).rg);
  vec2 slope = vec2(hR - hL, hDown - hUp) / (2.0 * uTexelSize);
  float signedHeight = f.r >= uThreshold ? height(f) + 1e-3
                                         : (f.r - uThreshold) * (uHeightCap / uThreshold);
  // Water towards the light shades the sheet here, softened by a blurred (mipmap) level.
  vec2 uv = gl_FragCoord.xy / vec2(textureSize(uField, 0));
  float shade = textureLod(uField, uv + uShadowShift, 1.6).r;
  float shadow = uShadow * 0.45 * smoothstep(0.25 * uThreshold, 1.6 * uThreshold, shade);
  fragSurface = vec4(signedHeight, shadow, slope);
}
