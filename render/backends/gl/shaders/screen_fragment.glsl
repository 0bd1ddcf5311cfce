// Screen-space items by KIND (defined before this text): 0 line, 1 arrow, 2 marker, 3 glyph,
// each anti-aliased from a signed distance. Writes premultiplied alpha.
in vec4 vColor;
in vec4 vA;
flat in vec4 vB;
flat in vec4 vC;
uniform sampler2D uAtlas;
out vec4 fragColor;

float sdSegment(vec2 p, vec2 a, vec2 b) {
  vec2 pa = p - a, ba = b - a;
  float h = clamp(dot(pa, ba) / dot(ba, ba), 0.0, 1.0);
  return length(pa - ba * h);
}
float sdBox(vec2 p, vec2 b) {
  vec2 d = abs(p) - b;
  return length(max(d, 0.0)) + min(max(d.x, d.y), 0.0);
}
float sdTriangle(vec2 p, vec2 p0, vec2 p1, vec2 p2) {
  vec2 e0 = p1 - p0, e1 = p2 - p1, e2 = p0 - p2;
  vec2 v0 = p - p0, v1 = p - p1, v2 = p - p2;
  vec2 pq0 = v0 - e0 * clamp(dot(v0, e0) / dot(e0, e0), 0.0, 1.0);
  vec2 pq1 = v1 - e1 * clamp(dot(v1, e1) / dot(e1, e1), 0.0, 1.0);
  vec2 pq2 = v2 - e2 * clamp(dot(v2, e2) / dot(e2, e2), 0.0, 1.0);
  float s = sign(e0.x * e2.y - e0.y * e2.x);
  vec2 d = min(min(vec2(dot(pq0, pq0), s * (v0.x * e0.y - v0.y * e0.x)),
                   vec2(dot(pq1, pq1), s * (v1.x * e1.y - v1.y * e1.x))),
               vec2(dot(pq2, pq2), s * (v2.x * e2.y - v2.y * e2.x)));
  return -sqrt(d.x) * sign(d.y);
}
// Fill (signed distance d, negative inside) with vColor over an outline of width o in vC.
vec4 filledWithOutline(float d, float o) {
  float fill = clamp(0.5 - d, 0.0, 1.0);
  float total = clamp(0.5 - (d - o), 0.0, 1.0);
  float ring = max(total - fill, 0.0);
  return vec4(vColor.rgb * vColor.a * fill + vC.rgb * vC.a * ring,
              vColor.a * fill + vC.a * ring);
}

void main() {
#if KIND == 0  // line: vA = (across, along), vB = (half width, dash length)
  {
    float cov = clamp(vB.x + 0.5 - abs(vA.x), 0.0, 1.0);
    if (vB.y > 0.0) {
      float m = mod(vA.y, 2.0 * vB.y);
      float inside = m <= vB.y ? min(m, vB.y - m) : max(vB.y - m, m - 2.0 * vB.y);
      cov *= clamp(inside + 0.5, 0.0, 1.0);
    }
    fragColor = vec4(vColor.rgb, 1.0) * (vColor.a * cov);
  }
#elif KIND == 1  // arrow: vA = (u, v, double head, outline), vB = (L, sw, hl, hw)
  {
    vec2 p = vA.xy;
    float L = vB.x, sw = vB.y, hl = vB.z, hw = vB.w;
    float tip = L;
    float d = sdTriangle(p, vec2(tip, 0.0), vec2(tip - hl, hw), vec2(tip - hl, -hw));
    if (vA.z > 0.5) {
      tip = L - 0.62 * hl;
      d = min(d, sdTriangle(p, vec2(tip, 0.0), vec2(tip - hl, hw), vec2(tip - hl, -hw)));
    }
    float shaft_end = max(tip - 0.6 * hl, 0.0);
    d = min(d, sdBox(p - vec2(0.5 * shaft_end, 0.0), vec2(0.5 * shaft_end, sw)));
    fragColor = filledWithOutline(d, vA.w);
  }
#elif KIND == 2  // marker: vA = (x, y), vB = (radius, shape, half line width, outline)
  {
    vec2 p = vA.xy;
    float R = vB.x, lw = vB.z;
    int shape = int(vB.y + 0.5);
    float d;
    if (shape == 0) {
      d = length(p) - R;
    } else if (shape == 1) {
      d = abs(length(p) - (R - lw)) - lw;
    } else if (shape == 2) {
      float a = 0.7071 * R;
      d = min(sdSegment(p, vec2(-a, -a), vec2(a, a)), sdSegment(p, vec2(-a, a), vec2(a, -a))) - lw;
    } else if (shape == 4) {  // centre of mass: ring, quarters with x y < 0 filled
      float ring = abs(length(p) - (R - lw)) - lw;
      float m = min(abs(p.x), abs(p.y));
      float quarters = p.x * p.y < 0.0 ? -m : m;
      d = min(ring, max(length(p) - R, quarters));
    } else {
      float ring = abs(length(p) - (R - lw)) - lw;
      float c = 1.3 * R;
      float cross = min(sdSegment(p, vec2(-c, 0.0), vec2(c, 0.0)),
                        sdSegment(p, vec2(0.0, -c), vec2(0.0, c))) - lw;
      d = min(ring, cross);
    }
    fragColor = filledWithOutline(d, vB.w);
  }
#else  // glyph: vA = atlas uv, vB = (screen px per atlas px, halo px or 0, sdf per atlas px)
  {
    float s = texture(uAtlas, vA.xy).r * 255.0;
    float d = (s - 128.0) / vB.z * vB.x;  // screen pixels, positive inside
    float cov = clamp(d + 0.5 + vB.y, 0.0, 1.0);
    fragColor = vec4(vColor.rgb, 1.0) * (vColor.a * cov);
  }
#endif
}
