#version 330 core
// Plain discs: the fallback when the water shaders fail, and the debug view of particles.
layout(location = 0) in vec2 aPosition;  // canvas units
layout(location = 1) in float aRadius;   // canvas units
layout(location = 2) in vec3 aColor;

uniform vec2 uCenter;
uniform float uZoom;
uniform vec2 uFramebuffer;
uniform float uMaxPointSize;

out vec3 vColor;
out float vSize;

void main() {
  vec2 screen = (aPosition - uCenter) * uZoom + 0.5 * uFramebuffer;  // y down
  gl_Position = vec4(screen.x / uFramebuffer.x * 2.0 - 1.0, 1.0 - screen.y / uFramebuffer.y * 2.0,
                     0.0, 1.0);
  vSize = clamp(2.0 * aRadius * uZoom + 1.0, 1.0, uMaxPointSize);
  gl_PointSize = vSize;
  vColor = aColor;
}
