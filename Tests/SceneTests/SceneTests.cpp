// The automated scene tests: one program runs every case of manifest.json through the
// mini-engine (its Vulkan renderer + the HBAO+ plugin with the validation layer on, or with
// `--rhi gl` its OpenGL renderer + the plugin's GL adapter with KHR_debug on) and compares each
// result with the backend's golden PNG (Goldens/vulkan/, Goldens/gl/). A failing case leaves its
// actual image and a difference heat map in the build tree. `--update-goldens` rewrites the goldens
// and the README's pictures instead: goldens change only when someone runs that on purpose.
#include <gtest/gtest.h>
#include <hbao_plugin/ConsoleCommands.h>
#include <hbao_plugin/ConsoleVariables.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "CommandLine.h"
#ifdef HBAO_D3D12_SCENES
#include "D3D12SceneRun.h"
#endif
#include "GLMiniEngine.h"
#include "ImageCompare.h"
#include "MiniEngine.h"
#include "PngReader.h"
#include "PngWriter.h"
#include "SceneFrameFile.h"

namespace hbao::scenetests {
namespace {

using mini::FrameRequest;
using mini::FrameResult;
using mini::GltfScene;
using mini::MiniEngine;

// "vulkan" or "gl" (main's --rhi). The README's pictures are the Vulkan goldens side by side.
std::string g_backend = "vulkan";
constexpr const char* kPictureBackend = "vulkan";
constexpr uint32_t kPairGap = 6;

struct SceneCase {
    std::string name, scene, camera, image, normals;
    uint32_t width = 0, height = 0;
    std::vector<std::pair<std::string, std::string>> cvars;
    bool expectAllOnes = false;
};

// gtest names a failing case by this, not by a dump of its bytes.
void PrintTo(const SceneCase& c, std::ostream* os) {
    *os << c.name;
}

struct Pair {
    std::string name, left, right, caption;
};

struct Manifest {
    Tolerance tolerance;
    std::vector<SceneCase> cases;
    std::vector<Pair> pairs;
    std::string error;  // non-empty: the manifest is broken, and why
};

std::string ManifestPath() {
    return std::string(HBAO_SCENE_TESTS_DIR) + "/manifest.json";
}
std::filesystem::path GoldenPath(const std::string& name, const std::string& backend = g_backend) {
    return std::filesystem::path(HBAO_SCENE_TESTS_DIR) / "Goldens" / backend / (name + ".png");
}
std::filesystem::path PicturePath(const std::string& name) {
    return std::filesystem::path(HBAO_SCENE_TESTS_DIR) / "Pictures" / (name + ".png");
}
std::filesystem::path OutputPath(const std::string& file) {
    return std::filesystem::path(HBAO_SCENE_TESTS_OUTPUT) / file;
}

// Values in the manifest are strings or numbers; both are read as text.
std::string Text(const nlohmann::json& value) {
    return value.is_string() ? value.get<std::string>() : value.dump();
}

Manifest LoadManifest() {
    Manifest m;
    std::ifstream file(ManifestPath());
    if (!file) {
        m.error = ManifestPath() + ": cannot open";
        return m;
    }
    const nlohmann::json j = nlohmann::json::parse(file, nullptr, false);
    if (j.is_discarded()) {
        m.error = ManifestPath() + ": not valid JSON";
        return m;
    }
    try {
        m.tolerance.maxAbsDifference = j.at("tolerance").at("maxAbsDifference").get<int>();
        m.tolerance.allowedFraction = j.at("tolerance").at("allowedFraction").get<double>();
        const nlohmann::json& defaults = j.at("defaults");
        for (const nlohmann::json& c : j.at("cases")) {
            SceneCase s;
            const auto field = [&](const char* key) {
                return Text(c.contains(key) ? c.at(key) : defaults.at(key));
            };
            s.name = c.at("name").get<std::string>();
            s.scene = field("scene");
            s.camera = field("camera");
            s.image = field("image");
            s.normals = field("normals");
            s.width = static_cast<uint32_t>(std::stoul(field("width")));
            s.height = static_cast<uint32_t>(std::stoul(field("height")));
            s.expectAllOnes = c.value("expectAllOnes", false);
            for (const auto& [name, value] : c.at("cvars").items())
                s.cvars.emplace_back(name, Text(value));
            if (s.image != "ao" && s.image != "composite" && s.image != "normals")
                throw std::runtime_error("case " + s.name +
                                         ": image must be ao, composite or normals");
            m.cases.push_back(std::move(s));
        }
        for (const nlohmann::json& p : j.at("pairs")) {
            m.pairs.push_back({p.at("name").get<std::string>(), p.at("left").get<std::string>(),
                               p.at("right").get<std::string>(),
                               p.at("caption").get<std::string>()});
        }
    } catch (const std::exception& e) {
        m.error = ManifestPath() + ": " + e.what();
    }
    return m;
}

const Manifest& TheManifest() {
    static const Manifest manifest = LoadManifest();
    return manifest;
}

std::string ScenePath(const std::string& scene) {
    if (scene == "courtyard") return mini::BundledScenePath();
    if (scene.rfind("assimp:", 0) == 0)
        return std::string(HBAO_ASSIMP_MODELS) + "/" + scene.substr(7);
    return std::string(HBAO_SOURCE_DIR) + "/" + scene;
}

// The image a case is judged by: its main view, its debug view, or the AO view as grey.
Image<Float4> CaseImage(const SceneCase& c, const mini::FrameImages& images) {
    if (c.image == "composite") return images.composite;
    if (c.image == "normals") return images.debugNormals;
    Image<Float4> grey(c.width, c.height);
    for (size_t i = 0; i < grey.texels.size(); ++i) {
        const float a = static_cast<float>(images.ao.texels[i]);
        grey.texels[i] = {a, a, a, 1.0f};
    }
    return grey;
}

// The largest difference of R, G and B over two images of one size, and where (the texel).
double LargestRgbDifference(const Image<Float4>& a, const Image<Float4>& b, size_t* where) {
    double largest = 0.0;
    *where = 0;
    for (size_t i = 0; i < a.texels.size(); ++i) {
        const Float4 &x = a.texels[i], &y = b.texels[i];
        const double d = std::max({double(std::abs(x.r - y.r)), double(std::abs(x.g - y.g)),
                                   double(std::abs(x.b - y.b))});
        if (d > largest) {
            largest = d;
            *where = i;
        }
    }
    return largest;
}

// One engine for the whole run, with the validation layer on; scenes loaded once each.
class Engine {
public:
    static Engine& Get() {
        static Engine engine(g_backend);
        return engine;
    }
    explicit Engine(const std::string& backend) : backend_(backend) {
        mini::MainOptions options;
        options.validation = true;
        mini::EngineOptions e = mini::MakeEngineOptions(options, false, {});
        e.printInfo = false;
        try {
            if (backend == "gl") {
                engine_ = std::make_unique<mini::GLMiniEngine>(e);
            } else {
                engine_ = std::make_unique<MiniEngine>(e);
            }
        } catch (const std::exception& ex) {
            error_ = ex.what();
        }
    }
    mini::FrameEngine* engine() { return engine_.get(); }
    const std::string& error() const { return error_; }

    // Renders a case; false with *why on any refusal.
    bool Render(const SceneCase& c, Image<Float4>* out, std::string* why) {
        CaseFrame frame;
        if (!RenderFrame(c, false, &frame, why)) return false;
        *out = CaseImage(c, frame.result.images);
        return true;
    }

    // A case's frame with what it was made from: the request (camera, size, normals) and the
    // plugin's settings for it.
    struct CaseFrame {
        FrameRequest request;
        plugin::ViewSettings settings;
        FrameResult result;
    };
    bool RenderFrame(const SceneCase& c, bool readBackNormals, CaseFrame* frame, std::string* why) {
        if (!engine_) {
            *why = "the engine did not start: " + error_;
            return false;
        }
        const std::string path = ScenePath(c.scene);
        if (path != loadedScene_) {
            GltfScene scene;
            if (!mini::LoadScene(path, &scene, why)) return false;
            engine_->LoadScene(scene);
            scene_ = std::move(scene);
            loadedScene_ = path;
        }
        plugin::ConsoleRegistry& console = engine_->Plugin().Console();
        console.ResetToDefaults();
        // A case's variables are one change, as an ini file's are (a JSON object has no order,
        // and a feature may come before the value it needs): set together, then their
        // combination checked.
        const plugin::SetResult set = console.SetAll(c.cvars, plugin::SetBy::Console);
        if (!set.ok) {
            *why = "cvars: " + set.message;
            return false;
        }
        frame->settings = console.Snapshot();
        FrameRequest& request = frame->request;
        if (!mini::ChooseCamera(scene_, c.camera, double(c.width) / c.height, &request.camera, why))
            return false;
        request.width = c.width;
        request.height = c.height;
        request.gbufferNormals = c.normals == "gbuffer";
        request.composite = c.image == "composite";
        request.debugNormals = c.image == "normals";
        request.readBack = true;
        request.readBackNormals = readBackNormals;
        frame->result = engine_->RenderFrame(request);
        if (!frame->result.status) {
            *why = std::string(StatusName(frame->result.status.status)) + ": " +
                   frame->result.status.detail;
            return false;
        }
        const std::vector<std::string> messages = engine_->DriverMessages();
        if (messages.size() > reportedMessages_) {
            *why = (backend_ == "gl" ? "GL debug output: " : "validation layer: ") +
                   messages[reportedMessages_];
            reportedMessages_ = messages.size();
            return false;
        }
        return true;
    }

private:
    std::string backend_;
    std::unique_ptr<mini::FrameEngine> engine_;
    std::string error_;
    std::string loadedScene_;
    GltfScene scene_;
    size_t reportedMessages_ = 0;
};

bool WriteImage(const std::filesystem::path& path, const Image<Float4>& image) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    return mini::WriteRgb(path.string(), image);
}

class SceneCaseTest : public ::testing::TestWithParam<SceneCase> {};

TEST_P(SceneCaseTest, MatchesTheGolden) {
    const SceneCase& c = GetParam();
    Image<Float4> actual;
    std::string why;
    ASSERT_TRUE(Engine::Get().Render(c, &actual, &why)) << c.name << ": " << why;
    if (c.expectAllOnes) {
        size_t notOne = 0;
        for (const Float4& t : actual.texels)
            notOne += t.r != 1.0f;
        EXPECT_EQ(notOne, 0u) << c.name << ": AO should be 1 everywhere";
    }
    Image<Float4> golden;
    if (!mini::ReadPng(GoldenPath(c.name).string(), &golden, &why)) {
        WriteImage(OutputPath(c.name + ".actual.png"), actual);
        FAIL() << "no golden for " << c.name << " (" << why
               << "); after checking the image, refresh with Tests/SceneTests/refresh-goldens.sh";
    }
    const Tolerance& tolerance = TheManifest().tolerance;
    const Comparison result = Compare(actual, golden, tolerance);
    if (!result.Passes(tolerance)) {
        const auto actualPath = OutputPath(c.name + ".actual.png");
        const auto diffPath = OutputPath(c.name + ".diff.png");
        WriteImage(actualPath, actual);
        WriteImage(diffPath, DifferenceHeatMap(actual, golden, tolerance));
        ADD_FAILURE() << c.name << ": " << result.Describe(tolerance)
                      << "\n  actual: " << actualPath.string()
                      << "\n  difference: " << diffPath.string()
                      << "\n  golden: " << GoldenPath(c.name).string();
    }
}

std::vector<SceneCase> Cases() {
    return TheManifest().cases;
}

INSTANTIATE_TEST_SUITE_P(Manifest, SceneCaseTest, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<SceneCase>& param) {
                             std::string name = param.param.name;
                             for (char& ch : name)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return name;
                         });

TEST(SceneManifest, IsWellFormed) {
    const Manifest& m = TheManifest();
    ASSERT_TRUE(m.error.empty()) << m.error;
    EXPECT_FALSE(m.cases.empty());
    std::map<std::string, int> seen;
    for (const SceneCase& c : m.cases)
        EXPECT_EQ(++seen[c.name], 1) << "duplicate case " << c.name;
    for (const Pair& p : m.pairs) {
        EXPECT_TRUE(seen.count(p.left)) << p.name << ": no case " << p.left;
        EXPECT_TRUE(seen.count(p.right)) << p.name << ": no case " << p.right;
    }
}

// The same cases on both backends, rendered now: GL (llvmpipe through EGL) and Vulkan (lavapipe)
// agree within 2/255 on every pixel. Each backend is held to its own goldens with the
// manifest's tolerance; this bounds how far the two may drift apart.
TEST(SceneBackends, VulkanAndGLAgreeWithinTwo255ths) {
    Engine vulkan("vulkan"), gl("gl");
    double worst = 0.0;
    std::string worstCase;
    size_t differing = 0;
    for (const SceneCase& c : TheManifest().cases) {
        Image<Float4> a, b;
        std::string why;
        ASSERT_TRUE(vulkan.Render(c, &a, &why)) << c.name << " on Vulkan: " << why;
        ASSERT_TRUE(gl.Render(c, &b, &why)) << c.name << " on GL: " << why;
        ASSERT_EQ(a.texels.size(), b.texels.size()) << c.name;
        size_t where = 0;
        const double caseWorst = LargestRgbDifference(a, b, &where);
        differing += caseWorst > 0.0;
        if (caseWorst > worst) {
            worst = caseWorst;
            worstCase = c.name;
        }
        EXPECT_LE(caseWorst, 2.0 / 255.0 + 1e-6)
            << c.name << ": GL and Vulkan differ by " << caseWorst * 255.0 << "/255";
    }
    std::printf("  %zu cases: %zu differ at all, the largest difference %.2f/255 (%s)\n",
                TheManifest().cases.size(), differing, worst * 255.0, worstCase.c_str());
}

// Every case with the AO enabled, as the Vulkan engine rendered it, written for the Windows
// build's D3D11 scene test (Tests/Windows: WindowsD3D11.SceneFramesAgreeWithVulkan, under wine),
// which cannot run Vulkan itself: the plugin's inputs, camera and parameters, and the image the
// case is judged by. Each file is read back and must hold what was written.
TEST(SceneExport, VulkanFramesForTheD3D11Comparison) {
    Engine vulkan("vulkan");
    const std::filesystem::path dir = HBAO_SCENE_FRAMES_DIR;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    size_t written = 0;
    for (const SceneCase& c : TheManifest().cases) {
        Engine::CaseFrame frame;
        std::string why;
        ASSERT_TRUE(vulkan.RenderFrame(c, true, &frame, &why)) << c.name << " on Vulkan: " << why;
        if (!frame.settings.enable) continue;  // the plugin drew nothing: no view to compare
        const mini::FrameImages& images = frame.result.images;
        SceneFrameFile f;
        f.width = c.width;
        f.height = c.height;
        f.projection = frame.request.camera.ForLibrary();
        f.worldToView = frame.request.camera.WorldToViewForLibrary();
        f.parameters = frame.settings.parameters;
        f.renderMask = frame.settings.debugView;
        f.givenNormals = frame.request.gbufferNormals ? 1u : 0u;
        if (c.image == "normals") {
            f.view = SceneFrameFile::View::DebugNormals;
            f.renderMask = RenderMask::DebugNormals;
        } else if (c.image == "composite") {
            f.view = SceneFrameFile::View::Composite;
        }
        f.depth.assign(images.depth.texels.begin(), images.depth.texels.end());
        f.secondDepth.assign(images.secondDepth.texels.begin(), images.secondDepth.texels.end());
        const auto rgba = [](const Image<Float4>& image, std::vector<float>* out) {
            for (const Float4& t : image.texels)
                out->insert(out->end(), {t.r, t.g, t.b, t.a});
        };
        if (f.givenNormals != 0) rgba(images.normals, &f.normals);
        rgba(images.lit, &f.lit);
        rgba(CaseImage(c, images), &f.vulkan);
        const std::string path = (dir / (c.name + ".frame")).string();
        ASSERT_TRUE(WriteSceneFrame(path, f, &why)) << why;
        SceneFrameFile back;
        ASSERT_TRUE(ReadSceneFrame(path, &back, &why)) << why;
        EXPECT_EQ(back.vulkan, f.vulkan) << path;
        EXPECT_EQ(back.depth, f.depth) << path;
        ++written;
    }
    EXPECT_GT(written, 0u);
    std::printf("  %zu cases written to %s\n", written, dir.string().c_str());
}

#ifdef HBAO_D3D12_SCENES
// Every case through the D3D12 context on the Vulkan engine's inputs for it (its depth buffers,
// G-buffer normals, camera and the plugin's parameters), agreeing with what the plugin drew on
// Vulkan within 2/255 on every pixel: the AO view's AO, the main view's and the debug view's
// colours.
TEST(SceneBackends, D3D12AgreesWithVulkanWithinTwo255ths) {
    // The D3D12 device first: the validation layer reads its settings (the log the D3D12 test
    // device reads) once per process, when the process's first instance loads it. CTest runs
    // this test in a process of its own.
    D3D12SceneRunner d3d12;
    ASSERT_TRUE(d3d12.error().empty()) << d3d12.error();
    Engine vulkan("vulkan");
    double worst = 0.0;
    std::string worstCase;
    size_t compared = 0;
    for (const SceneCase& c : TheManifest().cases) {
        Engine::CaseFrame frame;
        std::string why;
        ASSERT_TRUE(vulkan.RenderFrame(c, true, &frame, &why)) << c.name << " on Vulkan: " << why;
        // With r.HBAO.Enable 0 the plugin draws nothing: there is no view to compare.
        if (!frame.settings.enable) continue;
        D3D12SceneInputs in;
        in.images = &frame.result.images;
        in.projection = frame.request.camera.ForLibrary();
        in.givenNormals = frame.request.gbufferNormals;
        in.worldToView = frame.request.camera.WorldToViewForLibrary();
        in.parameters = frame.settings.parameters;
        in.renderMask = frame.settings.debugView;
        if (c.image == "normals") {
            in.view = D3D12SceneInputs::View::DebugNormals;
            in.renderMask = RenderMask::DebugNormals;
        } else if (c.image == "composite") {
            in.view = D3D12SceneInputs::View::Composite;
        }
        Image<Float4> d3d12Image;
        if (!d3d12.Render(in, &d3d12Image, &why)) {
            ADD_FAILURE() << c.name << " on D3D12: " << why;
            continue;
        }
        // Both as the case is judged: the AO view's red channel as grey.
        const Image<Float4> vulkanImage = CaseImage(c, frame.result.images);
        if (in.view == D3D12SceneInputs::View::AO)
            for (Float4& t : d3d12Image.texels)
                t = {t.r, t.r, t.r, 1.0f};
        ASSERT_EQ(d3d12Image.texels.size(), vulkanImage.texels.size()) << c.name;
        size_t worstTexel = 0;
        const double caseWorst = LargestRgbDifference(d3d12Image, vulkanImage, &worstTexel);
        ++compared;
        if (caseWorst > worst) {
            worst = caseWorst;
            worstCase = c.name;
        }
        if (caseWorst > 2.0 / 255.0 + 1e-6) {
            // The two images and where they differ, beside the golden test's outputs.
            const auto d3d12Path = OutputPath(c.name + ".d3d12.png");
            const auto diffPath = OutputPath(c.name + ".d3d12-vs-vulkan.png");
            WriteImage(d3d12Path, d3d12Image);
            WriteImage(diffPath, DifferenceHeatMap(d3d12Image, vulkanImage, Tolerance{2, 0.0}));
            ADD_FAILURE() << c.name << ": D3D12 and Vulkan differ by " << caseWorst * 255.0
                          << "/255 at (" << worstTexel % c.width << ", " << worstTexel / c.width
                          << ")\n  D3D12: " << d3d12Path.string()
                          << "\n  difference: " << diffPath.string();
        }
    }
    std::printf("  %zu cases compared: the largest difference %.2f/255 (%s)\n", compared,
                worst * 255.0, worstCase.c_str());
}
#endif

// The first pass is timed from its own start when the scene was rendered just before in the same
// command buffer. lavapipe takes a timestamp only at its next flush but runs a dispatch at once,
// so without a flush after the start stamp (a barrier) LinearizeDepth read 0.02 ms beside
// CoarseAO's 13 ms: a share of 0.002. Measured shares with the barrier: lavapipe 0.25 to 0.35,
// H100 0.15; the bound, 0.03, sits between with a margin both ways. Vulkan only: on GL, llvmpipe's
// rasterizer threads take the start stamp while the first dispatch keeps every core busy, and it
// still races there (shares 0.004 to 0.35 seen); waiting for it with glFinish made llvmpipe's
// compute path 30 % slower, so GL keeps its glFlush and this is left open.
TEST(FrameTimings, TheFirstPassIsTimedAfterTheSceneRender) {
    Engine engine("vulkan");
    ASSERT_NE(engine.engine(), nullptr) << engine.error();
    GltfScene scene;
    std::string why;
    ASSERT_TRUE(mini::LoadScene(mini::BundledScenePath(), &scene, &why)) << why;
    engine.engine()->LoadScene(scene);
    FrameRequest request;
    request.width = 320;
    request.height = 180;
    ASSERT_TRUE(mini::ChooseCamera(scene, "overview", 320.0 / 180.0, &request.camera, &why)) << why;
    FrameResult frame;
    for (int i = 0; i < 3; ++i) {
        frame = engine.engine()->RenderFrame(request);
        ASSERT_TRUE(frame.status.Ok()) << frame.status.detail;
    }
    ASSERT_TRUE(frame.timings.valid);
    double linearize = -1.0, coarse = -1.0;
    for (uint32_t i = 0; i < frame.timings.count; ++i) {
        const std::string pass = frame.timings.passes[i].pass;
        if (pass == "LinearizeDepth") linearize = frame.timings.passes[i].milliseconds;
        if (pass == "CoarseAO") coarse = frame.timings.passes[i].milliseconds;
    }
    ASSERT_GT(coarse, 0.0);
    EXPECT_GT(linearize, 0.03 * coarse)
        << "LinearizeDepth " << linearize << " ms, CoarseAO " << coarse << " ms";
    std::printf("  Vulkan: LinearizeDepth %.3f ms, CoarseAO %.3f ms (share %.3f)\n", linearize,
                coarse, linearize / coarse);
}

// Every r.HBAO.* variable is set to a value other than its default by at least one case: a new
// variable without a scene test fails here.
TEST(SceneManifest, SetsEveryConsoleVariableToANonDefaultValue) {
    const plugin::ViewSettings defaults;
    for (const plugin::ConsoleVariable& v : plugin::ConsoleVariables()) {
        bool covered = false;
        for (const SceneCase& c : TheManifest().cases) {
            for (const auto& [name, value] : c.cvars) {
                if (!plugin::EqualsIgnoringCase(name, v.name)) continue;
                plugin::ViewSettings set = defaults;
                covered |= plugin::SetConsoleVariable(set, name, value).ok &&
                           v.get(set) != v.get(defaults);
            }
        }
        EXPECT_TRUE(covered) << v.name << " is not set to a non-default value by any case";
    }
}

// The README's pictures are the goldens side by side: a refreshed golden without refreshed
// pictures (or the reverse) fails here.
TEST(ScenePictures, AreTheGoldensSideBySide) {
    for (const Pair& p : TheManifest().pairs) {
        Image<Float4> left, right, picture;
        std::string why;
        ASSERT_TRUE(mini::ReadPng(GoldenPath(p.left, kPictureBackend).string(), &left, &why))
            << why;
        ASSERT_TRUE(mini::ReadPng(GoldenPath(p.right, kPictureBackend).string(), &right, &why))
            << why;
        ASSERT_TRUE(mini::ReadPng(PicturePath(p.name).string(), &picture, &why)) << why;
        const Comparison c = Compare(picture, SideBySide(left, right, kPairGap), Tolerance{0, 0.0});
        EXPECT_TRUE(c.Passes(Tolerance{0, 0.0})) << p.name << ": " << c.Describe(Tolerance{0, 0.0});
    }
}

int UpdateGoldens() {
    const Manifest& m = TheManifest();
    if (!m.error.empty()) {
        std::fprintf(stderr, "error: %s\n", m.error.c_str());
        return 2;
    }
    int failures = 0;
    for (const SceneCase& c : m.cases) {
        Image<Float4> image;
        std::string why;
        if (!Engine::Get().Render(c, &image, &why)) {
            std::fprintf(stderr, "error: %s: %s\n", c.name.c_str(), why.c_str());
            ++failures;
            continue;
        }
        if (!WriteImage(GoldenPath(c.name), image)) ++failures;
        std::printf("golden %s\n", GoldenPath(c.name).string().c_str());
    }
    if (g_backend != kPictureBackend) return failures == 0 ? 0 : 1;
    for (const Pair& p : m.pairs) {
        Image<Float4> left, right;
        std::string why;
        if (!mini::ReadPng(GoldenPath(p.left).string(), &left, &why) ||
            !mini::ReadPng(GoldenPath(p.right).string(), &right, &why)) {
            std::fprintf(stderr, "error: %s: %s\n", p.name.c_str(), why.c_str());
            ++failures;
            continue;
        }
        if (!WriteImage(PicturePath(p.name), SideBySide(left, right, kPairGap))) ++failures;
        std::printf("picture %s\n", PicturePath(p.name).string().c_str());
    }
    return failures == 0 ? 0 : 1;
}

}  // namespace
}  // namespace hbao::scenetests

int main(int argc, char** argv) {
    // --rhi vulkan|gl chooses the backend (and its goldens); the rest is GoogleTest's.
    std::vector<char*> args;
    bool update = false;
    for (int i = 0; i < argc; ++i) {
        if (std::strcmp(argv[i], "--rhi") == 0 && i + 1 < argc) {
            hbao::scenetests::g_backend = argv[++i];
            if (hbao::scenetests::g_backend != "vulkan" && hbao::scenetests::g_backend != "gl") {
                std::fprintf(stderr, "error: --rhi %s: vulkan or gl\n", argv[i]);
                return 2;
            }
            continue;
        }
        update |= std::strcmp(argv[i], "--update-goldens") == 0;
        args.push_back(argv[i]);
    }
    if (update) return hbao::scenetests::UpdateGoldens();
    argc = static_cast<int>(args.size());
    args.push_back(nullptr);  // argv[argc] is null, as GoogleTest's flag parser relies on
    argv = args.data();
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
