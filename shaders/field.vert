#version 330 core
// Splats one drop (or one particle of a spread body of water) as a point sprite into the
// water field, a float texture at a fraction of the framebuffer's resolution.
layout(location = 0) in vec2 aPosition;  // canvas units
layout(location = 1) in float aRadius;   // the kernel's support radius, canvas units
layout(location = 2) in float aWeight;   // the kernel's peak value
layout(location = 3) in float aHeight;   // height of the water here, canvas units

uniform vec2 uCenter;      // canvas point at the framebuffer's centre
uniform float uZoom;       // framebuffer pixels per canvas unit
uniform vec2 uFramebuffer; // framebuffer size, pixels
uniform float uFieldScale; // field texels per framebuffer pixel
uniform float uMargin;     // field texels around the framebuffer's area
uniform vec2 uFieldSize;   // field texture size, texels
uniform float uMaxPointSize;

out float vWeight;
out float vHeight;

void main() {
  vec2 screen = (aPosition - uCenter) * uZoom + 0.5 * uFramebuffer;  // y down
  vec2 texel = screen * uFieldScale + uMargin;
  gl_Position = vec4(texel.x / uFieldSize.x * 2.0 - 1.0, 1.0 - texel.y / uFieldSize.y * 2.0,
                     0.0, 1.0);
  gl_PointSize = clamp(2.0 * aRadius * uZoom * uFieldScale, 1.0, uMaxPointSize);
  vWeight = aWeight;
  vHeight = aHeight;
}
