#version 330 core
// The smooth compact kernel (1 - r²/R²)³, summed by additive blending: red holds the
// water field, green the field times the water's height (so green / red is the height).
in float vWeight;
in float vHeight;
out vec2 fragField;

void main() {
  vec2 d = gl_PointCoord * 2.0 - 1.0;
  float q = 1.0 - dot(d, d);
  if (q <= 0.0) discard;
  float k = vWeight * q * q * q;
  fragField = vec2(k, k * vHeight);
}
