// Shadow casters (render/gl/pass_shadow.cpp): positions through the light's frustum, and the
// linear view depth the maps store. Lash cards also pass what their alpha test needs.
layout(location = ET_ATTR_POSITION) in vec3 aPosition;
layout(location = ET_ATTR_UV) in vec2 aUv;
layout(location = ET_ATTR_PART_DATA) in vec4 aPartData;  // render/core/part_geometry.h

uniform mat4 u_model;
uniform mat4 u_lightViewProj;
uniform mat4 u_lightView;

out float vViewDepth;
out vec3 vObjectPos;
out vec2 vUv;
out vec4 vPartData;

void main() {
  vec4 world = u_model * vec4(aPosition, 1.0);
  vViewDepth = -(u_lightView * world).z;
  vObjectPos = aPosition;
  vUv = aUv;
  vPartData = aPartData;
  gl_Position = u_lightViewProj * world;
}
