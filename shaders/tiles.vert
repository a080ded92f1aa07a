#version 330 core
// Rectangles of screen tiles as pairs of triangles (corners in framebuffer pixels, y down),
// mapped into a target that covers the framebuffer at `uScale` texels per pixel plus
// `uOffset` texels around it: the passes after the field run only where water or its
// shadow may be, since a CPU rasterizer shades every pixel it is given, and every branch
// of a shader. vField is where the corner lies in the field's textures, vPixel in the
// framebuffer; interpolated, they cost a CPU rasterizer far less than working them out
// from gl_FragCoord. Interpolated without perspective: w is 1 at every corner, so the values
// are those perspective-correct interpolation gives, without a division at every pixel.
layout(location = 0) in vec2 aCorner;
uniform vec2 uTargetSize;  // texels
uniform float uScale;
uniform float uOffset;
uniform float uFieldScale;  // field texels per framebuffer pixel
uniform float uMargin;      // field texels around the framebuffer's area
uniform vec2 uFieldSize;    // texels
uniform float uFramebufferHeight;  // pixels
noperspective out vec2 vField;
noperspective out vec2 vPixel;  // the framebuffer pixel, y up as gl_FragCoord's

void main() {
  vec2 t = aCorner * uScale + uOffset;
  gl_Position = vec4(t.x / uTargetSize.x * 2.0 - 1.0, 1.0 - t.y / uTargetSize.y * 2.0, 0.0, 1.0);
  vec2 f = (aCorner * uFieldScale + uMargin) / uFieldSize;
  vField = vec2(f.x, 1.0 - f.y);  // the field's rows run bottom-up
  vPixel = vec2(aCorner.x, uFramebufferHeight - aCorner.y);
}
