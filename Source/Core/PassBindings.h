// The per-pass resource table: for every pass, the slots its shader declares (Shaders/
// HBAOBindings.h) and what each holds, so that a backend binds by walking the table and never
// decides per pass. A D3D root signature or slot assignment is built from the same table.
#pragma once

#include <cstdint>

#include "Core/PassPlan.h"
#include "Core/TargetLayout.h"
#include "HBAOBindings.h"

namespace hbao::core {

// How a slot is bound.
enum class SlotAccess : uint32_t {
    UniformBuffer,  // the constants
    Sampled,        // read with texelFetch (Vulkan: combined image sampler; GL: texture unit)
    StorageImage,   // written (the output: also read, for the blend modes)
    StorageBuffer,  // the tile ranges, read and written with atomics
};

// The texture type a sampled or storage slot declares.
enum class SlotShape : uint32_t {
    None,     // a buffer
    Image2D,  // one layer
    Array2D,  // layered: a 2D array view, even with one layer
    Input,    // an application input: 2D, or 2D multisampled with HBAO_MSAA_INPUT
    Output,   // the application's output: 2D, or 2D multisampled with HBAO_OUTPUT_MS
};

struct SlotInfo {
    uint32_t slot;  // Vulkan binding
    const char* name;
    SlotAccess access;
    SlotShape shape;
    uint32_t glBinding;  // GL texture unit, image unit, or buffer binding point of its kind
};
constexpr uint32_t kSlotCount = HBAO_SLOT_COUNT;
// Every slot, indexed by slot number.
const SlotInfo& Slot(uint32_t slot);
// The slot's D3D register number (HBAOBindings.h): t and s for a sampled slot, b for the
// constants, u for storage (0-7, the 8 UAV slots of D3D11 at feature level 11_0).
uint32_t D3DRegister(const SlotInfo& slot);

// What a slot holds in one pass.
enum class Resource : uint32_t {
    Constants,         // this call's constant block
    InputDepth,        // the application's depth
    InputSecondDepth,  // its second depth layer
    InputNormals,      // its normals
    Target,            // an internal target (PassBinding::target)
    Output,            // the application's output
    Tiles,             // the tile buffer
    // Declared by the shader but not read or written by this pass or variant: any resource of
    // the slot's access and shape will do (Vulkan needs one; GL leaves the unit alone).
    StandIn,
};
const char* ResourceName(Resource resource);

struct PassBinding {
    uint32_t slot;
    Resource resource;
    TargetId target;  // with Resource::Target
};

struct PassBindingList {
    static constexpr uint32_t kMaxBindings = 10;
    PassBinding bindings[kMaxBindings];
    uint32_t count = 0;
};

// What a pass's shader declares, as written in the table.
PassBindingList DeclaredBindings(PassKind kind);

// The table resolved for one frame: an absent second depth or unread one (no dual layer) and
// absent normals are replaced by the depth input (the same sampler type); a target the layout
// lacks, and the tile buffer of a plan without tiles, by a stand-in.
PassBindingList ResolveBindings(const PassPlan& plan, const TargetLayout& layout,
                                const PlannedPass& pass, bool secondDepthGiven);

}  // namespace hbao::core
