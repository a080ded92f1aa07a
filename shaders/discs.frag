#version 330 core
in vec2 local;
in vec3 color;
out vec4 fragColor;

void main() {
  float r = length(local);
  if (r > 1.0) discard;
  // A soft rim so overlapping discs read as one body of water.
  float edge = smoothstep(1.0, 0.7, r);
  fragColor = vec4(color * (0.85 + 0.15 * (1.0 - r)), 0.85 * edge);
}
