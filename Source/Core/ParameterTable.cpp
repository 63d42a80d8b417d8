// The table behind hbao/ParameterRanges.h. Each entry names its field once: HBAO_FIELD turns it
// into the path a refusal prints and into the accessors, so a path cannot name another field.
#include <hbao/ParameterRanges.h>

#include <cfloat>
#include <iterator>
#include <type_traits>

namespace hbao {
namespace {

template <typename T>
constexpr T FromDouble(double value) {
    if constexpr (std::is_same_v<T, bool>) {
        return value != 0.0;
    } else if constexpr (std::is_enum_v<T>) {
        return static_cast<T>(static_cast<std::underlying_type_t<T>>(value));
    } else {
        return static_cast<T>(value);
    }
}

// A field's path and accessors.
struct Field {
    const char* path;
    double (*get)(const Parameters&);
    void (*set)(Parameters&, double);
};

#define HBAO_FIELD(field)                                                                       \
    Field {                                                                                     \
        "parameters." #field, [](const Parameters& p) { return static_cast<double>(p.field); }, \
            [](Parameters& p, double v) { p.field = FromDouble<decltype(p.field)>(v); }         \
    }

// A Float field's low bound: the value, whether it is excluded, and the field the value must
// also exceed.
struct LowBound {
    double value;
    bool open;
    ParameterId greaterThan;
};
constexpr LowBound AtLeast(double value) {
    return {value, false, ParameterId::None};
}
constexpr LowBound Above(double value, ParameterId greaterThan = ParameterId::None) {
    return {value, true, greaterThan};
}

constexpr ParameterRange Float(ParameterId id, Field field, double defaultValue, LowBound low,
                               double high, ParameterId enabledBy, const char* help) {
    return {.id = id,
            .path = field.path,
            .get = field.get,
            .set = field.set,
            .type = ParameterType::Float,
            .defaultValue = defaultValue,
            .low = low.value,
            .high = high,
            .lowOpen = low.open,
            .enabledBy = enabledBy,
            .greaterThan = low.greaterThan,
            .values = {},
            .help = help};
}

constexpr ParameterRange Bool(ParameterId id, Field field, bool defaultValue, ParameterId enabledBy,
                              const char* help) {
    return {.id = id,
            .path = field.path,
            .get = field.get,
            .set = field.set,
            .type = ParameterType::Bool,
            .defaultValue = defaultValue ? 1.0 : 0.0,
            .low = 0.0,
            .high = 1.0,
            .lowOpen = false,
            .enabledBy = enabledBy,
            .greaterThan = ParameterId::None,
            .values = {},
            .help = help};
}

// Its low and high are the smallest and the largest of its values.
template <typename E>
constexpr ParameterRange Enum(ParameterId id, Field field, E defaultValue,
                              std::span<const uint32_t> values, ParameterId enabledBy,
                              const char* help) {
    uint32_t low = values.front(), high = values.front();
    for (uint32_t v : values) {
        low = v < low ? v : low;
        high = v > high ? v : high;
    }
    return {.id = id,
            .path = field.path,
            .get = field.get,
            .set = field.set,
            .type = ParameterType::Enum,
            .defaultValue = static_cast<double>(static_cast<uint32_t>(defaultValue)),
            .low = static_cast<double>(low),
            .high = static_cast<double>(high),
            .lowOpen = false,
            .enabledBy = enabledBy,
            .greaterThan = ParameterId::None,
            .values = values,
            .help = help};
}

constexpr uint32_t kDepthStorages[] = {static_cast<uint32_t>(DepthStorage::FP16),
                                       static_cast<uint32_t>(DepthStorage::FP32)};
constexpr uint32_t kDepthClampModes[] = {static_cast<uint32_t>(DepthClampMode::ClampToEdge),
                                         static_cast<uint32_t>(DepthClampMode::ClampToBorder)};
constexpr uint32_t kBlurRadii[] = {static_cast<uint32_t>(BlurRadius::Two),
                                   static_cast<uint32_t>(BlurRadius::Four)};
constexpr uint32_t kStepCounts[] = {static_cast<uint32_t>(StepCount::Four),
                                    static_cast<uint32_t>(StepCount::Eight)};

using Id = ParameterId;
constexpr double kInf = kUnboundedParameter;

// Float(id, field, default, low bound, high, enabled by, help); Bool(id, field, default, enabled
// by, help); Enum(id, field, default, values, enabled by, help).
constexpr ParameterRange kTable[] = {
    Float(Id::Radius, HBAO_FIELD(radius), 1.0, Above(0), kInf, Id::None, "AO radius in metres."),
    Float(Id::Bias, HBAO_FIELD(bias), 0.1f, AtLeast(0), 0.5, Id::None,
          "Ignores samples at grazing angles; hides low-tessellation artefacts."),
    Float(Id::SmallScaleAO, HBAO_FIELD(smallScaleAO), 1.0, AtLeast(0), 2, Id::None,
          "Weight of the nearest sample of each direction."),
    Float(Id::LargeScaleAO, HBAO_FIELD(largeScaleAO), 1.0, AtLeast(0), 2, Id::None,
          "Weight of the other samples."),
    Float(Id::PowerExponent, HBAO_FIELD(powerExponent), 2.0, AtLeast(1), 4, Id::None,
          "Final AO = pow(AO, PowerExponent)."),
    Bool(Id::ForegroundAOEnable, HBAO_FIELD(foregroundAO.enable), false, Id::None,
         "Shrink the radius for close geometry."),
    Float(Id::ForegroundAOViewDepth, HBAO_FIELD(foregroundAO.foregroundViewDepth), 0, Above(0),
          kInf, Id::ForegroundAOEnable,
          "View depth nearer than which the radius shrinks (> 0 when enabled)."),
    Bool(Id::BackgroundAOEnable, HBAO_FIELD(backgroundAO.enable), false, Id::None,
         "Widen the radius for distant geometry."),
    Float(Id::BackgroundAOViewDepth, HBAO_FIELD(backgroundAO.backgroundViewDepth), 0, Above(0),
          kInf, Id::BackgroundAOEnable,
          "View depth beyond which the radius widens (> 0 when enabled)."),
    Enum(Id::DepthStorage, HBAO_FIELD(depthStorage), DepthStorage::FP16, kDepthStorages, Id::None,
         "Precision of the depths the AO pass samples."),
    Enum(Id::DepthClampMode, HBAO_FIELD(depthClampMode), DepthClampMode::ClampToEdge,
         kDepthClampModes, Id::None,
         "Off-screen samples: Edge repeats the edge depth, Border occludes nothing."),
    Bool(Id::DepthThresholdEnable, HBAO_FIELD(depthThreshold.enable), false, Id::None,
         "Fade AO out beyond a view depth."),
    Float(Id::DepthThresholdMaxViewDepth, HBAO_FIELD(depthThreshold.maxViewDepth), 0, Above(0),
          kInf, Id::DepthThresholdEnable, "View depth where AO has faded out (> 0 when enabled)."),
    Float(Id::DepthThresholdSharpness, HBAO_FIELD(depthThreshold.sharpness), 100, AtLeast(0), kInf,
          Id::DepthThresholdEnable, "How quickly AO fades near it."),
    Bool(Id::BlurEnable, HBAO_FIELD(blur.enable), true, Id::None, "Depth-aware blur of the AO."),
    Enum(Id::BlurRadius, HBAO_FIELD(blur.radius), BlurRadius::Four, kBlurRadii, Id::BlurEnable,
         "Blur taps on each side."),
    Float(Id::BlurSharpness, HBAO_FIELD(blur.sharpness), 16, AtLeast(0), kMaxBlurSharpness,
          Id::BlurEnable, "How strongly the blur stops at depth edges; 0 blurs across them."),
    Bool(Id::BlurSharpnessProfileEnable, HBAO_FIELD(blur.sharpnessProfile.enable), false,
         Id::BlurEnable, "Vary the blur sharpness with depth."),
    Float(Id::BlurSharpnessProfileForegroundScale,
          HBAO_FIELD(blur.sharpnessProfile.foregroundSharpnessScale), 4, AtLeast(0),
          kMaxBlurSharpnessForegroundScale, Id::BlurSharpnessProfileEnable,
          "Sharpness multiplier at the profile's foreground depth (times the blur sharpness, "
          "at most the largest float)."),
    Float(Id::BlurSharpnessProfileForegroundViewDepth,
          HBAO_FIELD(blur.sharpnessProfile.foregroundViewDepth), 0, AtLeast(0), kInf,
          Id::BlurSharpnessProfileEnable, "View depth where the profile starts."),
    Float(Id::BlurSharpnessProfileBackgroundViewDepth,
          HBAO_FIELD(blur.sharpnessProfile.backgroundViewDepth), 1,
          Above(0, Id::BlurSharpnessProfileForegroundViewDepth), kInf,
          Id::BlurSharpnessProfileEnable,
          "View depth where the profile ends (greater than the foreground depth)."),
    Enum(Id::StepCount, HBAO_FIELD(stepCount), StepCount::Four, kStepCounts, Id::None,
         "Steps per sampling direction."),
    Bool(Id::EnableDualLayerAO, HBAO_FIELD(enableDualLayerAO), false, Id::None,
         "Use the second depth layer to remove halos behind foreground objects."),
};

#undef HBAO_FIELD

// The table is the only place an integration reads a default or a range from, so it is held to
// the struct here, at build time.
constexpr bool EveryFieldOnceInOrder() {
    if (std::size(kTable) != kParameterCount) return false;
    for (uint32_t i = 0; i < kParameterCount; ++i)
        if (static_cast<uint32_t>(kTable[i].id) != i) return false;
    return true;
}
static_assert(kMaxFloat == double{FLT_MAX}, "kMaxFloat is the largest float");
static_assert(EveryFieldOnceInOrder(), "one entry per ParameterId, in ParameterId order");

constexpr bool DefaultsAreTheStructs() {
    const Parameters defaults{};
    for (const ParameterRange& range : kTable)
        if (range.get(defaults) != range.defaultValue) return false;
    return true;
}
static_assert(DefaultsAreTheStructs(), "each entry's default is what Parameters{} holds");

}  // namespace

std::span<const ParameterRange> ParameterRanges() {
    return kTable;
}

const ParameterRange* FindParameterRange(ParameterId id) {
    const auto index = static_cast<uint32_t>(id);
    return index < kParameterCount ? &kTable[index] : nullptr;
}

bool IsParameterInUse(const Parameters& parameters, ParameterId id) {
    for (const ParameterRange* range = FindParameterRange(id); range != nullptr;
         range = FindParameterRange(range->enabledBy)) {
        if (range->id != id && range->get(parameters) == 0.0) return false;
    }
    return true;
}

}  // namespace hbao
