// Tests of the glTF loader (GltfScene.h): assimp's glTF test models (Debian's
// assimp-testmodels), small glTF files written here with exactly known contents, and every
// kind of broken file, each of which must be refused with a message naming the file and the
// problem.
#include "GltfScene.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

namespace hbao::mini {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr int kFloat = 5126, kUByte = 5121, kUShort = 5123, kUInt = 5125;
constexpr int kTriangles = 4, kStrip = 5, kFan = 6;

std::string AssimpModel(const std::string& relative) {
    return std::string(HBAO_ASSIMP_MODELS_DIR) + "/glTF2/" + relative;
}

// A folder of this test's own (tests run in parallel processes).
fs::path WorkDir() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::path(HBAO_GLTF_TEST_WORK_DIR) /
                         (std::string(info->test_suite_name()) + "." + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::vector<unsigned char> ReadBytes(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    return std::vector<unsigned char>(std::istreambuf_iterator<char>(file), {});
}

std::string WriteBytes(const fs::path& path, const unsigned char* data, size_t size) {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path.string();
}

std::string WriteText(const fs::path& path, const std::string& text) {
    return WriteBytes(path, reinterpret_cast<const unsigned char*>(text.data()), text.size());
}

// The JSON of a .gltf, or of a .glb's JSON chunk.
Json ReadGltfJson(const std::string& path) {
    const std::vector<unsigned char> bytes = ReadBytes(path);
    if (bytes.size() >= 20 && std::memcmp(bytes.data(), "glTF", 4) == 0) {
        uint32_t length;
        std::memcpy(&length, bytes.data() + 12, 4);
        return Json::parse(bytes.begin() + 20, bytes.begin() + 20 + length);
    }
    return Json::parse(bytes.begin(), bytes.end());
}

struct Loaded {
    GltfLoadResult result;
    GltfScene scene;
};

Loaded Load(const std::string& path, const GltfLoadOptions& options = {}) {
    Loaded loaded;
    loaded.result = LoadGltfScene(path, &loaded.scene, options);
    return loaded;
}

glm::dvec3 Position(const GltfScene& s, size_t v) {
    return glm::dvec3(s.vertices[v].position[0], s.vertices[v].position[1],
                      s.vertices[v].position[2]);
}
glm::dvec3 Normal(const GltfScene& s, size_t v) {
    return glm::dvec3(s.vertices[v].normal[0], s.vertices[v].normal[1], s.vertices[v].normal[2]);
}

::testing::AssertionResult Near(const glm::dvec3& actual, const glm::dvec3& expected,
                                double tolerance = 1e-5) {
    if (glm::length(actual - expected) <= tolerance) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "(" << actual.x << ", " << actual.y << ", " << actual.z << ") is not (" << expected.x
           << ", " << expected.y << ", " << expected.z << ")";
}

bool HasWarning(const GltfLoadResult& result, const std::string& a, const std::string& b = "") {
    return std::any_of(result.warnings.begin(), result.warnings.end(), [&](const std::string& w) {
        return w.find(a) != std::string::npos && w.find(b) != std::string::npos;
    });
}

// What every loaded scene must be, whatever the file: indices in range, draws covering the
// indices in order, finite positions, finite unit normals, bounds of the vertices.
void ExpectWellFormed(const GltfScene& s) {
    ASSERT_EQ(s.indices.size() % 3, 0u);
    for (uint32_t index : s.indices)
        ASSERT_LT(index, s.vertices.size());
    uint32_t next = 0;
    for (const GltfDraw& draw : s.draws) {
        ASSERT_EQ(draw.firstIndex, next);
        ASSERT_EQ(draw.indexCount % 3, 0u);
        next += draw.indexCount;
    }
    ASSERT_EQ(next, s.indices.size());
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (size_t v = 0; v < s.vertices.size(); ++v) {
        const glm::dvec3 p = Position(s, v), n = Normal(s, v);
        ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << v;
        ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z)) << v;
        ASSERT_NEAR(glm::length(n), 1.0, 1e-5) << "vertex " << v;
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    if (s.vertices.empty()) lo = hi = glm::dvec3(0.0);
    EXPECT_TRUE(Near(s.boundsMin, lo, 0.0));
    EXPECT_TRUE(Near(s.boundsMax, hi, 0.0));
}

// The world matrix of every node from the file's JSON, computed here independently of the
// loader (matrix or T * R * S).
std::vector<glm::dmat4> WorldMatrices(const Json& doc) {
    const Json& nodes = doc["nodes"];
    std::vector<glm::dmat4> world(nodes.size(), glm::dmat4(1.0));
    std::vector<int> parent(nodes.size(), -1);
    for (size_t i = 0; i < nodes.size(); ++i) {
        for (const Json& c : nodes[i].value("children", Json::array())) {
            parent[c.get<size_t>()] = static_cast<int>(i);
        }
    }
    const auto local = [&](size_t i) {
        const Json& n = nodes[i];
        glm::dmat4 m(1.0);
        if (n.contains("matrix")) {
            for (int k = 0; k < 16; ++k)
                m[k / 4][k % 4] = n["matrix"][k].get<double>();
            return m;
        }
        glm::dmat4 t(1.0), r(1.0), s(1.0);
        if (n.contains("translation")) {
            t[3] = glm::dvec4(n["translation"][0], n["translation"][1], n["translation"][2], 1);
        }
        if (n.contains("rotation")) {
            const double x = n["rotation"][0], y = n["rotation"][1], z = n["rotation"][2],
                         w = n["rotation"][3];
            r[0] = glm::dvec4(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y), 0);
            r[1] = glm::dvec4(2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x), 0);
            r[2] = glm::dvec4(2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y), 0);
        }
        if (n.contains("scale")) {
            for (int k = 0; k < 3; ++k)
                s[k][k] = n["scale"][k].get<double>();
        }
        return t * r * s;
    };
    for (size_t i = 0; i < nodes.size(); ++i) {
        glm::dmat4 m(1.0);
        for (int k = static_cast<int>(i); k >= 0; k = parent[static_cast<size_t>(k)]) {
            m = local(static_cast<size_t>(k)) * m;
        }
        world[i] = m;
    }
    return world;
}

// Every draw's vertices lie in its POSITION accessor's min/max box as the node's world matrix
// moves it (the box of the transformed corners); with axis-aligned transforms the scene's
// bounds are exactly the union of those boxes.
void ExpectDrawsInsideAccessorBounds(const GltfScene& s, const Json& doc, bool exactBounds) {
    const std::vector<glm::dmat4> world = WorldMatrices(doc);
    glm::dvec3 allLo(INFINITY), allHi(-INFINITY);
    for (const GltfDraw& draw : s.draws) {
        ASSERT_GE(draw.node, 0);
        const Json& prim = doc["meshes"][draw.mesh]["primitives"][draw.primitive];
        const Json& accessor = doc["accessors"][prim["attributes"]["POSITION"].get<size_t>()];
        glm::dvec3 lo(INFINITY), hi(-INFINITY);
        for (int corner = 0; corner < 8; ++corner) {
            glm::dvec4 p(1.0);
            for (int k = 0; k < 3; ++k) {
                p[k] = accessor[(corner >> k) & 1 ? "max" : "min"][k].get<double>();
            }
            const glm::dvec3 w = glm::dvec3(world[static_cast<size_t>(draw.node)] * p);
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
        const double slack = 1e-4 * std::max(1.0, glm::length(hi - lo));
        for (uint32_t i = draw.firstIndex; i < draw.firstIndex + draw.indexCount; ++i) {
            const glm::dvec3 p = Position(s, s.indices[i]);
            for (int k = 0; k < 3; ++k) {
                ASSERT_GE(p[k], lo[k] - slack) << "draw of node " << draw.node;
                ASSERT_LE(p[k], hi[k] + slack) << "draw of node " << draw.node;
            }
        }
        allLo = glm::min(allLo, lo);
        allHi = glm::max(allHi, hi);
    }
    if (exactBounds) {
        EXPECT_TRUE(Near(s.boundsMin, allLo));
        EXPECT_TRUE(Near(s.boundsMax, allHi));
    }
}

// A refusal: ok false, an empty scene, and a one-line message naming the file and the problem.
::testing::AssertionResult Refused(const std::string& path, const std::string& phrase) {
    GltfScene scene;
    scene.indices = {0, 0, 0};  // must be cleared
    const GltfLoadResult result = LoadGltfScene(path, &scene);
    if (result.ok) return ::testing::AssertionFailure() << path << " loaded";
    if (result.message.rfind(path + ": ", 0) != 0) {
        return ::testing::AssertionFailure() << "no \"PATH: \" in: " << result.message;
    }
    if (result.message.find(phrase) == std::string::npos) {
        return ::testing::AssertionFailure()
               << "\"" << phrase << "\" is not in: " << result.message;
    }
    if (result.message.find('\n') != std::string::npos) {
        return ::testing::AssertionFailure() << "more than one line: " << result.message;
    }
    if (!scene.vertices.empty() || !scene.indices.empty() || !scene.draws.empty() ||
        !scene.cameras.empty()) {
        return ::testing::AssertionFailure() << "the scene was left filled";
    }
    return ::testing::AssertionSuccess() << result.message;
}

std::string Base64(const std::vector<unsigned char>& bytes) {
    static const char* const kDigits =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t b0 = bytes[i], b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0,
                       b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const uint32_t v = (b0 << 16) | (b1 << 8) | b2;
        out += kDigits[(v >> 18) & 63];
        out += kDigits[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? kDigits[v & 63] : '=';
    }
    return out;
}

// A glTF file written by the test: its JSON (doc, edited freely) and one buffer of binary data
// that Write() embeds as a base64 data URI. Each call appends to the arrays, so calls whose
// indices matter are sequenced in statements (function arguments are evaluated in any order).
class TestGltf {
public:
    Json doc = {
        {"asset", {{"version", "2.0"}}}, {"scene", 0}, {"scenes", {{{"nodes", Json::array()}}}}};
    std::vector<unsigned char> bin;

    int View(const void* data, size_t size, size_t stride = 0) {
        while (bin.size() % 4 != 0)
            bin.push_back(0);
        const size_t offset = bin.size();
        bin.insert(bin.end(), static_cast<const unsigned char*>(data),
                   static_cast<const unsigned char*>(data) + size);
        Json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
        if (stride != 0) view["byteStride"] = stride;
        return Append("bufferViews", view);
    }
    int Accessor(int view, int componentType, size_t count, const char* type) {
        return Append("accessors", {{"bufferView", view},
                                    {"componentType", componentType},
                                    {"count", count},
                                    {"type", type}});
    }
    int Vec3(const std::vector<glm::vec3>& v) {
        return Accessor(View(v.data(), v.size() * sizeof(glm::vec3)), kFloat, v.size(), "VEC3");
    }
    template <typename T>
    int Indices(const std::vector<T>& indices) {
        const int type = sizeof(T) == 1 ? kUByte : sizeof(T) == 2 ? kUShort : kUInt;
        return Accessor(View(indices.data(), indices.size() * sizeof(T)), type, indices.size(),
                        "SCALAR");
    }
    // A mesh of one primitive.
    int Mesh(int position, int normal = -1, int indices = -1, int mode = kTriangles,
             int material = -1) {
        Json prim = {{"attributes", {{"POSITION", position}}}, {"mode", mode}};
        if (normal >= 0) prim["attributes"]["NORMAL"] = normal;
        if (indices >= 0) prim["indices"] = indices;
        if (material >= 0) prim["material"] = material;
        return Append("meshes", {{"primitives", {prim}}});
    }
    int Node(const Json& node) { return Append("nodes", node); }
    void Roots(const std::vector<int>& roots) { doc["scenes"][0]["nodes"] = roots; }

    std::string Write(const fs::path& path) {
        if (!bin.empty()) {
            doc["buffers"] = {{{"byteLength", bin.size()},
                               {"uri", "data:application/octet-stream;base64," + Base64(bin)}}};
        }
        return WriteText(path, doc.dump(1));
    }

private:
    int Append(const char* array, const Json& element) {
        doc[array].push_back(element);
        return static_cast<int>(doc[array].size()) - 1;
    }
};

const std::vector<glm::vec3> kTriangle = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};

// A node with one triangle (positions, +Z normals, indices 0 1 2).
TestGltf OneTriangle() {
    TestGltf g;
    const int positions = g.Vec3(kTriangle);
    const int normals = g.Vec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    const int mesh = g.Mesh(positions, normals, g.Indices<uint16_t>({0, 1, 2}));
    g.Roots({g.Node({{"mesh", mesh}})});
    return g;
}

// ---------------------------------------------------------------------------------------------
// assimp's models.

void ExpectBoxTextured(const std::string& path, const std::string& imageWarning) {
    const Loaded box = Load(path);
    ASSERT_TRUE(box.result.ok) << box.result.message;
    ExpectWellFormed(box.scene);
    EXPECT_EQ(box.scene.TriangleCount(), 12u);
    EXPECT_EQ(box.scene.vertices.size(), 24u);
    ASSERT_EQ(box.scene.draws.size(), 1u);
    EXPECT_EQ(box.scene.draws[0].nodeName, "node 1");
    EXPECT_FALSE(box.scene.draws[0].dynamic);
    // Accessor min/max (+-0.5) through the root's matrix, a rotation about X: the same cube.
    ExpectDrawsInsideAccessorBounds(box.scene, ReadGltfJson(path), true);
    EXPECT_TRUE(Near(box.scene.boundsMin, glm::dvec3(-0.5)));
    EXPECT_TRUE(Near(box.scene.boundsMax, glm::dvec3(0.5)));
    EXPECT_TRUE(HasWarning(box.result, "texture skipped", imageWarning))
        << (box.result.warnings.empty() ? "no warnings" : box.result.warnings[0]);
    for (const std::string& w : box.result.warnings)
        EXPECT_EQ(w.rfind(path + ": ", 0), 0u) << w;
}

TEST(GltfSceneAssimpModels, LoadsBoxTexturedWithItsBinFile) {
    ExpectBoxTextured(AssimpModel("BoxTextured-glTF/BoxTextured.gltf"), "\"CesiumLogoFlat.png\"");
}

TEST(GltfSceneAssimpModels, LoadsBoxTexturedEmbedded) {
    ExpectBoxTextured(AssimpModel("BoxTextured-glTF-Embedded/BoxTextured.gltf"), "image 0");
}

TEST(GltfSceneAssimpModels, LoadsBoxTexturedBinary) {
    ExpectBoxTextured(AssimpModel("BoxTextured-glTF-Binary/BoxTextured.glb"), "bufferView 3");
}

TEST(GltfSceneAssimpModels, LoadsThe2CylinderEngineGlb) {
    const std::string path = AssimpModel("2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    const Loaded engine = Load(path);
    ASSERT_TRUE(engine.result.ok) << engine.result.message;
    ExpectWellFormed(engine.scene);
    // Counted from the file's JSON: 115 primitive instances (66 mesh nodes), 121496 indexed
    // triangles, 84657 vertices (every primitive has normals).
    EXPECT_EQ(engine.scene.TriangleCount(), 121496u);
    EXPECT_EQ(engine.scene.draws.size(), 115u);
    EXPECT_EQ(engine.scene.vertices.size(), 84657u);
    ExpectDrawsInsideAccessorBounds(engine.scene, ReadGltfJson(path), false);
    // Node 81 (a scene root) holds the file's one camera; its matrix is a rotation already.
    ASSERT_EQ(engine.scene.cameras.size(), 1u);
    const GltfCamera& camera = engine.scene.cameras[0];
    EXPECT_EQ(camera.node, 81);
    EXPECT_FALSE(camera.orthographic);
    EXPECT_NEAR(camera.yfov, 0.3143463730812073, 1e-12);
    EXPECT_NEAR(camera.zfar, 1000000.0, 1e-6);
    const Json doc = ReadGltfJson(path);
    for (int k = 0; k < 16; ++k) {
        EXPECT_NEAR(camera.cameraToWorld[k / 4][k % 4], doc["nodes"][81]["matrix"][k].get<double>(),
                    1e-5)
            << k;
    }
    EXPECT_TRUE(engine.result.warnings.empty());
}

TEST(GltfSceneAssimpModels, LoadsTheAssetGeneratorPrimitiveModes) {
    struct Case {
        const char* file;
        size_t triangles;
        const char* warning;
    };
    const Case cases[] = {{"00", 0, "POINTS primitive, skipped"},
                          {"01", 0, "LINES primitive, skipped"},
                          {"02", 0, "LINE_LOOP primitive, skipped"},
                          {"03", 0, "LINE_STRIP primitive, skipped"},
                          {"04", 2, nullptr},   // TRIANGLE_STRIP of 4 vertices
                          {"05", 2, nullptr},   // TRIANGLE_FAN of 4 vertices
                          {"06", 2, nullptr},   // TRIANGLES, no indices
                          {"11", 2, nullptr},   // indexed TRIANGLE_STRIP
                          {"12", 2, nullptr},   // indexed TRIANGLE_FAN
                          {"13", 2, nullptr},   // UNSIGNED_INT indices
                          {"14", 2, nullptr},   // UNSIGNED_BYTE indices
                          {"15", 2, nullptr}};  // UNSIGNED_SHORT indices
    for (const Case& c : cases) {
        const std::string path = AssimpModel(std::string("glTF-Asset-Generator/Mesh_PrimitiveMode/"
                                                         "Mesh_PrimitiveMode_") +
                                             c.file + ".gltf");
        SCOPED_TRACE(path);
        const Loaded loaded = Load(path);
        ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
        ExpectWellFormed(loaded.scene);
        EXPECT_EQ(loaded.scene.TriangleCount(), c.triangles);
        if (c.warning) {
            EXPECT_TRUE(HasWarning(loaded.result, c.warning));
        }
        // Every one of these is the same unit square facing +Z.
        if (c.triangles > 0) {
            EXPECT_TRUE(Near(loaded.scene.boundsMin, {-0.5, -0.5, 0}));
            EXPECT_TRUE(Near(loaded.scene.boundsMax, {0.5, 0.5, 0}));
            for (size_t v = 0; v < loaded.scene.vertices.size(); ++v) {
                EXPECT_TRUE(Near(Normal(loaded.scene, v), {0, 0, 1}));
            }
        }
    }
}

TEST(GltfSceneAssimpModels, LoadsTheCamerasOfCamerasGltf) {
    const Loaded loaded = Load(AssimpModel("cameras/Cameras.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ExpectWellFormed(loaded.scene);
    ASSERT_EQ(loaded.scene.cameras.size(), 2u);
    const GltfCamera& perspective = loaded.scene.cameras[0];
    EXPECT_FALSE(perspective.orthographic);
    EXPECT_DOUBLE_EQ(perspective.aspectRatio, 1.0);
    EXPECT_DOUBLE_EQ(perspective.yfov, 0.7);
    EXPECT_DOUBLE_EQ(perspective.zfar, 100.0);
    EXPECT_DOUBLE_EQ(perspective.znear, 0.01);
    EXPECT_TRUE(Near(glm::dvec3(perspective.cameraToWorld[3]), {0.5, 0.5, 3.0}));
    const GltfCamera& orthographic = loaded.scene.cameras[1];
    EXPECT_TRUE(orthographic.orthographic);
    EXPECT_DOUBLE_EQ(orthographic.xmag, 1.0);
    EXPECT_DOUBLE_EQ(orthographic.ymag, 1.0);
    EXPECT_EQ(orthographic.node, 2);
}

// ---------------------------------------------------------------------------------------------
// Files written here.

TEST(GltfSceneHandWritten, TrsHierarchyPlacesVerticesAndNormals) {
    TestGltf g;
    const float n = 0.6f, m = 0.8f;  // a unit normal (0, 0.6, 0.8)
    const int positions = g.Vec3(kTriangle);
    const int normals = g.Vec3({{0, n, m}, {0, n, m}, {0, n, m}});
    const int mesh = g.Mesh(positions, normals, g.Indices<uint16_t>({0, 1, 2}));
    const int child = g.Node({{"translation", {0, 1, 0}}, {"scale", {1, 3, 1}}, {"mesh", mesh}});
    const double h = std::sqrt(0.5);  // 90 degrees about +Y
    g.Roots({g.Node({{"translation", {10, 0, 0}},
                     {"rotation", {0, h, 0, h}},
                     {"scale", {2, 2, 2}},
                     {"children", {child}}})});
    const Loaded loaded = Load(g.Write(WorkDir() / "trs.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ExpectWellFormed(loaded.scene);
    ASSERT_EQ(loaded.scene.vertices.size(), 3u);
    // Child: (x, 3y, z) + (0, 1, 0); parent: scale 2, then (x, y, z) -> (z, y, -x), then +10 x.
    EXPECT_TRUE(Near(Position(loaded.scene, 0), {10, 2, 0}));
    EXPECT_TRUE(Near(Position(loaded.scene, 1), {10, 2, -2}));
    EXPECT_TRUE(Near(Position(loaded.scene, 2), {10, 8, 0}));
    // The inverse transpose: (0, 0.6 / 3, 0.8), renormalised, then rotated. (Transforming the
    // normal like a position would give (0.8, 1.8, 0) instead.)
    const glm::dvec3 expected = glm::normalize(glm::dvec3(0.8, 0.2, 0.0));
    for (size_t v = 0; v < 3; ++v)
        EXPECT_TRUE(Near(Normal(loaded.scene, v), expected));
    EXPECT_EQ(loaded.scene.indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_TRUE(Near(loaded.scene.boundsMin, {10, 2, -2}));
    EXPECT_TRUE(Near(loaded.scene.boundsMax, {10, 8, 0}));
}

TEST(GltfSceneHandWritten, MatrixNodesComposeWithTrsNodes) {
    TestGltf g;
    const float r = static_cast<float>(std::sqrt(0.5));
    const int positions = g.Vec3({{1, 1, 1}, {2, 1, 1}, {1, 2, 1}});
    const int mesh = g.Mesh(positions, g.Vec3({{r, 0, r}, {r, 0, r}, {r, 0, r}}));
    const int grandchild =  // matrix: scale (1, 1, 2)
        g.Node({{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1}}, {"mesh", mesh}});
    const int child = g.Node({{"translation", {1, 0, 0}}, {"children", {grandchild}}});
    // matrix: 90 degrees about +Z, (x, y, z) -> (-y, x, z), then + (1, 2, 3)
    g.Roots({g.Node(
        {{"matrix", {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1}}, {"children", {child}}})});
    const Loaded loaded = Load(g.Write(WorkDir() / "matrix.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ExpectWellFormed(loaded.scene);
    ASSERT_EQ(loaded.scene.vertices.size(), 3u);
    EXPECT_TRUE(Near(Position(loaded.scene, 0), {0, 4, 5}));
    EXPECT_TRUE(Near(Position(loaded.scene, 1), {0, 5, 5}));
    EXPECT_TRUE(Near(Position(loaded.scene, 2), {-1, 4, 5}));
    const glm::dvec3 expected = glm::normalize(glm::dvec3(0, 1, 0.5));
    for (size_t v = 0; v < 3; ++v)
        EXPECT_TRUE(Near(Normal(loaded.scene, v), expected));
}

// A mirroring transform turns a counter-clockwise triangle clockwise: the loader reverses it.
TEST(GltfSceneHandWritten, MirroringTransformKeepsFrontFacesCounterClockwise) {
    for (bool fileNormals : {true, false}) {
        SCOPED_TRACE(fileNormals ? "file normals" : "flat normals");
        TestGltf g;
        const int positions = g.Vec3(kTriangle);
        const int normals = fileNormals ? g.Vec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}}) : -1;
        const int mesh = g.Mesh(positions, normals, g.Indices<uint8_t>({0, 1, 2}));
        g.Roots({g.Node({{"scale", {-1, 1, 1}}, {"mesh", mesh}})});
        const Loaded loaded = Load(g.Write(WorkDir() / "mirror.gltf"));
        ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
        ExpectWellFormed(loaded.scene);
        const GltfScene& s = loaded.scene;
        ASSERT_EQ(s.TriangleCount(), 1u);
        const glm::dvec3 a = Position(s, s.indices[0]), b = Position(s, s.indices[1]),
                         c = Position(s, s.indices[2]);
        EXPECT_TRUE(Near(glm::normalize(glm::cross(b - a, c - a)), {0, 0, 1}));
        EXPECT_TRUE(Near(Normal(s, s.indices[0]), {0, 0, 1}));
        EXPECT_TRUE(Near(b, {0, 1, 0}));  // (a, c, b) of the mirrored file triangle
        EXPECT_TRUE(Near(c, {-1, 0, 0}));
    }
}

TEST(GltfSceneHandWritten, NonIndexedTrianglesKeepTheirOrder) {
    TestGltf g;
    const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0},
                                      {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
    const int positions = g.Vec3(p);
    const int mesh = g.Mesh(positions, g.Vec3(std::vector<glm::vec3>(6, {0, 0, 1})));
    g.Roots({g.Node({{"mesh", mesh}})});
    const Loaded loaded = Load(g.Write(WorkDir() / "nonindexed.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ExpectWellFormed(loaded.scene);
    EXPECT_EQ(loaded.scene.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
    for (size_t v = 0; v < 6; ++v)
        EXPECT_TRUE(Near(Position(loaded.scene, v), p[v]));
}

// A strip and a fan of 5 vertices, in the glTF spec's triangle order (which keeps the
// winding): strip p_i = {v_i, v_(i+1+i%2), v_(i+2-i%2)}, fan p_i = {v_(i+1), v_(i+2), v_0}.
TEST(GltfSceneHandWritten, TriangleStripsAndFansBecomeLists) {
    const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}};
    const std::vector<glm::vec3> up(5, {0, 0, 1});
    for (const auto& [mode, expected] :
         {std::pair{kStrip, std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}},
          std::pair{kFan, std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}}}) {
        for (bool indexed : {false, true}) {
            SCOPED_TRACE(std::string(mode == kStrip ? "strip" : "fan") +
                         (indexed ? ", indexed" : ""));
            TestGltf g;
            const int positions = g.Vec3(p);
            const int normals = g.Vec3(up);
            const int indices = indexed ? g.Indices<uint32_t>({0, 1, 2, 3, 4}) : -1;
            g.Roots({g.Node({{"mesh", g.Mesh(positions, normals, indices, mode)}})});
            const Loaded loaded = Load(g.Write(WorkDir() / "strip.gltf"));
            ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
            ExpectWellFormed(loaded.scene);
            EXPECT_EQ(loaded.scene.indices, expected);
        }
    }
}

// Without NORMAL every triangle gets three vertices of its own with its flat normal.
TEST(GltfSceneHandWritten, FlatNormalsWhereTheFileHasNone) {
    TestGltf g;
    const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 1}, {0, 1, 1}};
    const int positions = g.Vec3(p);
    g.Roots({g.Node({{"mesh", g.Mesh(positions, -1, g.Indices<uint16_t>({0, 1, 2, 0, 2, 3}))}})});
    const Loaded loaded = Load(g.Write(WorkDir() / "flat.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ExpectWellFormed(loaded.scene);
    const GltfScene& s = loaded.scene;
    ASSERT_EQ(s.vertices.size(), 6u);
    EXPECT_EQ(s.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
    const int order[6] = {0, 1, 2, 0, 2, 3};
    for (size_t v = 0; v < 6; ++v) {
        EXPECT_TRUE(Near(Position(s, v), p[static_cast<size_t>(order[v])]));
        EXPECT_TRUE(Near(Normal(s, v), glm::normalize(glm::dvec3(0, -1, 1))));
    }
}

TEST(GltfSceneHandWritten, ReadsByteShortAndIntIndices) {
    const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    for (int type : {kUByte, kUShort, kUInt}) {
        SCOPED_TRACE(type);
        TestGltf g;
        const int positions = g.Vec3(p);
        const int normals = g.Vec3(std::vector<glm::vec3>(4, {0, 0, 1}));
        const int indices = type == kUByte    ? g.Indices<uint8_t>({0, 1, 2, 0, 2, 3})
                            : type == kUShort ? g.Indices<uint16_t>({0, 1, 2, 0, 2, 3})
                                              : g.Indices<uint32_t>({0, 1, 2, 0, 2, 3});
        g.Roots({g.Node({{"mesh", g.Mesh(positions, normals, indices)}})});
        const Loaded loaded = Load(g.Write(WorkDir() / "indices.gltf"));
        ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
        ExpectWellFormed(loaded.scene);
        EXPECT_EQ(loaded.scene.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    }
}

// Two instances of one mesh: the second's indices point at its own vertices.
TEST(GltfSceneHandWritten, InstancesGetVerticesOfTheirOwn) {
    TestGltf g = OneTriangle();
    g.doc["nodes"].push_back({{"mesh", 0}, {"translation", {0, 0, 5}}});
    g.Roots({0, 1});
    const Loaded loaded = Load(g.Write(WorkDir() / "instances.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ExpectWellFormed(loaded.scene);
    EXPECT_EQ(loaded.scene.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_TRUE(Near(Position(loaded.scene, 4), {1, 0, 5}));
    ASSERT_EQ(loaded.scene.draws.size(), 2u);
    EXPECT_EQ(loaded.scene.draws[1].firstIndex, 3u);
}

TEST(GltfSceneHandWritten, DynamicIsInheritedFromAnAncestorsExtras) {
    TestGltf g = OneTriangle();
    g.doc["nodes"] = Json::array();
    const int wheel = g.Node({{"name", "Wheel"}, {"mesh", 0}});
    // An explicit false under a dynamic ancestor does not make it static.
    const int axle = g.Node({{"children", {wheel}}, {"extras", {{"hbao", {{"dynamic", false}}}}}});
    const int car = g.Node({{"children", {axle}}, {"extras", {{"hbao", {{"dynamic", true}}}}}});
    const int ground = g.Node({{"mesh", 0}, {"extras", {{"other", 1}}}});
    const int odd = g.Node({{"mesh", 0}, {"extras", {{"hbao", {{"dynamic", "yes"}}}}}});
    g.Roots({car, ground, odd});
    const Loaded loaded = Load(g.Write(WorkDir() / "dynamic.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ExpectWellFormed(loaded.scene);
    ASSERT_EQ(loaded.scene.draws.size(), 3u);
    EXPECT_TRUE(loaded.scene.draws[0].dynamic);
    EXPECT_EQ(loaded.scene.draws[0].nodeName, "Wheel");
    EXPECT_EQ(loaded.scene.draws[0].node, wheel);
    EXPECT_FALSE(loaded.scene.draws[1].dynamic);
    EXPECT_EQ(loaded.scene.draws[1].nodeName, "node " + std::to_string(ground));
    EXPECT_FALSE(loaded.scene.draws[2].dynamic);
    EXPECT_TRUE(HasWarning(loaded.result, "extras.hbao.dynamic is not true or false"));
}

TEST(GltfSceneHandWritten, BaseColorFactorWithWhiteAsTheDefault) {
    TestGltf g = OneTriangle();
    const Json prim = g.doc["meshes"][0]["primitives"][0];
    g.doc["meshes"][0]["primitives"] = {prim, prim, prim};
    g.doc["meshes"][0]["primitives"][0]["material"] = 0;
    g.doc["meshes"][0]["primitives"][2]["material"] = 1;
    g.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {0.25, 0.5, 0.75, 0.5}}}},
                           {"doubleSided", true}},
                          {{"name", "no pbr block"}}};
    const Loaded loaded = Load(g.Write(WorkDir() / "material.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ASSERT_EQ(loaded.scene.draws.size(), 3u);
    const float* c = loaded.scene.draws[0].baseColor;
    EXPECT_EQ(std::vector<float>(c, c + 4), (std::vector<float>{0.25f, 0.5f, 0.75f, 0.5f}));
    EXPECT_TRUE(loaded.scene.draws[0].doubleSided);
    for (size_t d : {1u, 2u}) {
        const float* white = loaded.scene.draws[d].baseColor;
        EXPECT_EQ(std::vector<float>(white, white + 4), (std::vector<float>{1, 1, 1, 1})) << d;
        EXPECT_FALSE(loaded.scene.draws[d].doubleSided);
    }
}

// A camera node rotated 90 degrees about +X, scaled (2, 3, 4) and moved to (1, 2, 3).
TEST(GltfSceneHandWritten, PerspectiveCameraWithZfarAndAspect) {
    TestGltf g;
    const double h = std::sqrt(0.5);
    g.doc["cameras"] = {
        {{"type", "perspective"},
         {"name", "Main"},
         {"perspective", {{"yfov", 0.8}, {"aspectRatio", 1.5}, {"znear", 0.1}, {"zfar", 50}}}}};
    g.Roots({g.Node({{"camera", 0},
                     {"translation", {1, 2, 3}},
                     {"rotation", {h, 0, 0, h}},
                     {"scale", {2, 3, 4}}})});
    const Loaded loaded = Load(g.Write(WorkDir() / "perspective.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    EXPECT_TRUE(loaded.scene.Empty());
    ASSERT_EQ(loaded.scene.cameras.size(), 1u);
    const GltfCamera& c = loaded.scene.cameras[0];
    EXPECT_EQ(c.name, "Main");
    EXPECT_FALSE(c.orthographic);
    EXPECT_DOUBLE_EQ(c.yfov, 0.8);
    EXPECT_DOUBLE_EQ(c.aspectRatio, 1.5);
    EXPECT_DOUBLE_EQ(c.znear, 0.1);
    EXPECT_DOUBLE_EQ(c.zfar, 50.0);
    // (x, y, z) -> (x, -z, y), no scale: columns +X, +Z, -Y.
    EXPECT_TRUE(Near(glm::dvec3(c.cameraToWorld[0]), {1, 0, 0}, 1e-12));
    EXPECT_TRUE(Near(glm::dvec3(c.cameraToWorld[1]), {0, 0, 1}, 1e-12));
    EXPECT_TRUE(Near(glm::dvec3(c.cameraToWorld[2]), {0, -1, 0}, 1e-12));
    EXPECT_EQ(c.cameraToWorld[3], glm::dvec4(1, 2, 3, 1));
    EXPECT_EQ(glm::dvec4(c.cameraToWorld[0][3], c.cameraToWorld[1][3], c.cameraToWorld[2][3], 0),
              glm::dvec4(0.0));
}

TEST(GltfSceneHandWritten, PerspectiveCameraWithoutZfarOrAspect) {
    TestGltf g;
    g.doc["cameras"] = {
        {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.01}}}}};
    g.Roots({g.Node({{"camera", 0}})});
    const Loaded loaded = Load(g.Write(WorkDir() / "infinite.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ASSERT_EQ(loaded.scene.cameras.size(), 1u);
    EXPECT_EQ(loaded.scene.cameras[0].zfar, 0.0);         // infinite
    EXPECT_EQ(loaded.scene.cameras[0].aspectRatio, 0.0);  // the viewport's
    EXPECT_EQ(loaded.scene.cameras[0].name, "camera 0");
    EXPECT_EQ(loaded.scene.cameras[0].cameraToWorld, glm::dmat4(1.0));
}

// An orthographic camera under a parent scaled 5 times: the translation scales, the axes do not.
TEST(GltfSceneHandWritten, OrthographicCameraUnderAScaledParent) {
    TestGltf g;
    g.doc["cameras"] = {
        {{"type", "orthographic"},
         {"orthographic", {{"xmag", 2}, {"ymag", 1}, {"znear", 0}, {"zfar", 100}}}}};
    const int camera = g.Node({{"name", "Top"}, {"camera", 0}, {"translation", {1, 0, 0}}});
    g.Roots({g.Node({{"scale", {5, 5, 5}}, {"translation", {0, 0, 10}}, {"children", {camera}}})});
    const Loaded loaded = Load(g.Write(WorkDir() / "orthographic.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ASSERT_EQ(loaded.scene.cameras.size(), 1u);
    const GltfCamera& c = loaded.scene.cameras[0];
    EXPECT_TRUE(c.orthographic);
    EXPECT_EQ(c.name, "Top");  // the camera has no name of its own
    EXPECT_DOUBLE_EQ(c.xmag, 2.0);
    EXPECT_DOUBLE_EQ(c.ymag, 1.0);
    EXPECT_DOUBLE_EQ(c.znear, 0.0);
    EXPECT_DOUBLE_EQ(c.zfar, 100.0);
    glm::dmat4 expected(1.0);
    expected[3] = glm::dvec4(5, 0, 10, 1);
    EXPECT_EQ(c.cameraToWorld, expected);
}

TEST(GltfSceneHandWritten, CamerasInDepthFirstOrder) {
    TestGltf g;
    const Json perspective = {{"type", "perspective"},
                              {"perspective", {{"yfov", 1}, {"znear", 1}}}};
    g.doc["cameras"] = {perspective, perspective, perspective};
    g.doc["nodes"] = {{{"camera", 0}, {"children", {1, 3}}},
                      {{"children", {2}}},
                      {{"camera", 1}},
                      {{"camera", 2}}};
    g.Roots({0});
    const Loaded loaded = Load(g.Write(WorkDir() / "order.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ASSERT_EQ(loaded.scene.cameras.size(), 3u);
    EXPECT_EQ(loaded.scene.cameras[0].node, 0);
    EXPECT_EQ(loaded.scene.cameras[1].node, 2);
    EXPECT_EQ(loaded.scene.cameras[2].node, 3);
}

TEST(GltfSceneHandWritten, EmptySceneLoads) {
    TestGltf g;  // one scene, "nodes": []
    const Loaded loaded = Load(g.Write(WorkDir() / "empty.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    EXPECT_TRUE(loaded.scene.Empty());
    EXPECT_EQ(loaded.scene.boundsMin, glm::dvec3(0.0));
    EXPECT_EQ(loaded.scene.boundsMax, glm::dvec3(0.0));
}

TEST(GltfSceneHandWritten, TheDefaultSceneIsTheOneDrawn) {
    TestGltf g = OneTriangle();
    g.doc["scenes"] = {{{"nodes", Json::array()}}, {{"nodes", {0}}}};
    g.doc["scene"] = 1;
    const Loaded loaded = Load(g.Write(WorkDir() / "default.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    EXPECT_EQ(loaded.scene.TriangleCount(), 1u);
    g.doc.erase("scene");  // then scenes[0]
    const Loaded first = Load(g.Write(WorkDir() / "first.gltf"));
    ASSERT_TRUE(first.result.ok) << first.result.message;
    EXPECT_TRUE(first.scene.Empty());
}

TEST(GltfSceneHandWritten, AMissingTextureIsOnlyAWarning) {
    TestGltf g = OneTriangle();
    g.doc["images"] = {{{"uri", "no-such-texture.png"}}};
    g.doc["textures"] = {{{"source", 0}}};
    g.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    g.doc["meshes"][0]["primitives"][0]["material"] = 0;
    const Loaded loaded = Load(g.Write(WorkDir() / "texture.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    EXPECT_EQ(loaded.scene.TriangleCount(), 1u);
    EXPECT_TRUE(HasWarning(loaded.result, "\"no-such-texture.png\"", "its file is missing"));
}

// A .glb written here from a .gltf's JSON and binary data: told apart by its magic, not its
// name (this one is called .gltf).
TEST(GltfSceneHandWritten, GlbIsToldApartByItsMagic) {
    TestGltf g = OneTriangle();
    std::vector<unsigned char> bin = g.bin;
    g.doc["buffers"] = {{{"byteLength", bin.size()}}};
    std::string json = g.doc.dump();
    while (json.size() % 4 != 0)
        json += ' ';
    while (bin.size() % 4 != 0)
        bin.push_back(0);
    std::vector<unsigned char> glb;
    const auto u32 = [&](uint32_t v) {
        for (int k = 0; k < 4; ++k)
            glb.push_back(static_cast<unsigned char>(v >> (8 * k)));
    };
    u32(0x46546C67);
    u32(2);
    u32(static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
    u32(static_cast<uint32_t>(json.size()));
    u32(0x4E4F534A);
    glb.insert(glb.end(), json.begin(), json.end());
    u32(static_cast<uint32_t>(bin.size()));
    u32(0x004E4942);
    glb.insert(glb.end(), bin.begin(), bin.end());
    const Loaded loaded = Load(WriteBytes(WorkDir() / "binary.gltf", glb.data(), glb.size()));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    EXPECT_EQ(loaded.scene.TriangleCount(), 1u);
}

// ---------------------------------------------------------------------------------------------
// Bad files: each refused with the path and a phrase naming its real problem.

TEST(GltfSceneBadFiles, IndexOutOfRange) {
    // Its first index is 255; the mesh has 24 vertices.
    EXPECT_TRUE(Refused(AssimpModel("IndexOutOfRange/IndexOutOfRange.gltf"),
                        "accessor 0 (indices of mesh 0 primitive 0): index 255 (at position 0) "
                        "is out of range, the primitive has 24 vertices; 1 of its 36 indices is "
                        "out of range"));
}

TEST(GltfSceneBadFiles, AllIndicesOutOfRange) {
    // Every index is 65535.
    EXPECT_TRUE(Refused(AssimpModel("IndexOutOfRange/AllIndicesOutOfRange.gltf"),
                        "index 65535 (at position 0) is out of range, the primitive has 24 "
                        "vertices; 36 of its 36 indices are out of range"));
}

// The largest index that is still out of range.
TEST(GltfSceneBadFiles, IndexEqualToTheVertexCount) {
    TestGltf g;
    const int positions = g.Vec3(kTriangle);
    const int normals = g.Vec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    g.Roots({g.Node({{"mesh", g.Mesh(positions, normals, g.Indices<uint32_t>({0, 1, 3}))}})});
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "index.gltf"),
                        "accessor 2 (indices of mesh 0 primitive 0): index 3 (at position 2) is "
                        "out of range, the primitive has 3 vertices"));
}

TEST(GltfSceneBadFiles, MissingBin) {
    EXPECT_TRUE(Refused(AssimpModel("MissingBin/BoxTextured.gltf"),
                        "buffer 0: its file \"BoxTextured0.bin\" is missing"));
}

// wrongTypes/: BoxTextured with one property of the wrong JSON type each. tinygltf 2.7 loads
// five of the six without a word (it skips what it cannot read), so the loader's schema check
// names them.
TEST(GltfSceneBadFiles, WrongTypesBadArray) {
    EXPECT_TRUE(Refused(AssimpModel("wrongTypes/badArray.gltf"),
                        "meshes[0].primitives: expected an array, found an object"));
}

TEST(GltfSceneBadFiles, WrongTypesBadExtension) {
    EXPECT_TRUE(Refused(AssimpModel("wrongTypes/badExtension.gltf"),
                        "materials[0].pbrMetallicRoughness.baseColorTexture.extensions."
                        "KHR_texture_transform: expected an object, found the string \"Not an "
                        "object\""));
}

TEST(GltfSceneBadFiles, WrongTypesBadNumber) {
    // normalTexture also lacks its required "index"; the wrong type is named first.
    EXPECT_TRUE(Refused(AssimpModel("wrongTypes/badNumber.gltf"),
                        "materials[0].normalTexture.scale: expected a number, found the string "
                        "\"not a number\""));
}

TEST(GltfSceneBadFiles, WrongTypesBadObject) {
    EXPECT_TRUE(Refused(AssimpModel("wrongTypes/badObject.gltf"),
                        "materials[0].pbrMetallicRoughness: expected an object, found an array"));
}

TEST(GltfSceneBadFiles, WrongTypesBadString) {
    EXPECT_TRUE(Refused(AssimpModel("wrongTypes/badString.gltf"),
                        "scenes[0].name: expected a string, found the number 42"));
}

TEST(GltfSceneBadFiles, WrongTypesBadUint) {
    EXPECT_TRUE(Refused(AssimpModel("wrongTypes/badUint.gltf"),
                        "materials[0].pbrMetallicRoughness.baseColorTexture.index: expected an "
                        "index (a non-negative integer), found the number -1"));
}

TEST(GltfSceneBadFiles, SchemaFailuresSceneWrongType) {
    // Its buffer's BoxTextured0.bin is missing too; the JSON is checked first.
    EXPECT_TRUE(Refused(AssimpModel("SchemaFailures/sceneWrongType.gltf"),
                        "scene: expected an index (a non-negative integer), found the string "
                        "\"hello\""));
}

TEST(GltfSceneBadFiles, BoxWithInfinites) {
    // Every POSITION has an x of +-infinity (the normals are fine): its one primitive is left
    // out, and nothing is left to render.
    EXPECT_TRUE(Refused(AssimpModel("BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb"),
                        "nothing renderable is left: every triangle primitive was left out "
                        "(accessor 2 (POSITION of mesh 0 primitive 0): vertex 0 has a non-finite "
                        "position (-inf, -0.5, 0.5); 24 of its 24 positions are non-finite)"));
}

// A primitive with a non-finite position is left out with a warning naming the accessor and the
// count; the rest of the scene renders.
TEST(GltfSceneRepairs, APrimitiveWithANonFinitePositionIsLeftOut) {
    TestGltf g;
    const float inf = std::numeric_limits<float>::infinity();
    const int good = g.Mesh(g.Vec3(kTriangle));
    const int bad = g.Mesh(g.Vec3({{0, 0, 0}, {inf, 0, 0}, {0, 1, 0}}));
    g.Roots({g.Node({{"mesh", bad}}), g.Node({{"mesh", good}}), g.Node({{"mesh", bad}})});
    const Loaded loaded = Load(g.Write(WorkDir() / "inf.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ExpectWellFormed(loaded.scene);
    EXPECT_EQ(loaded.scene.TriangleCount(), 1u);
    ASSERT_EQ(loaded.scene.draws.size(), 1u);
    EXPECT_EQ(loaded.scene.draws[0].mesh, good);
    EXPECT_TRUE(HasWarning(loaded.result,
                           "accessor 1 (POSITION of mesh 1 primitive 0): vertex 1 has a non-finite "
                           "position (inf, 0, 0); 1 of its 3 positions is non-finite; mesh 1 "
                           "primitive 0 is left out"));
    EXPECT_EQ(loaded.result.warnings.size(), 1u) << "one warning however many nodes instance it";
}

// Repaired, not refused: its NORMAL accessor has four (0, 0, 0), four (0, -0.1, 0) and sixteen
// unit normals; the zero ones are rebuilt from the faces around them and the short ones
// renormalised, each with a warning naming the accessor and the counts.
TEST(GltfSceneRepairs, BoxBadNormals) {
    const Loaded loaded = Load(AssimpModel("BoxBadNormals-glTF-Binary/BoxBadNormals.glb"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ExpectWellFormed(loaded.scene);
    EXPECT_TRUE(HasWarning(loaded.result,
                           "accessor 1 (NORMAL of mesh 0 primitive 0): vertex 0 has a zero-length "
                           "normal (0, 0, 0); of its 24 normals, 4 are zero-length, 4 are not "
                           "unit length; the zero-length and non-finite ones are rebuilt from the "
                           "faces around them"));
    EXPECT_TRUE(HasWarning(loaded.result, "accessor 1 (NORMAL of mesh 0 primitive 0): 4 of its 24",
                           "not unit length; renormalised"));
    // A box's faces have vertices of their own: every vertex's normal is its triangles' flat
    // normal, the rebuilt ones too.
    const GltfScene& s = loaded.scene;
    ASSERT_EQ(s.TriangleCount(), 12u);
    for (size_t t = 0; t < s.TriangleCount(); ++t) {
        const glm::dvec3 a = Position(s, s.indices[3 * t]), b = Position(s, s.indices[3 * t + 1]),
                         c = Position(s, s.indices[3 * t + 2]);
        const glm::dvec3 flat = glm::normalize(glm::cross(b - a, c - a));
        for (int k = 0; k < 3; ++k)
            EXPECT_TRUE(Near(Normal(s, s.indices[3 * t + k]), flat)) << "triangle " << t;
    }
}

TEST(GltfSceneBadFiles, RecursiveNodes) {
    EXPECT_TRUE(Refused(AssimpModel("RecursiveNodes/RecursiveNodes.gltf"),
                        "node 1 lists node 0 as a child, which is its own ancestor: the node "
                        "hierarchy has a cycle (node 0 -> node 1 -> node 0)"));
}

TEST(GltfSceneBadFiles, NoScene) {
    // "scene": 0, but no "scenes" at all.
    EXPECT_TRUE(Refused(AssimpModel("TestNoRootNode/NoScene.gltf"),
                        "the file has no scene to render: it has no \"scenes\" array"));
}

// SceneWithoutNodes.gltf is {"asset", "scene": 0, "scenes": [{}]}: its scene exists and simply
// has no "nodes" (glTF makes scene.nodes optional). That is a valid scene with nothing in it, so
// it loads, empty, rather than being refused.
TEST(GltfSceneBadFiles, SceneWithoutNodesIsAValidEmptyScene) {
    const Loaded loaded = Load(AssimpModel("TestNoRootNode/SceneWithoutNodes.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    EXPECT_TRUE(loaded.scene.Empty());
    EXPECT_TRUE(loaded.scene.cameras.empty());
}

TEST(GltfSceneBadFiles, IncorrectVertexArrays) {
    // Its meshes' vertex arrays are cut to 35 elements (its bufferViews 2 to 4 also run past
    // the 514-byte buffer, but no primitive reads them). The first drawn is TruncatedCube's.
    EXPECT_TRUE(Refused(AssimpModel("IncorrectVertexArrays/Cube.gltf"),
                        "mesh 1 (\"TruncatedCube\") primitive 0: a TRIANGLES primitive needs a "
                        "multiple of 3 vertices, it has 35 (accessor 6)"));
}

TEST(GltfSceneBadFiles, DracoIsAnUnsupportedRequiredExtension) {
    EXPECT_TRUE(Refused(AssimpModel("draco/2CylinderEngine.gltf"),
                        "the file requires the extension \"KHR_draco_mesh_compression\" "
                        "(extensionsRequired), which this loader does not support"));
}

// 2CylinderEngine.glb: a 12-byte header, the JSON chunk's header at 12, its 43444 bytes at 20,
// the BIN chunk's header at 43464 and its 1794612 bytes at 43472 (1838084 in all).
std::string TruncatedEngine(size_t length) {
    const std::vector<unsigned char> bytes =
        ReadBytes(AssimpModel("2CylinderEngine-glTF-Binary/2CylinderEngine.glb"));
    EXPECT_EQ(bytes.size(), 1838084u);
    return WriteBytes(WorkDir() / "truncated.glb", bytes.data(), std::min(length, bytes.size()));
}

TEST(GltfSceneBadFiles, GlbTruncatedInsideTheMagic) {
    EXPECT_TRUE(Refused(TruncatedEngine(2),
                        "truncated glTF binary: the file ends inside the "
                        "12-byte GLB header (it has 2 bytes)"));
}

TEST(GltfSceneBadFiles, GlbTruncatedInsideTheHeader) {
    EXPECT_TRUE(Refused(TruncatedEngine(9),
                        "truncated glTF binary: the file ends inside the "
                        "12-byte GLB header (it has 9 bytes)"));
}

TEST(GltfSceneBadFiles, GlbTruncatedInsideTheJsonChunkHeader) {
    EXPECT_TRUE(Refused(TruncatedEngine(15),
                        "truncated glTF binary: the file ends inside the 8-byte header of the "
                        "JSON chunk at byte 12 (the file has 15 of the 1838084 bytes"));
}

TEST(GltfSceneBadFiles, GlbTruncatedInsideTheJsonChunk) {
    EXPECT_TRUE(Refused(TruncatedEngine(2000),
                        "truncated glTF binary: the file ends inside the JSON chunk, which "
                        "declares 43444 bytes from byte 20 (the file has 2000 of the 1838084"));
}

TEST(GltfSceneBadFiles, GlbTruncatedBetweenTheChunks) {
    EXPECT_TRUE(Refused(TruncatedEngine(43464),
                        "truncated glTF binary: the file ends before the BIN chunk at byte 43464"));
}

TEST(GltfSceneBadFiles, GlbTruncatedInsideTheBinChunk) {
    EXPECT_TRUE(Refused(TruncatedEngine(500000),
                        "truncated glTF binary: the file ends inside the BIN chunk, which "
                        "declares 1794612 bytes from byte 43472 (the file has 500000 of"));
}

TEST(GltfSceneBadFiles, GlbMissingItsLastByte) {
    EXPECT_TRUE(Refused(TruncatedEngine(1838083), "the file ends inside the BIN chunk"));
}

TEST(GltfSceneBadFiles, ZeroByteFile) {
    EXPECT_TRUE(Refused(WriteText(WorkDir() / "empty.glb", ""), "the file is empty (0 bytes)"));
}

TEST(GltfSceneBadFiles, MissingPath) {
    EXPECT_TRUE(Refused((WorkDir() / "no-such-file.gltf").string(), "no such file"));
}

TEST(GltfSceneBadFiles, Directory) {
    EXPECT_TRUE(Refused(WorkDir().string(), "is a directory, not a glTF file"));
}

TEST(GltfSceneBadFiles, NotARegularFile) {
    EXPECT_TRUE(Refused("/dev/null", "is not a regular file"));
}

TEST(GltfSceneBadFiles, NeitherGlbNorJson) {
    EXPECT_TRUE(Refused(WriteText(WorkDir() / "text.gltf", "hello, world"),
                        "the file is neither a glTF binary (it does not start with \"glTF\") nor "
                        "valid JSON: [json.exception.parse_error.101]"));
}

// Random bytes are refused by the JSON parser at the first byte that cannot be JSON, with its
// line and column, whatever brackets happen to follow.
TEST(GltfSceneBadFiles, RandomBytesAreNotJson) {
    std::mt19937 random(14);
    std::vector<unsigned char> bytes(1 << 20);
    for (unsigned char& b : bytes)
        b = static_cast<unsigned char>(random());
    bytes[0] = 0xC3;  // not "glTF", not '{'
    EXPECT_TRUE(Refused(WriteBytes(WorkDir() / "random.gltf", bytes.data(), bytes.size()),
                        "nor valid JSON: [json.exception.parse_error.101] parse error at line 1, "
                        "column 1"));
}

TEST(GltfSceneBadFiles, GlbWithAnEmptyJsonChunk) {
    const auto u32 = [](std::vector<unsigned char>* out, uint32_t v) {
        for (int i = 0; i < 4; ++i)
            out->push_back(static_cast<unsigned char>(v >> (8 * i)));
    };
    // The JSON follows a chunk header that declares none of it, so that read as chunks, the
    // JSON text is the second chunk's header.
    const std::string json = "{\"asset\":{\"version\":\"2.0\"}}    ";
    std::vector<unsigned char> glb;
    u32(&glb, 0x46546C67);  // "glTF"
    u32(&glb, 2);
    u32(&glb, static_cast<uint32_t>(12 + 8 + json.size()));
    u32(&glb, 0);
    u32(&glb, 0x4E4F534A);  // "JSON"
    glb.insert(glb.end(), json.begin(), json.end());
    EXPECT_TRUE(Refused(WriteBytes(WorkDir() / "empty-json.glb", glb.data(), glb.size()),
                        "invalid glTF binary: its JSON chunk is empty (its length is 0)"));
}

TEST(GltfSceneBadFiles, TruncatedJson) {
    const std::string text = ReadGltfJson(AssimpModel("BoxTextured-glTF/BoxTextured.gltf")).dump();
    EXPECT_TRUE(Refused(WriteText(WorkDir() / "cut.gltf", text.substr(0, text.size() / 2)),
                        "nor valid JSON: [json.exception.parse_error.101] parse error"));
}

TEST(GltfSceneBadFiles, GltfOneIsRefused) {
    TestGltf g = OneTriangle();
    g.doc["asset"]["version"] = "1.0";
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "v1.gltf"),
                        "asset.version: the file is glTF "
                        "\"1.0\", this loader reads glTF 2.0 "
                        "only"));
}

// The count claims 10^12 positions in a 36-byte bufferView: refused before any allocation.
TEST(GltfSceneBadFiles, AccessorCountBeyondItsBuffer) {
    TestGltf g = OneTriangle();
    g.doc["accessors"][0]["count"] = 1000000000000;
    g.doc["meshes"][0]["primitives"][0]["attributes"].erase("NORMAL");
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "count.gltf"),
                        "accessor 0 (POSITION of mesh 0 primitive 0): its 1000000000000 elements "
                        "of 12 bytes (stride 12, byteOffset 0) need 12000000000000 bytes, beyond "
                        "the 36 bytes of bufferView 0"));
}

TEST(GltfSceneBadFiles, AccessorByteOffsetBeyondItsBufferView) {
    TestGltf g = OneTriangle();
    g.doc["accessors"][0]["byteOffset"] = 4;
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "offset.gltf"),
                        "its 3 elements of 12 bytes (stride 12, byteOffset 4) need 40 bytes, "
                        "beyond the 36 bytes of bufferView 0"));
}

TEST(GltfSceneBadFiles, BufferViewBeyondItsBuffer) {
    TestGltf g = OneTriangle();
    g.doc["bufferViews"][2]["byteLength"] = 600;
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "view.gltf"),
                        "bufferView 2: its 600 bytes from byteOffset 72 lie beyond the 78 bytes "
                        "of buffer 0 (used by accessor 2 (indices of mesh 0 primitive 0))"));
}

TEST(GltfSceneBadFiles, ByteStrideSmallerThanTheElement) {
    TestGltf g = OneTriangle();
    g.doc["bufferViews"][0]["byteStride"] = 8;
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "stride.gltf"),
                        "bufferView 0: its byteStride 8 is smaller than the 12-byte elements of "
                        "accessor 0 (POSITION of mesh 0 primitive 0)"));
}

TEST(GltfSceneBadFiles, ByteStrideNotAMultipleOfFour) {
    TestGltf g = OneTriangle();
    g.doc["bufferViews"][0]["byteStride"] = 14;
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "stride.gltf"),
                        "bufferViews[0].byteStride: expected a multiple of 4 from 4 to 252, found "
                        "14"));
}

TEST(GltfSceneBadFiles, DataUriShorterThanByteLength) {
    TestGltf g = OneTriangle();
    g.Write(WorkDir() / "unused.gltf");
    g.doc["buffers"][0]["byteLength"] = 79;
    EXPECT_TRUE(Refused(WriteText(WorkDir() / "short.gltf", g.doc.dump()),
                        "buffer 0: its data URI holds 78 bytes, but its byteLength is 79"));
}

TEST(GltfSceneBadFiles, VertexArraysThatDisagree) {
    TestGltf g;
    const int positions = g.Vec3(kTriangle);
    const int mesh = g.Mesh(positions, g.Vec3({{0, 0, 1}, {0, 0, 1}}));
    g.Roots({g.Node({{"mesh", mesh}})});
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "disagree.gltf"),
                        "mesh 0 primitive 0: its vertex arrays disagree: POSITION (accessor 0) "
                        "has 3 elements, NORMAL (accessor 1) has 2"));
}

TEST(GltfSceneBadFiles, QuantizedPositionsAreRefusedByName) {
    TestGltf g;
    const std::vector<uint16_t> p = {0, 0, 0, 0, 65535, 0, 0, 0, 65535, 0, 0, 0};  // padded VEC3s
    const int view = g.View(p.data(), p.size() * 2, 8);
    const int positions = g.Accessor(view, kUShort, 3, "VEC3");
    g.doc["accessors"][positions]["normalized"] = true;
    g.Roots({g.Node({{"mesh", g.Mesh(positions)}})});
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "quantized.gltf"),
                        "accessor 0 (POSITION of mesh 0 primitive 0): expected VEC3 FLOAT, found "
                        "normalized VEC3 UNSIGNED_SHORT, a KHR_mesh_quantization encoding, which "
                        "this loader does not support"));
}

TEST(GltfSceneBadFiles, PositionsOfTheWrongType) {
    TestGltf g = OneTriangle();
    g.doc["accessors"][0]["type"] = "VEC2";
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "vec2.gltf"),
                        "accessor 0 (POSITION of mesh 0 primitive 0): expected VEC3 FLOAT, found "
                        "VEC2 FLOAT"));
}

TEST(GltfSceneBadFiles, FloatIndices) {
    TestGltf g = OneTriangle();
    g.doc["accessors"][2]["componentType"] = kFloat;
    g.doc["accessors"][2]["count"] = 1;
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "indices.gltf"),
                        "accessor 2 (indices of mesh 0 primitive 0): indices must be SCALAR "
                        "UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, found SCALAR FLOAT"));
}

TEST(GltfSceneBadFiles, SparseAccessorsAreRefused) {
    TestGltf g = OneTriangle();
    const int indices = g.Indices<uint8_t>({1});
    g.doc["accessors"][0]["sparse"] = {
        {"count", 1},
        {"indices", {{"bufferView", indices}, {"componentType", kUByte}}},
        {"values", {{"bufferView", 0}}}};
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "sparse.gltf"),
                        "accessor 0 (POSITION of mesh 0 primitive 0) is sparse; sparse accessors "
                        "are not supported"));
}

TEST(GltfSceneBadFiles, PrimitiveWithoutPosition) {
    TestGltf g = OneTriangle();
    g.doc["meshes"][0]["primitives"][0]["attributes"].erase("POSITION");
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "noposition.gltf"),
                        "mesh 0 primitive 0: it has no POSITION attribute"));
}

TEST(GltfSceneRepairs, NonFiniteNormalIsRebuiltFromItsFace) {
    TestGltf g;
    const float nan = std::nanf("");
    const int positions = g.Vec3(kTriangle);
    const int mesh = g.Mesh(positions, g.Vec3({{0, 0, 1}, {nan, 0, 1}, {0, 0, 1}}));
    g.Roots({g.Node({{"mesh", mesh}})});
    const Loaded loaded = Load(g.Write(WorkDir() / "nan.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ExpectWellFormed(loaded.scene);
    EXPECT_TRUE(HasWarning(loaded.result,
                           "accessor 1 (NORMAL of mesh 0 primitive 0): vertex 1 has a non-finite "
                           "normal (nan, 0, 1); of its 3 normals, 1 is non-finite; the zero-length "
                           "and non-finite ones are rebuilt from the faces around them"));
    ASSERT_EQ(loaded.scene.vertices.size(), 3u);
    for (size_t v = 0; v < 3; ++v)
        EXPECT_TRUE(Near(Normal(loaded.scene, v), {0, 0, 1})) << "vertex " << v;
}

// A rebuilt normal is the area-weighted sum of the faces around the vertex, in the file's space:
// the node's transform then turns it as it turns the file's own normals (here a mirror, whose
// reversed winding keeps the front faces).
TEST(GltfSceneRepairs, ARebuiltNormalWeighsTheFacesAroundItsVertexByArea) {
    TestGltf g;
    // Vertex 0 is shared by a unit triangle facing +Z and a twice-as-large one facing +X.
    const int positions = g.Vec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 2, 0}, {0, 0, 2}});
    const int normals = g.Vec3({{0, 0, 0}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}});
    const int mesh = g.Mesh(positions, normals, g.Indices<uint16_t>({0, 1, 2, 0, 3, 4}));
    g.Roots({g.Node({{"mesh", mesh}}), g.Node({{"mesh", mesh}, {"scale", {-1, 1, 1}}})});
    const Loaded loaded = Load(g.Write(WorkDir() / "shared.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ExpectWellFormed(loaded.scene);
    const glm::dvec3 expected = glm::normalize(glm::dvec3(4, 0, 1));  // areas 2 and 0.5, doubled
    EXPECT_TRUE(Near(Normal(loaded.scene, 0), expected));
    EXPECT_TRUE(Near(Normal(loaded.scene, 5), {-expected.x, expected.y, expected.z}))
        << "the mirrored instance's normal is mirrored";
    EXPECT_EQ(std::count_if(loaded.result.warnings.begin(), loaded.result.warnings.end(),
                            [](const std::string& w) { return w.find("rebuilt") != w.npos; }),
              1)
        << "one warning for the accessor, however many nodes instance it";
}

// A zero normal whose vertex has no face of any area around it gets +Y, as a degenerate
// triangle's flat normal does.
TEST(GltfSceneRepairs, ANormalWithOnlyDegenerateFacesAroundItGetsPlusY) {
    TestGltf g;
    const int positions = g.Vec3({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
    const int mesh = g.Mesh(positions, g.Vec3({{0, 0, 0}, {0, 0, 1}, {0, 0, 1}}));
    g.Roots({g.Node({{"mesh", mesh}})});
    const Loaded loaded = Load(g.Write(WorkDir() / "degenerate.gltf"));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ExpectWellFormed(loaded.scene);
    EXPECT_TRUE(Near(Normal(loaded.scene, 0), {0, 1, 0}));
    EXPECT_TRUE(Near(Normal(loaded.scene, 1), {0, 0, 1})) << "a good normal stays";
}

TEST(GltfSceneBadFiles, SingularNodeTransform) {
    TestGltf g = OneTriangle();
    g.doc["nodes"][0]["name"] = "Flat";
    g.doc["nodes"][0]["scale"] = {1, 0, 1};
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "singular.gltf"),
                        "node 0 (\"Flat\"): its transform is singular (determinant 0), so its "
                        "normals cannot be transformed"));
}

TEST(GltfSceneBadFiles, SingularMatrixWithoutAMeshIsRefusedToo) {
    TestGltf g = OneTriangle();
    g.doc["nodes"].push_back(
        {{"matrix", {1, 0, 0, 0, 2, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}, {"children", {0}}});
    g.Roots({1});
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "singular.gltf"), "node 1: its transform is singular"));
}

TEST(GltfSceneBadFiles, WorldTransformThatOverflows) {
    TestGltf g = OneTriangle();
    g.doc["nodes"][0]["scale"] = {1e200, 1e200, 1e200};
    g.doc["nodes"].push_back({{"scale", {1e200, 1e200, 1e200}}, {"children", {0}}});
    g.Roots({1});
    EXPECT_TRUE(
        Refused(g.Write(WorkDir() / "overflow.gltf"), "node 0: its world transform overflows"));
}

TEST(GltfSceneBadFiles, ChildIndexOutOfRange) {
    TestGltf g = OneTriangle();
    g.doc["nodes"][0]["children"] = {5};
    EXPECT_TRUE(
        Refused(g.Write(WorkDir() / "child.gltf"),
                "nodes[0].children[0]: index 5 is out of range: the file's \"nodes\" array has 1 "
                "element"));
}

TEST(GltfSceneBadFiles, NodeWithTwoParents) {
    TestGltf g = OneTriangle();
    g.doc["nodes"].push_back({{"children", {0}}});
    g.doc["nodes"].push_back({{"children", {0}}});
    g.Roots({1, 2});
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "dag.gltf"),
                        "node 2 lists node 0 as a child, but that node already has another "
                        "parent"));
}

TEST(GltfSceneBadFiles, NodeThatIsItsOwnChild) {
    TestGltf g = OneTriangle();
    g.doc["nodes"][0]["children"] = {0};
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "self.gltf"),
                        "the node hierarchy has a cycle (node 0 -> node 0)"));
}

TEST(GltfSceneBadFiles, MatrixAndTrsTogether) {
    TestGltf g = OneTriangle();
    g.doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    g.doc["nodes"][0]["scale"] = {2, 2, 2};
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "both.gltf"),
                        "nodes[0]: a node has either \"matrix\" or translation/rotation/scale, "
                        "not both"));
}

TEST(GltfSceneBadFiles, CameraWithNegativeYfov) {
    TestGltf g;
    g.doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", -1}, {"znear", 1}}}}};
    g.Roots({g.Node({{"camera", 0}})});
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "yfov.gltf"),
                        "cameras[0].perspective.yfov: expected a number > 0, found -1"));
}

TEST(GltfSceneBadFiles, CameraWithZfarBeforeZnear) {
    TestGltf g;
    g.doc["cameras"] = {{{"type", "perspective"},
                         {"name", "Near"},
                         {"perspective", {{"yfov", 1}, {"znear", 1}, {"zfar", 0.5}}}}};
    g.Roots({g.Node({{"camera", 0}})});
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "zfar.gltf"),
                        "camera 0 (\"Near\") of node 0: zfar 0.5 is not beyond znear 1"));
}

TEST(GltfSceneBadFiles, CameraWithAYfovOf180Degrees) {
    TestGltf g;
    g.doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 3.5}, {"znear", 1}}}}};
    g.Roots({g.Node({{"camera", 0}})});
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "wide.gltf"),
                        "camera 0 of node 0: yfov 3.5 is not below pi (180 degrees)"));
}

TEST(GltfSceneBadFiles, OrthographicCameraWithNegativeXmag) {
    TestGltf g;
    g.doc["cameras"] = {{{"type", "orthographic"},
                         {"orthographic", {{"xmag", -2}, {"ymag", 1}, {"znear", 0}, {"zfar", 9}}}}};
    g.Roots({g.Node({{"camera", 0}})});
    EXPECT_TRUE(Refused(g.Write(WorkDir() / "xmag.gltf"),
                        "camera 0 of node 0: xmag must be a finite number > 0, it is -2"));
}

TEST(GltfSceneBadFiles, TooDeeplyNestedJson) {
    TestGltf g = OneTriangle();
    std::string text = g.doc.dump();
    text.insert(text.size() - 1,
                ", \"extras\": " + std::string(5000, '[') + std::string(5000, ']'));
    EXPECT_TRUE(
        Refused(WriteText(WorkDir() / "deep.gltf", text), "the JSON nests deeper than 100"));
}

// ---------------------------------------------------------------------------------------------
// Buffer and image uris: RFC 3986 URI-references, percent-decoded, read from the scene's folder
// only unless the loader is allowed out of it.

GltfLoadOptions AllowingFilesOutside() {
    GltfLoadOptions options;
    options.allowFilesOutsideSceneFolder = true;
    return options;
}

const std::string kOutsideNotAllowed =
    "; files outside the scene's folder are read only when allowed "
    "(GltfLoadOptions::allowFilesOutsideSceneFolder, the mini-engine's "
    "--allow-files-outside-scene-folder)";

// OneTriangle with its buffer in a file of its own: the binary data written to binFile (unless
// it is empty), the .gltf to gltf with the buffer's uri as given.
std::string WriteWithBufferFile(const fs::path& gltf, const std::string& uri,
                                const fs::path& binFile) {
    TestGltf g = OneTriangle();
    if (!binFile.empty()) WriteBytes(binFile, g.bin.data(), g.bin.size());
    g.doc["buffers"] = {{{"byteLength", g.bin.size()}, {"uri", uri}}};
    return WriteText(gltf, g.doc.dump(1));
}

// OneTriangle (its buffer a data URI) with one image of the given uri.
std::string WriteWithImage(const fs::path& gltf, const std::string& uri) {
    TestGltf g = OneTriangle();
    g.doc["images"] = {{{"uri", uri}}};
    g.doc["textures"] = {{{"source", 0}}};
    return g.Write(gltf);
}

::testing::AssertionResult LoadsOneTriangle(const std::string& path,
                                            const GltfLoadOptions& options = {}) {
    const Loaded loaded = Load(path, options);
    if (!loaded.result.ok) return ::testing::AssertionFailure() << loaded.result.message;
    if (loaded.scene.TriangleCount() != 1) {
        return ::testing::AssertionFailure() << loaded.scene.TriangleCount() << " triangles";
    }
    return ::testing::AssertionSuccess();
}

// The file system would end the name at the NUL and open "ok.bin".
TEST(GltfSceneUris, ANulCharacterInABufferUriIsRefused) {
    const fs::path dir = WorkDir();
    const std::string gltf =
        WriteWithBufferFile(dir / "scene.gltf", std::string("ok.bin\0junk", 11), dir / "ok.bin");
    EXPECT_TRUE(
        Refused(gltf, "buffers[0].uri: \"ok.bin\\u0000junk\" holds a NUL character (at byte 6)"));
}

TEST(GltfSceneUris, ANulCharacterInAnImageUriIsRefused) {
    const fs::path dir = WorkDir();
    WriteText(dir / "tex.png", "not decoded");
    EXPECT_TRUE(Refused(WriteWithImage(dir / "scene.gltf", std::string("tex.png\0.jpg", 12)),
                        "images[0].uri: \"tex.png\\u0000.jpg\" holds a NUL character (at byte 7)"));
}

TEST(GltfSceneUris, PercentZeroZeroIsANulCharacterToo) {
    const fs::path dir = WorkDir();
    EXPECT_TRUE(Refused(WriteWithBufferFile(dir / "scene.gltf", "ok.bin%00junk", dir / "ok.bin"),
                        "buffers[0].uri: \"ok.bin%00junk\" holds a NUL character once "
                        "percent-decoded (%00 at byte 6)"));
    EXPECT_TRUE(Refused(WriteWithImage(dir / "image.gltf", "tex.png%00.jpg"),
                        "images[0].uri: \"tex.png%00.jpg\" holds a NUL character once "
                        "percent-decoded (%00 at byte 7)"));
}

TEST(GltfSceneUris, DotDotOutOfTheFolderIsRefusedUnlessAllowed) {
    const fs::path dir = WorkDir();
    fs::create_directories(dir / "scene");
    const std::string gltf =
        WriteWithBufferFile(dir / "scene/scene.gltf", "../x.bin", dir / "x.bin");
    EXPECT_TRUE(Refused(gltf, "buffers[0].uri: \"../x.bin\" leads outside the scene's folder (to " +
                                  fs::weakly_canonical(dir / "x.bin").string() + ")" +
                                  kOutsideNotAllowed));
    EXPECT_TRUE(LoadsOneTriangle(gltf, AllowingFilesOutside()));
}

// The check is made on the decoded path: no spelling of ".." gets round it.
TEST(GltfSceneUris, PercentEncodedDotDotIsRefusedToo) {
    const fs::path dir = WorkDir();
    fs::create_directories(dir / "scene");
    WriteWithBufferFile(dir / "unused.gltf", "x.bin", dir / "x.bin");
    for (const char* uri :
         {"%2e%2e/x.bin", "%2E%2E%2Fx.bin", "%2e./x.bin", "sub/%2E%2e/../x.bin"}) {
        SCOPED_TRACE(uri);
        const std::string gltf = WriteWithBufferFile(dir / "scene/scene.gltf", uri, {});
        EXPECT_TRUE(Refused(
            gltf, "buffers[0].uri: \"" + std::string(uri) + "\" leads outside the scene's folder"));
    }
    EXPECT_TRUE(
        LoadsOneTriangle(WriteWithBufferFile(dir / "scene/scene.gltf", "%2E%2E%2Fx.bin", {}),
                         AllowingFilesOutside()));
}

TEST(GltfSceneUris, DotDotThatStaysInsideTheFolderLoads) {
    const fs::path dir = WorkDir();
    fs::create_directories(dir / "sub");
    EXPECT_TRUE(
        LoadsOneTriangle(WriteWithBufferFile(dir / "scene.gltf", "sub/../x.bin", dir / "x.bin")));
    EXPECT_TRUE(LoadsOneTriangle(WriteWithBufferFile(dir / "scene.gltf", "./x.bin", {})));
    EXPECT_TRUE(LoadsOneTriangle(WriteWithBufferFile(dir / "scene.gltf", "sub%2F..%2Fx.bin", {})));
}

// An absolute path leaves the folder even where it points back into it: the scene would not
// load anywhere else.
TEST(GltfSceneUris, AbsolutePathsAndFileUrisAreRefusedUnlessAllowed) {
    const fs::path dir = WorkDir();
    const std::string bin = fs::absolute(dir / "x.bin").string();
    WriteWithBufferFile(dir / "unused.gltf", "x.bin", bin);
    EXPECT_TRUE(
        Refused(WriteWithBufferFile(dir / "scene.gltf", "/etc/passwd", {}),
                "buffers[0].uri: \"/etc/passwd\" is an absolute path" + kOutsideNotAllowed));
    for (const std::string& uri : {bin, "file://" + bin, "file:" + bin, "file://LocalHost" + bin}) {
        SCOPED_TRACE(uri);
        const std::string gltf = WriteWithBufferFile(dir / "scene.gltf", uri, {});
        EXPECT_TRUE(Refused(gltf, std::string(uri[0] == '/' ? " is an absolute path"
                                                            : " is a file: URI, an absolute path") +
                                      kOutsideNotAllowed));
        EXPECT_TRUE(LoadsOneTriangle(gltf, AllowingFilesOutside()));
    }
    EXPECT_TRUE(Refused(WriteWithImage(dir / "image.gltf", "file:///etc/passwd"),
                        "images[0].uri: \"file:///etc/passwd\" is a file: URI, an absolute path" +
                            kOutsideNotAllowed));
}

TEST(GltfSceneUris, OtherSchemesAndHostsAreRefusedEvenWhenAllowed) {
    const fs::path dir = WorkDir();
    const std::pair<std::string, std::string> cases[] = {
        {"http://example.com/x.bin",
         "\"http://example.com/x.bin\" has the scheme \"http\"; the loader reads only "
         "relative paths and file: URIs"},
        {"HTTPS://example.com/x.bin", "\"HTTPS://example.com/x.bin\" has the scheme \"https\""},
        {"c:x.bin", "\"c:x.bin\" has the scheme \"c\""},
        {"//example.com/x.bin",
         "\"//example.com/x.bin\" names the host \"example.com\"; the loader reads only "
         "local files"},
        {"file://example.com/x.bin", "\"file://example.com/x.bin\" names the host \"example.com\""},
        {"file:x.bin", "\"file:x.bin\" is a file: URI without an absolute path"}};
    for (const auto& [uri, phrase] : cases) {
        SCOPED_TRACE(uri);
        const std::string gltf = WriteWithBufferFile(dir / "scene.gltf", uri, {});
        EXPECT_TRUE(Refused(gltf, "buffers[0].uri: " + phrase));
        const Loaded allowed = Load(gltf, AllowingFilesOutside());
        EXPECT_FALSE(allowed.result.ok);
        EXPECT_NE(allowed.result.message.find(phrase), std::string::npos) << allowed.result.message;
    }
}

// '+' is a space only in HTML form data, not in a URI path.
TEST(GltfSceneUris, APlusSignIsAPlusSign) {
    const fs::path dir = WorkDir();
    EXPECT_TRUE(
        LoadsOneTriangle(WriteWithBufferFile(dir / "scene.gltf", "a+b.bin", dir / "a+b.bin")));
    EXPECT_FALSE(fs::exists(dir / "a b.bin"));
}

TEST(GltfSceneUris, PercentEscapesAreDecodedWithEitherCaseOfHexDigits) {
    const fs::path dir = WorkDir();
    EXPECT_TRUE(
        LoadsOneTriangle(WriteWithBufferFile(dir / "scene.gltf", "a%20b.bin", dir / "a b.bin")));
    EXPECT_TRUE(LoadsOneTriangle(
        WriteWithBufferFile(dir / "scene.gltf", "a%2bb%c3%A9.bin", dir / "a+b\xC3\xA9.bin")));
    EXPECT_TRUE(LoadsOneTriangle(
        WriteWithBufferFile(dir / "scene.gltf", "x%3Fv%23.bin", dir / "x?v#.bin")));
}

// tinygltf's own decoding reads both uris as "a b.bin": each buffer must still get its own file.
TEST(GltfSceneUris, UrisThatTinygltfWouldDecodeAlikeReadTheirOwnFiles) {
    TestGltf g = OneTriangle();
    const fs::path dir = WorkDir();
    WriteBytes(dir / "a+b.bin", g.bin.data(), g.bin.size());
    std::vector<unsigned char> shifted = g.bin;
    const float x = 10.0f;  // the first vertex's x moved by 10
    std::memcpy(shifted.data(), &x, sizeof(x));
    WriteBytes(dir / "a b.bin", shifted.data(), shifted.size());
    g.doc["buffers"] = {{{"byteLength", g.bin.size()}, {"uri", "a+b.bin"}},
                        {{"byteLength", g.bin.size()}, {"uri", "a%20b.bin"}}};
    // A second node drawing the same triangle out of buffer 1.
    for (int k = 0; k < 3; ++k) {
        Json view = g.doc["bufferViews"][k];
        view["buffer"] = 1;
        g.doc["bufferViews"].push_back(view);
        Json accessor = g.doc["accessors"][k];
        accessor["bufferView"] = 3 + k;
        g.doc["accessors"].push_back(accessor);
    }
    g.doc["meshes"].push_back(
        {{"primitives", {{{"attributes", {{"POSITION", 3}, {"NORMAL", 4}}}, {"indices", 5}}}}});
    g.doc["nodes"].push_back({{"mesh", 1}});
    g.Roots({0, 1});
    const Loaded loaded = Load(WriteText(dir / "scene.gltf", g.doc.dump(1)));
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    ASSERT_EQ(loaded.scene.draws.size(), 2u);
    const auto firstX = [&](size_t draw) {
        return Position(loaded.scene, loaded.scene.indices[loaded.scene.draws[draw].firstIndex]).x;
    };
    EXPECT_EQ(firstX(0), 0.0);
    EXPECT_EQ(firstX(1), 10.0);
}

TEST(GltfSceneUris, MalformedPercentEncodingIsRefused) {
    const fs::path dir = WorkDir();
    EXPECT_TRUE(Refused(WriteWithBufferFile(dir / "a.gltf", "x%2", {}),
                        "buffers[0].uri: \"x%2\" has a malformed percent-encoding at byte 1: "
                        "\"%2\" is not '%' and two hex digits"));
    EXPECT_TRUE(Refused(WriteWithBufferFile(dir / "b.gltf", "%zz.bin", {}),
                        "buffers[0].uri: \"%zz.bin\" has a malformed percent-encoding at byte 0: "
                        "\"%zz\" is not '%' and two hex digits"));
    EXPECT_TRUE(Refused(WriteWithBufferFile(dir / "c.gltf", "50%.bin", {}),
                        "buffers[0].uri: \"50%.bin\" has a malformed percent-encoding at byte 2: "
                        "\"%.b\" is not '%' and two hex digits"));
    EXPECT_TRUE(Refused(WriteWithImage(dir / "d.gltf", "tex%g0.png"),
                        "images[0].uri: \"tex%g0.png\" has a malformed percent-encoding at byte "
                        "3: \"%g0\" is not '%' and two hex digits"));
}

TEST(GltfSceneUris, QueriesAndFragmentsAreRefused) {
    const fs::path dir = WorkDir();
    WriteWithBufferFile(dir / "unused.gltf", "x.bin", dir / "x.bin");
    EXPECT_TRUE(Refused(WriteWithBufferFile(dir / "a.gltf", "x.bin?v=2", {}),
                        "buffers[0].uri: \"x.bin?v=2\" has a query (from byte 5), which a file "
                        "does not have; a '?' in a file name is written %3F"));
    EXPECT_TRUE(Refused(WriteWithBufferFile(dir / "b.gltf", "x.bin#part", {}),
                        "buffers[0].uri: \"x.bin#part\" has a fragment (from byte 5), which a "
                        "file does not have; a '#' in a file name is written %23"));
    EXPECT_TRUE(Refused(WriteWithImage(dir / "c.gltf", "tex.png?v=2"),
                        "images[0].uri: \"tex.png?v=2\" has a query (from byte 7)"));
}

// tinygltf looks in the current directory when a file is not next to the glTF; the loader only
// next to it.
TEST(GltfSceneUris, AFileOnlyInTheCurrentDirectoryIsNotFound) {
    const fs::path dir = fs::absolute(WorkDir());
    fs::create_directories(dir / "cwd");
    fs::create_directories(dir / "scene");
    const std::string gltf =
        WriteWithBufferFile(dir / "scene/scene.gltf", "x.bin", dir / "cwd/x.bin");
    WriteText(dir / "cwd/tex.png", "not decoded");
    const std::string image = WriteWithImage(dir / "scene/image.gltf", "tex.png");
    const fs::path previous = fs::current_path();
    fs::current_path(dir / "cwd");
    EXPECT_TRUE(Refused(
        gltf, "buffer 0: its file \"x.bin\" is missing (" + (dir / "scene/x.bin").string() + ")"));
    const Loaded loaded = Load(image);
    fs::current_path(previous);
    ASSERT_TRUE(loaded.result.ok) << loaded.result.message;
    EXPECT_TRUE(HasWarning(loaded.result, "image 0 (\"tex.png\")", "its file is missing"));
}

// Symbolic links are followed before the check, as the read follows them.
TEST(GltfSceneUris, ASymbolicLinkOutOfTheFolderIsRefusedUnlessAllowed) {
    const fs::path dir = WorkDir();
    fs::create_directories(dir / "scene");
    WriteWithBufferFile(dir / "unused.gltf", "x.bin", dir / "x.bin");
    fs::create_symlink(fs::absolute(dir / "x.bin"), dir / "scene/out.bin");
    const std::string gltf = WriteWithBufferFile(dir / "scene/scene.gltf", "out.bin", {});
    EXPECT_TRUE(Refused(gltf, "buffers[0].uri: \"out.bin\" leads outside the scene's folder (to " +
                                  fs::weakly_canonical(dir / "x.bin").string() + ")"));
    EXPECT_TRUE(LoadsOneTriangle(gltf, AllowingFilesOutside()));

    // A link that stays in the folder, and the folder itself reached through a link.
    WriteWithBufferFile(dir / "scene/unused.gltf", "x.bin", dir / "scene/x.bin");
    fs::create_symlink("x.bin", dir / "scene/in.bin");
    EXPECT_TRUE(LoadsOneTriangle(WriteWithBufferFile(dir / "scene/scene.gltf", "in.bin", {})));
    fs::create_directory_symlink(fs::absolute(dir / "scene"), dir / "linked");
    EXPECT_TRUE(LoadsOneTriangle((dir / "linked/scene.gltf").string()));
}

TEST(GltfSceneUris, AnImageOutOfTheFolderIsRefusedLikeABuffer) {
    const fs::path dir = WorkDir();
    fs::create_directories(dir / "scene");
    WriteText(dir / "tex.png", "not decoded");
    const std::string gltf = WriteWithImage(dir / "scene/scene.gltf", "%2E%2E/tex.png");
    EXPECT_TRUE(Refused(gltf,
                        "images[0].uri: \"%2E%2E/tex.png\" leads outside the scene's "
                        "folder (to " +
                            fs::weakly_canonical(dir / "tex.png").string() + ")" +
                            kOutsideNotAllowed));
    const Loaded allowed = Load(gltf, AllowingFilesOutside());
    ASSERT_TRUE(allowed.result.ok) << allowed.result.message;
    EXPECT_TRUE(HasWarning(allowed.result, "image 0 (\"%2E%2E/tex.png\")", "texture skipped"));
    EXPECT_FALSE(HasWarning(allowed.result, "its file is missing"));
}

// Opening a FIFO would block the loader until something wrote to it; a device has no end.
TEST(GltfSceneUris, ABufferThatIsNotARegularFileIsNeverOpened) {
    const fs::path dir = WorkDir();
    ASSERT_EQ(::mkfifo((dir / "pipe.bin").c_str(), 0600), 0) << std::strerror(errno);
    fs::create_directories(dir / "folder.bin");
    for (const char* uri : {"pipe.bin", "folder.bin"}) {
        SCOPED_TRACE(uri);
        EXPECT_TRUE(Refused(
            WriteWithBufferFile(dir / "scene.gltf", uri, {}),
            "buffer 0: its uri \"" + std::string(uri) + "\" is not a readable regular file"));
    }
    const Loaded device =
        Load(WriteWithBufferFile(dir / "scene.gltf", "/dev/zero", {}), AllowingFilesOutside());
    EXPECT_FALSE(device.result.ok);
    EXPECT_NE(device.result.message.find("buffer 0: its uri \"/dev/zero\" is not a readable "
                                         "regular file"),
              std::string::npos)
        << device.result.message;
}

// ---------------------------------------------------------------------------------------------
// Robustness sweeps: these assert only that the loader returns (no crash, hang or abort; the
// sanitizer build checks memory) and that a refusal has a one-line message naming the path.

void ExpectLoadsOrFailsCleanly(const std::string& path) {
    GltfScene scene;
    const GltfLoadResult result = LoadGltfScene(path, &scene);
    if (result.ok) {
        ExpectWellFormed(scene);
    } else {
        EXPECT_EQ(result.message.rfind(path + ": ", 0), 0u) << result.message;
        EXPECT_GT(result.message.size(), path.size() + 2) << path;
        EXPECT_EQ(result.message.find('\n'), std::string::npos) << result.message;
        EXPECT_TRUE(scene.vertices.empty() && scene.indices.empty() && scene.draws.empty());
    }
}

// Every .gltf and .glb of assimp's glTF2 folder, good and bad.
TEST(GltfSceneRobustness, EveryAssimpGltfFileLoadsOrFailsCleanly) {
    size_t files = 0;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(AssimpModel(""))) {
        const std::string extension = entry.path().extension().string();
        if (!entry.is_regular_file() || (extension != ".gltf" && extension != ".glb")) continue;
        SCOPED_TRACE(entry.path().string());
        ExpectLoadsOrFailsCleanly(entry.path().string());
        ++files;
    }
    EXPECT_GE(files, 40u);
}

// Every prefix of a small .glb and .gltf.
TEST(GltfSceneRobustness, EveryTruncationFailsCleanly) {
    const fs::path dir = WorkDir();
    for (const char* model : {"BoxTextured-glTF-Binary/BoxTextured.glb",
                              "BoxTextured-glTF-Embedded/BoxTextured.gltf"}) {
        const std::vector<unsigned char> bytes = ReadBytes(AssimpModel(model));
        ASSERT_FALSE(bytes.empty());
        // A .gltf cut in its trailing white space is still whole.
        size_t end = bytes.size();
        while (end > 0 && std::isspace(bytes[end - 1]))
            --end;
        for (size_t length = 0; length < end; ++length) {
            const std::string path = WriteBytes(dir / "cut", bytes.data(), length);
            SCOPED_TRACE(std::string(model) + " cut to " + std::to_string(length));
            GltfScene scene;
            const GltfLoadResult result = LoadGltfScene(path, &scene);
            ASSERT_FALSE(result.ok);
            ASSERT_EQ(result.message.rfind(path + ": ", 0), 0u) << result.message;
        }
    }
}

// Every byte of a small .glb replaced by 0xFF and by 0x00 (header, chunk headers, JSON, BIN).
TEST(GltfSceneRobustness, EveryCorruptedByteLoadsOrFailsCleanly) {
    const fs::path dir = WorkDir();
    std::vector<unsigned char> bytes =
        ReadBytes(AssimpModel("BoxTextured-glTF-Binary/BoxTextured.glb"));
    ASSERT_FALSE(bytes.empty());
    for (size_t i = 0; i < bytes.size(); ++i) {
        const unsigned char original = bytes[i];
        for (int value : {0xFF, 0x00}) {
            bytes[i] = static_cast<unsigned char>(value);
            SCOPED_TRACE("byte " + std::to_string(i) + " = " + std::to_string(value));
            ExpectLoadsOrFailsCleanly(WriteBytes(dir / "corrupt.glb", bytes.data(), bytes.size()));
        }
        bytes[i] = original;
    }
}

}  // namespace
}  // namespace hbao::mini
