#version 330 core
// The sheet (colour, grain, underlay) and, where the water field passes the threshold,
// water: the sheet seen bent through it, a tint, a Fresnel rim, a sharp highlight, a dark
// meniscus line at its edge and a soft contact shadow offset away from the light.
// Built in variants (the renderer adds #defines after the #version line): SHEET_ONLY
// draws the sheet alone, which the renderer keeps until the view or the sheet changes;
// UNDERLAY adds the image; SHADOW_ONLY darkens the sheet where only a shadow falls.
// Without SHEET_ONLY, the water tiles read that kept sheet. A CPU
// rasterizer runs every branch of a shader, so variants, not ifs, keep each pass cheap.

uniform sampler2D uSheet;    // the sheet as drawn by the SHEET_ONLY variant, this view
uniform sampler2D uSurface;  // signed height, shadow, slope (surface.frag)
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

uniform vec2 uCenter;       // canvas point at the framebuffer's centre
uniform float uZoom;        // framebuffer pixels per canvas unit
uniform vec2 uFramebuffer;  // pixels
uniform float uFieldScale;  // field texels per framebuffer pixel
uniform float uMargin;      // field texels around the framebuffer's area
uniform vec2 uFieldSize;    // texels

uniform float uThreshold;  // field value at the water's edge
uniform float uHeightCap;  // the height large drops flatten to, canvas units
uniform vec2 uLightFlat;   // towards the light along the sheet, unit length (y down)
uniform vec3 uHalfway;     // unit vector halfway between the light and the eye (above)
uniform vec3 uTint;
uniform float uTintStrength;
uniform float uRefraction;
uniform float uSpecular;

out vec4 fragColor;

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
  vec2 screen = vec2(gl_FragCoord.x, uFramebuffer.y - gl_FragCoord.y);  // y down
  vec2 canvas = uCenter + (screen - 0.5 * uFramebuffer) / uZoom;
#if defined(SHEET_ONLY)
  fragColor = vec4(sheet(canvas), 1.0);
#elif defined(SHADOW_ONLY)
  vec2 texel = screen * uFieldScale + uMargin;
  fragColor = vec4(0.0, 0.0, 0.0,
                   texture(uSurface, vec2(texel.x / uFieldSize.x, 1.0 - texel.y / uFieldSize.y)).g);
#else
  vec2 texel = screen * uFieldScale + uMargin;
  vec2 uv = vec2(texel.x / uFieldSize.x, 1.0 - texel.y / uFieldSize.y);

  vec4 s = texture(uSurface, uv);  // 8-bit encoded (surface.frag)
  float signedHeight = (s.r - 0.5) * 2.0 * uHeightCap;
  vec2 slope = (s.ba - 0.5) * 4.0;
  float aa = max(fwidth(signedHeight), 1e-4);
  float inside = signedHeight / aa;  // about the distance inside the edge, pixels (2x, near it)
  float mask = clamp(inside + 0.5, 0.0, 1.0);
  float shadow = s.g;
  float h = max(signedHeight, 0.0);
  vec3 n = normalize(vec3(-slope, 1.0));

  // Refraction: the sheet is seen displaced towards the drop's centre, as through a lens.
  // The kept sheet has one texel per pixel: read whole texels (a filtered read costs a CPU
  // rasterizer several times more, and the lens's shift is what shows).
  vec2 bend = -n.xy * (h * uRefraction * 1.4 * uZoom);  // pixels, y down
  ivec2 at = clamp(ivec2(gl_FragCoord.xy + vec2(bend.x, -bend.y)), ivec2(0),
                   textureSize(uSheet, 0) - 1);
  vec3 seen = texelFetch(uSheet, at, 0).rgb;
  // Light focused by the drop brightens the side away from the light (a caustic); the
  // rim towards the light, where the surface bends the most light away, is the darkest.
  vec2 outward = n.xy * inversesqrt(max(dot(n.xy, n.xy), 1e-8));
  float towards = dot(outward, uLightFlat);  // 1 on the light's side of the drop
  float thick = clamp(h / uHeightCap, 0.0, 1.0);
  seen *= 1.0 + 0.9 * clamp(-towards, 0.0, 1.0) * thick * (1.0 - n.z * n.z) * 3.0;
  // Water on a light sheet reads a little darker than the sheet (it reflects the room,
  // not the sky), which is also what lets the highlight stand out.
  vec3 water = 0.86 * seen * mix(vec3(1.0), uTint, uTintStrength * (0.4 + 0.6 * thick));

  // Steep rims bend light from far away: darker, most on the light's side; then the thin
  // meniscus line where the water meets the sheet.
  float steep = 1.0 - n.z;
  water *= 1.0 - (0.3 + 0.3 * max(towards, 0.0)) * smoothstep(0.1, 0.6, steep);
  water *= 1.0 - 0.5 * (1.0 - smoothstep(1.0, 4.0, inside));

  // Fresnel (Schlick, R0 = 0.02 for water): the rim reflects a soft sky, brighter towards
  // the light. Looking straight down, cos θ = n.z.
  float m = 1.0 - n.z, m2 = m * m;
  float fresnel = 0.02 + 0.98 * m2 * m2 * m;
  vec3 env = mix(vec3(0.35, 0.37, 0.40), vec3(1.0), smoothstep(-0.6, 0.9, towards));
  water = mix(water, env, clamp(fresnel, 0.0, 1.0));

  // A sharp highlight with a faint glow around it (Blinn-Phong, half vector); powers by
  // squaring, cheaper than pow() on a CPU rasterizer.
  float nh = max(dot(n, uHalfway), 0.0);
  float p2 = nh * nh, p4 = p2 * p2, p8 = p4 * p4, p16 = p8 * p8, p32 = p16 * p16;
  float p64 = p32 * p32, p128 = p64 * p64, p256 = p128 * p128;
  water += uSpecular * (3.0 * p256 + 0.5 * p64 * thick + 0.1 * p16);

  // Over the sheet already in the framebuffer, blended (ONE, ONE_MINUS_SRC_ALPHA):
  // water where the mask is, the sheet darkened by the shadow elsewhere.
  fragColor = vec4(water * mask, 1.0 - (1.0 - shadow) * (1.0 - mask));
#endif
}
