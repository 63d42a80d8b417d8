// Numerical-stability stress tests of every backend under test (Tests/Conformance: Vulkan on
// lavapipe or the GPU present with the Khronos validation layer, GL on llvmpipe with KHR_debug; any
// message fails the test) and of the CPU reference:
//   1. near planes from 1e-4 to 10 and far planes from 1e2 to 1e7 and infinite, in the D3D, GL,
//      Vulkan, reversed-Z and reversed-infinite conventions, against the same scene at 0.1 / 100;
//      FP16 against FP32 depth storage with the scene far from the camera;
//   2. MetersToViewSpaceUnits from 1e-3 to 1e4 with the scene scaled to match;
//   3. NaN, +-Inf, negative, 0 and 1 texels scattered in an otherwise valid depth buffer;
//   4. huge radii up to the parameter's range end, and radii under a pixel;
//   5. viewports and textures from 1x1 to 8192x8192;
//   6. the invariants every case checks: output finite and in [0,1], sky exactly 1, an all-sky
//      buffer exactly 1 everywhere, the output outside the viewport untouched.
// Every case adds a row to a table printed when the program ends: its worst error against its
// baseline (max |diff| in 1/255), the fraction of pixels over its bound, and whether every output
// was finite, in range, and exactly 1 on sky. The bounds and why they hold are next to each test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <ostream>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <glm/vec3.hpp>

#include "BackendUnderTest.h"
#include "ProceduralScene.h"
#include "Reference/Passes.h"
#include "Reference/Reference.h"

namespace hbao::testing {
namespace {

using reference::Float4;
using reference::Image;
using scenes::Convention;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kFloatInf = std::numeric_limits<float>::infinity();
constexpr double kOne255 = 1.0 / 255.0;
// The output is cleared to this before each run; outside the viewport it must stay so.
constexpr float kClear[4] = {0.25f, 0.5f, 0.75f, 0.5f};

bool Sanitized() {
#ifdef HBAO_STRESS_SANITIZED
    return true;
#else
    return false;
#endif
}

bool LargeEnabled() {
    const char* v = std::getenv("HBAO_STRESS_LARGE");
    return v != nullptr && std::strcmp(v, "1") == 0;
}

std::string Format(const char* format, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), format, value);
    return buffer;
}

// "1e-04" -> "1e-4", for case names.
std::string Short(double value) {
    if (std::isinf(value)) return "inf";
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%g", value);
    std::string s = buffer;
    const size_t e = s.find("e");
    if (e != std::string::npos) {
        std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
        const bool negative = exponent[0] == '-';
        exponent = exponent.substr(exponent[0] == '-' || exponent[0] == '+' ? 1 : 0);
        while (exponent.size() > 1 && exponent[0] == '0')
            exponent = exponent.substr(1);
        s = mantissa + "e" + (negative ? "-" : "") + exponent;
    }
    return s;
}

const char* ConventionName(Convention c) {
    switch (c) {
        case Convention::D3D:
            return "d3d";
        case Convention::GL:
            return "gl";
        case Convention::Vulkan:
            return "vulkan";
        case Convention::ReversedZ:
            return "reversed-z";
        case Convention::InfiniteFar:
            return "gl-infinite";
        case Convention::ReversedInfinite:
            return "reversed-infinite";
        case Convention::Orthographic:
            return "orthographic";
    }
    return "?";
}

// ---------------------------------------------------------------------------------------------
// The results table.

struct Diff {
    double worst = 0.0;  // max |a - b|; +inf when either is NaN
    size_t over = 0;     // values beyond the bound
    size_t count = 0;
    double Fraction() const { return count == 0 ? 0.0 : double(over) / double(count); }
};

// Finite, in [0,1], exactly 1 on sky; written as (AO, AO, AO, alpha kept) inside the viewport and
// not at all outside it.
struct Health {
    size_t nonFinite = 0, outOfRange = 0, skyNotOne = 0, badWrites = 0;
    bool Ok() const { return nonFinite + outOfRange + skyNotOne + badWrites == 0; }
    void Add(const Health& h) {
        nonFinite += h.nonFinite;
        outOfRange += h.outOfRange;
        skyNotOne += h.skyNotOne;
        badWrites += h.badWrites;
    }
    std::string Describe() const {
        return "non-finite " + std::to_string(nonFinite) + ", outside [0,1] " +
               std::to_string(outOfRange) + ", sky != 1 " + std::to_string(skyNotOne) +
               ", wrong writes " + std::to_string(badWrites);
    }
};

struct Row {
    std::string test, name, baseline;
    Diff diff;
    double bound = 0.0;   // in /255; 0: nothing compared
    bool checked = true;  // false: the figure is reported, not asserted
    Health health;
    bool pass = true;
    std::string note;
};

std::vector<Row>& Rows() {
    static std::vector<Row> rows;
    return rows;
}

std::string CurrentTest() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    if (info == nullptr) return "?";
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    // "Prefix/Suite.Test/3" -> "Suite.Test/3": the instantiation prefix says nothing here.
    const size_t slash = name.find('/');
    if (slash != std::string::npos && slash < name.find('.')) name = name.substr(slash + 1);
    return name;
}

std::string BoundText(const Row& r);

// Records a row and prints it at once (the table at the end repeats it).
void Record(Row row) {
    row.test = CurrentTest();
    std::printf("  %-40s vs %-26s worst %8.3f/255  over %6.2f%%  bound %s  %s  %s%s%s\n",
                row.name.c_str(), row.baseline.c_str(), row.diff.worst * 255.0,
                100.0 * row.diff.Fraction(), BoundText(row).c_str(),
                row.health.Ok() ? "healthy" : row.health.Describe().c_str(),
                row.pass ? "ok" : "FAIL", row.note.empty() ? "" : "  ", row.note.c_str());
    std::fflush(stdout);
    Rows().push_back(row);
}

class TablePrinter : public ::testing::Environment {
public:
    void TearDown() override;
};

// ---------------------------------------------------------------------------------------------
// The backends (each keeps one context for the whole program), and the runs.

// The backend of the running test; Stress::SetUp sets it.
BackendUnderTest*& Current() {
    static BackendUnderTest* backend = nullptr;
    return backend;
}

// The backends the tests ran on, for the table's title.
std::set<std::string>& Described() {
    static std::set<std::string> described;
    return described;
}

std::string BoundText(const Row& r) {
    if (!r.checked) return "-";
    return r.bound > 0 ? Format("%.1f", r.bound) : "exact";
}

void TablePrinter::TearDown() {
    const std::vector<Row>& rows = Rows();
    int testWidth = 4, nameWidth = 4, baseWidth = 8;
    for (const Row& r : rows) {
        testWidth = std::max(testWidth, static_cast<int>(r.test.size()));
        nameWidth = std::max(nameWidth, static_cast<int>(r.name.size()));
        baseWidth = std::max(baseWidth, static_cast<int>(r.baseline.size()));
    }
    size_t failed = 0;
    for (const Row& r : rows)
        failed += !r.pass;
    std::string on;
    for (const std::string& d : Described())
        on += (on.empty() ? "" : "; ") + d;
    std::printf(
        "\n=== Numerical stress: %zu cases on %s, %zu failing ===\n"
        "worst: max |output - baseline| in 1/255; over: share of pixels beyond the bound; bound "
        "in 1/255 (exact: must equal the baseline, -: reported, not asserted); health: every "
        "output finite, in [0,1], exactly 1 on sky, nothing written outside the viewport\n",
        rows.size(), on.empty() ? "no backend" : on.c_str(), failed);
    std::printf("%-*s  %-*s  %-*s  %9s  %8s  %5s  %-6s  %-4s  %s\n", testWidth, "test", nameWidth,
                "case", baseWidth, "baseline", "worst/255", "over", "bound", "health", "ok",
                "note");
    for (const Row& r : rows) {
        std::printf("%-*s  %-*s  %-*s  %9.3f  %7.3f%%  %5s  %-6s  %-4s  %s\n", testWidth,
                    r.test.c_str(), nameWidth, r.name.c_str(), baseWidth, r.baseline.c_str(),
                    r.diff.worst * 255.0, 100.0 * r.diff.Fraction(), BoundText(r).c_str(),
                    r.health.Ok() ? "yes" : "NO", r.pass ? "yes" : "FAIL", r.note.c_str());
    }
    std::fflush(stdout);
}

struct Register {
    Register() { ::testing::AddGlobalTestEnvironment(new TablePrinter); }
} registerTable;

// A depth texture as the application hands it over.
struct DepthInput {
    uint32_t width = 0, height = 0;
    std::vector<float> texels;              // row-major, one float a texel
    DepthFormat format = DepthFormat::D32;  // or DepthFormat::R32F
    DepthDesc desc;
};

struct Rect {
    uint32_t x = 0, y = 0, width = 0, height = 0;
};

Rect ViewportOf(const DepthInput& in) {
    const Viewport& v = in.desc.viewport;
    return v.enable ? Rect{v.topLeftX, v.topLeftY, v.width, v.height}
                    : Rect{0, 0, in.width, in.height};
}

// The reference's CoarseAO turns each sample offset into an int (std::round, then 4 * offset + i)
// with no bound: once the projected radius nears 2^31 pixels (a huge radius, or a valid but tiny
// view depth such as 1e-30, or a hardware depth of -FLT_MAX in standard depth) that overflows,
// which is undefined behaviour and crashes (segfault in release, UBSan abort). Such runs skip the
// reference here; the ReferenceOverflow tests below reproduce the crash in a child process.
struct ReferencePreview {
    bool overflows = false;
    double maxRadiusPixels = 0.0;   // over the non-sky pixels
    std::vector<double> viewDepth;  // the linearised view depths of the viewport
};

ReferencePreview PreviewReference(const DepthInput& in, const std::vector<float>& texels,
                                  const Parameters& parameters) {
    ReferencePreview preview;
    core::FrameDesc frame;
    frame.depth = in.desc;
    frame.depthTexture = TextureInfo{in.width, in.height, 1};
    frame.outputTexture = frame.depthTexture;
    core::FrameSetup setup;
    if (!core::PrepareFrame(frame, parameters, &setup).Ok()) return preview;
    Image<float> depth(in.width, in.height, 1);
    depth.texels = texels;
    Image<double> z = reference::LinearizeDepth(setup, in.desc.type, depth);
    preview.viewDepth = std::move(z.texels);  // 8192x8192 is 512 MB of doubles: no copies
    for (double v : preview.viewDepth)
        if (!reference::IsSky(v))
            preview.maxRadiusPixels =
                std::max(preview.maxRadiusPixels, core::RadiusPixelsAt(setup, v));
    const double quarter = std::max(setup.quarterWidth, setup.quarterHeight);
    preview.overflows = preview.maxRadiusPixels + 4.0 * quarter + 16.0 >= 2147483648.0;
    return preview;
}

struct RunOptions {
    OutputFormat outputFormat = OutputFormat::RGBA32F;
    bool reference = true;  // also run the CPU reference (on what the GPU read)
};

// One case on the GPU and the reference, with the health of both outputs.
struct Outcome {
    bool ran = false;
    uint32_t width = 0, height = 0;  // the viewport
    std::vector<double> gpu, ref;    // AO of every viewport pixel, row-major
    std::vector<uint8_t> sky;        // the reference's view depth is sky there
    std::vector<double> viewDepth;   // the reference's linearised view depths
    std::vector<float> storedDepth;  // what the GPU's depth image holds
    Health gpuHealth, refHealth;
    double maxRadiusPixels = 0.0;   // over the non-sky pixels
    double seconds = 0.0;           // GPU run, upload to download
    bool referenceSkipped = false;  // it would overflow int (see PreviewReference)
    Health Both() const {
        Health h = gpuHealth;
        h.Add(refHealth);
        return h;
    }
};

Health CheckAO(const std::vector<double>& ao, const std::vector<uint8_t>& sky) {
    Health h;
    for (size_t i = 0; i < ao.size(); ++i) {
        if (!std::isfinite(ao[i])) {
            ++h.nonFinite;
        } else if (ao[i] < 0.0 || ao[i] > 1.0) {
            ++h.outOfRange;
        }
        if (!sky.empty() && sky[i] && ao[i] != 1.0) ++h.skyNotOne;
    }
    return h;
}

Outcome RunCase(const DepthInput& in, const Parameters& parameters,
                const RunOptions& options = {}) {
    Outcome o;
    BackendUnderTest* backend = Current();
    if (backend == nullptr || backend->Context() == nullptr) {
        ADD_FAILURE() << "no backend or context";
        return o;
    }
    const Rect vp = ViewportOf(in);
    o.width = vp.width;
    o.height = vp.height;
    const size_t pixels = size_t{vp.width} * vp.height;

    // The GPU.
    const auto start = std::chrono::steady_clock::now();
    TestFrame frame;
    frame.depth = in.desc;
    frame.depthImage = {in.width, in.height, 1, in.format, &in.texels};
    frame.outputFormat = options.outputFormat;
    frame.outputClear = {kClear[0], kClear[1], kClear[2], kClear[3]};
    const Result result = backend->Render(frame, parameters);
    EXPECT_TRUE(result.Ok()) << StatusName(result.status) << ": " << result.detail;
    std::vector<float> rgba;
    if (result.Ok()) rgba = backend->ReadOutput();
    // What a D32 upload of NaN or out-of-range values turned into on this driver.
    o.storedDepth = in.format == DepthFormat::D32 ? backend->ReadStoredDepth() : in.texels;
    backend->ReleaseFrame();
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!result.Ok()) return o;

    // Outside the viewport the clear colour stays; inside, the red channel is the AO (OverwriteRGB
    // writes the AO to r, g and b and keeps alpha).
    // UNORM8 holds the clear colour to half a step (0.5 becomes 128/255).
    const float tolerance = options.outputFormat == OutputFormat::RGBA8 ? 1.0f / 255 : 0.0f;
    o.gpu.resize(pixels);
    for (uint32_t y = 0; y < in.height; ++y) {
        for (uint32_t x = 0; x < in.width; ++x) {
            const float* t = &rgba[(size_t{y} * in.width + x) * 4];
            const bool inside =
                x >= vp.x && x < vp.x + vp.width && y >= vp.y && y < vp.y + vp.height;
            if (inside) {
                o.gpu[size_t{y - vp.y} * vp.width + (x - vp.x)] = t[0];
                if (!(t[1] == t[0] && t[2] == t[0]) || !(std::abs(t[3] - kClear[3]) <= tolerance)) {
                    ++o.gpuHealth.badWrites;
                }
            } else {
                for (int c = 0; c < 4; ++c)
                    if (!(std::abs(t[c] - kClear[c]) <= tolerance)) ++o.gpuHealth.badWrites;
            }
        }
    }
    std::vector<float>().swap(rgba);  // 1 GB at 8192x8192: gone before the reference's buffers

    // The reference, on what the GPU's depth image holds.
    ReferencePreview preview = PreviewReference(in, o.storedDepth, parameters);
    o.referenceSkipped = options.reference && preview.overflows;
    o.maxRadiusPixels = preview.maxRadiusPixels;
    o.viewDepth = std::move(preview.viewDepth);
    o.sky.resize(pixels);
    for (size_t i = 0; i < pixels && i < o.viewDepth.size(); ++i)
        o.sky[i] = reference::IsSky(o.viewDepth[i]);
    if (options.reference && !preview.overflows) {
        Image<float> depthImage(in.width, in.height, 1);
        depthImage.texels = o.storedDepth;
        reference::Inputs inputs;
        inputs.depth = in.desc;
        inputs.depthTexture = &depthImage;
        Image<Float4> target(in.width, in.height, 1,
                             Float4{kClear[0], kClear[1], kClear[2], kClear[3]});
        reference::Intermediates passes;
        const Result r = reference::Render(inputs, parameters, {OutputDesc{}, &target}, &passes);
        EXPECT_TRUE(r.Ok()) << StatusName(r.status) << ": " << r.detail;
        if (!r.Ok()) return o;
        o.ref.resize(pixels);
        for (uint32_t y = 0; y < vp.height; ++y)
            for (uint32_t x = 0; x < vp.width; ++x)
                o.ref[size_t{y} * vp.width + x] = target.At(vp.x + x, vp.y + y).r;
        o.refHealth = CheckAO(o.ref, o.sky);
    }
    Health g = CheckAO(o.gpu, o.sky);
    g.badWrites = o.gpuHealth.badWrites;
    o.gpuHealth = g;
    o.ran = true;
    EXPECT_EQ(o.gpuHealth.nonFinite, 0u) << "GPU output not finite";
    EXPECT_EQ(o.gpuHealth.outOfRange, 0u) << "GPU output outside [0,1]";
    EXPECT_EQ(o.gpuHealth.skyNotOne, 0u) << "GPU output on sky is not exactly 1";
    EXPECT_EQ(o.gpuHealth.badWrites, 0u)
        << "GPU output written outside the viewport, or not as (AO, AO, AO, alpha kept) inside";
    EXPECT_EQ(o.refHealth.nonFinite, 0u) << "reference output not finite";
    EXPECT_EQ(o.refHealth.outOfRange, 0u) << "reference output outside [0,1]";
    EXPECT_EQ(o.refHealth.skyNotOne, 0u) << "reference output on sky is not exactly 1";
    return o;
}

Diff Compare(const std::vector<double>& a, const std::vector<double>& b, double bound255,
             const std::vector<uint8_t>* include = nullptr) {
    Diff f;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
        if (include != nullptr && !(*include)[i]) continue;
        const double d = std::abs(a[i] - b[i]);
        const double v = std::isnan(d) ? kInf : d;
        f.worst = std::max(f.worst, v);
        f.over += v > bound255 * kOne255 + 1e-12;
        ++f.count;
    }
    return f;
}

// ---------------------------------------------------------------------------------------------
// Scenes and cameras.

// The courtyard with its infinite ground made a slab, so that whatever lies beyond it is sky at
// every far plane; every coordinate times `scale`.
scenes::Scene StressScene(double scale = 1.0) {
    scenes::Scene scene = scenes::Courtyard();
    scene.name = "bounded-courtyard";
    scenes::Primitive& ground = scene.primitives[0];
    ground.kind = scenes::Primitive::Kind::Box;
    ground.a = {-12.0, -1.0, -6.0};
    ground.b = {12.0, 0.0, 14.0};
    // Clutter on the open ground, for contact occlusion where the camera sees it best.
    const auto box = [](glm::dvec3 lo, glm::dvec3 hi) {
        scenes::Primitive p;
        p.kind = scenes::Primitive::Kind::Box;
        p.a = lo;
        p.b = hi;
        return p;
    };
    scene.primitives.push_back(box({-5.0, 0.0, -3.0}, {-3.0, 2.0, -1.0}));
    scene.primitives.push_back(box({-2.5, 0.0, -3.5}, {-1.5, 1.0, -2.5}));
    scene.primitives.push_back(box({3.0, 0.0, -4.0}, {7.0, 0.8, -3.0}));
    scenes::Primitive ball;
    ball.kind = scenes::Primitive::Kind::Sphere;
    ball.a = {1.5, 1.0, -1.0};
    ball.radius = 1.0;
    scene.primitives.push_back(ball);
    for (scenes::Primitive& p : scene.primitives) {
        p.a *= scale;
        p.b *= scale;
        p.radius *= scale;
    }
    return scene;
}

// Looks down at the courtyard from 20 to 45 (times scale) away: every visible point lies beyond a
// near plane of 10 and before a far plane of 100 (times scale).
scenes::Camera StressCamera(Convention convention, double nearPlane, double farPlane, double aspect,
                            double scale = 1.0) {
    const glm::dvec3 eye = scale * glm::dvec3(-9.0, 12.0, -22.0);
    const glm::dvec3 target = scale * glm::dvec3(0.0, 1.0, 4.0);
    const double fov = 30.0;
    if (!std::isinf(farPlane)) {
        return scenes::LookAt(convention, eye, target, fov, aspect, nearPlane, farPlane);
    }
    switch (convention) {
        case Convention::GL:
            return scenes::LookAt(Convention::InfiniteFar, eye, target, fov, aspect, nearPlane,
                                  1.0);
        case Convention::ReversedZ:
            return scenes::LookAt(Convention::ReversedInfinite, eye, target, fov, aspect, nearPlane,
                                  1.0);
        default: {
            // D3D and Vulkan (depth [0,1]) with the far plane at infinity: NDC z = 1 - near / w.
            scenes::Camera c =
                scenes::LookAt(convention, eye, target, fov, aspect, nearPlane, 2.0 * nearPlane);
            const double sign = convention == Convention::D3D ? 1.0 : -1.0;  // w = +z or -z
            c.projection[2][2] = sign;                                       // P22
            c.projection[3][2] = -nearPlane;                                 // P23
            return c;
        }
    }
}

DepthInput HardwareInput(const scenes::RenderedScene& rendered, const scenes::Camera& camera,
                         DepthFormat format = DepthFormat::D32) {
    DepthInput in;
    in.width = rendered.hardwareDepth.width;
    in.height = rendered.hardwareDepth.height;
    in.texels = rendered.hardwareDepth.texels;
    in.format = format;
    in.desc.type = DepthType::HardwareDepths;
    in.desc.projection = scenes::ToProjection(camera);
    return in;
}

DepthInput ViewInput(const scenes::RenderedScene& rendered, const scenes::Camera& camera) {
    DepthInput in = HardwareInput(rendered, camera, DepthFormat::R32F);
    in.texels = rendered.viewDepth.texels;
    in.desc.type = DepthType::ViewDepths;
    return in;
}

Parameters Fp32(float radius) {
    Parameters p;
    p.radius = radius;
    p.depthStorage = DepthStorage::FP32;
    return p;
}

// The largest relative error of the linearised view depths against the exact ones (what the
// buffer's quantisation leaves of the geometry), over pixels that are geometry in both.
double RelativeDepthError(const Outcome& o, const scenes::RenderedScene& exact) {
    double worst = 0.0;
    for (size_t i = 0; i < o.viewDepth.size(); ++i) {
        const double z = exact.viewDepth.texels[i];
        if (!std::isfinite(z) || reference::IsSky(o.viewDepth[i])) continue;
        worst = std::max(worst, std::abs(o.viewDepth[i] - z) / z);
    }
    return worst;
}

// Every test runs on the backend its parameter names, with that backend's one context.
class Stress : public ::testing::Test {
protected:
    virtual std::string BackendName() const = 0;
    void SetUp() override {
        Current() = nullptr;
        BackendUnderTest& backend = Backend(BackendName());
        HBAO_SET_UP_BACKEND(backend);
        if (backend.Context() == nullptr) {
            const Result r = backend.CreateContext({});
            ASSERT_TRUE(r.Ok()) << StatusName(r.status) << ": " << r.detail;
        }
        backend.TakeMessages();
        Described().insert(backend.Describe());
        Current() = &backend;
    }
    void TearDown() override {
        if (Current() == nullptr) return;
        Current()->ReleaseFrame();
        std::string messages;
        const std::vector<std::string> all = Current()->TakeMessages();
        for (const std::string& m : all)
            messages += m + "\n";
        EXPECT_TRUE(all.empty()) << messages;
        Current() = nullptr;
    }
};

// A test over a list of values, on every backend of StressBackends().
template <typename T>
class StressOf : public Stress, public ::testing::WithParamInterface<std::tuple<std::string, T>> {
protected:
    std::string BackendName() const override { return std::get<0>(this->GetParam()); }
    const T& Param() const { return std::get<1>(this->GetParam()); }
};

// A test on every backend of StressBackends().
class OnBackend : public Stress, public ::testing::WithParamInterface<std::string> {
protected:
    std::string BackendName() const override { return GetParam(); }
};

// The stress suite runs on Vulkan and on both GL paths of the 4.5 context; the GL 3.2 context
// runs the fragment path the forced one already covers.
std::vector<std::string> StressBackends() {
    return {"Vulkan", "GLCompute", "GLFragment"};
}

// "Backend_" + the value's own name.
template <typename T, typename Name>
auto WithBackend(Name name) {
    return [name](const ::testing::TestParamInfo<std::tuple<std::string, T>>& info) {
        return std::get<0>(info.param) + "_" +
               std::string(name(::testing::TestParamInfo<T>(std::get<1>(info.param), info.index)));
    };
}

std::string BackendOnly(const ::testing::TestParamInfo<std::string>& info) {
    return info.param;
}

// ---------------------------------------------------------------------------------------------
// 1. Depth ranges.
//
// With standard depth (D3D, GL, Vulkan and their infinite forms) a stored depth d ~ 1 - n/z has a
// spacing of 2^-24 near 1, so the D32 buffer itself holds the view depth to a relative
// 2^-25 z/n: 1.2e-5 at the courtyard's farthest 41 m with n = 0.1, 1.2e-2 with n = 1e-4. Reversed
// depth (d ~ n/z) keeps a relative 2^-24 everywhere. Each case measures that error (eps, the
// reference's linearised depth against the ray caster's exact one) and is held by the band it
// falls in, against the same scene at n = 0.1, f = 100:
//   eps <= 5e-5           max |AO - baseline| <= 2/255 on every pixel;
//   5e-5 < eps <= 5e-4    <= 2/255 on all but 1 % of the pixels, and <= 6/255 everywhere: the
//                         normals rebuilt from neighbouring depths tilt by about eps * (pixels per
//                         unit depth), 0.02 rad at eps = 1.3e-4 (measured: up to 4.9/255,
//                         0.55 % of the pixels over 2/255);
//   eps > 5e-4            the buffer cannot hold the scene (at n = 1e-4 a depth step is 2 % of
//                         the depth): reported only.
// In every band the GPU must follow the double-precision reference fed the same buffer within
// 1/255 (measured <= 0.37/255): whatever differs from the baseline is the buffer's quantisation,
// which the reference sees just the same, and none of it comes from the backend's float maths.

constexpr uint32_t kW = 96, kH = 64;
constexpr float kRadius = 4.0f;  // metres: 11 to 25 pixels over the courtyard at 96x64
constexpr double kTightEps = 5e-5, kLooseEps = 5e-4;

std::string ConventionCase(Convention c, double n, double f) {
    std::string name = ConventionName(c);
    if (std::isinf(f)) name = c == Convention::ReversedZ ? "reversed-infinite" : name + "-infinite";
    return name + " n=" + Short(n) + (std::isinf(f) ? "" : " f=" + Short(f));
}

// Holds a case against its baseline by the band of its depth error; records the row.
void CheckAgainstBaseline(const std::string& name, const std::string& baseline, const Outcome& o,
                          const Outcome& base, double eps) {
    const Diff vsBase = Compare(o.gpu, base.gpu, 2.0);
    const Diff vsRef = Compare(o.gpu, o.ref, 1.0);
    Row row{"", name, baseline, vsBase, 2.0, true, o.Both(), true, ""};
    row.note =
        "eps " + Format("%.1e", eps) + ", gpu-ref " + Format("%.2f", vsRef.worst * 255) + "/255";
    if (eps <= kTightEps) {
        row.pass = vsBase.over == 0;
        row.note += " [band: all <= 2/255]";
    } else if (eps <= kLooseEps) {
        row.pass = vsBase.Fraction() <= 0.01 && vsBase.worst <= 6.0 * kOne255;
        row.note += " [band: 99% <= 2/255, all <= 6/255]";
    } else {
        row.checked = false;
        row.note += " [band: quantisation-limited, reported]";
    }
    row.pass = row.pass && vsRef.over == 0 && o.Both().Ok();
    EXPECT_TRUE(row.pass) << name << ": " << row.note << ", worst " << vsBase.worst * 255
                          << "/255, " << vsBase.over << " of " << vsBase.count << " over 2/255";
    EXPECT_EQ(vsRef.over, 0u) << name << ": the GPU departs from the reference on the same buffer";
    Record(row);
}

// The baseline itself against the reference, with how much occlusion the scene has (so that no
// comparison above is vacuous).
void RecordBaseline(const std::string& name, const Outcome& base) {
    double minAO = 1.0, mean = 0.0;
    for (double v : base.gpu) {
        minAO = std::min(minAO, v);
        mean += v;
    }
    mean /= double(base.gpu.size());
    const Diff d = Compare(base.gpu, base.ref, 1.0);
    Row row{"",
            name + " (baseline)",
            "reference",
            d,
            1.0,
            true,
            base.Both(),
            d.over == 0 && minAO < 0.5 && base.Both().Ok(),
            "min AO " + Format("%.3f", minAO) + ", mean AO " + Format("%.3f", mean)};
    EXPECT_TRUE(row.pass) << name << ": " << row.note << ", worst vs reference " << d.worst * 255
                          << "/255";
    Record(row);
}

class DepthRange : public StressOf<Convention> {};

TEST_P(DepthRange, NearAndFarSweep) {
    const Convention convention = Param();
    const double aspect = double(kW) / kH;
    const scenes::Scene scene = StressScene();
    const scenes::RenderOptions ro{kW, kH, 1, 0.0f, 1.0f};
    const Parameters p = Fp32(kRadius);
    const scenes::Camera baseCamera = StressCamera(convention, 0.1, 100.0, aspect);
    const Outcome base =
        RunCase(HardwareInput(scenes::Render(scene, baseCamera, ro), baseCamera), p);
    ASSERT_TRUE(base.ran);
    const std::string baseName = ConventionCase(convention, 0.1, 100.0);
    RecordBaseline(baseName, base);
    for (double n : {1e-4, 1e-3, 1e-2, 0.1, 1.0, 10.0}) {
        for (double f : {1e2, 1e4, 1e7, kInf}) {
            const scenes::Camera camera = StressCamera(convention, n, f, aspect);
            const scenes::RenderedScene rendered = scenes::Render(scene, camera, ro);
            const Outcome o = RunCase(HardwareInput(rendered, camera), p);
            ASSERT_TRUE(o.ran);
            CheckAgainstBaseline(ConventionCase(convention, n, f), baseName, o, base,
                                 RelativeDepthError(o, rendered));
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Conventions, DepthRange,
    ::testing::Combine(::testing::ValuesIn(StressBackends()),
                       ::testing::Values(Convention::D3D, Convention::GL, Convention::Vulkan,
                                         Convention::ReversedZ)),
    WithBackend<Convention>([](const ::testing::TestParamInfo<Convention>& param) {
        std::string name = ConventionName(param.param);
        name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
        return name;
    }));

// The scene far from the camera: scaled by k (MetersToViewSpaceUnits = k keeps the AO the same),
// far planes 1e5 to 1e7, near 1 (far / near up to 1e7) or 0.1 k. FP32 storage is held by the bands
// above against the scene at scale 1. FP16 is measured against FP32 on the same buffer: it rounds
// view depths to 11 significant bits, a relative 2^-12 whatever the scale, so it loses at 4e4 what
// it loses at 4 (measured 0.4 to 1.4/255 against FP32; <= 4/255 asserted). A view depth of 65520
// or more overflows FP16: it must be sky, so FP16 loses all the AO there (AO exactly 1 asserted,
// as the reference gives).
struct FarCase {
    Convention convention;
    double nearPerScale;  // near = nearPerScale * k (0: near = 1)
};

void PrintTo(const FarCase& c, std::ostream* os) {
    *os << ConventionName(c.convention) << ", near " << (c.nearPerScale > 0 ? "scaled" : "1");
}

class FarScene : public StressOf<FarCase> {};

TEST_P(FarScene, Fp16VersusFp32) {
    const FarCase fc = Param();
    const double aspect = double(kW) / kH;
    const scenes::RenderOptions ro{kW, kH, 1, 0.0f, 1.0f};
    Parameters p32 = Fp32(kRadius), p16 = p32;
    p16.depthStorage = DepthStorage::FP16;
    const scenes::Camera baseCamera = StressCamera(fc.convention, 0.1, 100.0, aspect);
    const DepthInput baseInput =
        HardwareInput(scenes::Render(StressScene(), baseCamera, ro), baseCamera);
    const Outcome base = RunCase(baseInput, p32);
    const Outcome base16 = RunCase(baseInput, p16);
    ASSERT_TRUE(base.ran && base16.ran);
    const std::string baseName = ConventionCase(fc.convention, 0.1, 100.0);
    RecordBaseline(baseName + " fp32", base);
    for (double k : {128.0, 1024.0, 4096.0}) {
        for (double f : {1e5, 1e6, 1e7, kInf}) {
            if (50.0 * k > f) continue;  // the scene must lie before the far plane
            const double n = fc.nearPerScale > 0 ? fc.nearPerScale * k : 1.0;
            const scenes::Camera camera = StressCamera(fc.convention, n, f, aspect, k);
            const scenes::RenderedScene rendered = scenes::Render(StressScene(k), camera, ro);
            DepthInput in = HardwareInput(rendered, camera);
            in.desc.metersToViewSpaceUnits = static_cast<float>(k);
            const Outcome o32 = RunCase(in, p32);
            const Outcome o16 = RunCase(in, p16);
            ASSERT_TRUE(o32.ran && o16.ran);
            const std::string name = ConventionCase(fc.convention, n, f) + " k=" + Short(k);
            CheckAgainstBaseline(name + " fp32", baseName + " fp32", o32, base,
                                 RelativeDepthError(o32, rendered));
            // FP16: against FP32 on the same buffer (what FP16 loses), and against FP16 at scale 1.
            double zMax = 0.0;
            for (double z : o32.viewDepth)
                if (!reference::IsSky(z)) zMax = std::max(zMax, z);
            const Diff vs32 = Compare(o16.gpu, o32.gpu, 4.0);
            const Diff vsBase16 = Compare(o16.gpu, base16.gpu, 4.0);
            const Diff vsRef16 = Compare(o16.gpu, o16.ref, 4.0);
            Row row{"", name + " fp16", name + " fp32", vs32, 4.0, true, o16.Both(), true, ""};
            row.note = "max view depth " + Format("%.3g", zMax) + ", vs fp16 at scale 1 " +
                       Format("%.2f", vsBase16.worst * 255) + "/255, gpu-ref " +
                       Format("%.2f", vsRef16.worst * 255) + "/255";
            if (zMax < 65504.0) {
                row.pass = vs32.worst <= 4.0 * kOne255 && o16.Both().Ok();
                row.note += " [fp16 within the half range: <= 4/255]";
            } else {
                const std::vector<double> ones(o16.gpu.size(), 1.0);
                row.baseline = "exactly 1 (fp16 sky)";
                row.diff = Compare(o16.gpu, ones, 0.0);
                row.bound = 0.0;
                row.pass = row.diff.over == 0 && o16.Both().Ok();
                row.note += ", vs fp32 " + Format("%.2f", vs32.worst * 255) +
                            "/255 [fp16 overflow (view depth >= 65520) must be sky]";
            }
            EXPECT_TRUE(row.pass) << row.name << ": " << row.note;
            Record(row);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, FarScene,
                         ::testing::Combine(::testing::ValuesIn(StressBackends()),
                                            ::testing::Values(FarCase{Convention::ReversedZ, 0.0},
                                                              FarCase{Convention::D3D, 0.1},
                                                              FarCase{Convention::D3D, 0.0})),
                         WithBackend<FarCase>([](const ::testing::TestParamInfo<FarCase>& param) {
                             return std::string(param.param.convention == Convention::ReversedZ
                                                    ? "reversedz"
                                                    : "d3d") +
                                    (param.param.nearPerScale > 0 ? "_near_scaled" : "_near1");
                         }));

// ---------------------------------------------------------------------------------------------
// 2. MetersToViewSpaceUnits from 1e-3 to 1e4, the scene, the camera and its near and far planes
// scaled by the same factor. Stored depths, the projected radius and the blur's depth weights are
// all invariant under that scale, so FP32 must hold 1/255 against factor 1 (measured: 0.09/255 at
// most). FP16 keeps a relative 2^-12 at every scale, and holds 1/255 too while every view depth is
// inside the half range (measured 0.57/255 against FP16 at factor 1). At 1e4 the view depths (up
// to 4e5) overflow FP16, so 1/255 cannot hold: they must then be sky, AO exactly 1, which is what
// the reference gives and what is asserted.

struct ScaleCase {
    Convention convention;
    DepthType type;
    DepthStorage storage;
};

void PrintTo(const ScaleCase& c, std::ostream* os) {
    *os << ConventionName(c.convention)
        << (c.type == DepthType::ViewDepths ? ", view depths" : ", hardware depths")
        << (c.storage == DepthStorage::FP16 ? ", FP16" : ", FP32");
}

class MetersToViewSpaceUnits : public StressOf<ScaleCase> {};

TEST_P(MetersToViewSpaceUnits, ScaledSceneKeepsTheAO) {
    const ScaleCase sc = Param();
    const double aspect = double(kW) / kH;
    const scenes::RenderOptions ro{kW, kH, 1, 0.0f, 1.0f};
    Parameters p = Fp32(kRadius);
    p.depthStorage = sc.storage;
    Parameters p32 = Fp32(kRadius);
    const bool fp16 = sc.storage == DepthStorage::FP16;
    const auto input = [&](double factor) {
        const scenes::Camera camera =
            StressCamera(sc.convention, 0.1 * factor, 100.0 * factor, aspect, factor);
        const scenes::RenderedScene rendered = scenes::Render(StressScene(factor), camera, ro);
        DepthInput in = sc.type == DepthType::ViewDepths ? ViewInput(rendered, camera)
                                                         : HardwareInput(rendered, camera);
        in.desc.metersToViewSpaceUnits = static_cast<float>(factor);
        return in;
    };
    const Outcome base = RunCase(input(1.0), p);
    ASSERT_TRUE(base.ran);
    const std::string prefix = std::string(ConventionName(sc.convention)) +
                               (sc.type == DepthType::ViewDepths ? " view" : " hw") +
                               (fp16 ? " fp16" : " fp32");
    for (double factor : {1e-3, 1e-2, 0.1, 10.0, 1e2, 1e3, 1e4}) {
        const DepthInput in = input(factor);
        const Outcome o = RunCase(in, p);
        ASSERT_TRUE(o.ran);
        const Diff vsBase = Compare(o.gpu, base.gpu, 1.0);
        double zMax = 0.0;
        for (double z : o.viewDepth)
            if (!reference::IsSky(z)) zMax = std::max(zMax, z);
        Row row{"",
                prefix + " m2v=" + Short(factor),
                prefix + " m2v=1",
                vsBase,
                1.0,
                true,
                o.Both(),
                true,
                "max view depth " + Format("%.3g", zMax)};
        if (!fp16) {
            row.pass = vsBase.over == 0 && o.Both().Ok();
        } else {
            const Outcome o32 = RunCase(in, p32);
            const Diff vs32 = Compare(o.gpu, o32.gpu, 4.0);
            const Diff vsRef = Compare(o.gpu, o.ref, 4.0);
            row.note += ", vs fp32 " + Format("%.2f", vs32.worst * 255) + "/255, gpu-ref " +
                        Format("%.2f", vsRef.worst * 255) + "/255";
            if (zMax < 65504.0) {
                row.pass = vsBase.over == 0 && o.Both().Ok();
                row.note += " [fp16 within the half range: <= 1/255]";
            } else {
                const std::vector<double> ones(o.gpu.size(), 1.0);
                row.baseline = "exactly 1 (fp16 sky)";
                row.diff = Compare(o.gpu, ones, 0.0);
                row.bound = 0.0;
                row.pass = row.diff.over == 0 && o.Both().Ok();
                row.note += " [fp16 overflow (view depth >= 65520) must be sky]";
            }
        }
        EXPECT_TRUE(row.pass) << row.name << ": worst " << row.diff.worst * 255 << "/255; "
                              << row.note;
        Record(row);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MetersToViewSpaceUnits,
    ::testing::Combine(
        ::testing::ValuesIn(StressBackends()),
        ::testing::Values(
            ScaleCase{Convention::D3D, DepthType::HardwareDepths, DepthStorage::FP32},
            ScaleCase{Convention::ReversedZ, DepthType::HardwareDepths, DepthStorage::FP32},
            ScaleCase{Convention::D3D, DepthType::ViewDepths, DepthStorage::FP32},
            ScaleCase{Convention::D3D, DepthType::HardwareDepths, DepthStorage::FP16},
            ScaleCase{Convention::ReversedZ, DepthType::HardwareDepths, DepthStorage::FP16})),
    WithBackend<ScaleCase>([](const ::testing::TestParamInfo<ScaleCase>& param) {
        std::string name = param.param.convention == Convention::D3D ? "d3d" : "reversedz";
        name += param.param.type == DepthType::ViewDepths ? "_view" : "_hw";
        name += param.param.storage == DepthStorage::FP16 ? "_fp16" : "_fp32";
        return name;
    }));

// ---------------------------------------------------------------------------------------------
// 3. Bad texels: NaN, +-Inf, negative values, 0 and 1 (and a few more) scattered over the left
// part of an otherwise valid buffer. Every output must be finite and in [0,1], every texel the
// convention calls sky must give exactly 1, and pixels farther (Chebyshev) from every bad texel
// than the largest projected radius + 14 must equal the clean buffer's output within 1/255: a
// sample lies at most radiusPx + 6 pixels from its centre (start 1 quarter texel, rounding to a
// quarter texel, 3 more at an edge that is not a multiple of 4), the normal reads 1 neighbour and
// the two blur passes 4 pixels along each axis.

struct BadCase {
    const char* name;
    DepthType type;
    DepthFormat format;
    Convention convention;
};

void PrintTo(const BadCase& c, std::ostream* os) {
    *os << c.name;
}

class BadDepths : public StressOf<BadCase> {};

TEST_P(BadDepths, StayLocalAndFinite) {
    const BadCase bc = Param();
    const uint32_t w = 160, h = 112;
    const scenes::RenderOptions ro{w, h, 1, 0.0f, 1.0f};
    const scenes::Camera camera = StressCamera(bc.convention, 0.1, 100.0, double(w) / h);
    const scenes::RenderedScene rendered = scenes::Render(StressScene(), camera, ro);
    DepthInput clean = bc.type == DepthType::ViewDepths
                           ? ViewInput(rendered, camera)
                           : HardwareInput(rendered, camera, bc.format);
    const Parameters p = Fp32(1.5f);
    const Outcome base = RunCase(clean, p);
    ASSERT_TRUE(base.ran);
    const uint32_t spots[][2] = {{0, 0},   {0, 111}, {5, 50},  {20, 30}, {21, 30}, {20, 31},
                                 {21, 31}, {35, 90}, {40, 10}, {12, 70}, {40, 111}};
    const double margin = std::ceil(base.maxRadiusPixels) + 14.0;
    std::vector<uint8_t> far(size_t{w} * h, 1);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            for (const auto& s : spots)
                if (std::max(std::abs(double(x) - s[0]), std::abs(double(y) - s[1])) <= margin)
                    far[size_t{y} * w + x] = 0;
    size_t farCount = 0;
    for (uint8_t f : far)
        farCount += f;
    ASSERT_GT(farCount, size_t{w} * h / 4) << "margin " << margin << " leaves too few pixels";
    const float values[] = {kNaN, kFloatInf, -kFloatInf, -0.5f,   -FLT_MAX, -0.0f,
                            0.0f, 1.0f,      2.0f,       FLT_MAX, 1e-30f};
    const char* names[] = {"NaN", "+Inf", "-Inf", "-0.5",    "-FLT_MAX", "-0",
                           "0",   "1",    "2",    "FLT_MAX", "1e-30"};
    const std::string prefix = std::string(bc.name) + " ";
    for (size_t v = 0; v <= std::size(values); ++v) {
        DepthInput bad = clean;
        // The last run mixes every kind, one after the other over the spots.
        for (size_t s = 0; s < std::size(spots); ++s) {
            const float value = v < std::size(values) ? values[v] : values[s % std::size(values)];
            bad.texels[size_t{spots[s][1]} * w + spots[s][0]] = value;
        }
        const Outcome o = RunCase(bad, p);
        ASSERT_TRUE(o.ran);
        const Diff vsClean = Compare(o.gpu, base.gpu, 1.0, &far);
        // The GPU against the reference on the same buffer, everywhere: the conformance tolerance.
        const Diff vsRef = Compare(o.gpu, o.ref, 1.0), vsRef4 = Compare(o.gpu, o.ref, 4.0);
        // What the depth image holds at (20, 30): a driver may clamp a D32 upload.
        const float stored = o.storedDepth[size_t{spots[3][1]} * w + spots[3][0]];
        std::string note =
            "margin " + Format("%.0f", margin) + " px, far pixels " + std::to_string(farCount) +
            ", " +
            (o.referenceSkipped ? std::string("reference skipped (it would overflow int)")
                                : "gpu-ref " + Format("%.2f", vsRef.worst * 255) + "/255 (" +
                                      std::to_string(vsRef.over) + " px > 1/255)");
        if (bc.format == DepthFormat::D32 && v < std::size(values)) {
            note += ", D32 stores " + Format("%g", double(stored));
        }
        Row row{"",
                prefix + (v < std::size(values) ? names[v] : "mixed"),
                prefix + "clean",
                vsClean,
                1.0,
                true,
                o.Both(),
                true,
                note};
        const bool followsReference = vsRef4.over == 0 && vsRef.over <= vsRef.count / 1000;
        row.pass = vsClean.over == 0 && o.Both().Ok() && followsReference;
        EXPECT_TRUE(row.pass) << row.name << ": worst far pixel " << vsClean.worst * 255 << "/255, "
                              << o.Both().Describe() << "; " << note;
        Record(row);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadDepths,
    ::testing::Combine(::testing::ValuesIn(StressBackends()),
                       ::testing::Values(BadCase{"d32 hw d3d", DepthType::HardwareDepths,
                                                 DepthFormat::D32, Convention::D3D},
                                         BadCase{"d32 hw reversed", DepthType::HardwareDepths,
                                                 DepthFormat::D32, Convention::ReversedZ},
                                         BadCase{"r32f hw d3d", DepthType::HardwareDepths,
                                                 DepthFormat::R32F, Convention::D3D},
                                         BadCase{"r32f hw reversed", DepthType::HardwareDepths,
                                                 DepthFormat::R32F, Convention::ReversedZ},
                                         BadCase{"r32f view d3d", DepthType::ViewDepths,
                                                 DepthFormat::R32F, Convention::D3D},
                                         BadCase{"r32f view reversed-inf", DepthType::ViewDepths,
                                                 DepthFormat::R32F, Convention::ReversedInfinite})),
    WithBackend<BadCase>([](const ::testing::TestParamInfo<BadCase>& param) {
        std::string name = param.param.name;
        std::replace(name.begin(), name.end(), ' ', '_');
        std::replace(name.begin(), name.end(), '-', '_');
        return name;
    }));

// ---------------------------------------------------------------------------------------------
// 4. Radii: huge (up to the range end, 3.4e38) and under a pixel.

// Huge radii. The output must be finite and in [0,1] (asserted). Against the reference where it
// can run (its CoarseAO overflows int beyond ~2^31 pixels of projected radius, see
// ReferenceOverflow): within 1/255. With clamp to border every sample of a radius of 1e6 m or more
// lands off the image (the nearest starts r2 * step ~ 1e4 quarter texels out): AO exactly 1,
// asserted. With clamp to edge the AO has a limit as the radius grows (off-image samples take the
// edge depth at their own far-away position, so |V| / R tends to a constant): the departure from
// the 1e6 m result is reported, not asserted; beyond ~1e9 m the GPU's int sample offsets overflow
// (4 * offset in CoarseAO.comp, then the float-to-int conversion itself) and the value drifts.

class Radius : public StressOf<DepthClampMode> {};

TEST_P(Radius, HugeStaysFiniteAndInRange) {
    const DepthClampMode clamp = Param();
    const bool border = clamp == DepthClampMode::ClampToBorder;
    const scenes::RenderOptions ro{kW, kH, 1, 0.0f, 1.0f};
    const scenes::Camera camera = StressCamera(Convention::D3D, 0.1, 100.0, double(kW) / kH);
    const DepthInput in = HardwareInput(scenes::Render(StressScene(), camera, ro), camera);
    const std::string prefix = border ? "border" : "edge";
    Parameters p = Fp32(1e6f);
    p.depthClampMode = clamp;
    const Outcome limit = RunCase(in, p);
    ASSERT_TRUE(limit.ran);
    for (float radius : {1e3f, 1e6f, 1e9f, 1e12f, 1e20f, 1e30f, 3.4e38f}) {
        p.radius = radius;
        ASSERT_TRUE(ValidateParameters(p).Ok()) << radius;
        const Outcome o = RunCase(in, p);
        ASSERT_TRUE(o.ran);
        double minAO = 1.0;
        for (double v : o.gpu)
            minAO = std::min(minAO, v);
        std::string note = "max radius " + Format("%.3g", o.maxRadiusPixels) + " px, min AO " +
                           Format("%.3f", minAO);
        const Diff vsRef = Compare(o.gpu, o.ref, 1.0);
        note += o.referenceSkipped ? ", reference skipped (it would overflow int)"
                                   : ", gpu-ref " + Format("%.2f", vsRef.worst * 255) + "/255";
        Row row{"", prefix + " radius=" + Short(radius), "", {}, 1.0, true, o.Both(), true, ""};
        bool pass = o.Both().Ok() && vsRef.over == 0;
        if (border && radius >= 1e6f) {
            const std::vector<double> ones(o.gpu.size(), 1.0);
            row.baseline = "exactly 1 (all off-image)";
            row.diff = Compare(o.gpu, ones, 0.0);
            row.bound = 0.0;
            pass = pass && row.diff.over == 0;
        } else if (!o.referenceSkipped) {
            row.baseline = prefix + " reference";
            row.diff = vsRef;
        } else {
            row.baseline = prefix + " radius=1e6 (gpu)";
            row.diff = Compare(o.gpu, limit.gpu, 1.0);
            row.checked = false;
            note += " [drift from the large-radius limit: reported]";
        }
        row.note = note;
        row.pass = pass;
        EXPECT_TRUE(pass) << row.name << ": " << note << ", " << o.Both().Describe();
        Record(row);
    }
    // The range end: 3.4e38 is accepted, FLT_MAX and infinity are refused.
    p.radius = FLT_MAX;
    EXPECT_EQ(ValidateParameters(p).status, Status::ParameterOutOfRange);
    p.radius = kFloatInf;
    EXPECT_EQ(ValidateParameters(p).status, Status::ParameterNotFinite);
}

INSTANTIATE_TEST_SUITE_P(
    ClampModes, Radius,
    ::testing::Combine(::testing::ValuesIn(StressBackends()),
                       ::testing::Values(DepthClampMode::ClampToEdge,
                                         DepthClampMode::ClampToBorder)),
    WithBackend<DepthClampMode>([](const ::testing::TestParamInfo<DepthClampMode>& param) {
        return param.param == DepthClampMode::ClampToEdge ? "edge" : "border";
    }));

// The reference's CoarseAO on inputs whose projected radius overflows its int sample offsets, in
// a child process (a death test), expected to finish with finite output in [0,1]. These found a
// crash: Source/Reference/CoarseAO.cpp rounded ray * direction (up to radiusPx / 4 quarter texels)
// with static_cast<int>(std::round(...)) and computed 4 * sqx + i in int, both undefined once the
// radius nears 2^31 pixels (a segfault in release, a signed overflow under UBSan). The projected
// radius is bounded to 2^22 pixels (core::kMaxRadiusPixels), in the reference and in
// Shaders/CoarseAO.comp alike, which keeps every offset under 2^20 + 1 texels.
struct OverflowCase {
    const char* name;
    Convention convention;
    DepthType type;
    float radius;
    float badValue;  // written at pixel (20, 30); NaN: none
};

void PrintTo(const OverflowCase& c, std::ostream* os) {
    *os << c.name;
}

class ReferenceOverflow : public ::testing::TestWithParam<OverflowCase> {};

bool ReferenceFinishes(const DepthInput& in, const Parameters& parameters) {
    Image<float> depth(in.width, in.height, 1);
    depth.texels = in.texels;
    reference::Inputs inputs;
    inputs.depth = in.desc;
    inputs.depthTexture = &depth;
    Image<Float4> target(in.width, in.height, 1, Float4{});
    reference::Intermediates passes;
    if (!reference::Render(inputs, parameters, {OutputDesc{}, &target}, &passes).Ok()) return false;
    for (const Float4& t : target.texels)
        if (!(t.r >= 0.0f && t.r <= 1.0f)) return false;
    return true;
}

TEST_P(ReferenceOverflow, FinishesWithFiniteOutput) {
    const OverflowCase oc = GetParam();
    const scenes::Camera camera = StressCamera(oc.convention, 0.1, 100.0, double(kW) / kH);
    const scenes::RenderedScene rendered =
        scenes::Render(StressScene(), camera, {kW, kH, 1, 0.0f, 1.0f});
    DepthInput in = oc.type == DepthType::ViewDepths ? ViewInput(rendered, camera)
                                                     : HardwareInput(rendered, camera);
    if (!std::isnan(oc.badValue)) in.texels[size_t{30} * kW + 20] = oc.badValue;
    const Parameters p = Fp32(oc.radius);
    const ReferencePreview preview = PreviewReference(in, in.texels, p);
    EXPECT_TRUE(preview.overflows) << "the input no longer reaches the overflow";
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(std::_Exit(ReferenceFinishes(in, p) ? 0 : 3), ::testing::ExitedWithCode(0), "")
        << "the CPU reference crashed (or gave output outside [0,1]) on " << oc.name
        << ": max projected radius " << preview.maxRadiusPixels << " px";
    Row row{"",
            std::string("reference ") + oc.name,
            "finishes",
            {},
            0.0,
            true,
            {},
            !HasFailure(),
            "max radius " + Format("%.3g", preview.maxRadiusPixels) + " px; " +
                (HasFailure() ? "CRASHED (int overflow in Reference/CoarseAO.cpp)" : "finished")};
    Record(row);
}

INSTANTIATE_TEST_SUITE_P(Inputs, ReferenceOverflow,
                         ::testing::Values(OverflowCase{"radius 1e12", Convention::D3D,
                                                        DepthType::HardwareDepths, 1e12f, kNaN},
                                           OverflowCase{"d3d depth -FLT_MAX", Convention::D3D,
                                                        DepthType::HardwareDepths, 1.0f, -FLT_MAX},
                                           OverflowCase{"reversed depth FLT_MAX",
                                                        Convention::ReversedZ,
                                                        DepthType::HardwareDepths, 1.0f, FLT_MAX},
                                           OverflowCase{"view depth 1e-30", Convention::D3D,
                                                        DepthType::ViewDepths, 1.0f, 1e-30f}),
                         [](const ::testing::TestParamInfo<OverflowCase>& param) {
                             std::string name = param.param.name;
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

// Under a pixel of projected radius CoarseAO takes no sample (the documented early-out): AO is 1
// exactly, and so is every blur of it. The nearest sample lies a quarter-resolution texel (4
// pixels) away, so up to about 3.5 pixels no sample is within the radius either: exactly 1 too.
TEST_P(OnBackend, SubPixelRadiusGivesExactlyOne) {
    const double aspect = double(kW) / kH;
    const scenes::RenderOptions ro{kW, kH, 1, 0.0f, 1.0f};
    const scenes::Camera camera = StressCamera(Convention::D3D, 0.1, 100.0, aspect);
    const DepthInput courtyard = HardwareInput(scenes::Render(StressScene(), camera, ro), camera);
    const Outcome unit = RunCase(courtyard, Fp32(1.0f));  // radius in pixels per metre of radius
    ASSERT_TRUE(unit.ran);
    const double pxPerMetre = unit.maxRadiusPixels;
    struct Sub {
        std::string name;
        DepthInput in;
        float radius;
    };
    std::vector<Sub> cases;
    cases.push_back({"radius 1e-4 m", courtyard, 1e-4f});
    cases.push_back({"radius 1e-30 m", courtyard, 1e-30f});
    cases.push_back({"max 0.999 px", courtyard, static_cast<float>(0.999 / pxPerMetre)});
    cases.push_back({"max 3.5 px", courtyard, static_cast<float>(3.5 / pxPerMetre)});
    {
        const scenes::Camera farCamera =
            StressCamera(Convention::ReversedZ, 1.0, kInf, aspect, 1000.0);
        cases.push_back(
            {"scene 2e4-5e4 away, 1 m",
             HardwareInput(scenes::Render(StressScene(1000.0), farCamera, ro), farCamera), 1.0f});
        const scenes::RenderedScene r = scenes::Render(StressScene(1000.0), farCamera, ro);
        cases.push_back({"view depths 2e4-5e4, 1 m", ViewInput(r, farCamera), 1.0f});
    }
    {
        const scenes::Camera ortho = scenes::LookAt(Convention::Orthographic, {-9, 12, -22},
                                                    {0, 1, 4}, 0, aspect, 0.1, 100, 20.0);
        cases.push_back({"orthographic 0.99 px",
                         HardwareInput(scenes::Render(StressScene(), ortho, ro), ortho),
                         static_cast<float>(0.99 * 20.0 / (0.5 * kH * 2.0))});
    }
    for (const Sub& s : cases) {
        for (DepthStorage storage : {DepthStorage::FP32, DepthStorage::FP16}) {
            Parameters p;
            p.radius = s.radius;
            p.depthStorage = storage;
            const Outcome o = RunCase(s.in, p);
            ASSERT_TRUE(o.ran);
            const std::vector<double> ones(o.gpu.size(), 1.0);
            const Diff gpu = Compare(o.gpu, ones, 0.0);
            const Diff ref = Compare(o.ref, ones, 0.0);
            const std::string name = s.name + (storage == DepthStorage::FP16 ? " fp16" : " fp32");
            Row row{"",
                    name,
                    "exactly 1",
                    gpu,
                    0.0,
                    true,
                    o.Both(),
                    gpu.over + ref.over == 0,
                    "max radius " + Format("%.3g", o.maxRadiusPixels) + " px, reference " +
                        std::to_string(ref.over) + " px != 1"};
            row.pass = row.pass && o.Both().Ok();
            EXPECT_TRUE(row.pass) << name << ": " << gpu.over << " GPU and " << ref.over
                                  << " reference pixels are not exactly 1 (worst " << gpu.worst
                                  << ")";
            Record(row);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// 5. Viewports and textures from 1x1 to 8192x8192, against the reference with the conformance
// tolerance (FP32: <= 4/255 everywhere, <= 1/255 on 99.9 %).

struct Size {
    uint32_t width, height;
};

void PrintTo(const Size& c, std::ostream* os) {
    *os << c.width << "x" << c.height;
}

DepthInput SceneOfSize(uint32_t w, uint32_t h) {
    const scenes::Camera camera = StressCamera(Convention::D3D, 0.1, 100.0, double(w) / h);
    return HardwareInput(scenes::Render(StressScene(), camera, {w, h, 1, 0.0f, 1.0f}), camera);
}

void CheckAgainstReference(const std::string& name, const Outcome& o) {
    const Diff d = Compare(o.gpu, o.ref, 1.0);
    Row row{"",       name, "reference",
            d,        1.0,  true,
            o.Both(), true, Format("%.2f s on the GPU", o.seconds)};
    const Diff d4 = Compare(o.gpu, o.ref, 4.0);
    row.pass = d4.over == 0 && d.over <= d.count / 1000 && o.Both().Ok();
    row.note += " [<= 4/255 all, <= 1/255 on 99.9%]";
    EXPECT_TRUE(row.pass) << name << ": worst " << d.worst * 255 << "/255, " << d.over << " of "
                          << d.count << " over 1/255";
    Record(row);
}

// For runs without a reference: the GPU's output is finite, in [0,1], exactly 1 on sky and
// written inside the image only.
void CheckGpuHealth(const std::string& name, const Outcome& o, const char* baseline) {
    Row row{"",
            name,
            baseline,
            Diff{},
            0.0,
            true,
            o.gpuHealth,
            o.gpuHealth.Ok(),
            Format("%.2f s on the GPU", o.seconds)};
    EXPECT_TRUE(row.pass) << name << ": " << o.gpuHealth.Describe();
    Record(row);
}

class WholeTexture : public StressOf<Size> {};

TEST_P(WholeTexture, MatchesTheReference) {
    const Size s = Param();
    const Outcome o = RunCase(SceneOfSize(s.width, s.height), Fp32(kRadius));
    ASSERT_TRUE(o.ran);
    CheckAgainstReference("texture " + std::to_string(s.width) + "x" + std::to_string(s.height), o);
}

std::string SizeName(const ::testing::TestParamInfo<Size>& param) {
    return std::to_string(param.param.width) + "x" + std::to_string(param.param.height);
}

INSTANTIATE_TEST_SUITE_P(Sizes, WholeTexture,
                         ::testing::Combine(::testing::ValuesIn(StressBackends()),
                                            ::testing::Values(Size{1, 1}, Size{1, 37}, Size{53, 1},
                                                              Size{2, 3}, Size{3, 2}, Size{5, 7},
                                                              Size{33, 17}, Size{127, 65},
                                                              Size{4, 4}, Size{31, 33})),
                         WithBackend<Size>(SizeName));

// A viewport sub-rectangle: the scene rendered at the viewport's size is pasted into a larger
// texture whose other texels hold depth 0 (the near plane: strong occlusion if read). The output
// outside the viewport must keep its clear colour.
struct SubRect {
    uint32_t x, y, width, height;
};

void PrintTo(const SubRect& r, std::ostream* os) {
    *os << r.width << "x" << r.height << " at " << r.x << "," << r.y;
}

class ViewportRect : public StressOf<SubRect> {};

TEST_P(ViewportRect, MatchesTheReference) {
    const SubRect r = Param();
    const uint32_t tw = 96, th = 64;
    const DepthInput scene = SceneOfSize(r.width, r.height);
    DepthInput in = scene;
    in.width = tw;
    in.height = th;
    in.texels.assign(size_t{tw} * th, 0.0f);
    for (uint32_t y = 0; y < r.height; ++y)
        for (uint32_t x = 0; x < r.width; ++x)
            in.texels[size_t{r.y + y} * tw + r.x + x] = scene.texels[size_t{y} * r.width + x];
    in.desc.viewport = Viewport{true, r.x, r.y, r.width, r.height, 0.0f, 1.0f};
    const Outcome o = RunCase(in, Fp32(kRadius));
    ASSERT_TRUE(o.ran);
    CheckAgainstReference("viewport " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                              " at " + std::to_string(r.x) + "," + std::to_string(r.y),
                          o);
    // The same pixels as the scene alone in a texture of the viewport's size.
    const Outcome alone = RunCase(scene, Fp32(kRadius));
    ASSERT_TRUE(alone.ran);
    const Diff d = Compare(o.gpu, alone.gpu, 0.0);
    EXPECT_EQ(d.worst, 0.0) << "the viewport's output depends on texels outside it";
}

INSTANTIATE_TEST_SUITE_P(
    Rects, ViewportRect,
    ::testing::Combine(::testing::ValuesIn(StressBackends()),
                       ::testing::Values(SubRect{17, 9, 1, 1}, SubRect{95, 0, 1, 37},
                                         SubRect{0, 63, 53, 1}, SubRect{40, 30, 2, 3},
                                         SubRect{89, 59, 7, 5}, SubRect{31, 23, 33, 17},
                                         SubRect{1, 1, 95, 63}, SubRect{0, 0, 96, 64})),
    WithBackend<SubRect>([](const ::testing::TestParamInfo<SubRect>& param) {
        const SubRect& r = param.param;
        return std::to_string(r.width) + "x" + std::to_string(r.height) + "_at_" +
               std::to_string(r.x) + "_" + std::to_string(r.y);
    }));

// 4096x4096: 28 s in the release build on the 2-core CI machine (ray casting 6 s, lavapipe 5 s,
// the reference the rest), 2.7 GB peak. Under AddressSanitizer the reference comparison took 107 s
// and peaked at 11 GB (shadow memory and quarantine), too much beside the other tests on a 24 GB
// machine. So the sanitizer builds check the GPU's output alone at this size (finite, in [0,1],
// sky exactly 1, nothing written outside the image), and the release build (or
// HBAO_STRESS_LARGE=1) also compares it with the reference.
TEST_P(OnBackend, Texture4096) {
    const bool withReference = !Sanitized() || LargeEnabled();
    const auto start = std::chrono::steady_clock::now();
    const DepthInput in = SceneOfSize(4096, 4096);
    const double scene =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    RunOptions options;
    options.reference = withReference;
    const Outcome o = RunCase(in, Fp32(kRadius), options);
    ASSERT_TRUE(o.ran);
    std::printf("  4096x4096: %.1f s in all: ray casting %.1f s, GPU %.1f s\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                scene, o.seconds);
    if (withReference) {
        CheckAgainstReference("texture 4096x4096", o);
    } else {
        CheckGpuHealth("texture 4096x4096 (sanitizers: GPU only)", o, "health only");
    }
}

INSTANTIATE_TEST_SUITE_P(Backends, OnBackend, ::testing::ValuesIn(StressBackends()), BackendOnly);

// 8192x8192 in every build: a buffer of sky, which needs no ray casting and no reference (its AO
// is exactly 1 everywhere), so the targets, dispatch extents and tile buffer of the largest size
// are allocated and run within CI's time. The ray-cast scene at this size against the reference
// took 140-170 s (30 s of it on the GPU) and 10.7 GB in the release build: that part runs with
// HBAO_STRESS_LARGE=1, and never under the sanitizers (four times the 11 GB that 4096x4096's
// reference comparison takes there).
class LargestTexture : public OnBackend {};

TEST_P(LargestTexture, Texture8192) {
    RunOptions options;
    options.outputFormat = OutputFormat::RGBA8;  // 256 MB instead of 1 GB to read back
    options.reference = false;
    const scenes::Camera camera = StressCamera(Convention::D3D, 0.1, 100.0, 1.0);
    DepthInput sky;
    sky.width = sky.height = 8192;
    sky.texels.assign(size_t{8192} * 8192, 1.0f);  // the far plane of a standard-depth buffer
    sky.desc.projection = scenes::ToProjection(camera);
    const Outcome s = RunCase(sky, Fp32(kRadius), options);
    ASSERT_TRUE(s.ran);
    std::printf("  8192x8192 of sky: %.1f s on the GPU\n", s.seconds);
    const size_t notOne = static_cast<size_t>(
        std::count_if(s.gpu.begin(), s.gpu.end(), [](double ao) { return ao != 1.0; }));
    EXPECT_EQ(notOne, 0u) << "8192x8192 of sky: " << notOne << " pixels are not 1";
    CheckGpuHealth("texture 8192x8192 rgba8, all sky", s, "exactly 1");

    if (LargeEnabled() && !Sanitized()) {
        const auto start = std::chrono::steady_clock::now();
        const DepthInput in = SceneOfSize(8192, 8192);
        options.reference = true;
        const Outcome o = RunCase(in, Fp32(kRadius), options);
        ASSERT_TRUE(o.ran);
        std::printf("  8192x8192: %.1f s in all, %.1f s on the GPU\n",
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                    o.seconds);
        CheckAgainstReference("texture 8192x8192 rgba8", o);
    }
}

// On Vulkan only, for CI time: the GL paths run the same 8192x8192 of sky as fast and in as much
// memory (80 s and 3.2 GB on GL compute against 76 s and 3.3 GB on Vulkan, release build, a busy
// 2-core machine), and the largest targets, dispatch extents and tile buffer of GL are the code
// Texture4096 already runs on both GL paths; two more of these would add minutes to the
// sanitizer builds, where each runs several times slower.
INSTANTIATE_TEST_SUITE_P(Backends, LargestTexture, ::testing::Values("Vulkan"), BackendOnly);

// ---------------------------------------------------------------------------------------------
// 6. All-sky buffers: exactly 1 everywhere, whatever the convention, type and storage. (Finite,
// in range and sky = 1 are checked by every run above.)

struct SkyCase {
    const char* name;
    Convention convention;
    DepthType type;
    DepthFormat format;
    float value;
    float minDepth = 0.0f, maxDepth = 1.0f;  // HardwareDepthsSubRange
};

void PrintTo(const SkyCase& c, std::ostream* os) {
    *os << c.name;
}

class AllSky : public StressOf<SkyCase> {};

scenes::Camera SkyCamera(Convention c) {
    switch (c) {
        case Convention::Orthographic:
            return scenes::LookAt(Convention::Orthographic, {-9, 12, -22}, {0, 1, 4}, 0, 1.5, 0.1,
                                  100, 20.0);
        case Convention::InfiniteFar:
            return StressCamera(Convention::GL, 0.1, kInf, 1.5);
        case Convention::ReversedInfinite:
            return StressCamera(Convention::ReversedZ, 0.1, kInf, 1.5);
        default:
            return StressCamera(c, 0.1, 100.0, 1.5);
    }
}

TEST_P(AllSky, GivesExactlyOne) {
    const SkyCase sc = Param();
    const scenes::Camera camera = SkyCamera(sc.convention);
    DepthInput in;
    in.width = kW;
    in.height = kH;
    in.texels.assign(size_t{kW} * kH, sc.value);
    in.format = sc.format;
    in.desc.type = sc.type;
    in.desc.projection = scenes::ToProjection(camera);
    if (sc.type == DepthType::HardwareDepthsSubRange) {
        in.desc.viewport = Viewport{true, 0, 0, kW, kH, sc.minDepth, sc.maxDepth};
    }
    for (DepthStorage storage : {DepthStorage::FP32, DepthStorage::FP16}) {
        Parameters p;
        p.radius = 2.0f;
        p.depthStorage = storage;
        const Outcome o = RunCase(in, p);
        ASSERT_TRUE(o.ran);
        const std::vector<double> ones(o.gpu.size(), 1.0);
        const Diff gpu = Compare(o.gpu, ones, 0.0), ref = Compare(o.ref, ones, 0.0);
        size_t sky = 0;
        for (uint8_t v : o.sky)
            sky += v;
        const std::string name =
            std::string(sc.name) + (storage == DepthStorage::FP16 ? " fp16" : " fp32");
        Row row{"",
                name,
                "exactly 1",
                gpu,
                0.0,
                true,
                o.Both(),
                gpu.over + ref.over == 0 && o.Both().Ok(),
                "reference: " + std::to_string(sky) + " of " + std::to_string(o.sky.size()) +
                    " sky, " + std::to_string(ref.over) + " px != 1"};
        EXPECT_TRUE(row.pass) << name << ": " << gpu.over << " GPU and " << ref.over
                              << " reference pixels are not exactly 1";
        EXPECT_EQ(sky, o.sky.size()) << name << ": the reference does not call it all sky";
        Record(row);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Buffers, AllSky,
    ::testing::Combine(
        ::testing::ValuesIn(StressBackends()),
        ::testing::Values(
            SkyCase{"d3d d32 1", Convention::D3D, DepthType::HardwareDepths, DepthFormat::D32,
                    1.0f},
            SkyCase{"gl d32 1", Convention::GL, DepthType::HardwareDepths, DepthFormat::D32, 1.0f},
            SkyCase{"vulkan d32 1", Convention::Vulkan, DepthType::HardwareDepths, DepthFormat::D32,
                    1.0f},
            SkyCase{"reversed d32 0", Convention::ReversedZ, DepthType::HardwareDepths,
                    DepthFormat::D32, 0.0f},
            SkyCase{"reversed-inf d32 0", Convention::ReversedInfinite, DepthType::HardwareDepths,
                    DepthFormat::D32, 0.0f},
            SkyCase{"gl-inf d32 1", Convention::InfiniteFar, DepthType::HardwareDepths,
                    DepthFormat::D32, 1.0f},
            SkyCase{"ortho d32 1", Convention::Orthographic, DepthType::HardwareDepths,
                    DepthFormat::D32, 1.0f},
            SkyCase{"d3d r32f 1.5", Convention::D3D, DepthType::HardwareDepths, DepthFormat::R32F,
                    1.5f},
            SkyCase{"d3d r32f NaN", Convention::D3D, DepthType::HardwareDepths, DepthFormat::R32F,
                    kNaN},
            SkyCase{"reversed r32f -1", Convention::ReversedZ, DepthType::HardwareDepths,
                    DepthFormat::R32F, -1.0f},
            SkyCase{"d3d subrange 0.75", Convention::D3D, DepthType::HardwareDepthsSubRange,
                    DepthFormat::D32, 0.75f, 0.25f, 0.75f},
            SkyCase{"reversed subrange 0.25", Convention::ReversedZ,
                    DepthType::HardwareDepthsSubRange, DepthFormat::D32, 0.25f, 0.25f, 0.75f},
            SkyCase{"view +Inf", Convention::D3D, DepthType::ViewDepths, DepthFormat::R32F,
                    kFloatInf},
            SkyCase{"view NaN", Convention::D3D, DepthType::ViewDepths, DepthFormat::R32F, kNaN},
            SkyCase{"view 0", Convention::D3D, DepthType::ViewDepths, DepthFormat::R32F, 0.0f},
            SkyCase{"view -1", Convention::D3D, DepthType::ViewDepths, DepthFormat::R32F, -1.0f},
            SkyCase{"view beyond far 101", Convention::D3D, DepthType::ViewDepths,
                    DepthFormat::R32F, 101.0f},
            SkyCase{"view FLT_MAX", Convention::D3D, DepthType::ViewDepths, DepthFormat::R32F,
                    FLT_MAX},
            SkyCase{"view reversed-inf +Inf", Convention::ReversedInfinite, DepthType::ViewDepths,
                    DepthFormat::R32F, kFloatInf})),
    WithBackend<SkyCase>([](const ::testing::TestParamInfo<SkyCase>& param) {
        std::string name = param.param.name;
        for (char& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        return name;
    }));

}  // namespace
}  // namespace hbao::testing
