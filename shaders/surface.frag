#version 330 core
// The water's surface and its colour at the field's (reduced) resolution, so that the
// costly part runs on a quarter of the pixels; water.frag adds what needs every pixel
// (the crisp edge and its dark meniscus line) and lays the result over the sheet.
// One RGBA8 texel, so that water.frag reads a single texture (on a CPU rasterizer each
// read of every pixel of the frame costs about a millisecond):
//   red: the signed height (canvas units, encoded) whose zero is the water's edge, as the
//     CPU worked it out (src/render/water_field.h), so that interpolating it finds the
//     edge between texels;
//   green, blue, alpha: where the texel lies inside the water, the water's colour (the
//     sheet seen bent through it, tinted, lit); outside, the light the contact shadow
//     leaves on the sheet, 1 − darkness, as grey. The water hides the shadow and the
//     sheet shows no water colour, so one texel needs only one of the two; a pixel within
//     a texel of the edge reads a blend of both, which its meniscus line covers.
// The SHADOW_ONLY variant, for tiles that only a shadow reaches, writes the shadow alone.
uniform sampler2D uHeight;       // signed height, crease, slope (encoded): a texel per texel
uniform sampler2D uShadowField;  // the field's mean over 4x4 texels, read bilinearly
uniform sampler2D uSheet;        // the sheet as drawn for this view, a texel per pixel
uniform float uThreshold;  // field value at the water's edge
uniform float uHeightCap;  // the height large drops flatten to, canvas units
uniform float uZoom;       // framebuffer pixels per canvas unit
uniform vec2 uShadowShift; // texture units from a point to the water that shades it
uniform float uShadow;     // darkness of the shadow, 0 to 1
uniform vec2 uLightFlat;   // towards the light along the sheet, unit length (y down)
uniform vec3 uHalfway;     // unit vector halfway between the light and the eye (above)
uniform vec3 uTint;
uniform float uTintStrength;
uniform float uRefraction;
uniform float uSpecular;
in vec2 vField;  // this texel's place in the field's textures (tiles.vert)
in vec2 vPixel;  // and in the framebuffer, pixels, y up
out vec4 fragSurface;

void main() {
  // Water towards the light shades the sheet here, softened by the coarse field.
  float shade = texture(uShadowField, vField + uShadowShift).r;
  float shadow = uShadow * 0.45 * smoothstep(0.3 * uThreshold, 2.5 * uThreshold, shade);
#ifdef SHADOW_ONLY
  fragSurface = vec4(0.0, vec3(1.0 - shadow));
#else
  vec4 surface = texelFetch(uHeight, ivec2(gl_FragCoord.xy), 0);  // encoded: water_field.h
  vec3 n = normalize(vec3((0.5 - surface.ba) * 4.0, 1.0));
  float h = max((surface.r - 0.5) * 2.0 * uHeightCap, 0.0);
  float thick = clamp(h / uHeightCap, 0.0, 1.0);
  float crease = surface.g;  // the line where two bodies of water meet

  // Refraction: the sheet is seen displaced towards the drop's centre, as through a lens
  // (read here, at half resolution, it is also a little softened, as through water).
  vec2 bend = -n.xy * (h * uRefraction * 1.4 * uZoom);  // pixels, y down
  ivec2 at = clamp(ivec2(vPixel + vec2(bend.x, -bend.y)), ivec2(0), textureSize(uSheet, 0) - 1);
  vec3 seen = texelFetch(uSheet, at, 0).rgb;

  // Light focused by the drop brightens the side away from the light (a caustic); the
  // rim towards the light, where the surface bends the most light away, is the darkest.
  vec2 outward = n.xy * inversesqrt(max(dot(n.xy, n.xy), 1e-8));
  float towards = dot(outward, uLightFlat);  // 1 on the light's side of the drop
  seen *= 1.0 + 0.9 * clamp(-towards, 0.0, 1.0) * thick * (1.0 - n.z * n.z) * 3.0;
  // Water on a light sheet reads a little darker than the sheet (it reflects the room,
  // not the sky), which is also what lets the highlight stand out.
  vec3 water = 0.86 * seen * mix(vec3(1.0), uTint, uTintStrength * (0.4 + 0.6 * thick));
  // Steep rims bend light from far away: darker, most on the light's side.
  float steep = 1.0 - n.z;
  water *= 1.0 - (0.3 + 0.3 * max(towards, 0.0)) * smoothstep(0.1, 0.6, steep);
  water *= 1.0 - 0.5 * crease;

  // Fresnel (Schlick, R0 = 0.02 for water): the rim reflects a soft sky, brighter towards
  // the light. Looking straight down, cos θ = n.z.
  float m = 1.0 - n.z, m2 = m * m;
  float fresnel = clamp(0.02 + 0.98 * m2 * m2 * m, 0.0, 1.0);
  vec3 sky = mix(vec3(0.35, 0.37, 0.40), vec3(1.0), smoothstep(-0.6, 0.9, towards));
  water = mix(water, sky, fresnel);

  // A sharp highlight with a faint glow around it (Blinn-Phong, half vector; an exponent
  // of 128, which texels half a pixel apart still catch); powers by squaring, cheaper
  // than pow() on a CPU rasterizer.
  float nh = max(dot(n, uHalfway), 0.0);
  float p2 = nh * nh, p4 = p2 * p2, p8 = p4 * p4, p16 = p8 * p8, p32 = p16 * p16;
  float p64 = p32 * p32, p128 = p64 * p64;
  water += uSpecular * (3.0 * p128 + 0.4 * p32 * thick + 0.05 * p8);

  fragSurface = vec4(surface.r, surface.r > 0.5 ? water : vec3(1.0 - shadow));
#endif
}
