#version 330 core
// One instanced quad per particle: the particle's disc (the app's plain drawing of water).
layout(location = 0) in vec2 corner;    // -1..1
layout(location = 1) in vec2 previous;  // canvas position in the previous state
layout(location = 2) in vec2 current;   // canvas position in the current state
layout(location = 3) in float region;
uniform vec2 center;     // canvas point at the middle of the framebuffer
uniform vec2 scale;      // canvas units to clip space
uniform float radius;    // canvas units
uniform float blend;     // 0: previous state, 1: current state
uniform int byRegion;
out vec2 local;
out vec3 color;

vec3 regionColor(float r) {
  // A few well separated hues, repeating; neighbours rarely share one.
  float h = fract(r * 0.61803398875);
  vec3 k = clamp(abs(fract(h + vec3(0.0, 2.0 / 3.0, 1.0 / 3.0)) * 6.0 - 3.0) - 1.0, 0.0, 1.0);
  return mix(vec3(0.2), k, 0.8);
}

void main() {
  vec2 p = mix(previous, current, blend) + corner * radius;
  gl_Position = vec4((p - center) * scale, 0.0, 1.0);
  local = corner;
  color = byRegion != 0 ? regionColor(region) : vec3(0.30, 0.52, 0.78);
}
