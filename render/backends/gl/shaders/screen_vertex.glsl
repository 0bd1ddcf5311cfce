#version 330 core
// Screen-space items (lines, arrows, markers, glyphs) in output pixels, rows top-down.
layout(location = 0) in vec4 aPosition;  // pixel x, pixel y (down), NDC depth, kind
layout(location = 1) in vec4 aColor;
layout(location = 2) in vec4 aA;
layout(location = 3) in vec4 aB;
layout(location = 4) in vec4 aC;
uniform vec2 uViewport;
out vec4 vColor;
out vec4 vA;
flat out vec4 vB;
flat out vec4 vC;
void main() {
  // Pixel row 0 goes to GL row 0, so glReadPixels returns the rows top-down.
  gl_Position = vec4(aPosition.x / uViewport.x * 2.0 - 1.0, aPosition.y / uViewport.y * 2.0 - 1.0,
                     aPosition.z, 1.0);
  vColor = aColor;
  vA = aA;
  vB = aB;
  vC = aC;
}
