#version 330 core
// The full-screen pass: the sheet (colour, grain, underlay), and where the water field
// passes the threshold, water: a height from the field, a normal from the height's
// gradient, the sheet seen bent through it, a tint, a Fresnel rim, a sharp highlight, a
// dark meniscus line at the edge and a soft contact shadow offset away from the light.

uniform sampler2D uField;     // red: water field, green: field x height (canvas units)
uniform sampler2D uGrain;     // tileable grain of the sheet, 256 x 256
uniform sampler2D uUnderlay;  // the image under the water, covering the canvas
uniform bool uHasUnderlay;
uniform float uUnderlayOpacity;
uniform vec2 uCanvasSize;
uniform vec3 uSheetColor;
uniform float uTexture;  // grain strength, 0 to 1

uniform vec2 uCenter;
uniform float uZoom;
uniform vec2 uFramebuffer;
uniform float uFieldScale;
uniform float uMargin;
uniform vec2 uFieldSize;

uniform float uThreshold;   // field value at the water's edge
uniform float uHeightCap;   // the height large drops flatten to, canvas units
uniform vec3 uLight;        // unit vector towards the light, canvas axes (y down), z up
uniform vec3 uTint;
uniform float uTintStrength;
uniform float uRefraction;
uniform float uSpecular;
uniform float uShadow;
uniform bool uShowWater;

out vec4 fragColor;

vec3 sheet(vec2 p) {
  // Two scales of the same grain: fine tooth and a broad, faint mottling.
  float fine = texture(uGrain, p * (1.0 / 256.0)).r - 0.5;
  float broad = texture(uGrain, p * (1.0 / 2048.0) + vec2(0.37, 0.71)).r - 0.5;
  vec3 c = uSheetColor * (1.0 + uTexture * (0.16 * fine + 0.12 * broad));
  if (uHasUnderlay) {
    vec2 t = p / uCanvasSize;
    if (all(greaterThanEqual(t, vec2(0.0))) && all(lessThanEqual(t, vec2(1.0)))) {
      vec4 u = texture(uUnderlay, t);
      // Multiplied, as if printed on the sheet: dark lines stay dark under the tint.
      c *= mix(vec3(1.0), u.rgb, uUnderlayOpacity * u.a);
    }
  }
  return c;
}

vec2 fieldUv(vec2 screen) {  // screen: framebuffer pixels, y down
  vec2 texel = screen * uFieldScale + uMargin;
  return vec2(texel.x / uFieldSize.x, 1.0 - texel.y / uFieldSize.y);
}

// Height of the water (canvas units) from a field sample: 0 at the edge, rising inward;
// drops taller than the cap flatten to it, so large drops have flat tops.
float height(vec2 f) {
  float u = clamp((f.r - uThreshold) / (1.0 - uThreshold), 0.0, 1.0);
  float h = f.g / max(f.r, 1e-4) * pow(u, 0.55);
  return uHeightCap * tanh(h / uHeightCap);
}

void main() {
  vec2 screen = vec2(gl_FragCoord.x, uFramebuffer.y - gl_FragCoord.y);
  vec2 canvas = uCenter + (screen - 0.5 * uFramebuffer) / uZoom;
  vec2 uv = fieldUv(screen);
  vec3 light = normalize(uLight);
  vec2 toLight = light.xy / max(light.z, 0.2);  // canvas units of shift per unit of height

  // Contact shadow: water towards the light shades the sheet here, softened by reading a
  // blurred (mipmapped) level of the field.
  vec2 shadowShift = toLight * uHeightCap * 0.9 * uZoom * uFieldScale / uFieldSize;
  shadowShift.y = -shadowShift.y;
  float shade = textureLod(uField, uv + shadowShift, 1.6).r;
  float shadow = uShadow * 0.45 * smoothstep(0.25 * uThreshold, 1.6 * uThreshold, shade);
  vec3 base = sheet(canvas) * (1.0 - (uShowWater ? shadow : 0.0));

  vec2 f = textureLod(uField, uv, 0.0).rg;
  float aa = max(fwidth(f.r), 1e-4);
  float inside = (f.r - uThreshold) / aa;  // about the distance inside the edge, pixels
  float mask = clamp(inside + 0.5, 0.0, 1.0);
  if (!uShowWater || mask <= 0.0) {
    fragColor = vec4(base, 1.0);
    return;
  }

  // The normal from the height's central differences, 1.5 field texels apart.
  vec2 dt = vec2(1.5 / uFieldSize.x, 1.5 / uFieldSize.y);
  float hL = height(textureLod(uField, uv - vec2(dt.x, 0.0), 0.0).rg);
  float hR = height(textureLod(uField, uv + vec2(dt.x, 0.0), 0.0).rg);
  float hU = height(textureLod(uField, uv + vec2(0.0, dt.y), 0.0).rg);  // up on screen
  float hD = height(textureLod(uField, uv - vec2(0.0, dt.y), 0.0).rg);
  float h = height(f);
  float span = 2.0 * 1.5 / (uFieldScale * uZoom);  // canvas units between the samples
  vec2 slope = vec2(hR - hL, hD - hU) / span;      // dh/dx, dh/dy with y down
  vec3 n = normalize(vec3(-slope, 1.0));

  // Refraction: the sheet is seen displaced towards the drop's centre (a lens); red, green
  // and blue bend slightly differently.
  vec2 bend = -n.xy * h * uRefraction * 1.4;
  vec3 seen = vec3(sheet(canvas + bend * 0.97).r, sheet(canvas + bend).g,
                   sheet(canvas + bend * 1.03).b);
  // Light focused by the drop brightens the side away from the light (a caustic); the
  // side towards the light, where the surface tilts most, looks darker.
  float away = dot(n.xy, -normalize(light.xy + 1e-5));
  float thick = clamp(h / uHeightCap, 0.0, 1.0);
  seen *= 1.0 + 0.35 * clamp(away, 0.0, 1.0) * thick;
  vec3 absorb = mix(vec3(1.0), uTint, uTintStrength * (0.5 + 0.5 * thick));
  vec3 water = seen * absorb;

  // Steep rims bend light from far away: darker, then the thin meniscus line at the edge.
  float steep = 1.0 - n.z;
  water *= 1.0 - 0.45 * smoothstep(0.15, 0.75, steep);
  water *= 1.0 - 0.55 * (1.0 - smoothstep(0.5, 2.5, inside));

  // Fresnel (Schlick, R0 = 0.02 for water): the rim reflects a soft sky, brighter towards
  // the light.
  vec3 v = vec3(0.0, 0.0, 1.0);
  vec3 r = reflect(-v, n);
  float fresnel = 0.02 + 0.98 * pow(1.0 - n.z, 5.0);
  float sky = smoothstep(-0.6, 0.9, dot(normalize(r.xy + 1e-5), normalize(light.xy + 1e-5)));
  vec3 env = mix(vec3(0.30, 0.32, 0.36), vec3(1.0), sky);
  water = mix(water, env, clamp(fresnel * 1.5, 0.0, 1.0));

  // A sharp highlight with a faint glow around it (Blinn-Phong, half vector).
  vec3 hv = normalize(light + v);
  float nh = max(dot(n, hv), 0.0);
  float spec = 3.0 * pow(nh, 600.0) + 0.25 * pow(nh, 60.0);
  water += uSpecular * spec;

  fragColor = vec4(mix(base, water, mask), 1.0);
}
