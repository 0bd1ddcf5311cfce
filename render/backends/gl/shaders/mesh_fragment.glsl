#version 330 core
// The shaded solids: Lambert + ambient, edge darkening (uMode 1), flat outline hulls (uMode 2).
// Writes premultiplied alpha; blending is ONE, ONE_MINUS_SRC_ALPHA.
in vec3 vNormal;
in vec3 vWorld;
uniform vec4 uColor;
uniform vec3 uLightDir;
uniform float uAmbient;
uniform vec3 uEye;
uniform vec3 uViewDir;
uniform int uOrtho;
uniform int uMode;  // 0 shaded, 1 shaded with edge darkening, 2 flat (outline hull)
out vec4 fragColor;
void main() {
  if (uMode == 2) {
    fragColor = vec4(uColor.rgb * uColor.a, uColor.a);
    return;
  }
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  float diffuse = max(dot(n, uLightDir), 0.0);
  float shade = uAmbient + (1.0 - uAmbient) * diffuse;
  if (uMode == 1) {
    vec3 v = uOrtho == 1 ? uViewDir : normalize(uEye - vWorld);
    shade *= mix(0.75, 1.0, smoothstep(0.0, 0.5, abs(dot(n, v))));
  }
  fragColor = vec4(uColor.rgb * shade * uColor.a, uColor.a);
}
