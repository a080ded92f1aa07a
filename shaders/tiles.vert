#version 330 core
// Rectangles of screen tiles (framebuffer pixels, y down), mapped into a target that
// covers the framebuffer at `uScale` texels per pixel plus `uOffset` texels around it:
// the passes after the field run only where water or its shadow may be, since a CPU
// rasterizer shades every pixel it is given, and every branch of a shader.
layout(location = 0) in vec2 aScreen;
uniform vec2 uTargetSize;  // texels
uniform float uScale;
uniform float uOffset;

void main() {
  vec2 t = aScreen * uScale + uOffset;
  gl_Position = vec4(t.x / uTargetSize.x * 2.0 - 1.0, 1.0 - t.y / uTargetSize.y * 2.0, 0.0, 1.0);
}
