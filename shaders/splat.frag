#version 330 core
// One splat's kernel w·(1 − r²/R²)³ and the kernel times the water's height, added into the
// field by blending (ONE, ONE) into a float target: the sums WaterField::build makes on the
// CPU, term for term (SplatKernel in water_field.cpp).
flat in vec4 vKernel;
flat in float vHeight;
out vec2 fragField;

void main() {
  float dx = floor(gl_FragCoord.x) + vKernel.x;
  float dy = gl_FragCoord.y - vKernel.y;
  float rowLeft = 1.0 - dy * dy * vKernel.z;
  float q = rowLeft - dx * dx * vKernel.z;
  if (q <= 0.0) discard;
  float k = vKernel.w * q * q * q;
  fragField = vec2(k, k * vHeight);
}
