#version 330 core
// The shaded solids: unit meshes and loaded meshes placed by uModel, normals by uNormalMatrix.
// A loaded mesh's outline hull is its surface moved by uGrow world units times aGrow (its
// position's grow vector, kinematics/scene/mesh/triangle_mesh.hpp); unit meshes are grown by
// their model matrix instead (uGrow 0).
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aGrow;
uniform mat4 uModel;
uniform float uGrow;
uniform mat4 uViewProj;
uniform mat3 uNormalMatrix;
out vec3 vNormal;
out vec3 vWorld;
void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  if (uGrow != 0.0) world.xyz += uGrow * (uNormalMatrix * aGrow);
  vWorld = world.xyz;
  vNormal = uNormalMatrix * aNormal;
  gl_Position = uViewProj * world;
}
