// The viewport's antialiasing at rest (render/gl/pass_accumulate.h): one frame's display
// values (sRGB-encoded, tone-mapped: resolved after the tone map, as MSAA resolves are) into
// the running mean. The blend does the mean (constant alpha 1 / (n + 1)); this only reads.
in vec2 vUv;
layout(binding = ET_TEX_SOURCE) uniform sampler2D u_source;
layout(location = 0) out vec4 outColor;

void main() { outColor = texelFetch(u_source, ivec2(gl_FragCoord.xy), 0); }
