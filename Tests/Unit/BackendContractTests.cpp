// The backend contract the core holds for every backend: the binding table agrees with what each
// shader declares, the switch list with the GLSL, the target cache keeps and retires sets as it
// says, the timestamp ring converts stamps, and PreCreateTargets plans the targets a RenderAO of
// the same parameters uses.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "Core/FrameSetup.h"
#include "Core/PassBindings.h"
#include "Core/ShaderVariants.h"
#include "Core/TargetCache.h"
#include "Core/TimestampRing.h"
#include "ProceduralScene.h"

namespace hbao {
namespace {

using core::PassKind;
using core::TargetId;

constexpr PassKind kAllPasses[] = {PassKind::LinearizeDepth, PassKind::ReconstructNormals,
                                   PassKind::CoarseAO,       PassKind::ReinterleaveAO,
                                   PassKind::BlurX,          PassKind::BlurY,
                                   PassKind::BlurXY,         PassKind::DebugNormals,
                                   PassKind::Composite};

// glslang's reflection of one module: the binding of every resource it declares (uniform blocks,
// storage blocks, samplers and images), compiled as the build compiles it for Vulkan.
std::set<uint32_t> DeclaredBindingsOf(const std::string& file, const std::string& defines) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hbao_bindings";
    std::filesystem::create_directories(dir);
    const std::filesystem::path log = dir / (file + ".txt");
    const std::string command = std::string(HBAO_GLSLANG_VALIDATOR) +
                                " -V -q --target-env vulkan1.1 -I" + HBAO_SHADERS_DIR + " " +
                                defines + " -o " + (dir / "module.spv").string() + " " +
                                HBAO_SHADERS_DIR + "/" + file + " > " + log.string() + " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << "glslangValidator failed on " << file;
    std::ifstream in(log);
    std::set<uint32_t> bindings;
    std::string line;
    while (std::getline(in, line)) {
        const size_t at = line.find(", binding ");
        if (at == std::string::npos) continue;
        const long binding = std::strtol(line.c_str() + at + 10, nullptr, 10);
        if (binding >= 0) bindings.insert(static_cast<uint32_t>(binding));
    }
    return bindings;
}

TEST(BindingTable, EveryPassBindsExactlyTheSlotsItsShaderDeclares) {
    for (PassKind kind : kAllPasses) {
        const core::PassShader shader = core::ShaderFor(kind);
        const std::string file =
            shader.name != nullptr ? std::string(shader.name) + ".comp" : "Composite.frag";
        const std::string defines = shader.outputVariant ? "-DHBAO_OUTPUT_FORMAT=rgba8" : "";
        const std::set<uint32_t> declared = DeclaredBindingsOf(file, defines);
        std::set<uint32_t> table;
        const core::PassBindingList list = core::DeclaredBindings(kind);
        for (uint32_t i = 0; i < list.count; ++i) {
            EXPECT_TRUE(table.insert(list.bindings[i].slot).second)
                << core::PassName(kind) << " binds slot " << list.bindings[i].slot << " twice";
        }
        EXPECT_EQ(table, declared) << core::PassName(kind) << " (" << file << ")";
    }
}

TEST(BindingTable, SlotsNameOneResourceEach) {
    std::set<uint32_t> textureUnits, imageUnits;
    for (uint32_t s = 0; s < core::kSlotCount; ++s) {
        const core::SlotInfo& slot = core::Slot(s);
        EXPECT_EQ(slot.slot, s);
        if (slot.access == core::SlotAccess::Sampled) {
            EXPECT_TRUE(textureUnits.insert(slot.glBinding).second) << slot.name;
            EXPECT_LT(slot.glBinding, 16u) << slot.name << ": GL 3.2 guarantees 16 units";
        }
        if (slot.access == core::SlotAccess::StorageImage) {
            EXPECT_TRUE(imageUnits.insert(slot.glBinding).second) << slot.name;
            EXPECT_LT(slot.glBinding, 8u) << slot.name << ": GL 4.3 guarantees 8 image units";
        }
    }
    // A target is bound only where its slot's shape fits it.
    for (PassKind kind : kAllPasses) {
        const core::PassBindingList list = core::DeclaredBindings(kind);
        for (uint32_t i = 0; i < list.count; ++i) {
            const core::PassBinding& b = list.bindings[i];
            if (b.resource != core::Resource::Target) continue;
            const bool arrayShape = core::Slot(b.slot).shape == core::SlotShape::Array2D;
            EXPECT_EQ(arrayShape, core::IsLayered(b.target))
                << core::PassName(kind) << " slot " << core::Slot(b.slot).name << " holds "
                << core::TargetName(b.target);
        }
    }
}

// A frame of the courtyard, as a backend describes one.
core::FrameDesc Frame(uint32_t width, uint32_t height, bool secondDepth) {
    const scenes::Camera camera = scenes::LookAt(scenes::Convention::Vulkan, {-2, 3, -6}, {0, 1, 4},
                                                 60, double(width) / height, 0.1, 100);
    core::FrameDesc frame;
    frame.depth.projection = scenes::ToProjection(camera);
    frame.depthTexture = {width, height, 1};
    frame.outputTexture = frame.depthTexture;
    frame.hasSecondDepth = secondDepth;
    frame.secondDepthTexture = frame.depthTexture;
    return frame;
}

TEST(BindingTable, ResolvesAbsentResourcesToFallbacksAndStandIns) {
    Parameters p;
    core::FrameSetup setup;
    ASSERT_TRUE(core::PrepareFrame(Frame(64, 48, false), p, &setup).Ok());
    const core::TargetLayout layout = core::BuildTargetLayout(setup.plan);
    const core::PlannedPass* linearize = setup.plan.Find(PassKind::LinearizeDepth);
    ASSERT_NE(linearize, nullptr);
    const core::PassBindingList list = core::ResolveBindings(setup.plan, layout, *linearize, false);
    for (uint32_t i = 0; i < list.count; ++i) {
        const core::PassBinding& b = list.bindings[i];
        if (b.slot == HBAO_SLOT_INPUT_SECOND_DEPTH) {
            EXPECT_EQ(b.resource, core::Resource::InputDepth) << "no second layer: the depth";
        }
        if (b.slot == HBAO_SLOT_TILES) {
            EXPECT_EQ(b.resource, core::Resource::Tiles);
        }
    }
    // Without the composite the blur's second axis writes the output, so FinalAO is a stand-in.
    const core::PlannedPass* blurY = setup.plan.Find(PassKind::BlurY);
    ASSERT_NE(blurY, nullptr);
    const core::PassBindingList blur = core::ResolveBindings(setup.plan, layout, *blurY, false);
    bool sawFinal = false;
    for (uint32_t i = 0; i < blur.count; ++i) {
        if (blur.bindings[i].slot != HBAO_SLOT_FINAL_AO_OUT) continue;
        sawFinal = true;
        EXPECT_EQ(blur.bindings[i].resource, core::Resource::StandIn);
    }
    EXPECT_TRUE(sawFinal);
    // A custom blend composites: the composite reads BlurY's result.
    core::FrameDesc custom = Frame(64, 48, false);
    custom.output.blendMode = BlendMode::Custom;
    ASSERT_TRUE(core::PrepareFrame(custom, p, &setup).Ok());
    const core::TargetLayout customLayout = core::BuildTargetLayout(setup.plan);
    const core::PlannedPass* composite = setup.plan.Find(PassKind::Composite);
    ASSERT_NE(composite, nullptr);
    const core::PassBindingList c =
        core::ResolveBindings(setup.plan, customLayout, *composite, false);
    ASSERT_EQ(c.count, 2u);
    EXPECT_EQ(c.bindings[1].resource, core::Resource::Target);
    EXPECT_EQ(c.bindings[1].target, TargetId::FinalAO);
    // Without a blur it reads ReinterleaveAO's.
    p.blur.enable = false;
    ASSERT_TRUE(core::PrepareFrame(custom, p, &setup).Ok());
    const core::TargetLayout unblurred = core::BuildTargetLayout(setup.plan);
    const core::PassBindingList u =
        core::ResolveBindings(setup.plan, unblurred, *setup.plan.Find(PassKind::Composite), false);
    EXPECT_EQ(u.bindings[1].target, TargetId::AO);
}

TEST(SwitchList, IdsCountUpAndDefaultsMatchTheGLSL) {
    std::ifstream in(std::string(HBAO_SHADERS_DIR) + "/HBAOSwitches.h");
    std::stringstream text;
    text << in.rdbuf();
    for (uint32_t i = 0; i < core::kSwitchCount; ++i) {
        const core::SwitchInfo& s = core::Switches()[i];
        EXPECT_EQ(s.id, i) << s.name;
        const std::string type = s.isBool ? "bool" : "int";
        const std::string value =
            s.isBool ? (s.defaultValue != 0 ? "true" : "false") : std::to_string(s.defaultValue);
        const std::string entry =
            "X(" + std::to_string(i) + ", " + type + ", " + s.name + ", " + value + ")";
        EXPECT_NE(text.str().find(entry), std::string::npos) << entry;
    }
    // A pass's own switches.
    core::PlannedPass blurY{PassKind::BlurY, 8, 8, 1, true, {1, 1, 1}};
    const core::SwitchValues v = core::PassSwitchValues(core::FeatureSwitches{}, blurY);
    EXPECT_EQ(v[core::SwitchId::HBAO_BLUR_AXIS], 1);
    EXPECT_EQ(v[core::SwitchId::HBAO_WRITE_OUTPUT], 1);
}

TEST(SwitchList, VariantNamesFollowTheModuleList) {
    char name[core::kVariantNameSize];
    core::ShaderVariantName(core::ShaderFor(PassKind::DebugNormals), "rgba16f", true, true, name);
    EXPECT_STREQ(name, "DebugNormals_rgba16f_msin_msout");
    core::ShaderVariantName(core::ShaderFor(PassKind::BlurX), "rgba8", true, false, name);
    EXPECT_STREQ(name, "BlurAO_rgba8") << "BlurAO reads no application input";
    core::ShaderVariantName(core::ShaderFor(PassKind::CoarseAO), "rgba8", true, true, name);
    EXPECT_STREQ(name, "CoarseAO_rgba8_msin_msout") << "CoarseAO stores the output without a blur";
    core::ShaderVariantName(core::ShaderFor(PassKind::ReconstructNormals), "rgba8", true, true,
                            name);
    EXPECT_STREQ(name, "ReconstructNormals") << "no application input, no output";
}

// A stand-in for a backend's native objects: which sets exist.
struct FakeSet {
    int id = -1;
};

TEST(TargetCache, KeepsMaxSetsAndRetiresTheLeastRecentlyUsedAfterTheDelay) {
    core::TargetCache<FakeSet> cache;
    cache.Init(2);
    std::set<int> alive;
    int next = 0;
    const auto create = [&](const core::TargetLayout&, uint32_t, FakeSet* set) {
        set->id = next++;
        alive.insert(set->id);
        return Result{};
    };
    const auto destroy = [&](FakeSet& set) { alive.erase(set.id); };
    const auto layoutOf = [](uint32_t width) {
        core::TargetLayout layout;
        layout.targets[layout.count++] = {TargetId::AO, core::TargetFormat::R16F, width, 8, 1};
        return layout;
    };
    uint64_t call = 0;
    core::TargetCache<FakeSet>::Entry* entry = nullptr;
    constexpr uint32_t kMax = core::TargetCache<FakeSet>::kMaxSets;
    for (uint32_t w = 1; w <= kMax; ++w) {
        ASSERT_TRUE(cache.FindOrCreate(layoutOf(w), 0, call, create, destroy, &entry).Ok());
        cache.MarkUsed(entry, call++);
    }
    EXPECT_EQ(alive.size(), kMax);
    // Every kept size again, in turn, for many rounds: found, never created.
    for (int round = 0; round < 50; ++round) {
        for (uint32_t w = 1; w <= kMax; ++w) {
            ASSERT_TRUE(cache.FindOrCreate(layoutOf(w), 0, call, create, destroy, &entry).Ok());
            EXPECT_EQ(entry->set.id, static_cast<int>(w - 1));
            cache.MarkUsed(entry, call++);
        }
    }
    EXPECT_EQ(next, static_cast<int>(kMax));
    // Used again: found, not created.
    ASSERT_TRUE(cache.FindOrCreate(layoutOf(1), 0, call, create, destroy, &entry).Ok());
    EXPECT_EQ(entry->set.id, 0);
    cache.MarkUsed(entry, call++);
    // One size more retires the least recently used (width 2, id 1), which lives two more calls.
    ASSERT_TRUE(cache.FindOrCreate(layoutOf(kMax + 1), 0, call, create, destroy, &entry).Ok());
    cache.MarkUsed(entry, call++);
    EXPECT_EQ(cache.LastUsed(), entry);
    EXPECT_EQ(cache.LastUsed()->set.id, static_cast<int>(kMax));
    EXPECT_EQ(alive.size(), kMax + 1);
    cache.CollectRetired(call, destroy);
    EXPECT_TRUE(alive.count(1)) << "still within the delay";
    cache.CollectRetired(call + 1, destroy);
    EXPECT_FALSE(alive.count(1)) << "destroyed once the delay passed";
    // A different tile count is a different set.
    ASSERT_TRUE(cache.FindOrCreate(layoutOf(kMax + 1), 4, call, create, destroy, &entry).Ok());
    EXPECT_EQ(entry->set.id, static_cast<int>(kMax) + 1);
    cache.Clear(destroy);
    EXPECT_TRUE(alive.empty());
    EXPECT_EQ(cache.LastUsed(), nullptr);
}

TEST(TargetCache, WithoutDelayDestroysAtOnceAndAFailedCreateIsFreed) {
    core::TargetCache<FakeSet> cache;
    cache.Init(0);
    int created = 0, destroyed = 0;
    const auto destroy = [&](FakeSet&) { ++destroyed; };
    core::TargetCache<FakeSet>::Entry* entry = nullptr;
    constexpr uint32_t kMax = core::TargetCache<FakeSet>::kMaxSets;
    for (uint32_t w = 1; w <= kMax + 1; ++w) {
        core::TargetLayout layout;
        layout.targets[layout.count++] = {TargetId::AO, core::TargetFormat::R16F, w, 1, 1};
        ASSERT_TRUE(cache
                        .FindOrCreate(
                            layout, 0, w,
                            [&](const core::TargetLayout&, uint32_t, FakeSet*) {
                                ++created;
                                return Result{};
                            },
                            destroy, &entry)
                        .Ok());
        cache.MarkUsed(entry, w);
    }
    EXPECT_EQ(created, static_cast<int>(kMax) + 1);
    EXPECT_EQ(destroyed, 1) << "the size past kMaxSets destroyed the first at once";
    core::TargetLayout failing;
    failing.targets[failing.count++] = {TargetId::AO, core::TargetFormat::R16F, 99, 1, 1};
    const Result r = cache.FindOrCreate(
        failing, 0, kMax + 2,
        [](const core::TargetLayout&, uint32_t, FakeSet*) {
            Result fail;
            fail.status = Status::MemoryAllocationFailed;
            return fail;
        },
        destroy, &entry);
    EXPECT_EQ(r.status, Status::MemoryAllocationFailed);
    EXPECT_EQ(destroyed, 3) << "the least recently used made room, then the partial set was freed";
}

// A layout past the device's limits is refused naming the target, its size and the limit; a size
// whose byte count overflows 64 bits saturates instead of wrapping round to a small count.
TEST(TargetLimits, RefuseWhatTheDeviceCannotHold) {
    const core::TargetLimits limits{16384,
                                    "maxImageDimension2D",
                                    2048,
                                    "maxImageArrayLayers",
                                    uint64_t{1} << 30,
                                    "largest device-local heap"};
    core::TargetLayout layout;
    layout.targets[layout.count++] = {TargetId::ViewDepth, core::TargetFormat::R32F, 16384, 16384,
                                      1};
    layout.totalBytes = layout.targets[0].Bytes();
    EXPECT_EQ(layout.totalBytes, uint64_t{16384} * 16384 * 4);
    EXPECT_TRUE(core::CheckTargetLimits(layout, 0, limits).Ok()) << "1 GiB fits 1 GiB";
    Result r = core::CheckTargetLimits(layout, 8, limits);
    EXPECT_EQ(r.status, Status::MemoryAllocationFailed);
    EXPECT_STREQ(r.detail,
                 "the internal targets need 1073741832 bytes, more than the device's largest "
                 "device-local heap, 1073741824 bytes");
    layout.targets[0].width = 16385;
    r = core::CheckTargetLimits(layout, 0, limits);
    EXPECT_EQ(r.status, Status::InvalidViewportDimensions);
    EXPECT_STREQ(r.detail,
                 "the ViewDepth target is 16385x16384, larger than the device's "
                 "maxImageDimension2D, 16384");
    layout.targets[0] = {TargetId::SliceDepth, core::TargetFormat::R16F, 8, 8, 4096};
    r = core::CheckTargetLimits(layout, 0, limits);
    EXPECT_STREQ(r.detail,
                 "the SliceDepth target has 4096 layers, more than the device's "
                 "maxImageArrayLayers, 2048");
    const core::InternalTarget huge{TargetId::SliceDepth, core::TargetFormat::R32F, 0xFFFFFFFFu,
                                    0xFFFFFFFFu, 32};
    EXPECT_EQ(huge.Bytes(), std::numeric_limits<uint64_t>::max());
    core::TargetLayout overflowing;
    overflowing.targets[overflowing.count++] = huge;
    overflowing.totalBytes = huge.Bytes();
    const core::TargetLimits noMemoryQuery{
        0xFFFFFFFFu, "GL_MAX_TEXTURE_SIZE", 64, "GL_MAX_ARRAY_TEXTURE_LAYERS", 0, ""};
    r = core::CheckTargetLimits(overflowing, 0, noMemoryQuery);
    EXPECT_EQ(r.status, Status::MemoryAllocationFailed);
    EXPECT_STREQ(r.detail, "the internal targets' size in bytes overflows 64 bits");
}

TEST(TimestampRing, SlotsHoldTheirCallAndConvertMaskedTicks) {
    core::TimestampRing ring;
    ring.Init(2);
    EXPECT_EQ(ring.QueryCount(), 2 * core::TimestampRing::kStampsPerCall);
    EXPECT_EQ(ring.Begin(0), 0u);
    EXPECT_EQ(ring.AfterPass(0, PassKind::LinearizeDepth), 1u);
    EXPECT_EQ(ring.AfterPass(0, PassKind::CoarseAO), 2u);
    EXPECT_EQ(ring.Begin(1), core::TimestampRing::kStampsPerCall);
    uint32_t first = 0, count = 0;
    ASSERT_TRUE(ring.Find(0, &first, &count));
    EXPECT_EQ(first, 0u);
    EXPECT_EQ(count, 3u);
    EXPECT_FALSE(ring.Find(1, &first, &count)) << "no pass recorded yet";
    // A 32-bit counter that wraps between the first two stamps.
    const uint64_t stamps[3] = {0xfffffff0ull, 0x10ull, 0x30ull};
    PassTimings t;
    ring.Convert(0, stamps, 1000.0, 0xffffffffull, &t);
    EXPECT_TRUE(t.valid);
    EXPECT_EQ(t.count, 2u);
    EXPECT_STREQ(t.passes[0].pass, "LinearizeDepth");
    EXPECT_DOUBLE_EQ(t.passes[0].milliseconds, 0x20 * 1000.0 * 1e-6);
    EXPECT_DOUBLE_EQ(t.passes[1].milliseconds, 0x20 * 1000.0 * 1e-6);
    EXPECT_DOUBLE_EQ(t.totalMilliseconds, 0x40 * 1000.0 * 1e-6);
    // Call 2 reuses call 0's slot.
    ring.Begin(2);
    EXPECT_FALSE(ring.Find(0, &first, &count));
}

TEST(PreCreatePlan, MatchesTheTargetsOfARenderAOWithTheSameParameters) {
    struct Variant {
        const char* name;
        void (*change)(Parameters&, PreCreateDesc&);
    };
    const Variant variants[] = {
        {"defaults", [](Parameters&, PreCreateDesc&) {}},
        {"no blur", [](Parameters& p, PreCreateDesc&) { p.blur.enable = false; }},
        {"dual layer", [](Parameters& p, PreCreateDesc&) { p.enableDualLayerAO = true; }},
        {"FP32 storage",
         [](Parameters& p, PreCreateDesc&) { p.depthStorage = DepthStorage::FP32; }},
        {"blur 2", [](Parameters& p, PreCreateDesc&) { p.blur.radius = BlurRadius::Two; }},
        {"eight steps", [](Parameters& p, PreCreateDesc&) { p.stepCount = StepCount::Eight; }},
        {"custom blend",
         [](Parameters&, PreCreateDesc& v) { v.output.blendMode = BlendMode::Custom; }},
        {"custom blend, no blur",
         [](Parameters& p, PreCreateDesc& v) {
             p.blur.enable = false;
             v.output.blendMode = BlendMode::Custom;
         }},
        {"debug normals",
         [](Parameters&, PreCreateDesc& v) { v.output.renderMask = RenderMask::DebugNormals; }},
        {"debug normals given",
         [](Parameters&, PreCreateDesc& v) {
             v.output.renderMask = RenderMask::DebugNormalZ;
             v.inputNormals = true;
         }},
        {"multisampled output", [](Parameters&, PreCreateDesc& v) { v.outputSampleCount = 4; }},
    };
    for (bool classifies : {true, false}) {
        for (bool msaaByCompute : {true, false}) {
            for (const Variant& variant : variants) {
                Parameters p;
                PreCreateDesc views;
                views.viewportWidth = 80;
                views.viewportHeight = 45;
                variant.change(p, views);
                core::FrameDesc backend;
                backend.classifiesTiles = classifies;
                backend.computeWritesMultisampledOutput = msaaByCompute;
                core::FrameSetup pre, frame;
                ASSERT_TRUE(core::PreparePreCreateFrame(p, views, backend, &pre).Ok())
                    << variant.name;
                core::FrameDesc described = Frame(80, 45, p.enableDualLayerAO);
                described.classifiesTiles = classifies;
                described.computeWritesMultisampledOutput = msaaByCompute;
                described.output = views.output;
                described.outputTexture.sampleCount = views.outputSampleCount;
                described.normals.enable = views.inputNormals;
                described.normalTexture = described.depthTexture;
                ASSERT_TRUE(core::PrepareFrame(described, p, &frame).Ok()) << variant.name;
                EXPECT_TRUE(core::SameTargets(core::BuildTargetLayout(pre.plan),
                                              core::BuildTargetLayout(frame.plan)))
                    << variant.name;
                EXPECT_EQ(pre.plan.tileCount, frame.plan.tileCount) << variant.name;
            }
        }
    }
    core::FrameSetup setup;
    PreCreateDesc empty;
    empty.viewportHeight = 45;
    EXPECT_EQ(core::PreparePreCreateFrame(Parameters{}, empty, core::FrameDesc{}, &setup).status,
              Status::InvalidViewportDimensions);
}

}  // namespace
}  // namespace hbao
