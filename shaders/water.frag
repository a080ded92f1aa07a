#version 330 core
// The sheet (colour, grain, underlay) and, where the water field passes the threshold,
// water: the sheet seen bent through it, its graded rim, a Fresnel sky, a sharp highlight
// and a soft contact shadow offset away from the light. The water's colour and the
// shadow come worked out at half resolution on the CPU, in one texture (WaterField::shade,
// src/render/water_field.cpp); what needs every pixel (the crisp, antialiased edge) is done
// here.
// Built in variants (the renderer adds #defines after the #version line): SHEET_ONLY
// draws the sheet alone, which the renderer keeps until the view or the sheet changes;
// UNDERLAY adds the image; SHADOW_ONLY darkens the sheet where only a shadow falls;
// WHOLE_FRAME, for water nearly everywhere, draws every pixel in one pass, reading the
// sheet here instead of having it copied in first (on llvmpipe a copy into a window
// costs nearly as much as a pass); with SHEET_IN_FRAMEBUFFER, into a framebuffer object of
// the sheet's own format, the sheet is copied in first (there a plain memory copy) and read
// back from the framebuffer (EXT_shader_framebuffer_fetch): on llvmpipe a texture read
// gathers its texels one lane at a time, the framebuffer is read a block at a time.
// A CPU rasterizer runs every branch of a shader, so variants, not ifs, keep each pass cheap.
#ifdef SHEET_IN_FRAMEBUFFER
#extension GL_EXT_shader_framebuffer_fetch : require
#endif

uniform sampler2D uSurface;  // signed height; water colour or the shadow's light (WaterField::shaded)
uniform sampler2D uGrain;    // tileable grain of the sheet, one texel per canvas unit
uniform float uGrainSize;    // its side, texels
uniform float uGrainLod;     // mipmap level of the grain for this zoom
uniform vec3 uSheetColor;
uniform float uTexture;      // grain strength, 0 to 1
#ifdef UNDERLAY
uniform sampler2D uUnderlay;  // the image under the water
uniform float uUnderlayLod;
uniform float uUnderlayOpacity;
uniform vec2 uUnderlayOrigin;  // canvas position of its top-left corner
uniform vec2 uUnderlaySize;    // its size on the canvas, canvas units
#endif

#ifdef SHEET_ONLY
noperspective in vec2 vCanvas;  // this pixel's canvas point (fullscreen.vert)
#else
noperspective in vec2 vField;  // this pixel's place in the field's textures (tiles.vert)
#endif
#ifdef WHOLE_FRAME
noperspective in vec2 vPixel;  // the framebuffer pixel (tiles.vert)
uniform sampler2D uSheet;  // the sheet as drawn for this view, a texel per pixel
#endif

#ifdef SHEET_IN_FRAMEBUFFER
inout vec4 fragColor;  // the sheet, copied in, read here
#else
out vec4 fragColor;
#endif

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
  return c;
}
#endif

void main() {
#if defined(SHEET_ONLY)
  fragColor = vec4(sheet(vCanvas), 1.0);
#elif defined(SHADOW_ONLY)
  fragColor = vec4(0.0, 0.0, 0.0, 1.0 - texture(uSurface, vField).g);
#else
  vec4 s = texture(uSurface, vField);  // 8-bit encoded (WaterField::shaded)
  // How far inside the water's edge this pixel lies, in pixels (twice that right at it):
  // the encoded height over its change across one pixel.
  float inside = (s.r - 0.5) / max(fwidth(s.r), 1e-5);
  float mask = clamp(inside + 0.5, 0.0, 1.0);
  float lit = s.g;  // outside the water, what the shadow leaves of the sheet's light
  // Where the water meets the sheet its surface stands steepest: the rim's darkest, thin
  // line, fading inwards over a few pixels (the half-resolution colour grades it further,
  // by slope and side).
  vec3 water = s.gba * (0.7 + 0.3 * clamp(inside * 0.4, 0.0, 1.0));
  // Water where the mask is, the sheet darkened by the shadow elsewhere: over the sheet
  // already in the framebuffer, blended (ONE, ONE_MINUS_SRC_ALPHA), or with it read here.
#if defined(SHEET_IN_FRAMEBUFFER)
  vec3 under = fragColor.rgb;
  fragColor = vec4(mix(under * lit, water, mask), 1.0);
#elif defined(WHOLE_FRAME)
  vec3 under = texelFetch(uSheet, ivec2(vPixel), 0).rgb;
  fragColor = vec4(mix(under * lit, water, mask), 1.0);
#else
  fragColor = vec4(water * mask, 1.0 - lit * (1.0 - mask));
#endif
#endif
}
