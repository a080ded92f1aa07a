#version 330 core
// The water's surface and its colour at the field's (reduced) resolution, so that the
// costly part runs on a quarter of the pixels; water.frag adds what needs every pixel
// (the crisp, antialiased edge) and lays the result over the sheet.
// One RGBA8 texel, so that water.frag reads a single texture (on a CPU rasterizer each
// read of every pixel of the frame costs about a millisecond):
//   red: the signed height (canvas units, encoded) whose zero is the water's edge, as the
//     CPU worked it out (src/render/water_field.h), so that interpolating it finds the
//     edge between texels;
//   green, blue, alpha: where the texel lies inside the water, the water's colour (the
//     sheet seen bent through it, tinted, lit); outside, the light the contact shadow
//     leaves on the sheet, 1 − darkness, as grey. The water hides the shadow and the
//     sheet shows no water colour, so one texel needs only one of the two; a pixel within
//     a texel of the edge reads a blend of both: the rim's own dark band meeting the
//     shadow or the lit sheet.
// The SHADOW_ONLY variant, for tiles that only a shadow reaches, writes the shadow alone.
uniform sampler2D uHeight;       // signed height, unused, slope (encoded; water_field.h)
uniform sampler2D uSheet;        // the sheet as drawn for this view, a texel per pixel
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
noperspective in vec2 vField;  // this texel's place in the field's textures (tiles.vert)
noperspective in vec2 vPixel;  // and in the framebuffer, pixels, y up
out vec4 fragSurface;

void main() {
  // Water towards the light shades the sheet here. Read bilinearly, the encoded height is
  // 0.5·field/threshold outside the water: the shadow fades in from where the field is
  // 0.3 of the threshold, just outside the water's edge, to just inside it (a soft edge
  // as wide as the kernel's tail there: the wider, the larger the drop).
  float shade = texture(uHeight, vField + uShadowShift).r;
  float shadow = uShadow * 0.45 * smoothstep(0.15, 0.56, shade);
#ifdef SHADOW_ONLY
  fragSurface = vec4(0.0, vec3(1.0 - shadow));
#else
  vec4 surface = texelFetch(uHeight, ivec2(gl_FragCoord.xy), 0);  // encoded: water_field.h
  vec3 n = normalize(vec3((0.5 - surface.ba) * 4.0, 1.0));
  float h = max((surface.r - 0.5) * 2.0 * uHeightCap, 0.0);
  float thick = clamp(h / uHeightCap, 0.0, 1.0);

  // Refraction: the sheet is seen displaced towards the drop's centre, as through a lens,
  // so that what lies under the water looks magnified and pushed towards the rim (read
  // here, at half resolution, it is also a little softened, as through water).
  vec2 bend = -n.xy * (h * uRefraction * 1.4 * uZoom);  // pixels, y down
  ivec2 at = clamp(ivec2(vPixel + vec2(bend.x, -bend.y)), ivec2(0), textureSize(uSheet, 0) - 1);
  vec3 seen = texelFetch(uSheet, at, 0).rgb;

  // Clear water adds no colour of its own: the sheet seen through it, tinted only when a
  // tint is asked for (an ink in the water), the more the deeper the water.
  vec3 water = seen * mix(vec3(1.0), uTint, uTintStrength * (0.4 + 0.6 * thick));

  // The drop is a lens: it gathers the light it lets through into its far side (away from
  // the light), which reads brighter than the bare sheet (a caustic, inside the shadow
  // the drop casts), and a little everywhere inside it. The rim is darker where the
  // surface is steep (light from far away, and the dark room, bent into the eye), graded
  // inwards with the slope, and most on the shadow's side; a small flat drop has none.
  vec2 outward = n.xy * inversesqrt(max(dot(n.xy, n.xy), 1e-8));
  float towards = dot(outward, uLightFlat);  // 1 on the light's side of the drop
  float away = clamp(-towards, 0.0, 1.0);
  float steep = 1.0 - n.z;
  // Where the surface is level (a drop's top, a puddle's middle), a fifth of the tallest
  // water or more deep.
  float focus = min(5.0 * thick, 1.0) * (1.0 - smoothstep(0.05, 0.5, steep));
  // The side towards the light bends it away from the eye, and reads a little dimmer:
  // the ground its highlight stands out against.
  float near = clamp(towards, 0.0, 1.0) * smoothstep(0.02, 0.3, steep);
  float lens = 0.05 * focus + 0.35 * away * thick * smoothstep(0.02, 0.25, steep) - 0.12 * near;
  water = water * (1.0 + lens) + 0.015 * focus;
  water *= 1.0 - (0.35 + 0.2 * away) * smoothstep(0.15, 0.75, steep);

  // Fresnel (Schlick, R0 = 0.02 for water): the far rim reflects a soft, bright sky (the
  // window the light comes through, seen low), the near rim only the dim room. Looking
  // straight down, cos θ = n.z.
  float m = 1.0 - n.z, m2 = m * m;
  float fresnel = clamp(0.02 + 0.98 * m2 * m2 * m, 0.0, 1.0);
  vec3 sky = mix(vec3(0.3, 0.31, 0.33), vec3(0.97, 0.98, 1.0), smoothstep(-0.2, 0.8, away));
  water = mix(water, sky, fresnel);

  // One small, sharp highlight towards the light (Blinn-Phong, half vector; an exponent of
  // 128, which texels half a pixel apart still catch), with a faint glow around it;
  // powers by squaring, cheaper than pow() on a CPU rasterizer.
  float nh = max(dot(n, uHalfway), 0.0);
  float p2 = nh * nh, p4 = p2 * p2, p8 = p4 * p4, p16 = p8 * p8, p32 = p16 * p16;
  float p64 = p32 * p32, p128 = p64 * p64;
  water += uSpecular * (4.0 * p128 + 0.2 * p32 * thick);

  fragSurface = vec4(surface.r, surface.r > 0.5 ? water : vec3(1.0 - shadow));
#endif
}
