// Every binding point, texture unit and image unit the engine uses, and the constants that C++ and
// GLSL must agree on, compiled as C++ (engine, passes) and as GLSL (shaders). No other file names a
// unit number.
#ifdef __cplusplus
#pragma once
#endif

// Buffer binding points.
#define BINDING_FRAME 0     // uniform block: FrameData, once per frame
#define BINDING_VIEW 1      // uniform block: ViewData, the projection of the pass that draws
#define BINDING_MATERIAL 2  // uniform block: the drawn GpuMaterial (GpuScene)
#define BINDING_SHADOW_MAPS \
  3  // uniform block: GpuShadowMap[SHADOW_LAYERS_MAX], one per layer (ShadowPass)
#define BINDING_LIGHTS 0      // storage buffer: GpuLight[], the frame's light list
#define BINDING_LIGHT_BINS 1  // storage buffer: the light lists of screen tiles (LightBinPass)
#define BINDING_EXPOSURE 2    // storage buffer: the measured exposure (ExposurePass)
#define BINDING_EXPOSURE_PARTIALS 3  // storage buffer: each work group's log-luminance sum
// Storage buffers of pose.comp (GpuPoses): a primitive's rest vertices and tangents, its joints,
// weights and morph deltas, the instance's joint matrices, and the posed vertices and tangents.
#define BINDING_POSE_REST 4
#define BINDING_POSE_REST_TANGENTS 5
#define BINDING_POSE_JOINTS 6
#define BINDING_POSE_WEIGHTS 7
#define BINDING_POSE_DELTAS 8
#define BINDING_POSE_JOINT_MATRICES 9
#define BINDING_POSE_POSED 10
#define BINDING_POSE_POSED_TANGENTS 11
#define POSE_GROUP 64          // vertices per work group
#define MORPH_TARGETS_MAX 256  // = limits::kMorphTargets: uMorphWeights holds them four to a vec4

// Texture units, each for one thing: a pass never samples a unit that an earlier pass left bound to
// a texture the pass is drawing into.
#define UNIT_GBUFFER 0  // G-buffer channel i at UNIT_GBUFFER + i (GBUFFER_* defines, GBufferLayout)
#define UNIT_GBUFFER_END 6  // one past the last channel unit: the layout holds at most 6 channels
#define UNIT_DEPTH 7        // the G-buffer depth, sampled
#define UNIT_HDR 8  // the HDR target, sampled (the light-count view, SupersamplePass, ExposurePass)
#define UNIT_BASE_COLOR 9  // material textures, drawn by GpuScene
#define UNIT_EMISSIVE 10
#define UNIT_NORMAL_MAP 11
#define UNIT_OCCLUSION 12
#define UNIT_SHADOW_MAPS 13    // the shadow-map depth array, with depth compare (ShadowPass)
#define UNIT_SHADOW_TEXELS 14  // the same array read as depths, for the shadow-maps view
#define UNIT_METALLIC_ROUGHNESS 15
#define UNIT_LDR 16  // the tone-mapped image, filtered bilinearly (EdgeFilterPass)

// A material's texture slots (GpuMaterial::uvTransforms[SLOT_*]), and the bit of each in uDraw.x
// (what a draw samples, GpuScene::setMaterial) and uDraw.z (which read TEXCOORD_1).
#define SLOT_BASE_COLOR 0
#define SLOT_EMISSIVE 1
#define SLOT_NORMAL 2
#define SLOT_OCCLUSION 3
#define SLOT_METALLIC_ROUGHNESS 4
#define SLOTS 5
#define TEXTURE_BASE_COLOR (1 << SLOT_BASE_COLOR)
#define TEXTURE_EMISSIVE (1 << SLOT_EMISSIVE)
#define TEXTURE_NORMAL (1 << SLOT_NORMAL)
#define TEXTURE_OCCLUSION (1 << SLOT_OCCLUSION)
#define TEXTURE_METALLIC_ROUGHNESS (1 << SLOT_METALLIC_ROUGHNESS)

// Vertex attribute locations (GpuScene, mesh.vert, gouraud.vert); tangents and colours are
// separate streams, declared only where the scene has them (HAS_NORMAL_MAPS, HAS_VERTEX_COLORS,
// HAS_TEXCOORD_1).
#define ATTRIB_POSITION 0
#define ATTRIB_NORMAL 1
#define ATTRIB_TEXCOORD 2
#define ATTRIB_TANGENT 3
#define ATTRIB_COLOR 4
#define ATTRIB_TEXCOORD_1 5

// ExposurePass: the work group that sums a square of pixels' log luminance, and the darkest
// luminance that counts (darker pixels, the unlit background among them, would pull the average to
// black).
#define EXPOSURE_GROUP 16
#define EXPOSURE_DARKEST (1.0 / 16384.0)

// Image units: the HDR target, loaded and stored (tiled lighting writes it, the tone map saturates
// it).
#define IMAGE_HDR 0

// The most shadow-map layers a frame holds (ShadowLayout): the size of the uniform block of their
// matrices, which llvmpipe reads faster than a storage buffer at a per-pixel index.
#define SHADOW_LAYERS_MAX 64

// Tiled lighting: the compute work group is one TILE_SIZE x TILE_SIZE screen tile.
#define TILE_SIZE 16

// Light volumes (LightList::Volume, light_volume.vert): the shape drawn for each group of lights.
#define VOLUME_FULLSCREEN 0
#define VOLUME_SPHERE 1
#define VOLUME_CONE 2

// Debug views of the G-buffer (DebugViewPass, debug_view.frag).
#define DEBUG_VIEW_ALBEDO 0
#define DEBUG_VIEW_NORMAL 1
#define DEBUG_VIEW_DEPTH 2
#define DEBUG_VIEW_POSITION 3
#define DEBUG_VIEW_MATERIAL 4
#define DEBUG_VIEW_LIGHT_COUNT 5
#define DEBUG_VIEW_SHADOWS 6
#define DEBUG_VIEW_SHADOW_MAPS 7
