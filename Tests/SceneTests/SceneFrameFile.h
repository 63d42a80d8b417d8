// One scene-test case as the Vulkan mini-engine rendered it, in a file: the inputs the plugin got
// (its depth buffers, G-buffer normals, lit image, camera and parameters) and the image judged.
// The Linux scene tests write one per case (SceneExport.*); the Windows build's D3D11 scene test
// (Tests/Windows, under wine) reads them, renders each through the D3D11 context and compares.
// The structures are written as their bytes, so both sides check the sizes the file records:
// one built where a structure differs refuses the file, naming it.
#pragma once

#include <hbao/HBAO.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace hbao::scenetests {

struct SceneFrameFile {
    // How the plugin wrote the output: the AO view (overwrite, with the case's debug view), the
    // main view (multiplied over the lit image) or the normals debug view.
    enum class View : uint32_t { AO, Composite, DebugNormals };
    uint32_t width = 0, height = 0;
    Projection projection;
    Matrix4 worldToView;
    Parameters parameters;
    View view = View::AO;
    RenderMask renderMask = RenderMask::AmbientOcclusion;
    uint32_t givenNormals = 0;
    std::vector<float> depth, secondDepth;  // width x height each
    std::vector<float> normals, lit;        // RGBA, width x height (normals only if given)
    std::vector<float> vulkan;              // RGBA: the image the case is judged by, on Vulkan
};

namespace frame_file {

constexpr char kMagic[8] = {'H', 'B', 'A', 'O', 'S', 'C', 'N', '1'};
// The sizes of what is written as bytes, as this build lays it out.
constexpr uint32_t kSizes[4] = {sizeof(Projection), sizeof(Matrix4), sizeof(Parameters),
                                sizeof(RenderMask)};

inline bool WriteFloats(std::FILE* f, const std::vector<float>& v) {
    const uint64_t n = v.size();
    return std::fwrite(&n, sizeof(n), 1, f) == 1 &&
           (n == 0 || std::fwrite(v.data(), sizeof(float), n, f) == n);
}

inline bool ReadFloats(std::FILE* f, std::vector<float>* v) {
    uint64_t n = 0;
    if (std::fread(&n, sizeof(n), 1, f) != 1 || n > (uint64_t{1} << 28)) return false;
    v->resize(n);
    return n == 0 || std::fread(v->data(), sizeof(float), n, f) == n;
}

}  // namespace frame_file

inline bool WriteSceneFrame(const std::string& path, const SceneFrameFile& s, std::string* why) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) {
        *why = "cannot write " + path;
        return false;
    }
    const uint32_t header[4] = {s.width, s.height, static_cast<uint32_t>(s.view), s.givenNormals};
    bool ok = std::fwrite(frame_file::kMagic, 1, 8, f) == 8 &&
              std::fwrite(frame_file::kSizes, sizeof(frame_file::kSizes), 1, f) == 1 &&
              std::fwrite(header, sizeof(header), 1, f) == 1 &&
              std::fwrite(&s.projection, sizeof(s.projection), 1, f) == 1 &&
              std::fwrite(&s.worldToView, sizeof(s.worldToView), 1, f) == 1 &&
              std::fwrite(&s.parameters, sizeof(s.parameters), 1, f) == 1 &&
              std::fwrite(&s.renderMask, sizeof(s.renderMask), 1, f) == 1;
    for (const std::vector<float>* v : {&s.depth, &s.secondDepth, &s.normals, &s.lit, &s.vulkan})
        ok = ok && frame_file::WriteFloats(f, *v);
    ok = std::fclose(f) == 0 && ok;
    if (!ok) *why = "writing " + path + " failed";
    return ok;
}

inline bool ReadSceneFrame(const std::string& path, SceneFrameFile* s, std::string* why) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) {
        *why = "cannot read " + path;
        return false;
    }
    char magic[8] = {};
    uint32_t sizes[4] = {}, header[4] = {};
    bool ok = std::fread(magic, 1, 8, f) == 8 && std::memcmp(magic, frame_file::kMagic, 8) == 0 &&
              std::fread(sizes, sizeof(sizes), 1, f) == 1;
    if (ok && std::memcmp(sizes, frame_file::kSizes, sizeof(sizes)) != 0) {
        std::fclose(f);
        *why = path +
               ": written where Projection, Matrix4, Parameters or RenderMask has another "
               "size than in this build";
        return false;
    }
    ok = ok && std::fread(header, sizeof(header), 1, f) == 1 &&
         std::fread(&s->projection, sizeof(s->projection), 1, f) == 1 &&
         std::fread(&s->worldToView, sizeof(s->worldToView), 1, f) == 1 &&
         std::fread(&s->parameters, sizeof(s->parameters), 1, f) == 1 &&
         std::fread(&s->renderMask, sizeof(s->renderMask), 1, f) == 1;
    for (std::vector<float>* v : {&s->depth, &s->secondDepth, &s->normals, &s->lit, &s->vulkan})
        ok = ok && frame_file::ReadFloats(f, v);
    std::fclose(f);
    s->width = header[0];
    s->height = header[1];
    s->view = static_cast<SceneFrameFile::View>(header[2]);
    s->givenNormals = header[3];
    const size_t texels = size_t{s->width} * s->height;
    ok = ok && header[2] <= 2 && s->depth.size() == texels && s->secondDepth.size() == texels &&
         s->lit.size() == 4 * texels && s->vulkan.size() == 4 * texels &&
         (s->givenNormals == 0 || s->normals.size() == 4 * texels);
    if (!ok) *why = path + ": not a scene frame file, or cut short";
    return ok;
}

}  // namespace hbao::scenetests
