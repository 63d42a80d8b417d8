// The mini-engine's glTF loader on any bytes, as a .gltf or a .glb: it refuses with a message
// naming the file, or loads a scene that holds what GltfScene.h promises (indices in range,
// finite positions, unit normals, bounds around every vertex, the scene's size limits).
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "FuzzCheck.h"
#include "GltfScene.h"

namespace {

// The loader reads a path, and resolves a .gltf's external buffers beside it, so each input is
// written to the same file of a folder of its own: in memory where /dev/shm is.
class InputFile {
public:
    InputFile() {
        std::string folder = (access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp");
        folder += "/hbao-fuzz-gltf-XXXXXX";
        if (mkdtemp(folder.data()) == nullptr) {
            std::perror("mkdtemp");
            std::abort();
        }
        folder_ = folder;
        path_ = folder + "/input.gltf";
    }
    ~InputFile() {
        std::remove(path_.c_str());
        rmdir(folder_.c_str());
    }
    const std::string& Write(const uint8_t* data, size_t size) {
        FILE* file = std::fopen(path_.c_str(), "wb");
        FUZZ_CHECK(file != nullptr, "cannot write %s", path_.c_str());
        FUZZ_CHECK(size == 0 || std::fwrite(data, 1, size, file) == size, "short write");
        std::fclose(file);
        return path_;
    }

private:
    std::string folder_, path_;
};

void CheckLoaded(const hbao::mini::GltfScene& scene) {
    const size_t vertices = scene.vertices.size();
    FUZZ_CHECK(vertices <= size_t{1} << 26 && scene.indices.size() <= size_t{3} << 26,
               "%zu vertices, %zu indices", vertices, scene.indices.size());
    FUZZ_CHECK(scene.indices.size() % 3 == 0, "%zu indices", scene.indices.size());
    for (const hbao::mini::GltfDraw& draw : scene.draws) {
        FUZZ_CHECK(draw.indexCount % 3 == 0 &&
                       uint64_t{draw.firstIndex} + draw.indexCount <= scene.indices.size(),
                   "draw of node %d: indices [%u, +%u) of %zu", draw.node, draw.firstIndex,
                   draw.indexCount, scene.indices.size());
        for (float c : draw.baseColor)
            FUZZ_CHECK(std::isfinite(c), "draw of node %d: base colour %g", draw.node, c);
    }
    for (uint32_t index : scene.indices)
        FUZZ_CHECK(index < vertices, "index %u of %zu vertices", index, vertices);
    for (const hbao::mini::GltfVertex& v : scene.vertices) {
        double length = 0.0;
        for (int i = 0; i < 3; ++i) {
            FUZZ_CHECK(std::isfinite(v.position[i]) && std::isfinite(v.normal[i]),
                       "vertex (%g, %g, %g) normal (%g, %g, %g)", v.position[0], v.position[1],
                       v.position[2], v.normal[0], v.normal[1], v.normal[2]);
            FUZZ_CHECK(v.position[i] >= scene.boundsMin[i] && v.position[i] <= scene.boundsMax[i],
                       "vertex outside the bounds");
            length += double{v.normal[i]} * v.normal[i];
        }
        FUZZ_CHECK(std::abs(std::sqrt(length) - 1.0) < 1e-3, "normal (%g, %g, %g)", v.normal[0],
                   v.normal[1], v.normal[2]);
    }
    if (vertices == 0) {
        FUZZ_CHECK(scene.boundsMin == glm::dvec3(0.0) && scene.boundsMax == glm::dvec3(0.0),
                   "bounds of an empty scene");
    }
    for (const hbao::mini::GltfCamera& camera : scene.cameras) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                FUZZ_CHECK(std::isfinite(camera.cameraToWorld[c][r]), "camera %d's transform",
                           camera.camera);
        FUZZ_CHECK(std::isfinite(camera.znear) && std::isfinite(camera.zfar),
                   "camera %d: znear %g, zfar %g", camera.camera, camera.znear, camera.zfar);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static InputFile file;
    const std::string& path = file.Write(data, size);
    hbao::mini::GltfScene scene;
    const hbao::mini::GltfLoadResult r = hbao::mini::LoadGltfScene(path, &scene);
    if (!r.ok) {
        FUZZ_CHECK(r.message.rfind(path + ": ", 0) == 0 && r.message.size() > path.size() + 2,
                   "refused with '%s'", r.message.c_str());
        FUZZ_CHECK(scene.vertices.empty() && scene.indices.empty() && scene.draws.empty() &&
                       scene.cameras.empty() && r.warnings.empty(),
                   "a refused file left a scene or warnings");
        return 0;
    }
    for (const std::string& warning : r.warnings)
        FUZZ_CHECK(warning.rfind(path + ": ", 0) == 0, "warning '%s'", warning.c_str());
    CheckLoaded(scene);
    return 0;
}
