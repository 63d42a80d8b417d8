// The resource slots every pass binds, shared by the C++ core and every GLSL shader. A slot holds
// one thing in every pass that declares it (the view depths, the slice AO, the output, ...), so a
// slot number names a resource, never a role. Source/Core/PassBindings.h says which passes bind
// which slots and what each holds; the backends bind by walking that table, and a D3D root
// signature or slot assignment is built from it.
//
// Vulkan: one descriptor set, binding = the slot number. GL: sampled slots are texture units of
// the same number (GL 3.2 guarantees 16); storage images take image units 0-6 (GL 4.3 guarantees
// only 8), given by HBAO_IMAGE_UNIT_*; the uniform block and the tile buffer take binding 0 of
// their own kinds. D3D (HBAO_D3D): sampled slots are registers t and s of the same number, the
// constants b0, storage images the registers u of their image unit and the tile buffer
// u<HBAO_D3D_TILES_UAV>: D3D11 at feature level 11_0 has 8 UAV slots (u0-u7), so the storage
// slots are exactly 8.
#ifndef HBAO_BINDINGS_H
#define HBAO_BINDINGS_H

// Uniform buffer: HBAOFrameConstants (HBAOShared.h).
#define HBAO_SLOT_CONSTANTS 0

// Sampled textures (combined image samplers on Vulkan). The application's inputs first; their
// sampler type follows HBAO_MSAA_INPUT (HBAOInputs.glsl).
#define HBAO_SLOT_INPUT_DEPTH 1
#define HBAO_SLOT_INPUT_SECOND_DEPTH 2
#define HBAO_SLOT_INPUT_NORMALS 3
#define HBAO_SLOT_VIEW_DEPTH 4   // array: one layer per depth layer, full resolution, FP32
#define HBAO_SLOT_SLICE_DEPTH 5  // array: 16 quarter-resolution slices, a channel per depth layer
#define HBAO_SLOT_NORMALS 6      // 2D: reconstructed view-space normals (debug views)
#define HBAO_SLOT_SLICE_AO 7     // array: 16 quarter-resolution slices of AO
#define HBAO_SLOT_BLURRED_X 8    // 2D: the AO blurred along x
#define HBAO_SLOT_FINAL_AO 9     // 2D: the AO the composite writes (blurred or not)

// Storage images, written by the pass that produces them.
#define HBAO_SLOT_VIEW_DEPTH_OUT 10
#define HBAO_SLOT_SLICE_DEPTH_OUT 11
#define HBAO_SLOT_NORMALS_OUT 12
#define HBAO_SLOT_SLICE_AO_OUT 13
#define HBAO_SLOT_BLURRED_X_OUT 14
// The AO a composite draws: BlurY's result, or ReinterleaveAO's without a blur (the AO target).
#define HBAO_SLOT_FINAL_AO_OUT 15
#define HBAO_SLOT_OUTPUT 16  // the application's output, read and written (blend modes)

// Storage buffer: each tile's nearest and farthest view-depth keys.
#define HBAO_SLOT_TILES 17

#define HBAO_SLOT_COUNT 18

// GL image units of the storage images.
#define HBAO_IMAGE_UNIT_VIEW_DEPTH_OUT 0
#define HBAO_IMAGE_UNIT_SLICE_DEPTH_OUT 1
#define HBAO_IMAGE_UNIT_NORMALS_OUT 2
#define HBAO_IMAGE_UNIT_SLICE_AO_OUT 3
#define HBAO_IMAGE_UNIT_BLURRED_X_OUT 4
#define HBAO_IMAGE_UNIT_FINAL_AO_OUT 5
#define HBAO_IMAGE_UNIT_OUTPUT 6

// The D3D register of the tile buffer: u7, after the image units.
#define HBAO_D3D_TILES_UAV 7

#endif  // HBAO_BINDINGS_H
