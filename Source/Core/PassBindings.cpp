#include "Core/PassBindings.h"

#include <initializer_list>

namespace hbao::core {
namespace {

constexpr SlotInfo kSlots[kSlotCount] = {
    {HBAO_SLOT_CONSTANTS, "Constants", SlotAccess::UniformBuffer, SlotShape::None, 0},
    {HBAO_SLOT_INPUT_DEPTH, "InputDepth", SlotAccess::Sampled, SlotShape::Input,
     HBAO_SLOT_INPUT_DEPTH},
    {HBAO_SLOT_INPUT_SECOND_DEPTH, "InputSecondDepth", SlotAccess::Sampled, SlotShape::Input,
     HBAO_SLOT_INPUT_SECOND_DEPTH},
    {HBAO_SLOT_INPUT_NORMALS, "InputNormals", SlotAccess::Sampled, SlotShape::Input,
     HBAO_SLOT_INPUT_NORMALS},
    {HBAO_SLOT_VIEW_DEPTH, "ViewDepth", SlotAccess::Sampled, SlotShape::Array2D,
     HBAO_SLOT_VIEW_DEPTH},
    {HBAO_SLOT_SLICE_DEPTH, "SliceDepth", SlotAccess::Sampled, SlotShape::Array2D,
     HBAO_SLOT_SLICE_DEPTH},
    {HBAO_SLOT_NORMALS, "Normals", SlotAccess::Sampled, SlotShape::Image2D, HBAO_SLOT_NORMALS},
    {HBAO_SLOT_SLICE_AO, "SliceAO", SlotAccess::Sampled, SlotShape::Array2D, HBAO_SLOT_SLICE_AO},
    {HBAO_SLOT_BLURRED_X, "BlurredX", SlotAccess::Sampled, SlotShape::Image2D, HBAO_SLOT_BLURRED_X},
    {HBAO_SLOT_FINAL_AO, "FinalAO", SlotAccess::Sampled, SlotShape::Image2D, HBAO_SLOT_FINAL_AO},
    {HBAO_SLOT_VIEW_DEPTH_OUT, "ViewDepthOut", SlotAccess::StorageImage, SlotShape::Array2D,
     HBAO_IMAGE_UNIT_VIEW_DEPTH_OUT},
    {HBAO_SLOT_SLICE_DEPTH_OUT, "SliceDepthOut", SlotAccess::StorageImage, SlotShape::Array2D,
     HBAO_IMAGE_UNIT_SLICE_DEPTH_OUT},
    {HBAO_SLOT_NORMALS_OUT, "NormalsOut", SlotAccess::StorageImage, SlotShape::Image2D,
     HBAO_IMAGE_UNIT_NORMALS_OUT},
    {HBAO_SLOT_SLICE_AO_OUT, "SliceAOOut", SlotAccess::StorageImage, SlotShape::Array2D,
     HBAO_IMAGE_UNIT_SLICE_AO_OUT},
    {HBAO_SLOT_BLURRED_X_OUT, "BlurredXOut", SlotAccess::StorageImage, SlotShape::Image2D,
     HBAO_IMAGE_UNIT_BLURRED_X_OUT},
    {HBAO_SLOT_FINAL_AO_OUT, "FinalAOOut", SlotAccess::StorageImage, SlotShape::Image2D,
     HBAO_IMAGE_UNIT_FINAL_AO_OUT},
    {HBAO_SLOT_OUTPUT, "Output", SlotAccess::StorageImage, SlotShape::Output,
     HBAO_IMAGE_UNIT_OUTPUT},
    {HBAO_SLOT_TILES, "Tiles", SlotAccess::StorageBuffer, SlotShape::None, 0},
};

constexpr bool SlotsInOrder() {
    for (uint32_t i = 0; i < kSlotCount; ++i)
        if (kSlots[i].slot != i) return false;
    return true;
}
static_assert(SlotsInOrder(), "kSlots is indexed by slot number");

PassBinding Constants() {
    return {HBAO_SLOT_CONSTANTS, Resource::Constants, TargetId::ViewDepth};
}
PassBinding Tiles() {
    return {HBAO_SLOT_TILES, Resource::Tiles, TargetId::ViewDepth};
}
PassBinding Output() {
    return {HBAO_SLOT_OUTPUT, Resource::Output, TargetId::ViewDepth};
}
PassBinding Input(uint32_t slot, Resource input) {
    return {slot, input, TargetId::ViewDepth};
}
PassBinding Target(uint32_t slot, TargetId id) {
    return {slot, Resource::Target, id};
}
PassBinding StandIn(uint32_t slot) {
    return {slot, Resource::StandIn, TargetId::ViewDepth};
}

PassBindingList List(std::initializer_list<PassBinding> bindings) {
    PassBindingList list;
    for (const PassBinding& b : bindings)
        list.bindings[list.count++] = b;
    return list;
}

}  // namespace

const SlotInfo& Slot(uint32_t slot) {
    return kSlots[slot < kSlotCount ? slot : 0];
}

uint32_t D3DRegister(const SlotInfo& slot) {
    switch (slot.access) {
        case SlotAccess::UniformBuffer:
            return 0;
        case SlotAccess::Sampled:
            return slot.slot;
        case SlotAccess::StorageImage:
            return slot.glBinding;
        case SlotAccess::StorageBuffer:
            break;
    }
    return HBAO_D3D_TILES_UAV;
}

const char* ResourceName(Resource resource) {
    switch (resource) {
        case Resource::Constants:
            return "constants";
        case Resource::InputDepth:
            return "input depth";
        case Resource::InputSecondDepth:
            return "input second depth";
        case Resource::InputNormals:
            return "input normals";
        case Resource::Target:
            return "internal target";
        case Resource::Output:
            return "output";
        case Resource::Tiles:
            return "tile buffer";
        case Resource::StandIn:
            return "stand-in";
    }
    return "unknown";
}

PassBindingList DeclaredBindings(PassKind kind) {
    switch (kind) {
        case PassKind::LinearizeDepth:
            return List({Constants(), Input(HBAO_SLOT_INPUT_DEPTH, Resource::InputDepth),
                         Input(HBAO_SLOT_INPUT_SECOND_DEPTH, Resource::InputSecondDepth),
                         Target(HBAO_SLOT_VIEW_DEPTH_OUT, TargetId::ViewDepth),
                         Target(HBAO_SLOT_SLICE_DEPTH_OUT, TargetId::SliceDepth), Tiles()});
        case PassKind::ReconstructNormals:
            return List({Constants(), Target(HBAO_SLOT_VIEW_DEPTH, TargetId::ViewDepth),
                         Target(HBAO_SLOT_NORMALS_OUT, TargetId::Normals)});
        case PassKind::CoarseAO:
            // The view depths: CoarseAO rebuilds each normal from them. It writes the slices' AO,
            // or the output where nothing reads the slices (no blur, no composite).
            return List({Constants(), Input(HBAO_SLOT_INPUT_NORMALS, Resource::InputNormals),
                         Target(HBAO_SLOT_VIEW_DEPTH, TargetId::ViewDepth),
                         Target(HBAO_SLOT_SLICE_DEPTH, TargetId::SliceDepth),
                         Target(HBAO_SLOT_SLICE_AO_OUT, TargetId::SliceAO), Output(), Tiles()});
        case PassKind::ReinterleaveAO:
            return List({Constants(), Target(HBAO_SLOT_SLICE_AO, TargetId::SliceAO),
                         Target(HBAO_SLOT_FINAL_AO_OUT, TargetId::AO), Output()});
        case PassKind::BlurX:
            // One shader for both axes: BlurX reads the slices (reinterleaving as it reads) and
            // writes BlurredX; the other axis's resources are declared, not touched.
            return List({Constants(), Target(HBAO_SLOT_VIEW_DEPTH, TargetId::ViewDepth),
                         Target(HBAO_SLOT_SLICE_AO, TargetId::SliceAO),
                         StandIn(HBAO_SLOT_BLURRED_X),
                         Target(HBAO_SLOT_BLURRED_X_OUT, TargetId::BlurredX),
                         StandIn(HBAO_SLOT_FINAL_AO_OUT), Output(), Tiles()});
        case PassKind::BlurY:
            return List({Constants(), Target(HBAO_SLOT_VIEW_DEPTH, TargetId::ViewDepth),
                         StandIn(HBAO_SLOT_SLICE_AO),
                         Target(HBAO_SLOT_BLURRED_X, TargetId::BlurredX),
                         StandIn(HBAO_SLOT_BLURRED_X_OUT),
                         Target(HBAO_SLOT_FINAL_AO_OUT, TargetId::FinalAO), Output(), Tiles()});
        case PassKind::BlurXY:
            // BlurX's inputs and BlurY's outputs; no BlurredX target between them.
            return List({Constants(), Target(HBAO_SLOT_VIEW_DEPTH, TargetId::ViewDepth),
                         Target(HBAO_SLOT_SLICE_AO, TargetId::SliceAO),
                         StandIn(HBAO_SLOT_BLURRED_X), StandIn(HBAO_SLOT_BLURRED_X_OUT),
                         Target(HBAO_SLOT_FINAL_AO_OUT, TargetId::FinalAO), Output(), Tiles()});
        case PassKind::DebugNormals:
            // The colours go to the output, or to FinalAO for the composite to draw.
            return List({Constants(), Input(HBAO_SLOT_INPUT_NORMALS, Resource::InputNormals),
                         Target(HBAO_SLOT_NORMALS, TargetId::Normals),
                         Target(HBAO_SLOT_FINAL_AO_OUT, TargetId::FinalAO), Output()});
        case PassKind::Composite:
            // The AO the output gets: BlurY's result, or ReinterleaveAO's without a blur.
            return List({Constants(), Target(HBAO_SLOT_FINAL_AO, TargetId::FinalAO)});
    }
    return PassBindingList{};
}

PassBindingList ResolveBindings(const PassPlan& plan, const TargetLayout& layout,
                                const PlannedPass& pass, bool secondDepthGiven) {
    PassBindingList list = DeclaredBindings(pass.kind);
    for (uint32_t i = 0; i < list.count; ++i) {
        PassBinding& b = list.bindings[i];
        switch (b.resource) {
            case Resource::InputSecondDepth:
                if (!secondDepthGiven || !plan.features.dualLayer)
                    b.resource = Resource::InputDepth;
                break;
            case Resource::InputNormals:
                if (!plan.features.inputNormals) b.resource = Resource::InputDepth;
                break;
            case Resource::Target:
                if (pass.kind == PassKind::Composite && layout.Find(b.target) == nullptr)
                    b.target = TargetId::AO;
                if (layout.Find(b.target) == nullptr) b.resource = Resource::StandIn;
                break;
            case Resource::Tiles:
                if (plan.tileCount == 0) b.resource = Resource::StandIn;
                break;
            case Resource::Constants:
            case Resource::InputDepth:
            case Resource::Output:
            case Resource::StandIn:
                break;
        }
    }
    return list;
}

}  // namespace hbao::core
