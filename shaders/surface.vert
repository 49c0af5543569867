// Surface vertex shader: world-space position, normal and tangent frame.
layout(location = ET_ATTR_POSITION) in vec3 aPosition;
layout(location = ET_ATTR_NORMAL) in vec3 aNormal;
layout(location = ET_ATTR_UV) in vec2 aUv;
layout(location = ET_ATTR_TANGENT) in vec4 aTangent;
layout(location = ET_ATTR_PART_DATA) in vec4 aPartData;  // render/core/part_geometry.h; zeros for most parts

uniform mat4 u_model;
uniform mat3 u_normalMatrix;
uniform mat4 u_viewProj;

out vec3 vWorldPos;
out vec3 vNormal;
out vec2 vUv;
out vec4 vTangent;
out vec4 vPartData;

void main() {
  vec4 world = u_model * vec4(aPosition, 1.0);
  vWorldPos = world.xyz;
  vNormal = u_normalMatrix * aNormal;
  vTangent = vec4(mat3(u_model) * aTangent.xyz, aTangent.w);
  vUv = aUv;
  vPartData = aPartData;
  gl_Position = u_viewProj * world;
}
