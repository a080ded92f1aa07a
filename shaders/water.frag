#version 330 core
// The sheet (colour, grain, underlay) and, where the water field passes the threshold,
// water: the sheet seen through it at this pixel, bent by the surface's slope, times the
// gain (what the lens, the rim and the tint leave of it, and the light the surface
// reflects: the sky near the rim facing the light, the highlight); the contact line,
// darker where the rim is dark (away from the light); and outside the water the soft
// contact shadow. The height and the gain come worked out at half resolution, in one
// texture (WaterField::shade on the CPU, or surface.frag on the GPU); what needs every
// pixel (the sheet seen through the water, the crisp antialiased edge) is done here.
// Built in variants (the renderer adds #defines after the #version line): SHEET_ONLY
// draws the sheet alone, which the renderer keeps until the view or the sheet changes;
// UNDERLAY adds the image; STAIN the ink dried on the sheet (its absorbance, worked out at
// the field's resolution: buildStainField, or splat.frag's INK variant); SHADOW_ONLY darkens the sheet where only a shadow falls;
// WHOLE_FRAME, for water nearly everywhere and for the GPU backend, draws every pixel in
// one pass (without it, the pass draws tiles over the sheet copied in first, blended).
// A CPU rasterizer runs every branch of a shader, so variants, not ifs, keep each pass cheap.

uniform sampler2D uSurface;  // signed height; the sheet's gain, or the shadow's light (shaded)
uniform sampler2D uGrain;    // tileable grain of the sheet, one texel per canvas unit
uniform float uGrainSize;    // its side, texels
uniform float uGrainLod;     // mipmap level of the grain for this zoom
uniform vec3 uSheetColor;
uniform float uTexture;      // grain strength, 0 to 1
uniform float uBend;         // framebuffer pixels the sheet is displaced by under a full height
uniform float uHeightSlope;  // the slope of the surface per unit of its encoded height a pixel
uniform vec2 uLightFlat;     // towards the light along the sheet, unit, framebuffer axes (y up)
uniform vec2 uSheetLast;     // the sheet's last texel, x and y (it is the frame's size)
#ifdef UNDERLAY
uniform sampler2D uUnderlay;  // the image under the water
uniform float uUnderlayLod;
uniform float uUnderlayOpacity;
uniform vec2 uUnderlayOrigin;  // canvas position of its top-left corner
uniform vec2 uUnderlaySize;    // its size on the canvas, canvas units
#endif

#ifdef STAIN
uniform sampler2D uStain;  // the stain's absorbance, red, green, blue, on the field's texels
uniform vec3 uStainMap;    // canvas to those texels: scale, offset x, offset y (FieldMapping)
uniform vec2 uStainSize;   // texels
#endif

#ifdef SHEET_ONLY
noperspective in vec2 vCanvas;  // this pixel's canvas point (fullscreen.vert)
#else
noperspective in vec2 vField;  // this pixel's place in the field's textures (tiles.vert)
noperspective in vec2 vPixel;  // the framebuffer pixel (tiles.vert)
uniform sampler2D uSheet;  // the sheet as drawn for this view, a texel per pixel
#endif

out vec4 fragColor;

// The encoding of WaterField::shaded (water_field.h's, defined by the renderer).
const float kSheetGainRange = K_SHEET_GAIN_RANGE;
const float kKneeByte = K_GAIN_KNEE / K_SHEET_GAIN_RANGE;  // where the coarser steps begin
vec3 decodeGain(vec3 v) {  // encodeGain's inverse (water_field.h)
  return kSheetGainRange * v + (K_GAIN_ABOVE_KNEE - kSheetGainRange) * max(v - kKneeByte, 0.0);
}

#ifdef SHEET_ONLY
vec3 sheet(vec2 p) {
  // The grain texture holds a fine tooth and a broad, faint mottling (water_renderer.cpp).
  float grain = textureLod(uGrain, p / uGrainSize, uGrainLod).r - 0.5;
  vec3 c = uSheetColor * (1.0 + uTexture * 0.15 * grain);
#ifdef UNDERLAY
  vec2 t = (p - uUnderlayOrigin) / uUnderlaySize;
  vec4 u = textureLod(uUnderlay, t, uUnderlayLod);
  // Multiplied, as if printed on the sheet: dark lines stay dark under the water.
  float inside = step(0.0, t.x) * step(0.0, t.y) * step(t.x, 1.0) * step(t.y, 1.0);
  c *= mix(vec3(1.0), u.rgb, uUnderlayOpacity * u.a * inside);
#endif
#ifdef STAIN
  // The ink dried on the sheet: light through its absorbance (rows of the field bottom-up).
  vec2 s = vec2(p.x * uStainMap.x + uStainMap.y, uStainSize.y - (p.y * uStainMap.x + uStainMap.z));
  c *= exp(-texture(uStain, s / uStainSize).rgb);
#endif
  return c;
}
#endif

void main() {
#if defined(SHEET_ONLY)
  fragColor = vec4(sheet(vCanvas), 1.0);
#elif defined(SHADOW_ONLY)
  fragColor = vec4(0.0, 0.0, 0.0, 1.0 - kSheetGainRange * texture(uSurface, vField).g);
#else
  vec4 s = texture(uSurface, vField);
  // The encoded height's change across a pixel: how far inside the water's edge this pixel
  // lies, in pixels (twice that right at it), and the surface's slope.
  vec2 change = vec2(dFdx(s.r), dFdy(s.r));
  float perChange = 1.0 / max(abs(change.x) + abs(change.y), 1e-5);
  float inside = (s.r - 0.5) * perChange;
  float mask = clamp(inside + 0.5, 0.0, 1.0);
  vec3 gain = decodeGain(s.gba);  // outside the water, the light the shadow leaves
  // The sheet seen through the water, displaced towards the drop's middle as through a
  // lens, by the surface's slope times its height (none at the edge and outside, where
  // this is the sheet at this pixel). Framebuffer axes: y up. The slope, not the normal's
  // tilt (slope / √(1 + slope²)): the same where the surface is nearly level, a little more
  // on the rim, and on llvmpipe the normalization cost the pass a tenth of its time.
  float thick = clamp((s.r - 0.5) * 2.0, 0.0, 1.0);
  vec2 bend = change * (uHeightSlope * thick * uBend);
  ivec2 at = ivec2(clamp(vPixel + bend, vec2(0.0), uSheetLast));
  vec3 seen = texelFetch(uSheet, at, 0).rgb;
  // The contact line: the surface at its steepest, a thin line fading inwards over a few
  // pixels, dark on the rim away from the light (where the height rises towards the light:
  // it refracts the dim room beyond) and faint on the rim facing it, whatever the drop's
  // size on screen: a drop a few pixels across is a dark far edge and its glint.
  float rimDark = clamp(0.186 + 0.42 * perChange * dot(change, uLightFlat), 0.06, 0.48);
  float line = 1.0 - rimDark * (1.0 - clamp(inside * 0.4, 0.0, 1.0));
  vec3 water = seen * gain * line;
#if defined(WHOLE_FRAME)
  fragColor = vec4(mix(seen * gain.g, water, mask), 1.0);
#else
  // Over the sheet already in the framebuffer, blended (ONE, ONE_MINUS_SRC_ALPHA).
  fragColor = vec4(water * mask, 1.0 - gain.g * (1.0 - mask));
#endif
#endif
}
