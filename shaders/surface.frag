#version 330 core
// The GPU backend's optics: per field texel, from the surface (field.frag), the gain of the
// sheet seen through the water with the light reflected added as a gain of the sheet's
// colour, and outside the water the light the contact shadow leaves; encoded as
// WaterField::shaded() holds them. WaterField::shadeBand
// (src/render/water_field.cpp) is the same on the CPU, line for line: change both.
uniform sampler2D uHeights;  // the surface: signed height, -, slope x, slope y (field.frag)
uniform vec2 uShift;         // field texels from a point to the water that shades it
uniform float uShadowDepth;
uniform vec2 uLightFlat;     // towards the light along the sheet, unit (canvas axes, y down)
uniform vec3 uHalfway;       // unit, halfway between the light and the eye
uniform vec3 uTint;
uniform float uTintStrength;
uniform float uSpecular;
uniform vec3 uSheetColor;
uniform float uSky;          // the sky's light, times a white sheet's
#ifdef INK
// The INK variant: the pigment field Σ ink·K and the field Σ K (splat.frag's INK variant).
uniform sampler2D uInk;
uniform sampler2D uWaterField;  // the field and field x height (splat.frag)
uniform float uHeightCap;
const float kThicknessPerCap = K_THICKNESS_PER_CAP;
const float kSpreadHeight = K_SPREAD_HEIGHT;
const float kPoolInkDepth = K_POOL_INK_DEPTH;
#endif
out vec4 shaded;

// water_field.h's, defined by the renderer.
const float kSheetGainRange = K_SHEET_GAIN_RANGE;
const float kMirrorDown = K_MIRROR_DOWN;
const float kMirrorRim = K_MIRROR_RIM;
const float kSkyTowardsLight = K_SKY_TOWARDS_LIGHT;
const float kSteepest = 1.0 - 1.0 / sqrt(1.0 + K_RIM_SLOPE * K_RIM_SLOPE);
const float inv255 = 1.0 / 255.0;

float q8(float v) {  // as 8 bits, rounded as the CPU rounds
  return floor(clamp(v, 0.0, 1.0) * 255.0 + 0.5) * inv255;
}
vec3 encodeGain(vec3 g) {  // water_field.h's
  return min(g, vec3(K_GAIN_KNEE)) * (1.0 / kSheetGainRange) +
         max(g - K_GAIN_KNEE, 0.0) * (1.0 / K_GAIN_ABOVE_KNEE);
}
float sstep(float e0, float e1, float x) {  // smoothstep, as water_field.cpp's
  float t = clamp((x - e0) * (1.0 / (e1 - e0)), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}
vec4 bytesAt(ivec2 p) {  // the surface's bytes, 0 to 255
  return floor(texelFetch(uHeights, clamp(p, ivec2(0), textureSize(uHeights, 0) - 1), 0) * 255.0 + 0.5);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  // The shadow: the surface's red read bilinearly uShift texels away.
  vec2 f = floor(uShift);
  vec2 w = uShift - f;
  ivec2 d = ivec2(f);
  float a = bytesAt(p + d).r, b = bytesAt(p + d + ivec2(1, 0)).r;
  float c = bytesAt(p + d + ivec2(0, 1)).r, e = bytesAt(p + d + ivec2(1, 1)).r;
  float shade = ((1.0 - w.y) * ((1.0 - w.x) * a + w.x * b) + w.y * ((1.0 - w.x) * c + w.x * e)) * inv255;
  float toGain = 1.0 / kSheetGainRange;
  float grey = q8((1.0 - uShadowDepth * sstep(0.08, 0.56, shade)) * toGain);
  vec4 here = bytesAt(p);
  float red = here.r * inv255;
  if (here.r <= 127.0) {
    shaded = vec4(red, grey, grey, grey);
    return;
  }
  float sx = (128.0 - here.b) * (1.0 / 63.5);
  float sy = (128.0 - here.a) * (1.0 / 63.5);
  float norm = 1.0 / sqrt(sx * sx + sy * sy + 1.0);
  float n0 = sx * norm, n1 = sy * norm, n2 = norm;
  float t = clamp((red - 0.5) * 2.0, 0.0, 1.0);
  float level = 1.0 / sqrt(max(n0 * n0 + n1 * n1, 1e-8));
  float towards = (n0 * uLightFlat.x + n1 * uLightFlat.y) * level;
  float away = clamp(-towards, 0.0, 1.0);
  float rim = sstep(0.0, kSteepest, 1.0 - n2);
  float rim2 = rim * rim;
  float dark = rim2 * (0.12 + 0.7 * away);
  float crescent = away * min(4.0 * t, 1.0) * sstep(0.05, 0.25, rim) * (1.0 - sstep(0.3, 0.6, rim));
  float fresnel = kMirrorDown + kMirrorRim * rim2 * rim;
  float ra = 2.0 * n2 * (n0 * uLightFlat.x + n1 * uLightFlat.y);
  float above = uSky * clamp(1.0 + kSkyTowardsLight * ra, 0.1, 2.0);
  float beyond = 0.1 + 1.05 * sstep(-0.4, 0.9, towards);
  float sky = above + (beyond - above) * rim;
  float k = uTintStrength * (0.4 + 0.6 * t);
  float gain = (1.0 - dark) * (1.0 + 0.5 * crescent) * (1.0 - fresnel);
  float nh = max(n0 * uHalfway.x + n1 * uHalfway.y + n2 * uHalfway.z, 0.0);
  float p2 = nh * nh, p4 = p2 * p2, p8 = p4 * p4, p16 = p8 * p8, p32 = p16 * p16;
  float hz2 = uHalfway.z * uHalfway.z, hz4 = hz2 * hz2, hz8 = hz4 * hz4, hz16 = hz8 * hz8;
  float level64 = hz16 * hz16 * hz16 * hz16;
  float glint = max(p32 * p32 - level64, 0.0);
  float reflected = fresnel * sky + uSpecular * 2.0 * glint;
  vec3 through = gain * (1.0 + (uTint - 1.0) * k);
#ifdef INK
  // The ink here (pigment field over field) through the water's thickness.
  vec4 ink = texelFetch(uInk, p, 0);
  vec2 water = texelFetch(uWaterField, p, 0).rg;
  float field = max(ink.a, 1e-12);
  float pool = clamp((water.g / field / uHeightCap - 1.0) * (1.0 / (kSpreadHeight - 1.0)), 0.0, 1.0);
  float depth = kThicknessPerCap * t * (1.0 + kPoolInkDepth * pool) / field;
  through *= exp(-ink.rgb * depth);
#endif
  // The light reflected added to the light through the water in linear light (squared).
  vec3 sheet = max(uSheetColor, vec3(0.1));
  vec3 seen = sheet * through;
  vec3 tinted = encodeGain(sqrt(seen * seen + reflected) * (1.0 / sheet));
  shaded = vec4(red, q8(tinted.r), q8(tinted.g), q8(tinted.b));
}
