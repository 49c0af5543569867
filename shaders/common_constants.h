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
#define ET_ATTR_PART_DATA 4   // per-part derived data (render/core/part_geometry.h): lash strand coordinates, tongue mask

// Eye-occlusion rims (render/core/part_geometry.h OcclusionRim, shaders/eye_occlusion.frag).
#define ET_RIM_MAX_POINTS 192
#define ET_RIM_MAX_LOOPS 4

// Texture units.
#define ET_TEX_SOURCE 0
#define ET_TEX_IRIS 4
#define ET_TEX_SCLERA 5
#define ET_TEX_DEPTH 1
#define ET_TEX_NORMAL_MATERIAL 2
#define ET_TEX_AO 3

// Environment lighting (render/gl/environment_gpu.cpp, shaders/common_env.glsl, docs/ENVIRONMENT.md).
#define ET_TEX_ENV_DIFFUSE 8      // samplerCube: E_d, irradiance / pi
#define ET_TEX_ENV_SPECULAR 9     // samplerCubeArray: the E_k levels (see ET_ENV_SPEC_LEVELS)
#define ET_TEX_ENV_SOURCE 10      // samplerCube: the unfiltered environment (background, prefilter input)
// Hybrid normal maps (spec 1.2.2): per-channel diffuse normals and the specular normal.
#define ET_TEX_NORMAL_DIFFUSE_R 12
#define ET_TEX_NORMAL_DIFFUSE_G 13
#define ET_TEX_NORMAL_DIFFUSE_B 14
#define ET_TEX_NORMAL_SPECULAR 15
// The eye shader's one baked map: the iris's diffuse normal in the eye's frame, polar layout
// (u = angle, t = pupil to limbus), from the Virtual Light Stage through the cornea (spec 1.5, 2).
#define ET_TEX_IRIS_NORMAL ET_TEX_NORMAL_DIFFUSE_R
// Colour maps of loaded parts (texture slots "albedo" and "specular" of the shading models).
#define ET_TEX_ALBEDO 16
#define ET_TEX_SPECULAR_ALBEDO 17
// Shadow maps (render/gl/pass_shadow.cpp, shaders/common_shadow.glsl, docs/SHADOWS.md): one
// layer per light (layer i = light i) and one for the environment's dominant direction.
#define ET_TEX_SHADOW 18          // the lights' maps (2D array): linear view depth, 0..1 over near..far; compare sampler
#define ET_TEX_SHADOW_DEPTH 19    // the same texture, raw depth (blocker search)
#define ET_TEX_SHADOW_ENV 20      // the environment's map (2D, shadow.resolution / 4): compare sampler
#define ET_TEX_SHADOW_ENV_DEPTH 21 // the same, raw depth
#define ET_TEX_SHADOW_MASK 22     // skin's shadow mask (render/gl/pass_shadow_mask.h): RGBA32UI, the maps' visibilities and distance
#define ET_SHADOW_MAPS 5          // ET_MAX_LIGHTS + 1
#define ET_SHADOW_ENV 4           // the environment's layer
#define ET_SHADOW_BLOCKER_TAPS 12 // PCSS blocker search samples
#define ET_SHADOW_FILTER_TAPS 24  // PCF samples (the first ET_SHADOW_BLOCKER_TAPS also search)
#define ET_SHADOW_FAST_BLOCKER_TAPS 6  // shadow.quality = fast: the first taps of the same disk
#define ET_SHADOW_FAST_FILTER_TAPS 8
#define ET_SHADOW_MASK_FILTER_TAPS 12  // skin's shadow mask at shadow.quality = full (common_shadow.glsl)
// Values of the per-material normal_space enums (surface.normal_space).
#define ET_NORMAL_SPACE_TANGENT 0
#define ET_NORMAL_SPACE_OBJECT 1

// Face regions of the procedural skin variation (render/core/skin_color.cpp skinRegions()).
#define ET_SKIN_REGIONS 10
// ... as skin.frag evaluates them: mirrored pairs folded into one slot (skinRegionSlots()).
#define ET_SKIN_REGION_SLOTS 6
// Specular prefilter chain: level j holds the Blinn-Phong exponent k_j = ET_ENV_K_MAX / 2^(j/2),
// j = 0 .. ET_ENV_SPEC_LEVELS-1 (k from 2048 down to 1, a factor sqrt(2) apart), stored in one
// cube-map array at mip m = min(j / ET_ENV_SPEC_LEVELS_PER_MIP, ET_ENV_SPEC_MIPS - 1), layer
// j - ET_ENV_SPEC_LEVELS_PER_MIP * m: each mip covers a factor 4 in k (2 in lobe width), and the
// last mip (1/16 of mip 0's face) also holds the widest levels, so none is stored below 8^2.
#define ET_ENV_K_MAX 2048.0
#define ET_ENV_SPEC_LEVELS 23
#define ET_ENV_SPEC_LEVELS_PER_MIP 4
#define ET_ENV_SPEC_MIPS 5
#define ET_ENV_SPEC_LAYERS 7      // ET_ENV_SPEC_LEVELS - ET_ENV_SPEC_LEVELS_PER_MIP * (ET_ENV_SPEC_MIPS - 1)
#define ET_ENV_SPEC_SIZE 128      // face size of mip 0 of the specular chain
#define ET_ENV_DIFFUSE_SIZE 32    // face size of E_d (2.8 deg texels)
#define ET_ENV_SOURCE_MAX_SIZE 512 // face size of the unfiltered cube: map width / 4 as a power of 2, 64..this
#define ET_BACKGROUND_BLUR_K 64.0 // background.mode = blurred shows E_k at this k

// Material ids written to the material-id target (the AO mask and the `material` AOV):
// one per shading model of the registry (render/core/shading_models.cpp), which names
// them; ids are stable across versions because compositors key mattes on them.
#define ET_MATERIAL_NONE 0           // background
#define ET_MATERIAL_GENERIC 1
#define ET_MATERIAL_SCLERA 2
#define ET_MATERIAL_TEETH 3
#define ET_MATERIAL_GUMS 4
#define ET_MATERIAL_SKIN 5
#define ET_MATERIAL_IRIS 6
#define ET_MATERIAL_CORNEA 7
#define ET_MATERIAL_TONGUE 8
#define ET_MATERIAL_EYELASHES 9
#define ET_MATERIAL_EYE_OCCLUSION 10
#define ET_MATERIAL_TEAR_FILM 11
#define ET_MATERIAL_HIDDEN 12        // never drawn
#define ET_MATERIAL_COUNT 13

// Tone map ids match the order of post.tonemap's options.
#define ET_TONEMAP_NONE 0
#define ET_TONEMAP_FILMIC 1

#endif
