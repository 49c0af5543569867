// Shadow casters (render/gl/pass_shadow.cpp): positions through the light's frustum, and the
// linear view depth the maps store.
layout(location = ET_ATTR_POSITION) in vec3 aPosition;

uniform mat4 u_model;
uniform mat4 u_lightViewProj;
uniform mat4 u_lightView;

out float vViewDepth;

void main() {
  vec4 world = u_model * vec4(aPosition, 1.0);
  vViewDepth = -(u_lightView * world).z;
  gl_Position = u_lightViewProj * world;
}
