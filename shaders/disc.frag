#version 330 core
in vec3 vColor;
in float vSize;
out vec4 fragColor;

void main() {
  // Distance from the disc's rim in pixels, for a one-pixel antialiased edge.
  float r = length(gl_PointCoord * 2.0 - 1.0) * 0.5 * vSize;
  float alpha = clamp(0.5 * vSize - 0.5 - r + 0.5, 0.0, 1.0);
  if (alpha <= 0.0) discard;
  fragColor = vec4(vColor, alpha);
}
