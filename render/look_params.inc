// [THE LOOK PARAMETER TABLE] — the single source of truth for every look parameter.
// One line per parameter. The editor panels, the JSON presets, the shader uniforms
// (generated GLSL struct `group` with member `field`) and `--set group.field=value`
// all walk this table. Names: `group.field`, snake_case; a group is one editor panel.
//
//   ET_FLOAT(group, field, default, min, max, unit, help)
//   ET_INT  (group, field, default, min, max, unit, help)
//   ET_BOOL (group, field, default, help)
//   ET_ENUM (group, field, default_index, "opt0|opt1|...", help)
//   ET_COLOR(group, field, r, g, b, help)                       linear RGB, 0..max
//   ET_VEC3 (group, field, x, y, z, min, max, unit, help)
//   ET_CURVE(group, field, "x0 y0; x1 y1; ...", help)           control points in [0,1]^2
//   ET_PATH (group, field, default, help)                       not a uniform
//
// Scene units: millimetres for the face assets; the reference sphere is unit-less.

// ---- scene -------------------------------------------------------------------------
ET_ENUM (scene, model, 0, "sphere", "What is rendered: the reference sphere")
ET_FLOAT(scene, rotation_y, 0.0, -360.0, 360.0, "deg", "Model rotation about the vertical axis (turntables turn this)")

// ---- camera ------------------------------------------------------------------------
ET_VEC3 (camera, position, 0.0, 0.0, 4.0, -10000.0, 10000.0, "scene units", "Camera position")
ET_VEC3 (camera, target, 0.0, 0.0, 0.0, -10000.0, 10000.0, "scene units", "Point the camera looks at (up is +y)")
ET_FLOAT(camera, fov, 30.0, 1.0, 120.0, "deg", "Vertical field of view (focal length = 12 mm / tan(fov/2) on a 24 mm-high sensor)")

// ---- surface: the generic material of the reference sphere ----------------------------
ET_COLOR(surface, diffuse_albedo, 0.25, 0.2, 0.15, "Diffuse albedo alpha_d (spec 1.2.1)")
ET_FLOAT(surface, specular_albedo, 1.0, 0.0, 1.0, "", "Specular albedo alpha_s (spec 1.3.1)")
ET_FLOAT(surface, specular_exponent, 50.0, 1.0, 2000.0, "", "Blinn-Phong exponent k (spec 1.3.1)")
ET_FLOAT(surface, ior, 1.4, 1.0, 3.0, "", "Index of refraction i of the Schlick Fresnel term (spec 1.3.1)")

// ---- shading -----------------------------------------------------------------------
ET_ENUM (shading, debug_view, 0, "beauty|diffuse|specular|normals", "What the viewport shows: the full shading, only D, only S, or the shading normal (0.5 + 0.5 n)")
ET_ENUM (shading, diffuse_model, 0, "soft_terminator|lambert", "Point-light diffuse: the spec's soft shadow terminator (1.2.1) or Lambert for comparison")

// ---- lights: up to ET_MAX_LIGHTS (shaders/common_constants.h) ------------------------------
ET_BOOL (light0, enabled, true, "Light 0 on")
ET_ENUM (light0, type, 0, "directional|point", "Directional: position is the direction towards the light; point: a position with 1/d^2 falloff")
ET_COLOR(light0, color, 1.0, 1.0, 1.0, "Light colour (linear)")
ET_FLOAT(light0, intensity, 1.0, 0.0, 10000.0, "W/m^2 (dir) or W/sr (point)", "Irradiance of a directional light at normal incidence, or radiant intensity of a point light")
ET_VEC3 (light0, position, 1.0, 1.0, 1.0, -10000.0, 10000.0, "scene units", "Point light position, or direction towards a directional light")
ET_BOOL (light1, enabled, false, "Light 1 on")
ET_ENUM (light1, type, 1, "directional|point", "Directional: position is the direction towards the light; point: a position with 1/d^2 falloff")
ET_COLOR(light1, color, 1.0, 0.9, 0.8, "Light colour (linear)")
ET_FLOAT(light1, intensity, 20.0, 0.0, 10000.0, "W/m^2 (dir) or W/sr (point)", "Irradiance of a directional light at normal incidence, or radiant intensity of a point light")
ET_VEC3 (light1, position, -3.0, 2.0, 3.0, -10000.0, 10000.0, "scene units", "Point light position, or direction towards a directional light")
ET_BOOL (light2, enabled, false, "Light 2 on")
ET_ENUM (light2, type, 1, "directional|point", "Directional: position is the direction towards the light; point: a position with 1/d^2 falloff")
ET_COLOR(light2, color, 0.8, 0.9, 1.0, "Light colour (linear)")
ET_FLOAT(light2, intensity, 20.0, 0.0, 10000.0, "W/m^2 (dir) or W/sr (point)", "Irradiance of a directional light at normal incidence, or radiant intensity of a point light")
ET_VEC3 (light2, position, 3.0, -1.0, 3.0, -10000.0, 10000.0, "scene units", "Point light position, or direction towards a directional light")
ET_BOOL (light3, enabled, false, "Light 3 on")
ET_ENUM (light3, type, 1, "directional|point", "Directional: position is the direction towards the light; point: a position with 1/d^2 falloff")
ET_COLOR(light3, color, 1.0, 1.0, 1.0, "Light colour (linear)")
ET_FLOAT(light3, intensity, 20.0, 0.0, 10000.0, "W/m^2 (dir) or W/sr (point)", "Irradiance of a directional light at normal incidence, or radiant intensity of a point light")
ET_VEC3 (light3, position, 0.0, 4.0, -3.0, -10000.0, 10000.0, "scene units", "Point light position, or direction towards a directional light")

// ---- background --------------------------------------------------------------------
ET_COLOR(background, color, 0.0, 0.0, 0.0, "Background colour (linear)")

// ---- post: exposure and display ------------------------------------------------------
ET_FLOAT(post, exposure, 0.0, -16.0, 16.0, "stops", "Exposure: linear colour is scaled by 2^exposure (EXR and PNG)")
ET_ENUM (post, tonemap, 1, "none|filmic", "Display transform for 8-bit output and the viewport; EXR stays linear")
