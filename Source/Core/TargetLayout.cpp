#include "Core/TargetLayout.h"

#include <limits>

#include "Core/ResultBuilder.h"

namespace hbao::core {
namespace {

uint64_t SaturatingMultiply(uint64_t a, uint64_t b) {
    uint64_t product = 0;
    return __builtin_mul_overflow(a, b, &product) ? std::numeric_limits<uint64_t>::max() : product;
}

uint64_t SaturatingAdd(uint64_t a, uint64_t b) {
    uint64_t sum = 0;
    return __builtin_add_overflow(a, b, &sum) ? std::numeric_limits<uint64_t>::max() : sum;
}

}  // namespace

uint64_t InternalTarget::Bytes() const {
    return SaturatingMultiply(SaturatingMultiply(SaturatingMultiply(width, height), layers),
                              BytesPerTexel(format));
}

uint32_t BytesPerTexel(TargetFormat format) {
    switch (format) {
        case TargetFormat::R16F:
            return 2;
        case TargetFormat::R32F:
        case TargetFormat::RG16F:
            return 4;
        case TargetFormat::RG32F:
        case TargetFormat::RGBA16F:
            return 8;
    }
    return 0;
}

uint32_t ChannelCount(TargetFormat format) {
    switch (format) {
        case TargetFormat::R16F:
        case TargetFormat::R32F:
            return 1;
        case TargetFormat::RG16F:
        case TargetFormat::RG32F:
            return 2;
        case TargetFormat::RGBA16F:
            return 4;
    }
    return 0;
}

const char* TargetName(TargetId id) {
    switch (id) {
        case TargetId::ViewDepth:
            return "ViewDepth";
        case TargetId::SliceDepth:
            return "SliceDepth";
        case TargetId::Normals:
            return "Normals";
        case TargetId::SliceAO:
            return "SliceAO";
        case TargetId::AO:
            return "AO";
        case TargetId::BlurredX:
            return "BlurredX";
        case TargetId::FinalAO:
            return "FinalAO";
    }
    return "Unknown";
}

bool IsLayered(TargetId id) {
    return id == TargetId::ViewDepth || id == TargetId::SliceDepth || id == TargetId::SliceAO;
}

const InternalTarget* TargetLayout::Find(TargetId id) const {
    for (uint32_t i = 0; i < count; ++i)
        if (targets[i].id == id) return &targets[i];
    return nullptr;
}

TargetLayout BuildTargetLayout(const PassPlan& plan) {
    TargetLayout layout;
    const FeatureSwitches& f = plan.features;
    const uint32_t w = plan.width, h = plan.height;
    const uint32_t qw = DivideRoundingUp(w, 4), qh = DivideRoundingUp(h, 4);
    auto add = [&layout](TargetId id, TargetFormat format, uint32_t tw, uint32_t th,
                         uint32_t layers) {
        layout.targets[layout.count++] = InternalTarget{id, format, tw, th, layers};
        layout.totalBytes =
            SaturatingAdd(layout.totalBytes, layout.targets[layout.count - 1].Bytes());
    };
    // Who writes the output decides which intermediate results need a target of their own.
    const bool composite = plan.Contains(PassKind::Composite);
    if (plan.Contains(PassKind::LinearizeDepth)) {
        // The first depth layer's only: the normals and the blur read no other, and CoarseAO
        // reads the second layer's depths from the slices.
        add(TargetId::ViewDepth, TargetFormat::R32F, w, h, 1);
    }
    if (plan.Contains(PassKind::CoarseAO)) {
        // The second depth layer's slices are the second channel of the first's: one fetch gives
        // a sample both depths (CoarseAO is bound by its texture fetches as much as by its
        // arithmetic: Tests/Benchmarks/Results/pass_profile.md, twelfth round).
        const TargetFormat one = f.fp16Depth ? TargetFormat::R16F : TargetFormat::R32F;
        const TargetFormat two = f.fp16Depth ? TargetFormat::RG16F : TargetFormat::RG32F;
        add(TargetId::SliceDepth, f.dualLayer ? two : one, qw, qh, 16);
    }
    if (plan.Contains(PassKind::ReconstructNormals)) {
        add(TargetId::Normals, TargetFormat::RGBA16F, w, h, 1);
    }
    const bool blur = plan.Contains(PassKind::BlurX) || plan.Contains(PassKind::BlurXY);
    // Without a pass that reads the slices' AO, CoarseAO writes the output itself.
    if (plan.Contains(PassKind::CoarseAO) && (blur || plan.Contains(PassKind::ReinterleaveAO)))
        add(TargetId::SliceAO, TargetFormat::R16F, qw, qh, 16);
    if (plan.Contains(PassKind::ReinterleaveAO) && composite) {
        add(TargetId::AO, TargetFormat::R16F, w, h, 1);
    }
    if (plan.Contains(PassKind::BlurX)) add(TargetId::BlurredX, TargetFormat::R16F, w, h, 1);
    if (blur && composite) add(TargetId::FinalAO, TargetFormat::R16F, w, h, 1);
    if (plan.Contains(PassKind::DebugNormals) && composite) {
        add(TargetId::FinalAO, TargetFormat::RGBA16F, w, h, 1);  // the debug colours
    }
    return layout;
}

Result CheckTargetLimits(const TargetLayout& layout, uint64_t tileBytes,
                         const TargetLimits& limits) {
    for (uint32_t i = 0; i < layout.count; ++i) {
        const InternalTarget& t = layout.targets[i];
        if (t.width > limits.maxDimension || t.height > limits.maxDimension) {
            return Fail(Status::InvalidViewportDimensions,
                        "the %s target is %ux%u, larger than the device's %s, %u", TargetName(t.id),
                        t.width, t.height, limits.maxDimensionName, limits.maxDimension);
        }
        if (t.layers > limits.maxLayers) {
            return Fail(Status::InvalidViewportDimensions,
                        "the %s target has %u layers, more than the device's %s, %u",
                        TargetName(t.id), t.layers, limits.maxLayersName, limits.maxLayers);
        }
    }
    const uint64_t bytes = SaturatingAdd(layout.totalBytes, tileBytes);
    if (bytes == std::numeric_limits<uint64_t>::max()) {
        return Fail(Status::MemoryAllocationFailed,
                    "the internal targets' size in bytes overflows 64 bits");
    }
    if (limits.maxBytes != 0 && bytes > limits.maxBytes) {
        return Fail(Status::MemoryAllocationFailed,
                    "the internal targets need %llu bytes, more than the device's %s, %llu bytes",
                    static_cast<unsigned long long>(bytes), limits.maxBytesName,
                    static_cast<unsigned long long>(limits.maxBytes));
    }
    return Success();
}

bool SameTargets(const TargetLayout& a, const TargetLayout& b) {
    if (a.count != b.count) return false;
    for (uint32_t i = 0; i < a.count; ++i) {
        const InternalTarget &x = a.targets[i], &y = b.targets[i];
        if (x.id != y.id || x.format != y.format || x.width != y.width || x.height != y.height ||
            x.layers != y.layers) {
            return false;
        }
    }
    return true;
}

}  // namespace hbao::core
