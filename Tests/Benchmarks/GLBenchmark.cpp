// The Vulkan benchmark's twin on OpenGL (Tests/Benchmarks/VulkanBenchmark.cpp): GPU time per pass
// and in total (the GL backend's timestamp queries, GetCallTimings), median over many frames after
// warm-up, for the same configurations over the same procedural scene and cameras (in the GL
// convention), each on both GL paths in the same run: compute (GL 4.3+) and the fragment path
// forced on the same context (ContextCreateInfo::forceFragmentPath), so the table gives their
// ratio. The Vulkan benchmark's two baselines (classic HBAO and the copy floor, the same GLSL,
// compiled here as GL compute shaders) are measured in the same run with the same kind of
// timestamps, so figures compare across machines as ratios ("x copy").
//
// Frames go in batches (--batch): one unmeasured frame, then the measured ones back to back, one
// glFinish, then every call's timings. The two paths take turns batch by batch (and so do the two
// baselines), so that both see the same load on a shared machine. "wall ms" is the CPU's elapsed
// time per frame of those batches, glFinish included: on a software rasterizer, the cost of a
// frame as the application sees it. "context MB" is all the GPU memory the path's context holds
// at that point, the targets of every size it keeps (up to TargetCache's kMaxSets) included. Not a
// test: figures only; but any KHR_debug message the device records is printed and makes it exit
// with status 1.
#include <hbao/GL.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "BaselineGLSL.h"
#include "BenchmarkViews.h"
#include "Core/FrameConstants.h"
#include "Core/FrameSetup.h"
#include "Core/ShaderVariants.h"
#include "GLTestDevice.h"
#include "ProceduralScene.h"
#include "RHI/GL/GLShaders.h"

namespace {

using hbao::testing::GLTestDevice;
using hbao::testing::Median;

struct Row {
    std::string size, config, path;
    double total = 0.0;
    double wall = 0.0;  // CPU ms per frame of the whole batch, glFinish included
    std::map<std::string, double> passes;
    double memoryMB = 0.0;
};

// Prints every KHR_debug message (and helper error) the device recorded; true when there was none.
bool NoMessages(const GLTestDevice& d, const std::string& where) {
    if (d.messages().empty()) return true;
    std::fprintf(stderr, "error: %zu GL debug message(s) during %s:\n", d.messages().size(),
                 where.c_str());
    for (const std::string& m : d.messages())
        std::fprintf(stderr, "  %s\n", m.c_str());
    return false;
}

// The timer-query entry points the device's table does not carry.
struct TimerQueries {
    PFNGLGENQUERIESPROC GenQueries = nullptr;
    PFNGLDELETEQUERIESPROC DeleteQueries = nullptr;
    PFNGLQUERYCOUNTERPROC QueryCounter = nullptr;
    PFNGLGETQUERYOBJECTUI64VPROC GetQueryObjectui64v = nullptr;
    bool Load() {
        const auto load = [](auto* f, const char* name) {
            *f = reinterpret_cast<std::remove_pointer_t<decltype(f)>>(
                GLTestDevice::GetProcAddress(name, nullptr));
            return *f != nullptr;
        };
        return load(&GenQueries, "glGenQueries") && load(&DeleteQueries, "glDeleteQueries") &&
               load(&QueryCounter, "glQueryCounter") &&
               load(&GetQueryObjectui64v, "glGetQueryObjectui64v");
    }
};

// A baseline compute shader of Tests/Benchmarks (Vulkan GLSL) as a GL 4.3 program: the GL
// backend's HBAOCommon.glsl (HBAO_GL, every switch at the default the list declares, as the Vulkan
// baselines run without specialisation), then the shader's own text without its #version and
// include lines and with the Vulkan-only "set = 0, " taken out of its layouts.
class Baseline {
public:
    Baseline(const GLTestDevice& d, const TimerQueries& t, const char* glsl) : d_(d), t_(t) {
        std::string common;
        if (!hbao::gl::BuildShaderSource("HBAOCommon.glsl", "", "", &common, &error_)) return;
        std::string source = "#version 430 core\n#define HBAO_GL 1\n";
        // Every switch at its default, from the core's one list (Shaders/HBAOSwitches.h).
        const hbao::core::SwitchValues defaults = hbao::core::DefaultSwitchValues();
        for (uint32_t i = 0; i < hbao::core::kSwitchCount; ++i) {
            const hbao::core::SwitchInfo& info = hbao::core::Switches()[i];
            source += std::string("#define ") + info.name + "_VALUE " +
                      (info.isBool ? (defaults.values[i] != 0 ? "true" : "false")
                                   : std::to_string(defaults.values[i])) +
                      "\n";
        }
        source += common;
        std::string body = glsl;
        for (size_t at = 0; (at = body.find("set = 0, ", at)) != std::string::npos;)
            body.erase(at, std::strlen("set = 0, "));
        size_t start = 0;
        while (start < body.size()) {
            size_t end = body.find('\n', start);
            if (end == std::string::npos) end = body.size();
            const std::string line = body.substr(start, end - start);
            const bool drop = line.rfind("#version", 0) == 0 || line.rfind("#extension", 0) == 0 ||
                              line.rfind("#include", 0) == 0;
            source += (drop ? std::string() : line) + "\n";
            start = end + 1;
        }
        const auto& gl = d_.gl();
        const GLuint shader = gl.CreateShader(GL_COMPUTE_SHADER);
        const char* text = source.c_str();
        gl.ShaderSource(shader, 1, &text, nullptr);
        gl.CompileShader(shader);
        GLint ok = GL_FALSE;
        gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        char log[1024] = {};
        if (ok != GL_TRUE) {
            gl.GetShaderInfoLog(shader, sizeof(log), nullptr, log);
            error_ = std::string("compiling: ") + log;
            gl.DeleteShader(shader);
            return;
        }
        program_ = gl.CreateProgram();
        gl.AttachShader(program_, shader);
        gl.LinkProgram(program_);
        gl.DeleteShader(shader);
        gl.GetProgramiv(program_, GL_LINK_STATUS, &ok);
        if (ok != GL_TRUE) {
            gl.GetProgramInfoLog(program_, sizeof(log), nullptr, log);
            error_ = std::string("linking: ") + log;
            return;
        }
        // The dispatches cover the image in the shader's own workgroups.
        gl.GetProgramiv(program_, GL_COMPUTE_WORK_GROUP_SIZE, group_);
    }
    ~Baseline() {
        if (program_ != 0) d_.gl().DeleteProgram(program_);
        if (!queries_.empty())
            t_.DeleteQueries(static_cast<GLsizei>(queries_.size()), queries_.data());
    }
    Baseline(const Baseline&) = delete;
    Baseline& operator=(const Baseline&) = delete;
    const std::string& error() const { return error_; }

    // Runs the shader `runs` times back to back over the viewport, a timestamp before and after
    // each dispatch, waits, and returns each run's milliseconds.
    std::vector<double> Run(GLuint constants, GLuint depth, GLuint out, uint32_t width,
                            uint32_t height, uint32_t runs) {
        const auto& gl = d_.gl();
        if (queries_.size() < 2 * size_t{runs}) {
            if (!queries_.empty())
                t_.DeleteQueries(static_cast<GLsizei>(queries_.size()), queries_.data());
            queries_.resize(2 * size_t{runs});
            t_.GenQueries(static_cast<GLsizei>(queries_.size()), queries_.data());
        }
        gl.UseProgram(program_);
        gl.BindBufferBase(GL_UNIFORM_BUFFER, 0, constants);
        gl.ActiveTexture(GL_TEXTURE1);  // inputDepth: binding 1
        gl.BindTexture(GL_TEXTURE_2D, depth);
        gl.BindImageTexture(7, out, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);  // outputImage
        gl.MemoryBarrier(GL_ALL_BARRIER_BITS);
        for (uint32_t i = 0; i < runs; ++i) {
            t_.QueryCounter(queries_[2 * i], GL_TIMESTAMP);
            const auto gx = static_cast<uint32_t>(group_[0]), gy = static_cast<uint32_t>(group_[1]);
            gl.DispatchCompute((width + gx - 1) / gx, (height + gy - 1) / gy, 1);
            t_.QueryCounter(queries_[2 * i + 1], GL_TIMESTAMP);
            gl.MemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        }
        gl.Finish();
        std::vector<double> ms;
        for (uint32_t i = 0; i < runs; ++i) {
            GLuint64 begin = 0, end = 0;
            t_.GetQueryObjectui64v(queries_[2 * i], GL_QUERY_RESULT, &begin);
            t_.GetQueryObjectui64v(queries_[2 * i + 1], GL_QUERY_RESULT, &end);
            ms.push_back(static_cast<double>(end - begin) * 1e-6);
        }
        gl.BindImageTexture(7, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
        gl.BindTexture(GL_TEXTURE_2D, 0);
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindBufferBase(GL_UNIFORM_BUFFER, 0, 0);
        gl.UseProgram(0);
        return ms;
    }

private:
    const GLTestDevice& d_;
    const TimerQueries& t_;
    std::string error_;
    GLuint program_ = 0;
    GLint group_[3] = {1, 1, 1};
    std::vector<GLuint> queries_;
};

// A pass whose median reads as (next to) nothing while the frame took time: its timestamps were
// not taken around its work. (llvmpipe takes a timestamp when it rasterizes the scene it binned
// it in, while a compute dispatch runs at once: a timestamp before a dispatch may be taken after
// it. On the compute path the first pass reads 0 ms and is missing from the total; "wall ms"
// still holds it.)
bool Unmeasured(double passMs, double wallMs) {
    return wallMs > 0.0 && passMs < 1e-3 * wallMs;
}

std::string JsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) >= 0x20) out += c;
    }
    return out + "\"";
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "HBAO+ GL benchmark: GPU time per pass on the compute and fragment paths against two "
        "baselines"};
    std::vector<std::string> sizes = {"1920x1080", "3840x2160"};
    int frames = 60, warmup = 10, batchFrames = 10;
    std::string json = "gl_benchmark.json";
    app.add_option("--size", sizes, "WxH, repeatable");
    app.add_option("--frames", frames, "measured frames per configuration")
        ->check(CLI::Range(1, 10000));
    app.add_option("--warmup", warmup, "frames before measuring")->check(CLI::Range(0, 10000));
    app.add_option("--batch", batchFrames,
                   "measured frames per batch (the paths, and the baselines, take turns)")
        ->check(CLI::Range(1, 10000));
    app.add_option("--json", json, "where to write the figures");
    CLI11_PARSE(app, argc, argv);

    GLTestDevice d(4, 5);
    if (!d.ok()) {
        std::fprintf(stderr, "error: %s\n", d.error().c_str());
        return 1;
    }
    const auto& gl = d.gl();
    const auto glString = [&](GLenum name) {
        const GLubyte* s = gl.GetString(name);
        return s != nullptr ? std::string(reinterpret_cast<const char*>(s)) : std::string();
    };
    const std::string renderer = glString(GL_RENDERER), version = glString(GL_VERSION);
    std::printf("device: %s\nGL_VERSION: %s\n", renderer.c_str(), version.c_str());
    TimerQueries timer;
    if (!timer.Load()) {
        std::fprintf(stderr, "error: no timer-query entry points (GL_ARB_timer_query)\n");
        return 1;
    }

    // One context per path on the same GL context; the compute path needs GL 4.3.
    const bool hasCompute = d.majorVersion() * 10 + d.minorVersion() >= 43;
    struct Path {
        const char* name;
        hbao::gl::Context* context = nullptr;
    };
    std::vector<Path> paths;
    if (hasCompute) paths.push_back({"compute"});
    paths.push_back({"fragment"});
    for (Path& path : paths) {
        hbao::gl::ContextCreateInfo info;
        info.getProcAddress = &GLTestDevice::GetProcAddress;
        info.enableTimestamps = true;
        // One query set per call of a batch, its unmeasured first frame included.
        info.maxCallsInFlight = static_cast<uint32_t>(batchFrames + 1);
        info.forceFragmentPath = std::strcmp(path.name, "fragment") == 0;
        const hbao::Result r = hbao::gl::CreateContext(info, &path.context);
        if (!r) {
            std::fprintf(stderr, "error: CreateContext (%s path): %s\n", path.name, r.detail);
            return 1;
        }
    }
    std::printf("paths: %s\n", hasCompute ? "compute, fragment (forced)"
                                          : "fragment only (no GL 4.3: no compute path)");
    std::unique_ptr<Baseline> classic, copy;
    if (hasCompute) {
        classic = std::make_unique<Baseline>(d, timer, kGlsl_ClassicHBAO);
        copy = std::make_unique<Baseline>(d, timer, kGlsl_CopyDepth);
        for (const Baseline* b : {classic.get(), copy.get()}) {
            if (!b->error().empty()) {
                std::fprintf(stderr, "error: baseline shader: %s\n", b->error().c_str());
                return 1;
            }
        }
    }
    // The baselines' constants.
    GLuint ubo = 0;
    gl.GenBuffers(1, &ubo);
    if (!NoMessages(d, "set-up")) return 1;

    std::vector<Row> rows;
    for (const std::string& size : sizes) {
        uint32_t w = 0, h = 0;
        if (!hbao::testing::ParseBenchmarkSize(size, &w, &h)) return 2;
        for (const hbao::testing::BenchmarkView& v : hbao::testing::kBenchmarkViews) {
            hbao::scenes::Camera camera;
            const auto scene =
                hbao::testing::RenderBenchmarkView(v, hbao::scenes::Convention::GL, w, h, &camera);
            const GLuint depth = d.CreateTexture2D(GL_DEPTH_COMPONENT32F, w, h,
                                                   scene.hardwareDepth.texels.data(), 1);
            const GLuint second = d.CreateTexture2D(GL_DEPTH_COMPONENT32F, w, h,
                                                    scene.secondHardwareDepth.texels.data(), 1);
            const GLuint out = d.CreateTexture2D(GL_RGBA8, w, h);
            const GLuint framebuffer = d.CreateFramebuffer(out);
            if (!NoMessages(d, std::string("creating the textures of ") + v.name)) return 1;

            hbao::gl::InputData input;
            input.depth.projection = hbao::scenes::ToProjection(camera);
            input.depthTexture = {GL_TEXTURE_2D, depth, {w, h, 1}};
            hbao::gl::OutputData output;
            output.target.framebuffer = framebuffer;
            output.target.info = {w, h, 1};

            const std::vector<hbao::testing::BenchmarkConfig> configs =
                hbao::testing::BenchmarkConfigs(v);
            // What one row gathers over its batches.
            struct Samples {
                std::vector<double> totals;
                std::map<std::string, std::vector<double>> passes;
                double wallMs = 0.0;
                int wallFrames = 0;
            };
            for (const hbao::testing::BenchmarkConfig& c : configs) {
                input.secondDepthTexture = c.dualLayer
                                               ? hbao::gl::Texture{GL_TEXTURE_2D, second, {w, h, 1}}
                                               : hbao::gl::Texture{};
                output.desc.blendMode = c.blendMode;
                const std::string name = std::string(v.name) + "/" + c.name;
                hbao::Result r;
                // Warm up each path for at least 0.3 s of wall time (programs compiled, targets
                // created, clocks up after the CPU ray cast).
                for (const Path& path : paths) {
                    const auto warmStart = std::chrono::steady_clock::now();
                    do {
                        for (int f = 0; f < std::max(warmup, 1) && r; ++f)
                            r = path.context->RenderAO(input, c.parameters, output);
                        d.Finish();
                    } while (r && std::chrono::steady_clock::now() - warmStart <
                                      std::chrono::milliseconds(300));
                }
                // Batches of the paths in turn, so that both see the same load on a shared
                // machine. A batch: one frame that is not measured (the switch from the other
                // path), then the measured frames back to back, one glFinish, then each call's
                // timestamps.
                std::vector<Samples> samples(paths.size());
                for (int done = 0; done < frames && r; done += batchFrames) {
                    const int n = std::min(batchFrames, frames - done);
                    for (size_t k = 0; k < paths.size() && r; ++k) {
                        hbao::gl::Context* context = paths[k].context;
                        const uint64_t firstCall = context->GetStatistics().renderCalls;
                        const auto batchStart = std::chrono::steady_clock::now();
                        for (int f = 0; f < 1 + n && r; ++f)
                            r = context->RenderAO(input, c.parameters, output);
                        d.Finish();
                        const std::chrono::duration<double, std::milli> batch =
                            std::chrono::steady_clock::now() - batchStart;
                        if (!r) {
                            std::fprintf(stderr, "error: RenderAO (%s, %s path): %s\n",
                                         name.c_str(), paths[k].name, r.detail);
                            return 1;
                        }
                        samples[k].wallMs += batch.count();
                        samples[k].wallFrames += 1 + n;
                        for (int f = 1; f < 1 + n; ++f) {
                            hbao::PassTimings t;
                            r = context->GetCallTimings(firstCall + static_cast<uint64_t>(f), &t);
                            if (!r) {
                                std::fprintf(stderr, "error: GetCallTimings (%s, %s path): %s\n",
                                             name.c_str(), paths[k].name, r.detail);
                                return 1;
                            }
                            if (!t.valid) continue;
                            samples[k].totals.push_back(t.totalMilliseconds);
                            for (uint32_t i = 0; i < t.count; ++i)
                                samples[k].passes[t.passes[i].pass].push_back(
                                    t.passes[i].milliseconds);
                        }
                    }
                }
                if (!r) {
                    std::fprintf(stderr, "error: RenderAO (%s, warm-up): %s\n", name.c_str(),
                                 r.detail);
                    return 1;
                }
                for (size_t k = 0; k < paths.size(); ++k) {
                    if (samples[k].totals.size() != size_t(frames)) {
                        std::fprintf(stderr, "error: %s, %s path: %zu of %d calls had timings\n",
                                     name.c_str(), paths[k].name, samples[k].totals.size(), frames);
                        return 1;
                    }
                    if (!NoMessages(d, name + " on the " + paths[k].name + " path")) return 1;
                    Row row{
                        size,
                        name,
                        paths[k].name,
                        Median(samples[k].totals),
                        samples[k].wallMs / samples[k].wallFrames,
                        {},
                        double(paths[k].context->GetAllocatedGpuMemoryBytes()) / (1024.0 * 1024.0)};
                    for (auto& [pass, values] : samples[k].passes)
                        row.passes[pass] = Median(values);
                    rows.push_back(row);
                    std::printf("  %-34s %-8s %9.4f ms\n", name.c_str(), paths[k].name, row.total);
                }
                std::fflush(stdout);
            }
            if (std::string(v.name) == "courtyard" && hasCompute) {
                hbao::core::FrameDesc frame;
                frame.depth = input.depth;
                frame.depthTexture = frame.outputTexture = {w, h, 1};
                hbao::core::FrameSetup setup;
                const hbao::Result r =
                    hbao::core::PrepareFrame(frame, configs.front().parameters, &setup);
                if (!r) {
                    std::fprintf(stderr, "error: PrepareFrame: %s\n", r.detail);
                    return 1;
                }
                hbao::shader::HBAOFrameConstants constants{};
                hbao::core::BuildFrameConstants(setup, frame.output, &constants);
                gl.BindBuffer(GL_UNIFORM_BUFFER, ubo);
                gl.BufferData(GL_UNIFORM_BUFFER, sizeof(constants), &constants, GL_STATIC_DRAW);
                gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
                // The two baselines in turn, batch by batch, like the paths.
                const std::pair<const char*, Baseline*> baselines[] = {
                    {"classic-hbao-steps4", classic.get()}, {"copy-floor", copy.get()}};
                for (const auto& [baselineName, baseline] : baselines) {
                    const auto warmStart = std::chrono::steady_clock::now();
                    while (std::chrono::steady_clock::now() - warmStart <
                           std::chrono::milliseconds(300))
                        baseline->Run(ubo, depth, out, w, h,
                                      static_cast<uint32_t>(std::max(warmup, 1)));
                }
                Samples baselineSamples[2];
                for (int done = 0; done < frames; done += batchFrames) {
                    const int n = std::min(batchFrames, frames - done);
                    for (size_t k = 0; k < 2; ++k) {
                        const auto batchStart = std::chrono::steady_clock::now();
                        const std::vector<double> all = baselines[k].second->Run(
                            ubo, depth, out, w, h, static_cast<uint32_t>(1 + n));
                        const std::chrono::duration<double, std::milli> batch =
                            std::chrono::steady_clock::now() - batchStart;
                        baselineSamples[k].totals.insert(baselineSamples[k].totals.end(),
                                                         all.begin() + 1, all.end());
                        baselineSamples[k].wallMs += batch.count();
                        baselineSamples[k].wallFrames += 1 + n;
                    }
                }
                if (!NoMessages(d, "the baselines")) return 1;
                for (size_t k = 0; k < 2; ++k) {
                    rows.push_back({size,
                                    std::string("courtyard/") + baselines[k].first,
                                    "baseline",
                                    Median(baselineSamples[k].totals),
                                    baselineSamples[k].wallMs / baselineSamples[k].wallFrames,
                                    {},
                                    0.0});
                    std::printf("  %-34s %-8s %9.4f ms\n", rows.back().config.c_str(), "baseline",
                                rows.back().total);
                }
                std::fflush(stdout);
            }
            d.DeleteFramebuffer(framebuffer);
            d.DeleteTexture(depth);
            d.DeleteTexture(second);
            d.DeleteTexture(out);
        }
    }

    // The copy floor of each size, for the "x copy" column.
    std::map<std::string, double> floors;
    for (const Row& row : rows)
        if (row.config == "courtyard/copy-floor") floors[row.size] = row.total;
    const auto overFloor = [&](const Row& row) {
        const auto f = floors.find(row.size);
        return f != floors.end() && f->second > 0.0 ? row.total / f->second : 0.0;
    };
    std::printf("\n%-10s %-34s %-9s %10s %8s %9s %10s   per pass (ms)\n", "size", "configuration",
                "path", "total ms", "x copy", "wall ms", "context MB");
    int unmeasuredPasses = 0;
    for (const Row& row : rows) {
        std::printf("%-10s %-34s %-9s %10.4f %8.2f %9.3f %10.1f  ", row.size.c_str(),
                    row.config.c_str(), row.path.c_str(), row.total, overFloor(row), row.wall,
                    row.memoryMB);
        for (const auto& [name, ms] : row.passes) {
            const bool unmeasured = Unmeasured(ms, row.wall);
            unmeasuredPasses += unmeasured;
            std::printf(" %s %.4f%s", name.c_str(), ms, unmeasured ? "*" : "");
        }
        std::printf("\n");
    }
    if (unmeasuredPasses != 0) {
        std::printf(
            "* %d pass median(s) under 0.1%% of the wall time per frame: the driver took that\n"
            "  pass's timestamps together, so its time is missing from the row's GPU total (on\n"
            "  llvmpipe a timestamp is taken when the scene it was binned in is rasterized, a\n"
            "  compute dispatch runs at once; wall ms, glFinish included, still holds it)\n",
            unmeasuredPasses);
    }

    // Fragment path over compute path, in total and per pass (passes both paths have).
    struct Ratio {
        std::string size, config;
        double total, wall;
        std::map<std::string, double> passes;
    };
    std::vector<Ratio> ratios;
    for (const Row& fragment : rows) {
        if (fragment.path != "fragment") continue;
        for (const Row& compute : rows) {
            if (compute.path != "compute" || compute.size != fragment.size ||
                compute.config != fragment.config || compute.total <= 0.0)
                continue;
            Ratio q{fragment.size,
                    fragment.config,
                    fragment.total / compute.total,
                    compute.wall > 0.0 ? fragment.wall / compute.wall : 0.0,
                    {}};
            for (const auto& [name, ms] : fragment.passes) {
                const auto c = compute.passes.find(name);
                if (c != compute.passes.end() && !Unmeasured(c->second, compute.wall) &&
                    !Unmeasured(ms, fragment.wall))
                    q.passes[name] = ms / c->second;
            }
            ratios.push_back(q);
        }
    }
    if (!ratios.empty()) {
        std::printf(
            "\nfragment path / compute path: GPU totals, wall times, passes timed on both\n");
        std::printf("%-10s %-34s %9s %9s   per pass\n", "size", "configuration", "GPU", "wall");
        for (const Ratio& q : ratios) {
            std::printf("%-10s %-34s %9.3f %9.3f  ", q.size.c_str(), q.config.c_str(), q.total,
                        q.wall);
            for (const auto& [name, x] : q.passes)
                std::printf(" %s %.3f", name.c_str(), x);
            std::printf("\n");
        }
    }

    FILE* f = std::fopen(json.c_str(), "w");
    if (f == nullptr) {
        std::fprintf(stderr, "error: cannot write %s\n", json.c_str());
        return 1;
    }
    std::fprintf(f,
                 "{\n  \"device\": %s,\n  \"gl_version\": %s,\n  \"frames\": %d,\n"
                 "  \"warmup\": %d,\n  \"rows\": [\n",
                 JsonString(renderer).c_str(), JsonString(version).c_str(), frames, warmup);
    for (size_t i = 0; i < rows.size(); ++i) {
        const Row& row = rows[i];
        std::fprintf(f,
                     "    {\"size\": \"%s\", \"config\": \"%s\", \"path\": \"%s\", "
                     "\"median_total_ms\": %.6f, \"over_copy_floor\": %.4f, "
                     "\"wall_ms_per_frame\": %.6f, \"memory_mb\": %.2f, \"passes\": {",
                     row.size.c_str(), row.config.c_str(), row.path.c_str(), row.total,
                     overFloor(row), row.wall, row.memoryMB);
        size_t k = 0;
        for (const auto& [name, ms] : row.passes)
            std::fprintf(f, "%s\"%s\": %.6f", k++ ? ", " : "", name.c_str(), ms);
        std::fprintf(f, "}}%s\n", i + 1 < rows.size() ? "," : "");
    }
    std::fprintf(f, "  ],\n  \"fragment_over_compute\": [\n");
    for (size_t i = 0; i < ratios.size(); ++i) {
        const Ratio& q = ratios[i];
        std::fprintf(f,
                     "    {\"size\": \"%s\", \"config\": \"%s\", \"total\": %.4f, \"wall\": %.4f, "
                     "\"passes\": {",
                     q.size.c_str(), q.config.c_str(), q.total, q.wall);
        size_t k = 0;
        for (const auto& [name, x] : q.passes)
            std::fprintf(f, "%s\"%s\": %.4f", k++ ? ", " : "", name.c_str(), x);
        std::fprintf(f, "}}%s\n", i + 1 < ratios.size() ? "," : "");
    }
    std::fprintf(f, "  ]\n}\n");
    std::fclose(f);
    std::printf("wrote %s\n", json.c_str());

    gl.DeleteBuffers(1, &ubo);
    classic.reset();
    copy.reset();
    for (Path& path : paths)
        path.context->Release();
    if (!NoMessages(d, "shut-down")) return 1;
    return 0;
}
