#version 330 core
// One splat's kernel w·(1 − r²/R²)³ and the kernel times the water's height, added into the
// field by blending (ONE, ONE) into a float target: the sums WaterField::build makes on the
// CPU, term for term (SplatKernel in water_field.cpp). The INK variant adds, into a second
// target, the kernel times the splat's ink and the kernel again (SplatKernel::addInk; the
// stain's dots are drawn with it too, into a target of their own: buildStainField).
flat in vec4 vKernel;
flat in float vHeight;
#ifdef INK
flat in vec3 vInk;
layout(location = 0) out vec2 fragField;
layout(location = 1) out vec4 fragInk;
#else
out vec2 fragField;
#endif

void main() {
  float dx = floor(gl_FragCoord.x) + vKernel.x;
  float dy = gl_FragCoord.y - vKernel.y;
  float rowLeft = 1.0 - dy * dy * vKernel.z;
  float q = rowLeft - dx * dx * vKernel.z;
  if (q <= 0.0) discard;
  float k = vKernel.w * q * q * q;
  fragField = vec2(k, k * vHeight);
#ifdef INK
  fragInk = vec4(k * vInk, k);
#endif
}
