// The ground truth's disk cache (GroundTruth.h): one small binary file per key.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "GroundTruth.h"

namespace hbao::groundtruth {
namespace {

constexpr char kMagic[8] = {'H', 'B', 'A', 'O', '-', 'G', 'T', '\n'};

uint64_t Fnv1a(const unsigned char* data, size_t size) {
    uint64_t h = 0xCBF29CE484222325ull;
    for (size_t i = 0; i < size; ++i) {
        h ^= data[i];
        h *= 0x100000001B3ull;
    }
    return h;
}

// Bytes in the machine's order (the cache is a build-tree artefact, never shipped).
class Writer {
public:
    template <typename T>
    void Put(const T& value) {
        const auto* p = reinterpret_cast<const unsigned char*>(&value);
        bytes.insert(bytes.end(), p, p + sizeof(T));
    }
    void PutFloats(const std::vector<float>& values) {
        const auto* p = reinterpret_cast<const unsigned char*>(values.data());
        bytes.insert(bytes.end(), p, p + values.size() * sizeof(float));
    }
    std::vector<unsigned char> bytes;
};

std::vector<unsigned char> KeyBytes(const CacheKey& key) {
    Writer w;
    w.Put(key.formatVersion);
    w.Put(key.sceneHash);
    for (double v : key.view)
        w.Put(v);
    for (double v : key.projection)
        w.Put(v);
    w.Put(key.orthographic);
    w.Put(key.width);
    w.Put(key.height);
    w.Put(key.radius);
    w.Put(key.raysPerPixel);
    w.Put(key.seed);
    return w.bytes;
}

size_t ImageBytes(const CacheKey& key) {
    return size_t{key.width} * key.height * sizeof(float);
}

}  // namespace

CacheKey MakeCacheKey(uint64_t sceneHash, const mini::ViewCamera& camera, uint32_t width,
                      uint32_t height, const TraceSettings& settings) {
    CacheKey key;
    key.sceneHash = sceneHash;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            key.view[4 * c + r] = camera.view[c][r];
            key.projection[4 * c + r] = camera.projection[c][r];
        }
    }
    key.orthographic = camera.orthographic ? 1u : 0u;
    key.width = width;
    key.height = height;
    key.radius = settings.radius;
    key.raysPerPixel = settings.raysPerPixel;
    key.seed = settings.seed;
    return key;
}

std::string CacheFileName(const CacheKey& key) {
    const std::vector<unsigned char> bytes = KeyBytes(key);
    char name[32];
    std::snprintf(name, sizeof(name), "gt-%016llx.bin",
                  static_cast<unsigned long long>(Fnv1a(bytes.data(), bytes.size())));
    return name;
}

std::string DefaultCacheDirectory() {
    return HBAO_GROUND_TRUTH_DEFAULT_CACHE;
}

bool LoadFromCache(const std::string& directory, const CacheKey& key, GroundTruthImage* image) {
    const std::filesystem::path path = std::filesystem::path(directory) / CacheFileName(key);
    std::ifstream file(path, std::ios::binary);
    if (!file) return false;
    const std::vector<unsigned char> contents((std::istreambuf_iterator<char>(file)),
                                              std::istreambuf_iterator<char>());
    const std::vector<unsigned char> keyBytes = KeyBytes(key);
    const size_t header = sizeof(kMagic) + keyBytes.size() + sizeof(uint64_t);
    const size_t expected = header + 3 * ImageBytes(key) + sizeof(uint64_t);
    if (contents.size() != expected) return false;
    if (std::memcmp(contents.data(), kMagic, sizeof(kMagic)) != 0) return false;
    if (std::memcmp(contents.data() + sizeof(kMagic), keyBytes.data(), keyBytes.size()) != 0)
        return false;  // another key with the same file name
    uint64_t checksum = 0;
    std::memcpy(&checksum, contents.data() + expected - sizeof(uint64_t), sizeof(checksum));
    if (checksum != Fnv1a(contents.data(), expected - sizeof(uint64_t))) return false;

    GroundTruthImage out;
    out.raysPerPixel = key.raysPerPixel;
    std::memcpy(&out.raysTraced, contents.data() + header - sizeof(uint64_t),
                sizeof(out.raysTraced));
    const unsigned char* p = contents.data() + header;
    for (reference::Image<float>* target : {&out.ao, &out.viewDepth, &out.variance}) {
        *target = reference::Image<float>(key.width, key.height);
        std::memcpy(target->texels.data(), p, ImageBytes(key));
        p += ImageBytes(key);
    }
    *image = std::move(out);
    return true;
}

bool StoreInCache(const std::string& directory, const CacheKey& key,
                  const GroundTruthImage& image) {
    const size_t texels = size_t{key.width} * key.height;
    if (image.ao.texels.size() != texels || image.viewDepth.texels.size() != texels ||
        image.variance.texels.size() != texels) {
        std::fprintf(stderr, "ground truth cache: the image does not match its key's size\n");
        return false;
    }
    std::error_code ec;
    std::filesystem::create_directories(directory, ec);
    if (ec) {
        std::fprintf(stderr, "ground truth cache: cannot create %s: %s\n", directory.c_str(),
                     ec.message().c_str());
        return false;
    }
    Writer w;
    w.bytes.insert(w.bytes.end(), kMagic, kMagic + sizeof(kMagic));
    const std::vector<unsigned char> keyBytes = KeyBytes(key);
    w.bytes.insert(w.bytes.end(), keyBytes.begin(), keyBytes.end());
    w.Put(image.raysTraced);
    w.PutFloats(image.ao.texels);
    w.PutFloats(image.viewDepth.texels);
    w.PutFloats(image.variance.texels);
    w.Put(Fnv1a(w.bytes.data(), w.bytes.size()));

    // A name of this process and call, then an atomic rename over the entry.
    static std::atomic<uint64_t> counter{0};
    const std::filesystem::path path = std::filesystem::path(directory) / CacheFileName(key);
    std::filesystem::path temporary = path;
    temporary += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    {
        std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
        file.write(reinterpret_cast<const char*>(w.bytes.data()),
                   static_cast<std::streamsize>(w.bytes.size()));
        if (!file) {
            std::fprintf(stderr, "ground truth cache: cannot write %s\n", temporary.c_str());
            std::filesystem::remove(temporary, ec);
            return false;
        }
    }
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        std::fprintf(stderr, "ground truth cache: cannot rename to %s: %s\n", path.c_str(),
                     ec.message().c_str());
        std::filesystem::remove(temporary, ec);
        return false;
    }
    return true;
}

GroundTruthImage TraceWithCache(const Triangles& triangles, const mini::ViewCamera& camera,
                                uint32_t width, uint32_t height, const TraceSettings& settings,
                                const std::string& cacheDirectory, CachedTraceInfo* info) {
    CachedTraceInfo local;
    CachedTraceInfo& result = info ? *info : local;
    result = CachedTraceInfo{};
    const auto start = std::chrono::steady_clock::now();
    const auto since = [](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t)
            .count();
    };
    const CacheKey key = MakeCacheKey(SceneHash(triangles), camera, width, height, settings);
    GroundTruthImage image;
    if (!cacheDirectory.empty() && LoadFromCache(cacheDirectory, key, &image)) {
        result.cacheHit = true;
        result.traceMilliseconds = since(start);
        return image;
    }
    const Tracer tracer(triangles);
    result.buildMilliseconds = tracer.BuildMilliseconds();
    const auto traceStart = std::chrono::steady_clock::now();
    image = tracer.Trace(camera, width, height, settings);
    result.traceMilliseconds = since(traceStart);
    if (!cacheDirectory.empty()) StoreInCache(cacheDirectory, key, image);
    return image;
}

}  // namespace hbao::groundtruth
