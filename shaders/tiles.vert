#version 330 core
// Squares of screen tiles as point sprites (centre and side in framebuffer pixels, y down),
// mapped into a target that covers the framebuffer at `uScale` texels per pixel plus
// `uOffset` texels around it: the passes after the field run only where water or its
// shadow may be, since a CPU rasterizer shades every pixel it is given, and every branch
// of a shader.
layout(location = 0) in vec3 aSquare;  // x, y of the centre; side
uniform vec2 uTargetSize;  // texels
uniform float uScale;
uniform float uOffset;
uniform float uPad;  // texels added to the side, where tiles are not whole texels

void main() {
  vec2 t = aSquare.xy * uScale + uOffset;
  gl_Position = vec4(t.x / uTargetSize.x * 2.0 - 1.0, 1.0 - t.y / uTargetSize.y * 2.0, 0.0, 1.0);
  gl_PointSize = aSquare.z * uScale + uPad;
}
