// Constants shared by C++ and GLSL. This file must stay valid in both
// languages: only #define of plain literals and comments. C++ includes it from
// render/; shaders include it with #include "common_constants.h".
#ifndef EYETOOTH_COMMON_CONSTANTS_H
#define EYETOOTH_COMMON_CONSTANTS_H

#define ET_PI 3.14159265358979323846

// Lights in the look table (light0..light3); the shader loops over them.
#define ET_MAX_LIGHTS 4

// Curve-typed parameters are sampled to this many uniform floats, x = i/(N-1).
#define ET_CURVE_SAMPLES 64

// Vertex attribute locations.
#define ET_ATTR_POSITION 0
#define ET_ATTR_NORMAL 1
#define ET_ATTR_UV 2
#define ET_ATTR_TANGENT 3

// Texture units.
#define ET_TEX_SOURCE 0

// Material ids written to the material-id target (for AO masks and AOVs).
#define ET_MATERIAL_NONE 0
#define ET_MATERIAL_SURFACE 1

// Tone map ids match the order of post.tonemap's options.
#define ET_TONEMAP_NONE 0
#define ET_TONEMAP_FILMIC 1

#endif
