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
ET_ENUM (scene, model, 4, "sphere|eyes|teeth|eyes_teeth|head", "What is rendered when scene.mesh is empty: the reference sphere, generated eyes, the generated dentition, both, or the ICT-FaceKit head shipped in assets/ (millimetres)")
ET_PATH (scene, mesh, "", "A head to load instead of scene.model: .obj (+ .mtl), .gltf or .glb; relative paths are relative to the preset's folder (docs/HEADS.md)")
ET_ENUM (scene, units, 0, "auto|mm|cm|m|in", "Length unit of scene.mesh: auto takes metres for glTF and guesses OBJ's from its size (printed); shading parameters stay in millimetres")
ET_INT  (scene, subdivision, 0, 0, 3, "levels", "Catmull-Clark subdivision of scene.mesh's quads and n-gons (OpenSubdiv)")
ET_PATH (scene, blendshape_dir, "", "OBJ only: a folder of same-topology OBJs, one blendshape each (weights in the preset's \"blendshapes\")")
ET_FLOAT(scene, rotation_y, 0.0, -360.0, 360.0, "deg", "Model rotation about the vertical axis (turntables turn this)")

// ---- camera ------------------------------------------------------------------------
ET_VEC3 (camera, position, 0.0, 5.2, 468.0, -10000.0, 10000.0, "scene units", "Camera position (mm for the face assets; the default frames the default head's face, --view face)")
ET_VEC3 (camera, target, 0.0, 5.2, 96.5, -10000.0, 10000.0, "scene units", "Point the camera looks at (up is +y)")
ET_FLOAT(camera, fov, 30.0, 1.0, 120.0, "deg", "Vertical field of view (focal length = 12 mm / tan(fov/2) on a 24 mm-high sensor)")

// ---- surface: the generic material of the reference sphere ----------------------------
ET_COLOR(surface, diffuse_albedo, 0.25, 0.2, 0.15, "Diffuse albedo alpha_d (spec 1.2.1)")
ET_FLOAT(surface, specular_albedo, 1.0, 0.0, 1.0, "", "Specular albedo alpha_s (spec 1.3.1)")
ET_FLOAT(surface, specular_exponent, 50.0, 1.0, 2000.0, "", "Blinn-Phong exponent k (spec 1.3.1)")
ET_FLOAT(surface, ior, 1.4, 1.0, 3.0, "", "Index of refraction i of the Schlick Fresnel term (spec 1.3.1)")
ET_ENUM (surface, normal_space, 0, "tangent|object", "Space of the hybrid normal maps (spec 1.2.2) bound to this material; without maps all four normals are the geometry normal")

// ---- skin (spec 1.4): shaders/skin.frag, colour model render/core/skin_color.cpp, docs/SKIN.md ----
ET_ENUM (skin, albedo_mode, 0, "physical|constant", "Diffuse albedo without an albedo map: physical = two-layer Kubelka-Munk skin from melanin and haemoglobin (Donner & Jensen 2006), constant = skin.diffuse_albedo")
ET_COLOR(skin, diffuse_albedo, 0.55, 0.38, 0.30, "Diffuse albedo of skin when albedo_mode = constant (an albedo map multiplies it)")
ET_FLOAT(skin, melanin, 0.05, 0.0, 0.5, "", "Melanosome volume fraction of the epidermis C_m (Jacques 1998: 0.013-0.063 light, 0.11-0.16 medium, 0.18-0.43 dark skin)")
ET_FLOAT(skin, melanin_blend, 0.6, 0.0, 1.0, "", "Eumelanin share beta_m of the melanin, the rest pheomelanin (Donner & Jensen 2006; lower = more yellow-red)")
ET_FLOAT(skin, haemoglobin, 0.03, 0.0, 0.2, "", "Blood volume fraction of the dermis C_h (Donner & Jensen 2006: 0.001-0.1; Jacques 1998: about 0.002-0.07)")
ET_FLOAT(skin, oxygenation, 0.75, 0.0, 1.0, "", "Oxygenated share of the dermis's haemoglobin (arterial 0.97, venous about 0.7; lower = bluer)")
ET_FLOAT(skin, region_strength, 1.0, 0.0, 2.0, "", "Procedural variation by face region of the ICT UV layout (lips, cheeks, nose, ears redder; around the eyes darker and bluish; brows hair-toned): 0 = uniform, 1 = as designed")
ET_FLOAT(skin, specular_albedo, 0.5, 0.0, 1.0, "", "Specular albedo of skin (a specular map multiplies it)")
ET_FLOAT(skin, specular_exponent, 40.0, 1.0, 2000.0, "", "Blinn-Phong exponent of skin's broad lobe (spec 1.3.1: a blend of 40 and 100; two lobes after Ghosh et al. 2008)")
ET_FLOAT(skin, specular_exponent_2, 100.0, 1.0, 2000.0, "", "Blinn-Phong exponent of skin's sharp lobe (spec 1.3.1; the oily layer of Ghosh et al. 2008)")
ET_FLOAT(skin, specular_mix, 0.5, 0.0, 1.0, "", "Weight of the sharp lobe: S = (1 - mix) S(k) + mix S(k_2) (spec 1.3.1's blend; Weyrich et al. 2006 fit both lobes per region)")
ET_FLOAT(skin, ior, 1.38, 1.0, 2.0, "", "IOR of skin's Fresnel term (Weyrich et al. 2006: about 1.38)")
ET_ENUM (skin, normal_space, 0, "tangent|object", "Space of skin's hybrid normal maps (spec 1.2.2)")

// ---- tongue and eyelashes: loaded heads --------------------------------------------------
ET_COLOR(tongue, diffuse_albedo, 0.45, 0.12, 0.13, "Albedo of the tongue")
ET_FLOAT(tongue, specular_albedo, 0.6, 0.0, 1.0, "", "Specular albedo of the wet tongue")
ET_FLOAT(tongue, specular_exponent, 60.0, 1.0, 2000.0, "", "Blinn-Phong exponent of the wet tongue")
ET_FLOAT(tongue, ior, 1.4, 1.0, 2.0, "", "IOR of the tongue's Fresnel term")
ET_COLOR(eyelashes, diffuse_albedo, 0.02, 0.015, 0.012, "Albedo of the lashes (dark brown-black; an albedo map multiplies it)")
ET_FLOAT(eyelashes, specular_albedo, 0.3, 0.0, 1.0, "", "Specular albedo of the lashes")
ET_FLOAT(eyelashes, specular_exponent, 40.0, 1.0, 2000.0, "", "Blinn-Phong exponent of the lashes")
ET_FLOAT(eyelashes, ior, 1.55, 1.0, 2.0, "", "IOR of hair keratin (about 1.55)")

// ---- eye_occlusion and tear_film: the thin shells over a loaded eye --------------------------
ET_FLOAT(eye_occlusion, strength, 0.45, 0.0, 1.0, "", "Darkening of the eye at the lid margin: radiance *= 1 - strength × mask, the mask 1 on the shell's rim (the lids and corners) easing to 0 inside")
ET_FLOAT(eye_occlusion, softness, 0.6, 0.01, 1.0, "", "How far the darkening reaches in from the lids: the fraction of the eye opening's depth (rim to the point furthest from it) over which the mask eases to 0")
ET_FLOAT(tear_film, specular_albedo, 1.0, 0.0, 1.0, "", "Specular albedo of the wet line along the lids (no diffuse)")
ET_FLOAT(tear_film, specular_exponent, 600.0, 1.0, 4000.0, "", "Blinn-Phong exponent of the tear film")
ET_FLOAT(tear_film, ior, 1.336, 1.0, 2.0, "", "IOR of tears (about water's)")

// ---- small parts: lash strands, the eye-occlusion rim, the tongue (docs/SMALL_PARTS.md) -------
ET_FLOAT(eyelashes, density, 2.0, 0.2, 4.0, "1/mm", "Procedural strands per mm of lid on each lash card (the ICT head has three cards per lid: 6/mm in all; Elder 1997: 90-160 upper and 75-80 lower lashes over a lid of about 30 mm)")
ET_FLOAT(eyelashes, thickness, 0.1, 0.02, 0.4, "mm", "Width of a procedural strand at its root, tapering towards the tip (lash shafts are about 0.1 mm thick)")
ET_FLOAT(eyelashes, spread, 0.8, 0.0, 2.0, "mm", "Random lean and curl of each procedural strand along the lid, reached at its tip (0: parallel strands)")
ET_FLOAT(eyelashes, lower_density, 0.4, 0.0, 1.0, "", "Density of the lower lid's strands as a fraction of eyelashes.density (Elder 1997: about half as many lower lashes, and finer)")
ET_FLOAT(eye_occlusion, lower_lid, 0.5, 0.0, 1.0, "", "Darkening along the lower lid as a fraction of the upper lid's (the upper lid and its lashes overhang the eye more)")
ET_FLOAT(tongue, scatter_blend, 0.5, 0.0, 1.0, "", "Scattering blend of the tongue as for the teeth (spec 1.2.4): n_d = normalize(w n_c + (1-w) n_g), n_c the lower arch cylinder's normal; where the part has baked maps (bake.use) they replace it")

// ---- eye: generic eye geometry (REFERENCES.md: Nishino & Nayar 2004; ANATOMY.md) ----------
ET_FLOAT(eye, sclera_radius, 12.0, 10.0, 14.0, "mm", "Eyeball (sclera sphere) radius; adult axial length ≈ 24 mm")
ET_FLOAT(eye, cornea_apex_radius, 7.8, 6.5, 9.5, "mm", "Radius of curvature of the cornea at its apex (Nishino & Nayar: 7.8)")
ET_FLOAT(eye, cornea_eccentricity, 0.5, 0.0, 0.8, "", "Eccentricity e of the corneal ellipsoid, p = 1 - e^2 (Nishino & Nayar: 0.5)")
ET_FLOAT(eye, limbus_radius, 5.5, 4.5, 6.5, "mm", "Radius of the limbus, where cornea meets sclera; also the visible iris radius")
ET_FLOAT(eye, iris_depth, 3.0, 1.5, 4.0, "mm", "Distance from the corneal apex back to the iris plane (anterior chamber depth)")
ET_FLOAT(eye, interpupillary_distance, 63.0, 50.0, 75.0, "mm", "Distance between the two eyeball centres")
ET_FLOAT(eye, right_yaw, 0.0, -40.0, 40.0, "deg", "Gaze of the subject's right eye (image left): + looks to image right")
ET_FLOAT(eye, right_pitch, 0.0, -30.0, 30.0, "deg", "Gaze of the subject's right eye: + looks up")
ET_FLOAT(eye, left_yaw, 0.0, -40.0, 40.0, "deg", "Gaze of the subject's left eye (image right): + looks to image right")
ET_FLOAT(eye, left_pitch, 0.0, -30.0, 30.0, "deg", "Gaze of the subject's left eye: + looks up")
ET_ENUM (eye, fit, 0, "mesh|sphere", "Loaded eyeballs: mesh takes the limbus, corneal apex and iris plane from the mesh (docs/HEADS.md, fitting); sphere keeps only the fitted centre, radius and axis and shapes the cornea, limbus and iris from the eye.* parameters as for generated eyes, for a mesh whose fit reads wrong")
ET_INT  (eye, texture_size, 1024, 256, 4096, "px", "Resolution of the generated iris and sclera textures (cached on disk)")

// ---- sclera (spec 1.2.4, 1.5) --------------------------------------------------------
ET_FLOAT(sclera, scatter_blend, 0.1, 0.0, 1.0, "", "Scattering blend weight w: n_d = normalize(w n_f + (1-w) n_g) (spec 1.2.4: 0.1)")
ET_FLOAT(sclera, specular_exponent, 50.0, 1.0, 2000.0, "", "Blinn-Phong exponent k of the wet conjunctiva (spec 1.3.1: 50)")
ET_FLOAT(sclera, ior, 1.33, 1.0, 2.0, "", "IOR of the sclera's Fresnel term (spec 1.3.1: 1.33)")
ET_FLOAT(sclera, specular_albedo, 1.0, 0.0, 1.0, "", "Specular albedo (spec 1.5: 1)")
ET_FLOAT(sclera, bump_strength, 1.0, 0.0, 4.0, "", "Conjunctiva bump on the specular normals (structured noise + vessel relief)")
ET_FLOAT(sclera, vascularity, 0.5, 0.0, 1.0, "", "Amount of blood vessels in the conjunctiva")
ET_COLOR(sclera, tint, 1.0, 1.0, 1.0, "Multiplier on the generated sclera colour")
ET_INT  (sclera, seed, 7, 0, 1000000, "", "Seed of the vessel and bump generator")

// ---- cornea (spec 1.5: corneal refraction) ---------------------------------------------
ET_FLOAT(cornea, ior, 1.336, 1.0, 1.6, "", "Refractive index for the view ray entering the eye (aqueous humour 1.336; cornea 1.376)")
ET_FLOAT(cornea, specular_exponent, 1500.0, 50.0, 5000.0, "", "Blinn-Phong exponent of the smooth tear film on the cornea")
ET_FLOAT(cornea, specular_ior, 1.33, 1.0, 2.0, "", "IOR of the cornea's reflection Fresnel term")

// ---- iris (spec 1.5) -------------------------------------------------------------------
ET_ENUM (iris, color, 0, "brown|blue|green|hazel|grey", "Pigmentation of the generated iris texture")
ET_INT  (iris, seed, 1, 0, 1000000, "", "Seed of the iris texture generator")
ET_COLOR(iris, tint, 1.0, 1.0, 1.0, "Multiplier on the generated iris colour")
ET_CURVE(iris, darkening, "0 1; 0.55 0.97; 0.8 0.85; 0.93 0.6; 1 0.35", "Iris brightness over normalized iris radius (pupil 0 to limbus 1), approximating Francois et al. 2009's refraction darkening")
ET_FLOAT(iris, caustic_blend, 0.5, 0.0, 1.0, "", "How far the iris diffuse normal moves towards the concave normal (spec 1.5: half-way)")
ET_FLOAT(iris, caustic_z_scale, 0.3, 0.0, 1.0, "", "Scale of the corneal normal's z in the concave normal")
ET_FLOAT(iris, limbal_ring, 0.6, 0.0, 1.0, "", "Darkness of the limbal ring where iris meets sclera")

// ---- pupil: adapts to light (Watson & Yellott 2012) --------------------------------------------
ET_ENUM (pupil, mode, 0, "auto|manual", "auto: diameter follows the light reaching the eye; manual: pupil.diameter")
ET_FLOAT(pupil, diameter, 4.0, 1.5, 8.5, "mm", "Pupil diameter in manual mode")
ET_FLOAT(pupil, luminance_scale, 200.0, 0.001, 100000.0, "cd/m^2", "Luminance of scene radiance 1 (absolute scale for the pupil formula)")
ET_FLOAT(pupil, field_area, 2827.0, 1.0, 20000.0, "deg^2", "Adapting field area a of Watson & Yellott (2827 = a 60° wide field)")
ET_FLOAT(pupil, age, 30.0, 20.0, 83.0, "years", "Observer age y in Watson & Yellott's formula")
ET_FLOAT(pupil, constriction_time, 0.3, 0.01, 5.0, "s", "Time constant when the pupil constricts (fast, Pamplona et al. 2009)")
ET_FLOAT(pupil, dilation_time, 1.5, 0.01, 20.0, "s", "Time constant when the pupil dilates (several times slower)")

// ---- teeth (spec 1.2.4, 1.6; ANATOMY.md) --------------------------------------------------
ET_VEC3 (teeth, position, 0.0, -62.0, 2.0, -500.0, 500.0, "mm", "Where the dental arch's incisal midpoint sits relative to the midpoint between the eyes")
ET_FLOAT(teeth, arch_width, 52.0, 40.0, 65.0, "mm", "Upper inter-molar width of the dental arch (lower arch: 0.93x)")
ET_FLOAT(teeth, arch_depth, 28.0, 20.0, 36.0, "mm", "Arch depth, incisors to the line of the first molars")
ET_FLOAT(teeth, arch_shape, 2.2, 1.5, 4.0, "", "Arch curve exponent: 2 parabolic, higher U-shaped")
ET_FLOAT(teeth, variation, 1.0, 0.0, 2.0, "", "Per-tooth random rotation and size (about ±3°, ±3% at 1)")
ET_FLOAT(teeth, wear, 0.2, 0.0, 1.0, "", "Flattening of incisal edges and cusps")
ET_INT  (teeth, seed, 3, 0, 1000000, "", "Seed of the per-tooth variation")
ET_FLOAT(teeth, scatter_blend, 0.9, 0.0, 1.0, "", "Scattering blend weight w: n_d = normalize(w n_c + (1-w) n_g), n_c the fitted cylinder's normal (spec 1.2.4: 0.9); where the teeth have baked maps (bake.use) they replace it")
ET_FLOAT(teeth, specular_exponent, 800.0, 1.0, 4000.0, "", "Blinn-Phong exponent k of enamel (spec 1.3.1: 800)")
ET_FLOAT(teeth, ior, 1.4, 1.0, 2.0, "", "IOR of the enamel's Fresnel term (spec 1.3.1: 1.4)")
ET_FLOAT(teeth, specular_albedo, 1.0, 0.0, 1.0, "", "Specular albedo (spec 1.6: 1)")
ET_COLOR(teeth, enamel_color, 0.56, 0.51, 0.41, "Albedo of the enamel (a shade near Vita A2)")
ET_COLOR(teeth, dentin_color, 0.55, 0.40, 0.22, "Albedo of the dentin showing through near the gum line")
ET_FLOAT(teeth, edge_translucency, 0.5, 0.0, 1.0, "", "Bluish-grey translucency of the incisal edges")
ET_FLOAT(teeth, stain, 0.0, 0.0, 1.0, "", "Yellow-brown stain towards the gum line and between teeth")

// ---- gums ---------------------------------------------------------------------------
ET_COLOR(gums, color, 0.40, 0.10, 0.095, "Albedo of the gingiva (pink-red)")
ET_FLOAT(gums, scatter_blend, 0.5, 0.0, 1.0, "", "Blend of the geometry normal towards the view-independent cylinder normal, softening the gums' diffuse shading like the teeth's; where the gums have baked maps (bake.use) they replace it")
ET_FLOAT(gums, specular_exponent, 60.0, 1.0, 2000.0, "", "Blinn-Phong exponent of the wet gums")
ET_FLOAT(gums, ior, 1.4, 1.0, 2.0, "", "IOR of the gums' Fresnel term")
ET_FLOAT(gums, specular_albedo, 0.6, 0.0, 1.0, "", "Specular albedo of the wet gums")

// ---- ao: screen-space ambient occlusion (spec 1.2.3), horizon-based -------------------------
ET_BOOL (ao, enabled, true, "Screen-space ambient occlusion on eyes, teeth, gums (never on skin: baked into its hybrid normals, spec 1.4)")
ET_FLOAT(ao, radius, 3.0, 0.01, 100.0, "scene units", "World-space radius of the occlusion search (mm for the face assets)")
ET_FLOAT(ao, intensity, 1.5, 0.0, 4.0, "", "Strength: AO term = max(0, 1 - intensity * occlusion)")
ET_INT  (ao, directions, 8, 2, 16, "", "Screen-space directions per pixel")
ET_INT  (ao, steps, 6, 1, 16, "", "Samples along each direction")
ET_FLOAT(ao, bias, 0.05, 0.0, 0.5, "", "Angle bias (sine) ignoring tessellation and tangent-plane samples")
ET_BOOL (ao, blur, true, "Edge-aware (depth and normal) blur of the AO term, joined with the upsample at half resolution")
ET_ENUM (ao, resolution, 1, "full|half", "Where the AO estimate runs: every pixel, or one in four (2x2) with a depth- and normal-aware upsample (docs/PERFORMANCE.md)")

// ---- shading -----------------------------------------------------------------------
ET_ENUM (shading, debug_view, 0, "beauty|diffuse|specular|normals|iris_hit|ao|mask|shadows", "What the viewport shows: the full shading, only D, only S, the shading normal (0.5 + 0.5 n), the refracted iris-plane hit (x, y in mm; z = 1 on the cornea), the ambient occlusion term, the AO mask (white: AO applied; material colours), or the shadow visibilities (red and green: the lights' product, blue: the environment's; white lit, black in both shadows)")
ET_ENUM (shading, diffuse_model, 0, "soft_terminator|lambert", "Point-light diffuse: the spec's soft shadow terminator (1.2.1) or Lambert for comparison")
ET_ENUM (shading, light_specular, 0, "spec|physical", "Point/directional-light specular: the spec's S = alpha_s N(k) (n.h)^k F E (1.3.1), or physical: the same lobe as a BRDF, times pi (n.l), consistent with the diffuse D = alpha E (n.l) (the path-traced reference's highlights; docs/REFERENCE_RENDER.md, Light units)")
ET_INT  (shading, texture_anisotropy, 8, 1, 16, "x", "Anisotropic filtering of the material textures (specular normal, albedo, iris and sclera maps; the smooth diffuse normals are always trilinear): sharper at grazing angles, 1 = trilinear. Nearly free on GPUs; on llvmpipe any value above 1 costs about a sixth of a frame (docs/PERFORMANCE.md). The editor uses 1 while a slider or the camera moves")

// ---- lights: up to ET_MAX_LIGHTS (shaders/common_constants.h) ------------------------------
ET_BOOL (light0, enabled, true, "Light 0 on")
ET_ENUM (light0, type, 0, "directional|point", "Directional: position is the direction towards the light; point: a position with 1/d^2 falloff")
ET_COLOR(light0, color, 1.0, 1.0, 1.0, "Light colour (linear)")
ET_FLOAT(light0, intensity, 1.0, 0.0, 10000.0, "W/m^2 (dir) or W/sr (point)", "Irradiance of a directional light at normal incidence, or radiant intensity of a point light")
ET_VEC3 (light0, position, 1.0, 1.0, 1.0, -10000.0, 10000.0, "scene units", "Point light position, or direction towards a directional light")
ET_BOOL (light0, shadow, true, "Light 0 casts shadows (a shadow map; shadow.* sets resolution and bias)")
ET_FLOAT(light0, softness, 2.0, 0.0, 45.0, "deg", "Angular diameter of the light seen from the subject: penumbra width of its shadows (PCSS); the sun is 0.53")
ET_BOOL (light1, enabled, false, "Light 1 on")
ET_ENUM (light1, type, 1, "directional|point", "Directional: position is the direction towards the light; point: a position with 1/d^2 falloff")
ET_COLOR(light1, color, 1.0, 0.9, 0.8, "Light colour (linear)")
ET_FLOAT(light1, intensity, 20.0, 0.0, 10000.0, "W/m^2 (dir) or W/sr (point)", "Irradiance of a directional light at normal incidence, or radiant intensity of a point light")
ET_VEC3 (light1, position, -3.0, 2.0, 3.0, -10000.0, 10000.0, "scene units", "Point light position, or direction towards a directional light")
ET_BOOL (light1, shadow, true, "Light 1 casts shadows (a shadow map; shadow.* sets resolution and bias)")
ET_FLOAT(light1, softness, 2.0, 0.0, 45.0, "deg", "Angular diameter of the light seen from the subject: penumbra width of its shadows (PCSS); the sun is 0.53")
ET_BOOL (light2, enabled, false, "Light 2 on")
ET_ENUM (light2, type, 1, "directional|point", "Directional: position is the direction towards the light; point: a position with 1/d^2 falloff")
ET_COLOR(light2, color, 0.8, 0.9, 1.0, "Light colour (linear)")
ET_FLOAT(light2, intensity, 20.0, 0.0, 10000.0, "W/m^2 (dir) or W/sr (point)", "Irradiance of a directional light at normal incidence, or radiant intensity of a point light")
ET_VEC3 (light2, position, 3.0, -1.0, 3.0, -10000.0, 10000.0, "scene units", "Point light position, or direction towards a directional light")
ET_BOOL (light2, shadow, true, "Light 2 casts shadows (a shadow map; shadow.* sets resolution and bias)")
ET_FLOAT(light2, softness, 2.0, 0.0, 45.0, "deg", "Angular diameter of the light seen from the subject: penumbra width of its shadows (PCSS); the sun is 0.53")
ET_BOOL (light3, enabled, false, "Light 3 on")
ET_ENUM (light3, type, 1, "directional|point", "Directional: position is the direction towards the light; point: a position with 1/d^2 falloff")
ET_COLOR(light3, color, 1.0, 1.0, 1.0, "Light colour (linear)")
ET_FLOAT(light3, intensity, 20.0, 0.0, 10000.0, "W/m^2 (dir) or W/sr (point)", "Irradiance of a directional light at normal incidence, or radiant intensity of a point light")
ET_VEC3 (light3, position, 0.0, 4.0, -3.0, -10000.0, 10000.0, "scene units", "Point light position, or direction towards a directional light")
ET_BOOL (light3, shadow, true, "Light 3 casts shadows (a shadow map; shadow.* sets resolution and bias)")
ET_FLOAT(light3, softness, 2.0, 0.0, 45.0, "deg", "Angular diameter of the light seen from the subject: penumbra width of its shadows (PCSS); the sun is 0.53")

// ---- shadow: shadow maps for the lights and the environment's dominant direction (docs/SHADOWS.md)
ET_BOOL (shadow, enabled, true, "Shadows from the lights (those with lightN.shadow) and from the environment's dominant direction")
ET_INT  (shadow, resolution, 2048, 256, 8192, "texels", "Width and height of each shadow map (one per shadowed light, one for the environment)")
ET_FLOAT(shadow, bias, 1.0, 0.0, 20.0, "texels", "Constant depth bias, in shadow-map texels of depth at the receiver (acne vs. peter-panning)")
ET_FLOAT(shadow, normal_offset, 1.5, 0.0, 20.0, "texels", "The lookup moves this far along the geometric normal, scaled by sin of the light angle (no acne at grazing light)")
ET_FLOAT(shadow, environment, 0.6, 0.0, 1.0, "", "How much the environment's dominant direction is shadowed: its share of env diffuse and specular towards it that the shadow removes")
ET_FLOAT(shadow, environment_softness, 20.0, 0.0, 45.0, "deg", "Angular diameter of the environment's dominant light (penumbra of its shadow)")
ET_ENUM (shadow, quality, 0, "full|fast", "PCSS taps per map and fragment: full = 12 blocker-search + 24 filter taps, fast = 6 + 8 (noisier penumbrae, about a third of the skin's shadow cost on llvmpipe). The editor uses fast while a slider or the camera moves")
ET_ENUM (shadow, skin_resolution, 1, "full|half", "Where skin's shadow visibility (the PCSS of every map) is computed: at every pixel, or at one in four (2x2) in a shadow mask drawn before the surface pass and upsampled by distance to the camera (a pixel takes only texels of its own surface; penumbrae about a pixel softer, docs/SHADOWS.md). Half costs about a quarter of full on llvmpipe")
ET_FLOAT(shadow, eyelash_opacity, 0.5, 0.0, 1.0, "", "Lashes cast their strands' coverage times this: a faint shadow on the eye (0: none)")

// ---- env: image-based lighting (spec 1.1, 1.2.1, 1.3.1; docs/ENVIRONMENT.md) ---------------
ET_PATH (env, path, "", "Equirectangular HDR/EXR environment (+y up, image centre = -z); relative to the preset's folder; empty: the built-in env.builtin")
ET_ENUM (env, builtin, 0, "studio|sky", "The procedural environment when env.path is empty: a dark studio with key, fill and rim boxes, or an outdoor sky (blue zenith, bright horizon, ground bounce, a glow round the sun at azimuth 40 deg right, elevation 40 deg: aim a sun light0 there)")
ET_BOOL (env, enabled, true, "Environment lighting on (D = alpha_d E_d(n_d), S = alpha_s E_k(r) F); off: point lights only, background.color behind")
ET_FLOAT(env, intensity, 0.0, -16.0, 16.0, "stops", "Environment radiance scale 2^intensity (lighting and background)")
ET_FLOAT(env, rotation, 0.0, -360.0, 360.0, "deg", "Environment rotation about +y (counter-clockwise seen from above)")

// ---- background --------------------------------------------------------------------
ET_ENUM (background, mode, 0, "environment|blurred|color", "Behind the scene: the environment, a blurred environment (the k = 64 prefilter level), or background.color")
ET_COLOR(background, color, 0.0, 0.0, 0.0, "Background colour (linear); also behind the scene when env.enabled is off")

// ---- post: exposure and display ------------------------------------------------------
ET_FLOAT(post, exposure, 0.0, -16.0, 16.0, "stops", "Exposure: linear colour is scaled by 2^exposure (EXR and PNG)")
ET_ENUM (post, tonemap, 1, "none|filmic", "Display transform for 8-bit output and the viewport; EXR stays linear")

// ---- bake: the Virtual Light Stage (spec 2; render/offline/light_stage.h, docs/VIRTUAL_LIGHT_STAGE.md) ----
ET_BOOL (bake, use, true, "Use the Virtual Light Stage's baked hybrid normal maps where a part has them (the ICT head ships them; `eyetooth bake` makes them for any mesh); off: the unbaked shading, for A/B")
ET_INT  (bake, size, 1024, 16, 4096, "texels", "Width and height of the baked maps (in the part's UV layout)")
ET_INT  (bake, samples, 64, 1, 4096, "paths/texel", "Light paths per texel under the stage's illumination: the quality knob (noise falls as 1/sqrt(samples))")
ET_INT  (bake, seed, 1, 0, 1000000, "", "Seed of the bake's random numbers (the same seed gives the same maps bit for bit)")
ET_INT  (bake, bounces, 2, 0, 8, "", "Interreflections a path may make off the surrounding geometry (0: occlusion only)")
ET_FLOAT(bake, scattering, 1.0, 0.0, 4.0, "", "Scale of the tissues' measured diffusion lengths (0: no subsurface scattering; media in render/offline/media.cpp)")
ET_FLOAT(bake, detail_scale, 0.45, 0.05, 5.0, "mm", "Pore spacing of the skin's procedural detail height (UV space); applied only where a bake resolves it (3 texels or more: 2048 texels and up for the ICT face)")
ET_FLOAT(bake, detail_strength, 1.0, 0.0, 4.0, "", "Slope of the skin's pores and fine wrinkles in the specular normals (0: geometry only)")
ET_INT  (bake, gutter, 8, 0, 64, "texels", "Dilation around every UV island so mipmaps never fetch unbaked texels")
