#version 330 core
// One triangle that covers the whole target; no vertex buffer needed. vCanvas is the
// canvas point under each corner (the view's mapping, y down), interpolated: on llvmpipe
// working it out from gl_FragCoord at every pixel cost the sheet pass a sixth more.
uniform vec2 uCenter;       // canvas point at the framebuffer's centre
uniform float uZoom;        // framebuffer pixels per canvas unit
uniform vec2 uFramebuffer;  // pixels
noperspective out vec2 vCanvas;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
  vec2 screen = vec2(p.x * uFramebuffer.x, uFramebuffer.y - p.y * uFramebuffer.y);
  vCanvas = uCenter + (screen - 0.5 * uFramebuffer) / uZoom;
}
