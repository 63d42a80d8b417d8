// The glTF 2.0 loader: tinygltf reads the file, everything around it makes sure a bad file is
// refused with a message instead of reaching the renderer (or crashing the process).
//
// The steps, each of which can refuse the file:
// 1. Read the file ourselves (missing, directory, empty, too large) and tell .glb from .gltf by
//    the GLB magic; walk the GLB container and report where a truncated file ends.
// 2. Parse the JSON with nlohmann and check it against the glTF 2.0 schema: tinygltf 2.7 skips
//    most type errors in silence (a string "scene", an object "primitives", a textureInfo index
//    of -1 read as "no texture"), so a file it would read half of is refused here, naming the
//    JSON path. Index properties are checked against the arrays they index, and required
//    extensions against what the loader implements.
// 3. Decode every buffer's and image's uri into the one file it names (or refuse it), and check
//    every buffer's data source against its byteLength before tinygltf allocates anything.
// 4. tinygltf builds its model (with file access and image loading of our own: no textures are
//    decoded or read); its error text, if any, is passed through on one line.
// 5. Walk the default scene's node trees (cycles, shared nodes, singular transforms), validate
//    every accessor a triangle primitive reads against the bytes it lies in, and write the
//    triangles in world space.
#include "GltfScene.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>
#include <initializer_list>
#include <limits>
#include <new>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>
#include <utility>

// tinygltf is compiled here and only here. No stb: the image callback below skips every image
// (the renderer uses no textures), and external images are never even read. No built-in file
// access either: the callbacks below refuse what is not a regular file.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_FS
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wtype-limits"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <tiny_gltf.h>
#pragma GCC diagnostic pop

namespace hbao::mini {
namespace {

static_assert(std::endian::native == std::endian::little, "glTF binary data is little-endian");

using Json = nlohmann::json;

constexpr uintmax_t kMaxFileBytes = uintmax_t{1} << 30;  // tinygltf takes 32-bit sizes
constexpr int kMaxJsonDepth = 100;                       // tinygltf converts "extras" recursively
constexpr size_t kMaxSceneVertices = size_t{1} << 26;
constexpr size_t kMaxSceneIndices = size_t{3} << 26;

constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kGlbJsonChunk = 0x4E4F534A;  // "JSON"
constexpr uint32_t kGlbBinChunk = 0x004E4942;   // "BIN\0"

// A refusal: the message without the "PATH: " prefix.
class GltfError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

[[noreturn]] void Fail(const std::string& what) {
    throw GltfError(what);
}

std::string Str(uint64_t v) {
    return std::to_string(v);
}
std::string Str(int v) {
    return std::to_string(v);
}

std::string Num(double v) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.9g", v);
    return text;
}

std::string Vec3Text(const glm::dvec3& v) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "(" + std::string&&.
    std::string text = "(";
    text += Num(v.x);
    text += ", ";
    text += Num(v.y);
    text += ", ";
    text += Num(v.z);
    text += ")";
    return text;
}

// Length of the valid UTF-8 sequence at s[i], or 0 where it is not one.
size_t Utf8Length(std::string_view s, size_t i) {
    const auto c = static_cast<unsigned char>(s[i]);
    size_t n = 0;
    if (c < 0x80) return 1;
    if (c >= 0xC2 && c <= 0xDF) n = 2;
    if (c >= 0xE0 && c <= 0xEF) n = 3;
    if (c >= 0xF0 && c <= 0xF4) n = 4;
    if (n == 0 || i + n > s.size()) return 0;
    for (size_t k = 1; k < n; ++k) {
        if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
    }
    return n;
}

// Text from a file or a library on one readable line: line breaks become "; ", other control
// characters and invalid UTF-8 become spaces or '?', runs of blanks collapse, and the result is
// cut to maxLength.
std::string OneLine(std::string_view text, size_t maxLength = 300) {
    std::string out;
    bool pendingBreak = false, pendingSpace = false;
    for (size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n' || c == '\r') {
            pendingBreak = !out.empty();
            ++i;
            continue;
        }
        if (c < 0x20 || c == 0x7F || c == ' ') {
            pendingSpace = !out.empty();
            ++i;
            continue;
        }
        if (pendingBreak) {
            while (!out.empty() && (out.back() == '.' || out.back() == ';'))
                out.pop_back();
            out += "; ";
        } else if (pendingSpace) {
            out += ' ';
        }
        pendingBreak = pendingSpace = false;
        const size_t n = Utf8Length(text, i);
        if (n == 0) {
            out += '?';
            ++i;
        } else {
            out.append(text.substr(i, n));
            i += n;
        }
        if (out.size() > maxLength) {
            size_t cut = maxLength;
            while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xC0) == 0x80)
                --cut;
            out.resize(cut);
            out += "...";
            return out;
        }
    }
    return out;
}

std::string Quoted(std::string_view s) {
    return "\"" + OneLine(s, 60) + "\"";
}

// What a JSON value is, for "expected X, found Y".
std::string Describe(const Json& v) {
    switch (v.type()) {
        case Json::value_t::null:
            return "null";
        case Json::value_t::object:
            return "an object";
        case Json::value_t::array:
            return "an array";
        case Json::value_t::string:
            return "the string " + Quoted(v.get_ref<const std::string&>());
        case Json::value_t::boolean:
            return v.get<bool>() ? "true" : "false";
        case Json::value_t::number_integer:
        case Json::value_t::number_unsigned:
        case Json::value_t::number_float:
            return "the number " + v.dump();
        default:
            return "an invalid value";
    }
}

// ---------------------------------------------------------------------------------------------
// Step 1: the file and the GLB container.

enum class ReadStatus { kOk, kMissing, kNotRegular, kDirectory, kTooLarge, kUnreadable };

ReadStatus ReadWholeFile(const std::string& path, std::vector<unsigned char>* out,
                         std::string* detail) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (status.type() == fs::file_type::not_found) return ReadStatus::kMissing;
    if (ec) {
        *detail = ec.message();
        return ReadStatus::kUnreadable;
    }
    if (status.type() == fs::file_type::directory) return ReadStatus::kDirectory;
    if (status.type() != fs::file_type::regular) return ReadStatus::kNotRegular;
    const uintmax_t size = fs::file_size(path, ec);
    if (ec) {
        *detail = ec.message();
        return ReadStatus::kUnreadable;
    }
    if (size > kMaxFileBytes) {
        *detail = Str(static_cast<uint64_t>(size));
        return ReadStatus::kTooLarge;
    }
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        *detail = "it cannot be opened";
        return ReadStatus::kUnreadable;
    }
    out->resize(static_cast<size_t>(size));
    if (size > 0) {
        file.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size));
        if (static_cast<uintmax_t>(file.gcount()) != size) {
            *detail = "it could not be read completely";
            return ReadStatus::kUnreadable;
        }
    }
    return ReadStatus::kOk;
}

uint32_t ReadU32(const unsigned char* p) {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

struct GlbLayout {
    size_t length = 0;  // the total length the header declares (at most the file's size)
    const unsigned char* json = nullptr;
    size_t jsonSize = 0;
    bool hasBin = false;
    size_t binSize = 0;
};

bool LooksLikeGlb(const std::vector<unsigned char>& bytes) {
    const size_t n = std::min<size_t>(bytes.size(), 4);
    return n > 0 && std::memcmp(bytes.data(), "glTF", n) == 0;
}

GlbLayout ParseGlbContainer(const std::vector<unsigned char>& bytes,
                            std::vector<std::string>* notes) {
    const size_t size = bytes.size();
    if (size < 12) {
        Fail("truncated glTF binary: the file ends inside the 12-byte GLB header (it has " +
             Str(uint64_t{size}) + " bytes)");
    }
    if (ReadU32(bytes.data()) != kGlbMagic) Fail("not a glTF binary (bad magic)");
    const uint32_t version = ReadU32(bytes.data() + 4);
    if (version != 2) {
        Fail("glTF binary version " + Str(uint64_t{version}) +
             " is not supported (only version 2)");
    }
    const size_t declared = ReadU32(bytes.data() + 8);
    if (declared < 12) {
        Fail("invalid glTF binary: its header declares a total length of " +
             Str(uint64_t{declared}) + " bytes, less than the header itself");
    }
    const std::string ofDeclared = " (the file has " + Str(uint64_t{size}) + " of the " +
                                   Str(uint64_t{declared}) + " bytes its header declares)";

    GlbLayout layout;
    layout.length = declared;
    size_t offset = 12;
    int chunk = 0;
    while (offset < declared) {
        const std::string name = chunk == 0   ? "the JSON chunk"
                                 : chunk == 1 ? "the BIN chunk"
                                              : "chunk " + Str(chunk);
        if (declared - offset < 8) {
            Fail("invalid glTF binary: its declared total length ends inside the header of " +
                 name);
        }
        if (size < offset + 8) {
            Fail("truncated glTF binary: the file ends " +
                 std::string(size <= offset ? "before " : "inside the 8-byte header of ") + name +
                 " at byte " + Str(uint64_t{offset}) + ofDeclared);
        }
        const size_t chunkLength = ReadU32(bytes.data() + offset);
        const uint32_t type = ReadU32(bytes.data() + offset + 4);
        const size_t start = offset + 8;
        if (chunk == 0 && type != kGlbJsonChunk) {
            Fail("invalid glTF binary: its first chunk is not the JSON chunk");
        }
        if (chunk == 0 && chunkLength == 0) {
            Fail("invalid glTF binary: its JSON chunk is empty (its length is 0)");
        }
        if (chunk == 1 && type != kGlbBinChunk) {
            Fail("invalid glTF binary: its second chunk is not a BIN chunk (type 0x" + [&] {
                char hex[16];
                std::snprintf(hex, sizeof(hex), "%08X", static_cast<unsigned>(type));
                return std::string(hex);
            }() + "), which tinygltf cannot skip");
        }
        if (chunkLength > declared - start) {
            Fail("invalid glTF binary: " + name + " (" + Str(uint64_t{chunkLength}) +
                 " bytes from byte " + Str(uint64_t{start}) +
                 ") runs past the total length its header declares (" + Str(uint64_t{declared}) +
                 " bytes)");
        }
        if (chunkLength > size - start) {
            Fail("truncated glTF binary: the file ends inside " + name + ", which declares " +
                 Str(uint64_t{chunkLength}) + " bytes from byte " + Str(uint64_t{start}) +
                 ofDeclared);
        }
        if (chunk == 0) {
            layout.json = bytes.data() + start;
            layout.jsonSize = chunkLength;
        } else if (chunk == 1) {
            if (chunkLength % 4 != 0) {
                Fail("invalid glTF binary: the BIN chunk's length (" + Str(uint64_t{chunkLength}) +
                     " bytes) is not a multiple of 4");
            }
            layout.hasBin = true;
            layout.binSize = chunkLength;
        }
        offset = start + chunkLength;
        ++chunk;
    }
    if (chunk == 0) Fail("invalid glTF binary: it has no JSON chunk");
    if (size > declared) {
        notes->push_back(Str(uint64_t{size - declared}) +
                         " bytes after the end its GLB header declares are ignored");
    }
    return layout;
}

// ---------------------------------------------------------------------------------------------
// Step 2: the JSON and the glTF schema.

// A byte that may stand outside a string in JSON: whitespace, punctuation, and the characters of
// numbers and of true, false and null.
bool MayStandOutsideAString(unsigned char c) {
    return std::strchr(" \t\r\n{}[]:,-+.0123456789eEtruefalsn", c) != nullptr && c != '\0';
}

// Counts the nesting only up to the first byte that cannot be JSON: the parser stops there with
// its own message and position, which says more about a file that is not JSON at all (random
// bytes, say) than a depth counted over brackets that happen to be in it.
void CheckJsonDepth(const unsigned char* data, size_t size) {
    int depth = 0;
    bool inString = false, escape = false;
    for (size_t i = 0; i < size; ++i) {
        const unsigned char c = data[i];
        if (inString) {
            if (escape) {
                escape = false;
            } else if (c == '\\') {
                escape = true;
            } else if (c == '"') {
                inString = false;
            }
        } else if (c == '"') {
            inString = true;
        } else if (!MayStandOutsideAString(c)) {
            return;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth) {
                Fail("the JSON nests deeper than " + Str(kMaxJsonDepth) +
                     " levels, which the loader does not accept");
            }
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
}

Json ParseJson(const unsigned char* data, size_t size, bool glb) {
    CheckJsonDepth(data, size);
    try {
        Json root = Json::parse(data, data + size);
        if (!root.is_object()) {
            Fail("the glTF JSON is not an object (it is " + Describe(root) + ")");
        }
        return root;
    } catch (const Json::exception& e) {
        Fail(std::string(glb ? "the GLB's JSON chunk is not valid JSON: "
                             : "the file is neither a glTF binary (it does not start with "
                               "\"glTF\") nor valid JSON: ") +
             OneLine(e.what(), 200));
    }
}

// Required extensions that change nothing the loader produces: materials (only baseColorFactor
// is read), textures (never loaded) and lights.
bool IsIgnorableExtension(const std::string& name) {
    static const char* const kIgnorable[] = {"KHR_texture_transform", "KHR_texture_basisu",
                                             "EXT_texture_webp",      "EXT_texture_avif",
                                             "KHR_lights_punctual",   "KHR_materials_variants"};
    if (name.rfind("KHR_materials_", 0) == 0) return true;
    return std::find(std::begin(kIgnorable), std::end(kIgnorable), name) != std::end(kIgnorable);
}

// The glTF 2.0 JSON schema (the core properties; extensions are only checked to be objects).
// Within an object, the properties present are type-checked before missing required ones are
// reported, so a wrongly typed property is named even where a required one is also absent.
class SchemaCheck {
public:
    explicit SchemaCheck(const Json& root) : root_(root) {}

    void Run() {
        CheckAsset();
        CheckExtensionLists();
        static const char* const kArrays[] = {
            "accessors", "animations", "buffers",  "bufferViews", "cameras", "images",  "materials",
            "meshes",    "nodes",      "samplers", "scenes",      "skins",   "textures"};
        for (const char* name : kArrays)
            ArrayMember(root_, name, "");
        ObjectMember(root_, "extensions", "");
        CheckExtensions(root_, "");
        if (const Json* scene = Find(root_, "scene"); scene && !IsIndexValue(*scene)) {
            Bad("scene", "expected an index (a non-negative integer), found " + Describe(*scene));
        }
        if (Count("scenes") == 0) {
            const Json* scene = Find(root_, "scene");
            Fail("the file has no scene to render: " +
                 std::string(Find(root_, "scenes") ? "its \"scenes\" array is empty"
                                                   : "it has no \"scenes\" array") +
                 (scene ? " (though \"scene\" is " + scene->dump() + ")" : ""));
        }
        IndexMember(root_, "scene", "", "scenes");

        Elements("scenes", [&](const Json& o, const std::string& p) {
            IndexArrayMember(o, "nodes", p, "nodes", 0);
        });
        Elements("nodes", [&](const Json& o, const std::string& p) { CheckNode(o, p); });
        Elements("meshes", [&](const Json& o, const std::string& p) { CheckMesh(o, p); });
        Elements("accessors", [&](const Json& o, const std::string& p) { CheckAccessor(o, p); });
        Elements("bufferViews",
                 [&](const Json& o, const std::string& p) { CheckBufferView(o, p); });
        Elements("buffers", [&](const Json& o, const std::string& p) {
            StringMember(o, "uri", p);
            UintMember(o, "byteLength", p, 1);
            Require(o, p, {"byteLength"});
        });
        Elements("materials", [&](const Json& o, const std::string& p) { CheckMaterial(o, p); });
        Elements("textures", [&](const Json& o, const std::string& p) {
            IndexMember(o, "sampler", p, "samplers");
            IndexMember(o, "source", p, "images");
        });
        Elements("images", [&](const Json& o, const std::string& p) {
            StringMember(o, "uri", p);
            StringMember(o, "mimeType", p);
            IndexMember(o, "bufferView", p, "bufferViews");
            const bool uri = Find(o, "uri") != nullptr, view = Find(o, "bufferView") != nullptr;
            if (uri == view) Bad(p, "an image needs exactly one of \"uri\" and \"bufferView\"");
        });
        Elements("samplers", [&](const Json& o, const std::string& p) {
            IntEnumMember(o, "magFilter", p, {9728, 9729});
            IntEnumMember(o, "minFilter", p, {9728, 9729, 9984, 9985, 9986, 9987});
            IntEnumMember(o, "wrapS", p, {33071, 33648, 10497});
            IntEnumMember(o, "wrapT", p, {33071, 33648, 10497});
        });
        Elements("cameras", [&](const Json& o, const std::string& p) { CheckCamera(o, p); });
        Elements("skins", [&](const Json& o, const std::string& p) {
            IndexMember(o, "inverseBindMatrices", p, "accessors");
            IndexMember(o, "skeleton", p, "nodes");
            IndexArrayMember(o, "joints", p, "nodes", 1);
            Require(o, p, {"joints"});
        });
        Elements("animations", [&](const Json& o, const std::string& p) { CheckAnimation(o, p); });
    }

private:
    enum class Range { kAny, kPositive, kNonNegative, kUnit, kNonZero };

    const Json& root_;

    [[noreturn]] static void Bad(const std::string& where, const std::string& what) {
        Fail((where.empty() ? std::string("the glTF root") : where) + ": " + what);
    }
    static std::string Key(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }
    static std::string At(const std::string& path, size_t i) {
        return path + "[" + Str(uint64_t{i}) + "]";
    }
    static const Json* Find(const Json& o, const char* key) {
        const auto it = o.find(key);
        return it == o.end() ? nullptr : &*it;
    }
    size_t Count(const char* array) const {
        const Json* v = Find(root_, array);
        return v && v->is_array() ? v->size() : 0;
    }
    static bool IsIndexValue(const Json& v) {
        return v.is_number_unsigned() || (v.is_number_integer() && v.get<int64_t>() >= 0);
    }

    static void Require(const Json& o, const std::string& path,
                        std::initializer_list<const char*> keys) {
        for (const char* key : keys) {
            if (!Find(o, key)) {
                Bad(path, "the required property \"" + std::string(key) + "\" is missing");
            }
        }
    }
    static const Json* ObjectMember(const Json& o, const char* key, const std::string& path) {
        const Json* v = Find(o, key);
        if (v && !v->is_object()) Bad(Key(path, key), "expected an object, found " + Describe(*v));
        return v;
    }
    static const Json* ArrayMember(const Json& o, const char* key, const std::string& path,
                                   size_t minItems = 0) {
        const Json* v = Find(o, key);
        if (!v) return nullptr;
        if (!v->is_array()) Bad(Key(path, key), "expected an array, found " + Describe(*v));
        if (v->size() < minItems) {
            Bad(Key(path, key), "expected at least " + Str(uint64_t{minItems}) +
                                    " element(s), found an empty array");
        }
        return v;
    }
    static void StringMember(const Json& o, const char* key, const std::string& path) {
        const Json* v = Find(o, key);
        if (v && !v->is_string()) Bad(Key(path, key), "expected a string, found " + Describe(*v));
    }
    static void BoolMember(const Json& o, const char* key, const std::string& path) {
        const Json* v = Find(o, key);
        if (v && !v->is_boolean()) {
            Bad(Key(path, key), "expected true or false, found " + Describe(*v));
        }
    }
    static void CheckNumber(const Json& v, const std::string& where, Range range) {
        if (!v.is_number()) Bad(where, "expected a number, found " + Describe(v));
        const double x = v.get<double>();
        switch (range) {
            case Range::kAny:
                break;
            case Range::kPositive:
                if (!(x > 0.0)) Bad(where, "expected a number > 0, found " + v.dump());
                break;
            case Range::kNonNegative:
                if (!(x >= 0.0)) Bad(where, "expected a number >= 0, found " + v.dump());
                break;
            case Range::kUnit:
                if (!(x >= 0.0 && x <= 1.0)) {
                    Bad(where, "expected a number in [0, 1], found " + v.dump());
                }
                break;
            case Range::kNonZero:
                if (x == 0.0) Bad(where, "expected a non-zero number, found " + v.dump());
                break;
        }
    }
    static void NumberMember(const Json& o, const char* key, const std::string& path,
                             Range range = Range::kAny) {
        if (const Json* v = Find(o, key)) CheckNumber(*v, Key(path, key), range);
    }
    static void NumberArrayMember(const Json& o, const char* key, const std::string& path,
                                  size_t minLength, size_t maxLength, Range range = Range::kAny) {
        const Json* v = ArrayMember(o, key, path);
        if (!v) return;
        if (v->size() < minLength || v->size() > maxLength) {
            Bad(Key(path, key), (minLength == maxLength ? "expected " + Str(uint64_t{minLength})
                                                        : "expected " + Str(uint64_t{minLength}) +
                                                              " to " + Str(uint64_t{maxLength})) +
                                    " numbers, found " + Str(uint64_t{v->size()}));
        }
        for (size_t i = 0; i < v->size(); ++i)
            CheckNumber((*v)[i], At(Key(path, key), i), range);
    }
    static void UintMember(const Json& o, const char* key, const std::string& path,
                           uint64_t minimum = 0) {
        const Json* v = Find(o, key);
        if (!v) return;
        if (!IsIndexValue(*v)) {
            Bad(Key(path, key), "expected a non-negative integer, found " + Describe(*v));
        }
        if (v->get<uint64_t>() < minimum) {
            Bad(Key(path, key), "expected an integer >= " + Str(minimum) + ", found " + v->dump());
        }
    }
    // target: what the index indexes, "the file's \"nodes\"" for one.
    static void CheckIndex(const Json& v, const std::string& where, const std::string& target,
                           size_t count) {
        if (!IsIndexValue(v)) {
            Bad(where, "expected an index (a non-negative integer), found " + Describe(v));
        }
        if (v.get<uint64_t>() >= count) {
            Bad(where, "index " + v.dump() + " is out of range: " + target +
                           (count == 0 ? " array is missing or empty"
                                       : " array has " + Str(uint64_t{count}) +
                                             (count == 1 ? " element" : " elements")));
        }
    }
    static std::string Target(const char* array) {
        return "the file's \"" + std::string(array) + "\"";
    }
    void IndexMember(const Json& o, const char* key, const std::string& path,
                     const char* target) const {
        if (const Json* v = Find(o, key)) {
            CheckIndex(*v, Key(path, key), Target(target), Count(target));
        }
    }
    void IndexArrayMember(const Json& o, const char* key, const std::string& path,
                          const char* target, size_t minItems) const {
        const Json* v = ArrayMember(o, key, path, minItems);
        if (!v) return;
        std::set<uint64_t> seen;
        for (size_t i = 0; i < v->size(); ++i) {
            CheckIndex((*v)[i], At(Key(path, key), i), Target(target), Count(target));
            if (!seen.insert((*v)[i].get<uint64_t>()).second) {
                Bad(At(Key(path, key), i), "index " + (*v)[i].dump() + " is listed twice");
            }
        }
    }
    static void IntEnumMember(const Json& o, const char* key, const std::string& path,
                              std::initializer_list<int64_t> values) {
        const Json* v = Find(o, key);
        if (!v) return;
        std::string list;
        for (int64_t value : values)
            list += (list.empty() ? "" : ", ") + std::to_string(value);
        if (!v->is_number_integer() ||
            std::find(values.begin(), values.end(), v->get<int64_t>()) == values.end()) {
            Bad(Key(path, key), "expected one of " + list + ", found " + Describe(*v));
        }
    }
    static void StringEnumMember(const Json& o, const char* key, const std::string& path,
                                 std::initializer_list<const char*> values) {
        const Json* v = Find(o, key);
        if (!v) return;
        std::string list;
        bool found = false;
        for (const char* value : values) {
            list += (list.empty() ? "\"" : ", \"") + std::string(value) + "\"";
            found = found || (v->is_string() && v->get_ref<const std::string&>() == value);
        }
        if (!found) Bad(Key(path, key), "expected one of " + list + ", found " + Describe(*v));
    }
    // "name", "extensions" (each value an object, as the schema says) and "extras" (anything).
    static void CheckExtensions(const Json& o, const std::string& path) {
        StringMember(o, "name", path);
        const Json* extensions = ObjectMember(o, "extensions", path);
        if (!extensions) return;
        for (auto it = extensions->begin(); it != extensions->end(); ++it) {
            if (!it->is_object()) {
                Bad(Key(Key(path, "extensions"), it.key()),
                    "expected an object, found " + Describe(*it));
            }
        }
    }
    template <typename Check>
    void Elements(const char* array, Check check) {
        const Json* v = Find(root_, array);
        if (!v) return;
        for (size_t i = 0; i < v->size(); ++i) {
            const Json& element = (*v)[i];
            const std::string path = At(array, i);
            if (!element.is_object()) Bad(path, "expected an object, found " + Describe(element));
            CheckExtensions(element, path);
            check(element, path);
        }
    }
    // A member object: type-checked, its name/extensions checked, then check(object, path).
    template <typename Check>
    void Sub(const Json& o, const char* key, const std::string& path, Check check) {
        if (const Json* v = ObjectMember(o, key, path)) {
            CheckExtensions(*v, Key(path, key));
            check(*v, Key(path, key));
        }
    }

    void CheckAsset() {
        const Json* asset = ObjectMember(root_, "asset", "");
        if (!asset) Bad("", "the required property \"asset\" is missing");
        CheckExtensions(*asset, "asset");
        for (const char* key : {"version", "minVersion", "generator", "copyright"}) {
            StringMember(*asset, key, "asset");
        }
        Require(*asset, "asset", {"version"});
        const std::string& version = asset->at("version").get_ref<const std::string&>();
        if (version.rfind("2.", 0) != 0) {
            Bad("asset.version",
                "the file is glTF " + Quoted(version) + ", this loader reads glTF 2.0 only");
        }
    }

    void CheckExtensionLists() {
        for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
            const Json* list = ArrayMember(root_, key, "");
            if (!list) continue;
            for (size_t i = 0; i < list->size(); ++i) {
                if (!(*list)[i].is_string()) {
                    Bad(At(key, i), "expected a string, found " + Describe((*list)[i]));
                }
            }
        }
        if (const Json* required = Find(root_, "extensionsRequired")) {
            for (const Json& name : *required) {
                const std::string& s = name.get_ref<const std::string&>();
                if (!IsIgnorableExtension(s)) {
                    Fail("the file requires the extension " + Quoted(s) +
                         " (extensionsRequired), which this loader does not support");
                }
            }
        }
    }

    void CheckNode(const Json& o, const std::string& p) {
        IndexMember(o, "camera", p, "cameras");
        IndexArrayMember(o, "children", p, "nodes", 0);
        IndexMember(o, "skin", p, "skins");
        IndexMember(o, "mesh", p, "meshes");
        NumberArrayMember(o, "matrix", p, 16, 16);
        NumberArrayMember(o, "rotation", p, 4, 4);
        NumberArrayMember(o, "scale", p, 3, 3);
        NumberArrayMember(o, "translation", p, 3, 3);
        NumberArrayMember(o, "weights", p, 1, std::numeric_limits<size_t>::max());
        if (Find(o, "matrix") &&
            (Find(o, "translation") || Find(o, "rotation") || Find(o, "scale"))) {
            Bad(p, "a node has either \"matrix\" or translation/rotation/scale, not both");
        }
    }

    void CheckMesh(const Json& o, const std::string& p) {
        const Json* primitives = ArrayMember(o, "primitives", p, 1);
        NumberArrayMember(o, "weights", p, 1, std::numeric_limits<size_t>::max());
        Require(o, p, {"primitives"});
        for (size_t i = 0; i < primitives->size(); ++i) {
            const Json& prim = (*primitives)[i];
            const std::string pp = At(Key(p, "primitives"), i);
            if (!prim.is_object()) Bad(pp, "expected an object, found " + Describe(prim));
            CheckExtensions(prim, pp);
            if (const Json* attributes = ObjectMember(prim, "attributes", pp)) {
                CheckAttributeMap(*attributes, Key(pp, "attributes"));
            }
            IndexMember(prim, "indices", pp, "accessors");
            IndexMember(prim, "material", pp, "materials");
            IntEnumMember(prim, "mode", pp, {0, 1, 2, 3, 4, 5, 6});
            if (const Json* targets = ArrayMember(prim, "targets", pp, 1)) {
                for (size_t t = 0; t < targets->size(); ++t) {
                    const std::string tp = At(Key(pp, "targets"), t);
                    if (!(*targets)[t].is_object()) {
                        Bad(tp, "expected an object, found " + Describe((*targets)[t]));
                    }
                    CheckAttributeMap((*targets)[t], tp);
                }
            }
            Require(prim, pp, {"attributes"});
        }
    }
    void CheckAttributeMap(const Json& attributes, const std::string& path) const {
        for (auto it = attributes.begin(); it != attributes.end(); ++it) {
            CheckIndex(*it, Key(path, it.key()), Target("accessors"), Count("accessors"));
        }
    }

    void CheckAccessor(const Json& o, const std::string& p) {
        IndexMember(o, "bufferView", p, "bufferViews");
        UintMember(o, "byteOffset", p);
        IntEnumMember(o, "componentType", p, {5120, 5121, 5122, 5123, 5125, 5126});
        BoolMember(o, "normalized", p);
        UintMember(o, "count", p, 1);
        StringEnumMember(o, "type", p, {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"});
        NumberArrayMember(o, "max", p, 1, 16);
        NumberArrayMember(o, "min", p, 1, 16);
        Sub(o, "sparse", p, [&](const Json& s, const std::string& sp) {
            UintMember(s, "count", sp, 1);
            Sub(s, "indices", sp, [&](const Json& i, const std::string& ip) {
                IndexMember(i, "bufferView", ip, "bufferViews");
                UintMember(i, "byteOffset", ip);
                IntEnumMember(i, "componentType", ip, {5121, 5123, 5125});
                Require(i, ip, {"bufferView", "componentType"});
            });
            Sub(s, "values", sp, [&](const Json& v, const std::string& vp) {
                IndexMember(v, "bufferView", vp, "bufferViews");
                UintMember(v, "byteOffset", vp);
                Require(v, vp, {"bufferView"});
            });
            Require(s, sp, {"count", "indices", "values"});
        });
        Require(o, p, {"componentType", "count", "type"});
    }

    void CheckBufferView(const Json& o, const std::string& p) {
        IndexMember(o, "buffer", p, "buffers");
        UintMember(o, "byteOffset", p);
        UintMember(o, "byteLength", p, 1);
        if (const Json* stride = Find(o, "byteStride")) {
            UintMember(o, "byteStride", p);
            const uint64_t s = stride->get<uint64_t>();
            if (s < 4 || s > 252 || s % 4 != 0) {
                Bad(Key(p, "byteStride"),
                    "expected a multiple of 4 from 4 to 252, found " + stride->dump());
            }
        }
        IntEnumMember(o, "target", p, {34962, 34963});
        Require(o, p, {"buffer", "byteLength"});
    }

    void CheckTextureInfo(const Json& o, const char* key, const std::string& path,
                          const char* factor = nullptr, Range factorRange = Range::kAny) {
        Sub(o, key, path, [&](const Json& t, const std::string& tp) {
            IndexMember(t, "index", tp, "textures");
            UintMember(t, "texCoord", tp);
            if (factor) NumberMember(t, factor, tp, factorRange);
            Require(t, tp, {"index"});
        });
    }

    void CheckMaterial(const Json& o, const std::string& p) {
        Sub(o, "pbrMetallicRoughness", p, [&](const Json& pbr, const std::string& pp) {
            NumberArrayMember(pbr, "baseColorFactor", pp, 4, 4, Range::kUnit);
            CheckTextureInfo(pbr, "baseColorTexture", pp);
            NumberMember(pbr, "metallicFactor", pp, Range::kUnit);
            NumberMember(pbr, "roughnessFactor", pp, Range::kUnit);
            CheckTextureInfo(pbr, "metallicRoughnessTexture", pp);
        });
        CheckTextureInfo(o, "normalTexture", p, "scale");
        CheckTextureInfo(o, "occlusionTexture", p, "strength", Range::kUnit);
        CheckTextureInfo(o, "emissiveTexture", p);
        NumberArrayMember(o, "emissiveFactor", p, 3, 3, Range::kUnit);
        StringEnumMember(o, "alphaMode", p, {"OPAQUE", "MASK", "BLEND"});
        NumberMember(o, "alphaCutoff", p, Range::kNonNegative);
        BoolMember(o, "doubleSided", p);
    }

    void CheckCamera(const Json& o, const std::string& p) {
        StringEnumMember(o, "type", p, {"perspective", "orthographic"});
        Sub(o, "perspective", p, [&](const Json& c, const std::string& cp) {
            NumberMember(c, "aspectRatio", cp, Range::kPositive);
            NumberMember(c, "yfov", cp, Range::kPositive);
            NumberMember(c, "zfar", cp, Range::kPositive);
            NumberMember(c, "znear", cp, Range::kPositive);
            Require(c, cp, {"yfov", "znear"});
        });
        Sub(o, "orthographic", p, [&](const Json& c, const std::string& cp) {
            NumberMember(c, "xmag", cp, Range::kNonZero);
            NumberMember(c, "ymag", cp, Range::kNonZero);
            NumberMember(c, "zfar", cp, Range::kPositive);
            NumberMember(c, "znear", cp, Range::kNonNegative);
            Require(c, cp, {"xmag", "ymag", "zfar", "znear"});
        });
        Require(o, p, {"type"});
        const std::string& type = o.at("type").get_ref<const std::string&>();
        Require(o, p, {type.c_str()});
    }

    void CheckAnimation(const Json& o, const std::string& p) {
        const Json* channels = ArrayMember(o, "channels", p, 1);
        const Json* samplers = ArrayMember(o, "samplers", p, 1);
        Require(o, p, {"channels", "samplers"});
        for (size_t i = 0; i < samplers->size(); ++i) {
            const Json& s = (*samplers)[i];
            const std::string sp = At(Key(p, "samplers"), i);
            if (!s.is_object()) Bad(sp, "expected an object, found " + Describe(s));
            CheckExtensions(s, sp);
            IndexMember(s, "input", sp, "accessors");
            StringEnumMember(s, "interpolation", sp, {"LINEAR", "STEP", "CUBICSPLINE"});
            IndexMember(s, "output", sp, "accessors");
            Require(s, sp, {"input", "output"});
        }
        for (size_t i = 0; i < channels->size(); ++i) {
            const Json& c = (*channels)[i];
            const std::string cp = At(Key(p, "channels"), i);
            if (!c.is_object()) Bad(cp, "expected an object, found " + Describe(c));
            CheckExtensions(c, cp);
            if (const Json* sampler = Find(c, "sampler")) {
                CheckIndex(*sampler, Key(cp, "sampler"), "the animation's \"samplers\"",
                           samplers->size());
            }
            Sub(c, "target", cp, [&](const Json& t, const std::string& tp) {
                IndexMember(t, "node", tp, "nodes");
                StringEnumMember(t, "path", tp, {"translation", "rotation", "scale", "weights"});
                Require(t, tp, {"path"});
            });
            Require(c, cp, {"sampler", "target"});
        }
    }
};

// ---------------------------------------------------------------------------------------------
// Step 3: every buffer's bytes exist and match its byteLength (tinygltf refuses a mismatch, but
// with a message naming neither the buffer nor the problem).

// The data URI prefixes tinygltf decodes (IsDataURI); any other "data:" URI it takes for a path.
constexpr const char* kDataUriPrefixes[] = {"data:application/octet-stream;base64,",
                                            "data:application/gltf-buffer;base64,",
                                            "data:image/jpeg;base64,",
                                            "data:image/png;base64,",
                                            "data:image/bmp;base64,",
                                            "data:image/gif;base64,",
                                            "data:text/plain;base64,"};

// The number of bytes a strict base64 payload decodes to, or nullopt (with the position of the
// first bad character) where it is not strict base64.
std::optional<size_t> Base64DecodedSize(std::string_view payload, size_t* badAt) {
    size_t n = payload.size();
    size_t padding = 0;
    while (n > 0 && payload[n - 1] == '=' && padding < 2) {
        --n;
        ++padding;
    }
    for (size_t i = 0; i < n; ++i) {
        const auto c = static_cast<unsigned char>(payload[i]);
        const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                        (c >= '0' && c <= '9') || c == '+' || c == '/';
        if (!ok) {
            *badAt = i;
            return std::nullopt;
        }
    }
    if (n % 4 == 1 || (padding > 0 && (n + padding) % 4 != 0)) {
        *badAt = payload.size();
        return std::nullopt;
    }
    return n / 4 * 3 + (n % 4 == 0 ? 0 : n % 4 - 1);
}

// The glTF file's folder, as tinygltf takes it: empty for the current one.
std::string GetBaseDir(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return std::string();
    return slash == 0 ? std::string("/") : path.substr(0, slash);
}

// A uri as its JSON string holds it, control characters escaped as JSON escapes them: a NUL
// would otherwise print as a blank, or end the message.
std::string QuotedUri(std::string_view uri) {
    std::string text;
    for (const char c : uri) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7F) {
            char escape[8];
            std::snprintf(escape, sizeof(escape), "\\u%04x", static_cast<unsigned>(u));
            text += escape;
        } else {
            text += c;
        }
    }
    return Quoted(text);
}

int HexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

char AsciiLower(char c) {
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

// RFC 3986: scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ).
bool IsScheme(std::string_view s) {
    const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
    if (s.empty() || !alpha(s[0])) return false;
    return std::all_of(s.begin(), s.end(), [&](char c) {
        return alpha(c) || (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
    });
}

// Whether target is folder or lies under it, compared by whole path components (both canonical).
bool IsWithin(const std::filesystem::path& folder, const std::filesystem::path& target) {
    auto t = target.begin();
    for (const std::filesystem::path& part : folder) {
        if (t == target.end() || *t != part) return false;
        ++t;
    }
    return true;
}

constexpr const char* kOutsideNotAllowed =
    "; files outside the scene's folder are read only when allowed "
    "(GltfLoadOptions::allowFilesOutsideSceneFolder, the mini-engine's "
    "--allow-files-outside-scene-folder)";

// The file a buffer's or image's uri (not a data URI) names, for field = "buffers[2].uri" or
// "images[0].uri": the one decoding of a uri into a path, which the buffer checks, the image
// warnings and tinygltf's reads (through TinyGltfFiles) all use, so no two of them can disagree on
// the file. glTF 2.0 uris are RFC 3986 URI-references: a relative path is percent-decoded (%XX
// only; '+' is a plus sign, not a space as in HTML forms) and resolved against the glTF file's
// folder.
std::string UriToPath(const std::string& field, const std::string& uri, const std::string& baseDir,
                      const GltfLoadOptions& options) {
    const std::string its = field + ": " + QuotedUri(uri);
    // The file system would end the name there and open a file the uri does not name.
    if (const size_t nul = uri.find('\0'); nul != std::string::npos) {
        Fail(its + " holds a NUL character (at byte " + Str(uint64_t{nul}) + ")");
    }
    // A file has no query or fragment, so dropping one would read a file the uri does not quite
    // name, and a '?' or '#' that is part of a file name must be written %3F or %23: refused.
    if (const size_t at = uri.find_first_of("?#"); at != std::string::npos) {
        const bool query = uri[at] == '?';
        Fail(its + " has a " + (query ? "query" : "fragment") + " (from byte " + Str(uint64_t{at}) +
             "), which a file does not have; a '" + uri[at] + "' in a file name is written " +
             (query ? "%3F" : "%23"));
    }

    std::string_view rest = uri;
    bool fileScheme = false;
    // A first segment with a ':' but no valid scheme before it is not a URI-reference at all;
    // it is read as the relative path it spells.
    if (const size_t colon = uri.find_first_of(":/");
        colon != std::string::npos && uri[colon] == ':' && IsScheme(rest.substr(0, colon))) {
        std::string scheme(rest.substr(0, colon));
        std::transform(scheme.begin(), scheme.end(), scheme.begin(), AsciiLower);
        if (scheme != "file") {
            Fail(its + " has the scheme \"" + scheme +
                 "\"; the loader reads only relative paths and file: URIs");
        }
        fileScheme = true;
        rest.remove_prefix(colon + 1);
    }
    if (rest.rfind("//", 0) == 0) {
        const size_t end = std::min(rest.find('/', 2), rest.size());
        std::string host(rest.substr(2, end - 2));
        std::transform(host.begin(), host.end(), host.begin(), AsciiLower);
        if (!host.empty() && host != "localhost") {
            Fail(its + " names the host " + Quoted(host) + "; the loader reads only local files");
        }
        rest.remove_prefix(end);
    }
    if (fileScheme && (rest.empty() || rest[0] != '/')) {
        Fail(its + " is a file: URI without an absolute path");
    }
    const bool absolute = !rest.empty() && rest[0] == '/';

    std::string decoded;
    const size_t start = uri.size() - rest.size();
    for (size_t i = 0; i < rest.size(); ++i) {
        if (rest[i] != '%') {
            decoded += rest[i];
            continue;
        }
        const size_t at = start + i;
        const int high = i + 1 < rest.size() ? HexDigit(rest[i + 1]) : -1;
        const int low = i + 2 < rest.size() ? HexDigit(rest[i + 2]) : -1;
        if (high < 0 || low < 0) {
            Fail(its + " has a malformed percent-encoding at byte " + Str(uint64_t{at}) + ": " +
                 QuotedUri(std::string_view(uri).substr(at, 3)) + " is not '%' and two hex digits");
        }
        if (high == 0 && low == 0) {
            Fail(its + " holds a NUL character once percent-decoded (%00 at byte " +
                 Str(uint64_t{at}) + ")");
        }
        decoded += static_cast<char>(high * 16 + low);
        i += 2;
    }

    if (absolute) {
        if (!options.allowFilesOutsideSceneFolder) {
            Fail(its + (fileScheme ? " is a file: URI, an absolute path" : " is an absolute path") +
                 kOutsideNotAllowed);
        }
        return decoded;
    }
    // Joined as text, so that a decoded leading '/' (%2F) stays a name inside the folder.
    const std::string folder = baseDir.empty() ? std::string(".") : baseDir;
    const std::string path = folder + (folder.back() == '/' ? "" : "/") + decoded;
    if (!options.allowFilesOutsideSceneFolder) {
        // Checked on the decoded path, so no spelling of ".." (%2e%2e, %2F) gets round it, and
        // with symbolic links resolved as the read will resolve them: a link in the folder that
        // points out of it is outside, a folder reached through a link is still the folder.
        namespace fs = std::filesystem;
        std::error_code ec;
        const fs::path canonicalFolder = fs::weakly_canonical(folder, ec);
        fs::path target;
        if (!ec) target = fs::weakly_canonical(path, ec);
        if (ec) Fail(its + " leads to a path that cannot be resolved (" + ec.message() + ")");
        if (!IsWithin(canonicalFolder, target)) {
            Fail(its + " leads outside the scene's folder (to " + OneLine(target.string()) + ")" +
                 kOutsideNotAllowed);
        }
    }
    return path;
}

// The files tinygltf may read: every external buffer's, under the name tinygltf asks for (its
// own url-decoding of the uri, which reads '+' as a space and a malformed % as a byte, joined to
// the folder) with the path UriToPath resolved. Nothing else exists for it, so its second search,
// in the current directory, finds nothing.
struct TinyGltfFiles {
    struct File {
        std::string requested, path;
        bool read = false;
    };
    // Two uris can share a requested name ("a+b.bin" and "a%20b.bin"); tinygltf reads the
    // buffers in order, so each read takes the first file of its name not yet read.
    std::vector<File> files;

    File* Find(const std::string& requested) {
        for (File& f : files) {
            if (!f.read && f.requested == requested) return &f;
        }
        return nullptr;
    }
};

// Every buffer's data source checked against its byteLength; the files of the external ones for
// tinygltf.
TinyGltfFiles CheckBuffers(const Json& root, const std::string& baseDir, const GlbLayout* glb,
                           const GltfLoadOptions& options) {
    TinyGltfFiles files;
    const auto buffers = root.find("buffers");
    if (buffers == root.end()) return files;
    for (size_t i = 0; i < buffers->size(); ++i) {
        const Json& b = (*buffers)[i];
        const std::string name = "buffer " + Str(uint64_t{i});
        const uint64_t byteLength = b.at("byteLength").get<uint64_t>();
        const auto uriIt = b.find("uri");
        if (uriIt == b.end()) {
            if (!glb) Fail(name + " has no uri (only a glTF binary can hold buffer data)");
            if (i != 0) {
                Fail(name + " has no uri; only buffer 0 may refer to the GLB's BIN chunk");
            }
            if (!glb->hasBin) {
                Fail(name + " refers to the GLB's BIN chunk, but the file has no BIN chunk");
            }
            if (byteLength > glb->binSize) {
                Fail(name + ": its byteLength " + Str(byteLength) +
                     " is larger than the GLB's BIN chunk (" + Str(uint64_t{glb->binSize}) +
                     " bytes)");
            }
            continue;
        }
        const std::string& uri = uriIt->get_ref<const std::string&>();
        if (uri.empty()) Fail(name + " has an empty uri");
        if (uri.rfind("data:", 0) == 0) {
            const char* prefix = nullptr;
            for (const char* candidate : kDataUriPrefixes) {
                if (uri.rfind(candidate, 0) == 0) prefix = candidate;
            }
            if (!prefix) {
                Fail(name + ": its data URI " + Quoted(uri.substr(0, uri.find(',') + 1)) +
                     " is not base64 buffer data (data:application/octet-stream;base64,...)");
            }
            size_t badAt = 0;
            const std::string_view payload = std::string_view(uri).substr(std::strlen(prefix));
            const std::optional<size_t> decoded = Base64DecodedSize(payload, &badAt);
            if (!decoded) {
                Fail(name + ": its data URI is not valid base64 (at character " +
                     Str(uint64_t{badAt}) + " of the payload)");
            }
            if (*decoded != byteLength) {
                Fail(name + ": its data URI holds " + Str(uint64_t{*decoded}) +
                     " bytes, but its byteLength is " + Str(byteLength));
            }
            continue;
        }
        const std::string file =
            UriToPath("buffers[" + Str(uint64_t{i}) + "].uri", uri, baseDir, options);
        namespace fs = std::filesystem;
        std::error_code ec;
        const fs::file_status status = fs::status(file, ec);
        if (status.type() == fs::file_type::not_found) {
            Fail(name + ": its file " + QuotedUri(uri) + " is missing (" + OneLine(file) + ")");
        }
        if (status.type() != fs::file_type::regular) {
            Fail(name + ": its uri " + QuotedUri(uri) + " is not a readable regular file" +
                 (ec ? " (" + ec.message() + ")" : ""));
        }
        const uintmax_t size = fs::file_size(file, ec);
        if (ec) Fail(name + ": its file " + QuotedUri(uri) + " cannot be read: " + ec.message());
        if (size != byteLength) {
            Fail(name + ": its file " + QuotedUri(uri) + " has " +
                 Str(static_cast<uint64_t>(size)) + " bytes, but its byteLength is " +
                 Str(byteLength));
        }
        files.files.push_back(
            {tinygltf::JoinPath(baseDir, tinygltf::dlib::urldecode(uri)), file, false});
    }
    return files;
}

// The file each image's uri names (empty for a data URI, or where it has no uri): refused as a
// buffer's would be, though images are never read, so that a scene that loads names only files
// it may name.
std::vector<std::string> ImagePaths(const Json& root, const std::string& baseDir,
                                    const GltfLoadOptions& options) {
    std::vector<std::string> paths;
    const auto images = root.find("images");
    if (images == root.end()) return paths;
    for (size_t i = 0; i < images->size(); ++i) {
        const auto uri = (*images)[i].find("uri");
        std::string path;
        if (uri != (*images)[i].end()) {
            const std::string& text = uri->get_ref<const std::string&>();
            if (!text.empty() && text.rfind("data:", 0) != 0) {
                path = UriToPath("images[" + Str(uint64_t{i}) + "].uri", text, baseDir, options);
            }
        }
        paths.push_back(std::move(path));
    }
    return paths;
}

// tinygltf hands an image in a bufferView to the image callback as a pointer into the buffer,
// before checking that the bufferView lies inside it.
void CheckImageViews(const Json& root) {
    const auto images = root.find("images");
    if (images == root.end()) return;
    for (size_t i = 0; i < images->size(); ++i) {
        const auto view = (*images)[i].find("bufferView");
        if (view == (*images)[i].end()) continue;
        const Json& bv = root.at("bufferViews").at(view->get<size_t>());
        const size_t buffer = bv.at("buffer").get<size_t>();
        const uint64_t length = root.at("buffers").at(buffer).at("byteLength").get<uint64_t>();
        const uint64_t offset = bv.value("byteOffset", uint64_t{0});
        const uint64_t bytes = bv.at("byteLength").get<uint64_t>();
        if (offset > length || bytes > length - offset) {
            Fail("image " + Str(uint64_t{i}) + ": its bufferView " + view->dump() +
                 " lies beyond the " + Str(length) + " bytes of buffer " + Str(uint64_t{buffer}));
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Step 4: tinygltf, with file access and image loading of our own.

bool FsFileExists(const std::string& path, void* files) {
    return static_cast<TinyGltfFiles*>(files)->Find(path) != nullptr;
}

std::string FsExpandFilePath(const std::string& path, void*) {
    return path;
}

bool FsReadWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* files) {
    TinyGltfFiles::File* file = static_cast<TinyGltfFiles*>(files)->Find(path);
    if (!file) {
        if (err) *err += "the loader reads no file " + path + "\n";
        return false;
    }
    file->read = true;
    std::string detail;
    if (ReadWholeFile(file->path, out, &detail) == ReadStatus::kOk) return true;
    if (err) *err += "cannot read " + file->path + (detail.empty() ? "" : ": " + detail) + "\n";
    return false;
}

bool FsWriteWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                      void*) {
    if (err) *err += "the loader does not write files\n";
    return false;
}

// Textures are never needed: every image is accepted undecoded (warned about afterwards).
bool SkipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
    return true;
}

void AddLines(const std::string& text, const std::string& prefix, std::vector<std::string>* out) {
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        const std::string line = OneLine(std::string_view(text).substr(start, end - start));
        if (!line.empty()) out->push_back(prefix + line);
        start = end + 1;
    }
}

// ---------------------------------------------------------------------------------------------
// Step 5: the scene.

const char* ComponentTypeName(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
            return "BYTE";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return "UNSIGNED_BYTE";
        case TINYGLTF_COMPONENT_TYPE_SHORT:
            return "SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return "UNSIGNED_SHORT";
        case TINYGLTF_COMPONENT_TYPE_INT:
            return "INT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return "UNSIGNED_INT";
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return "FLOAT";
        case TINYGLTF_COMPONENT_TYPE_DOUBLE:
            return "DOUBLE";
        default:
            return "an unknown component type";
    }
}

const char* TypeName(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return "SCALAR";
        case TINYGLTF_TYPE_VEC2:
            return "VEC2";
        case TINYGLTF_TYPE_VEC3:
            return "VEC3";
        case TINYGLTF_TYPE_VEC4:
            return "VEC4";
        case TINYGLTF_TYPE_MAT2:
            return "MAT2";
        case TINYGLTF_TYPE_MAT3:
            return "MAT3";
        case TINYGLTF_TYPE_MAT4:
            return "MAT4";
        default:
            return "an unknown type";
    }
}

const char* ModeName(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS:
            return "POINTS";
        case TINYGLTF_MODE_LINE:
            return "LINES";
        case TINYGLTF_MODE_LINE_LOOP:
            return "LINE_LOOP";
        case TINYGLTF_MODE_LINE_STRIP:
            return "LINE_STRIP";
        case TINYGLTF_MODE_TRIANGLES:
            return "TRIANGLES";
        case TINYGLTF_MODE_TRIANGLE_STRIP:
            return "TRIANGLE_STRIP";
        case TINYGLTF_MODE_TRIANGLE_FAN:
            return "TRIANGLE_FAN";
        default:
            return "an unknown mode";
    }
}

// a * b + c, or false where it does not fit in 64 bits.
bool MulAdd(uint64_t a, uint64_t b, uint64_t c, uint64_t* out) {
    uint64_t product;
    return !__builtin_mul_overflow(a, b, &product) && !__builtin_add_overflow(product, c, out);
}

// A validated accessor: count elements of elementSize bytes at base + i * stride, all inside the
// buffer's bytes.
struct AccessorView {
    int index = -1;
    const unsigned char* base = nullptr;
    size_t stride = 0;
    size_t count = 0;
    int componentType = 0;
};

enum class Use { kPosition, kNormal, kIndices };

// tinygltf::Value::Get(key) asserts that the value is an object.
const tinygltf::Value* Member(const tinygltf::Value& v, const char* key) {
    return v.IsObject() && v.Has(key) ? &v.Get(key) : nullptr;
}

bool AllFinite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(m[c][r])) return false;
        }
    }
    return true;
}

// Whether the 3x3 part collapses an axis: a zero column, or columns (nearly) linearly dependent
// relative to their lengths, so the test does not depend on the scene's units.
// (Non-finite values are not singular: the callers report them as such.)
bool IsSingular(const glm::dmat3& m) {
    glm::dmat3 unit;
    for (int c = 0; c < 3; ++c) {
        const double largest = std::max({std::abs(m[c].x), std::abs(m[c].y), std::abs(m[c].z)});
        if (!std::isfinite(largest)) return false;
        if (!(largest > 0.0)) return true;
        unit[c] = glm::normalize(m[c] / largest);  // scaled first: no overflow in the length
    }
    return !(std::abs(glm::determinant(unit)) > 1e-12);
}

class SceneBuilder {
public:
    SceneBuilder(const tinygltf::Model& model, GltfScene* out, std::vector<std::string>* warnings,
                 const std::string& warningPrefix)
        : model_(model), out_(*out), warnings_(*warnings), warningPrefix_(warningPrefix) {}

    void Build(int sceneIndex) {
        const tinygltf::Scene& scene = model_.scenes[static_cast<size_t>(sceneIndex)];
        const size_t nodeCount = model_.nodes.size();
        state_.assign(nodeCount, kUnvisited);
        world_.assign(nodeCount, glm::dmat4(1.0));
        dynamic_.assign(nodeCount, false);
        struct Frame {
            int node;
            size_t next;
        };
        std::vector<Frame> stack;
        for (int root : scene.nodes) {
            CheckNodeIndex(root, "scene " + Str(sceneIndex) + " lists");
            if (state_[static_cast<size_t>(root)] != kUnvisited) {
                Fail(NodeLabel(root) + " is reached twice from scene " + Str(sceneIndex) +
                     " (it is listed as a root and is also the child of another node); glTF "
                     "nodes must form trees");
            }
            Enter(root, glm::dmat4(1.0), false);
            stack.push_back({root, 0});
            while (!stack.empty()) {
                Frame& top = stack.back();
                const tinygltf::Node& node = model_.nodes[static_cast<size_t>(top.node)];
                if (top.next == node.children.size()) {
                    state_[static_cast<size_t>(top.node)] = kDone;
                    stack.pop_back();
                    continue;
                }
                const int parent = top.node;
                const int child = node.children[top.next++];
                CheckNodeIndex(child, NodeLabel(parent) + " lists");
                const size_t c = static_cast<size_t>(child);
                if (state_[c] == kOnPath) {
                    std::string cycle;
                    size_t from = 0;
                    while (stack[from].node != child)
                        ++from;
                    for (size_t k = from; k < stack.size(); ++k) {
                        cycle += "node " + Str(stack[k].node) + " -> ";
                        if (cycle.size() > 200) {
                            cycle += "... -> ";
                            break;
                        }
                    }
                    Fail(NodeLabel(parent) + " lists " + NodeLabel(child) +
                         " as a child, which is its own ancestor: the node hierarchy has a "
                         "cycle (" +
                         cycle + "node " + Str(child) + ")");
                }
                if (state_[c] == kDone) {
                    Fail(NodeLabel(parent) + " lists " + NodeLabel(child) +
                         " as a child, but that node already has another parent (or is a "
                         "scene root); glTF nodes must form trees");
                }
                Enter(child, world_[static_cast<size_t>(parent)],
                      dynamic_[static_cast<size_t>(parent)]);
                stack.push_back({child, 0});
            }
        }
        if (out_.Empty() && !leftOut_.empty()) {
            std::string why;
            for (const std::string& w : leftOut_)
                why += (why.empty() ? "" : "; ") + w;
            Fail("nothing renderable is left: every triangle primitive was left out (" + why + ")");
        }
        ComputeBounds();
    }

private:
    enum : uint8_t { kUnvisited, kOnPath, kDone };

    const tinygltf::Model& model_;
    GltfScene& out_;
    std::vector<std::string>& warnings_;
    const std::string& warningPrefix_;
    std::vector<uint8_t> state_;
    std::vector<glm::dmat4> world_;
    std::vector<bool> dynamic_;
    std::set<std::pair<int, int>> skippedPrimitives_;
    std::vector<std::string> leftOut_;               // why triangle primitives were left out
    std::set<int> warnedNormals_, repairedNormals_;  // NORMAL accessors warned about

    void Warn(const std::string& what) { warnings_.push_back(warningPrefix_ + what); }

    void CheckNodeIndex(int node, const std::string& who) const {
        if (node < 0 || static_cast<size_t>(node) >= model_.nodes.size()) {
            Fail(who + " node " + Str(node) + ", which does not exist (there are " +
                 Str(uint64_t{model_.nodes.size()}) + " nodes)");
        }
    }

    std::string NodeLabel(int node) const {
        const std::string& name = model_.nodes[static_cast<size_t>(node)].name;
        return "node " + Str(node) + (name.empty() ? "" : " (" + Quoted(name) + ")");
    }
    std::string MeshLabel(int mesh, int prim) const {
        const std::string& name = model_.meshes[static_cast<size_t>(mesh)].name;
        return "mesh " + Str(mesh) + (name.empty() ? "" : " (" + Quoted(name) + ")") +
               " primitive " + Str(prim);
    }
    static std::string AccessorLabel(int accessor, const std::string& role, int mesh, int prim) {
        return "accessor " + Str(accessor) + " (" + role + " of mesh " + Str(mesh) + " primitive " +
               Str(prim) + ")";
    }

    glm::dmat4 LocalTransform(int index) const {
        const tinygltf::Node& node = model_.nodes[static_cast<size_t>(index)];
        const auto finite = [](const std::vector<double>& v) {
            return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
        };
        if (!finite(node.matrix) || !finite(node.translation) || !finite(node.rotation) ||
            !finite(node.scale)) {
            Fail(NodeLabel(index) +
                 ": its matrix or translation/rotation/scale has a "
                 "non-finite value");
        }
        glm::dmat4 m(1.0);
        if (node.matrix.size() == 16) {
            m = glm::make_mat4(node.matrix.data());
            if (std::abs(m[0][3]) > 1e-6 || std::abs(m[1][3]) > 1e-6 || std::abs(m[2][3]) > 1e-6 ||
                std::abs(m[3][3] - 1.0) > 1e-6) {
                Fail(NodeLabel(index) + ": its matrix is not affine (its last row is " +
                     Num(m[0][3]) + ", " + Num(m[1][3]) + ", " + Num(m[2][3]) + ", " +
                     Num(m[3][3]) + ")");
            }
            m[0][3] = m[1][3] = m[2][3] = 0.0;
            m[3][3] = 1.0;
        } else {
            glm::dmat3 r(1.0);
            if (node.rotation.size() == 4) {
                double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2],
                       w = node.rotation[3];
                const double length = std::sqrt(x * x + y * y + z * z + w * w);
                if (!(length > 1e-9)) {
                    Fail(NodeLabel(index) + ": its rotation quaternion has zero length");
                }
                x /= length, y /= length, z /= length, w /= length;
                // Columns of the rotation matrix of the unit quaternion (x, y, z, w).
                r[0] =
                    glm::dvec3(1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w));
                r[1] =
                    glm::dvec3(2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w));
                r[2] =
                    glm::dvec3(2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y));
            }
            glm::dvec3 s(1.0);
            if (node.scale.size() == 3) s = glm::dvec3(node.scale[0], node.scale[1], node.scale[2]);
            for (int c = 0; c < 3; ++c)
                m[c] = glm::dvec4(r[c] * s[c], 0.0);
            if (node.translation.size() == 3) {
                m[3] =
                    glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
            }
        }
        if (IsSingular(glm::dmat3(m))) {
            Fail(NodeLabel(index) + ": its transform is singular (determinant " +
                 Num(glm::determinant(glm::dmat3(m))) + "), so its normals cannot be transformed");
        }
        return m;
    }

    void Enter(int index, const glm::dmat4& parentWorld, bool parentDynamic) {
        const size_t i = static_cast<size_t>(index);
        state_[i] = kOnPath;
        const glm::dmat4 world = parentWorld * LocalTransform(index);
        if (!AllFinite(world) || IsSingular(glm::dmat3(world))) {
            Fail(NodeLabel(index) + ": its world transform " +
                 (AllFinite(world) ? "is singular" : "overflows") +
                 " (the product of its ancestors' transforms)");
        }
        world_[i] = world;
        const tinygltf::Node& node = model_.nodes[i];
        bool dynamic = parentDynamic;
        if (const tinygltf::Value* hbao = Member(node.extras, "hbao")) {
            if (const tinygltf::Value* flag = Member(*hbao, "dynamic")) {
                if (flag->IsBool()) {
                    dynamic = dynamic || flag->Get<bool>();
                } else {
                    Warn(NodeLabel(index) + ": extras.hbao.dynamic is not true or false; ignored");
                }
            }
        }
        dynamic_[i] = dynamic;
        if (node.camera >= 0) AddCamera(index, world);
        if (node.mesh >= 0) {
            const tinygltf::Mesh& mesh = model_.meshes[static_cast<size_t>(node.mesh)];
            for (size_t p = 0; p < mesh.primitives.size(); ++p) {
                AddPrimitive(index, node.mesh, static_cast<int>(p), world, dynamic);
            }
        }
    }

    void AddCamera(int nodeIndex, const glm::dmat4& world) {
        const tinygltf::Node& node = model_.nodes[static_cast<size_t>(nodeIndex)];
        const tinygltf::Camera& cam = model_.cameras[static_cast<size_t>(node.camera)];
        const std::string label = "camera " + Str(node.camera) +
                                  (cam.name.empty() ? "" : " (" + Quoted(cam.name) + ")") + " of " +
                                  NodeLabel(nodeIndex);
        GltfCamera c;
        c.name = !cam.name.empty()    ? cam.name
                 : !node.name.empty() ? node.name
                                      : "camera " + Str(node.camera);
        c.node = nodeIndex;
        c.camera = node.camera;
        const auto positive = [&](double v, const char* what) {
            if (!std::isfinite(v) || !(v > 0.0)) {
                Fail(label + ": " + what + " must be a finite number > 0, it is " + Num(v));
            }
        };
        if (cam.type == "perspective") {
            const tinygltf::PerspectiveCamera& p = cam.perspective;
            positive(p.yfov, "yfov");
            if (!(p.yfov < std::numbers::pi)) {
                Fail(label + ": yfov " + Num(p.yfov) + " is not below pi (180 degrees)");
            }
            positive(p.znear, "znear");
            if (p.aspectRatio != 0.0) positive(p.aspectRatio, "aspectRatio");
            if (p.zfar != 0.0 && !(std::isfinite(p.zfar) && p.zfar > p.znear)) {
                Fail(label + ": zfar " + Num(p.zfar) + " is not beyond znear " + Num(p.znear));
            }
            c.yfov = p.yfov;
            c.aspectRatio = p.aspectRatio;
            c.znear = p.znear;
            c.zfar = p.zfar;
        } else if (cam.type == "orthographic") {
            const tinygltf::OrthographicCamera& o = cam.orthographic;
            positive(o.xmag, "xmag");
            positive(o.ymag, "ymag");
            if (!std::isfinite(o.znear) || o.znear < 0.0) {
                Fail(label + ": znear must be a finite number >= 0, it is " + Num(o.znear));
            }
            if (!(std::isfinite(o.zfar) && o.zfar > o.znear)) {
                Fail(label + ": zfar " + Num(o.zfar) + " is not beyond znear " + Num(o.znear));
            }
            c.orthographic = true;
            c.xmag = o.xmag;
            c.ymag = o.ymag;
            c.znear = o.znear;
            c.zfar = o.zfar;
        } else {
            Fail(label + ": unknown camera type " + Quoted(cam.type));
        }
        // Scale and shear removed: -Z keeps the node's Z axis, +Y its Y axis orthogonalised.
        const glm::dvec3 z = glm::normalize(glm::dvec3(world[2]));
        const glm::dvec3 y =
            glm::normalize(glm::dvec3(world[1]) - glm::dot(glm::dvec3(world[1]), z) * z);
        const glm::dvec3 x = glm::cross(y, z);
        c.cameraToWorld =
            glm::dmat4(glm::dvec4(x, 0.0), glm::dvec4(y, 0.0), glm::dvec4(z, 0.0), world[3]);
        out_.cameras.push_back(std::move(c));
    }

    AccessorView Resolve(int index, Use use, const std::string& label) const {
        if (index < 0 || static_cast<size_t>(index) >= model_.accessors.size()) {
            Fail(label + ": the accessor does not exist");
        }
        const tinygltf::Accessor& a = model_.accessors[static_cast<size_t>(index)];
        const std::string found = std::string(a.normalized ? "normalized " : "") +
                                  TypeName(a.type) + " " + ComponentTypeName(a.componentType);
        if (use == Use::kIndices) {
            if (a.type != TINYGLTF_TYPE_SCALAR ||
                (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                 a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                 a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
                Fail(label +
                     ": indices must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or "
                     "UNSIGNED_INT, found " +
                     found);
            }
        } else {
            if (a.type != TINYGLTF_TYPE_VEC3) Fail(label + ": expected VEC3 FLOAT, found " + found);
            if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.normalized) {
                const bool quantized = a.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
                                       a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                       a.componentType == TINYGLTF_COMPONENT_TYPE_SHORT ||
                                       a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
                Fail(label + ": expected VEC3 FLOAT, found " + found +
                     (quantized ? ", a KHR_mesh_quantization encoding, which this loader does "
                                  "not support"
                                : ""));
            }
        }
        if (a.sparse.isSparse) Fail(label + " is sparse; sparse accessors are not supported");
        if (a.bufferView < 0 || static_cast<size_t>(a.bufferView) >= model_.bufferViews.size()) {
            Fail(label +
                 " has no bufferView (its data would be all zeros), which is not "
                 "supported");
        }
        const tinygltf::BufferView& bv = model_.bufferViews[static_cast<size_t>(a.bufferView)];
        const std::string viewLabel = "bufferView " + Str(a.bufferView);
        if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model_.buffers.size()) {
            Fail(viewLabel + " refers to buffer " + Str(bv.buffer) + ", which does not exist");
        }
        const tinygltf::Buffer& buffer = model_.buffers[static_cast<size_t>(bv.buffer)];
        const uint64_t bufferBytes = buffer.data.size();
        uint64_t viewEnd = 0;
        if (__builtin_add_overflow(uint64_t{bv.byteOffset}, uint64_t{bv.byteLength}, &viewEnd) ||
            viewEnd > bufferBytes) {
            Fail(viewLabel + ": its " + Str(uint64_t{bv.byteLength}) + " bytes from byteOffset " +
                 Str(uint64_t{bv.byteOffset}) + " lie beyond the " + Str(bufferBytes) +
                 " bytes of buffer " + Str(bv.buffer) + " (used by " + label + ")");
        }
        const size_t componentSize = static_cast<size_t>(
            tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType)));
        const size_t components =
            static_cast<size_t>(tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)));
        const size_t elementSize = componentSize * components;
        if (bv.byteStride != 0 && bv.byteStride < elementSize) {
            Fail(viewLabel + ": its byteStride " + Str(uint64_t{bv.byteStride}) +
                 " is smaller than the " + Str(uint64_t{elementSize}) + "-byte elements of " +
                 label);
        }
        const size_t stride = bv.byteStride != 0 ? bv.byteStride : elementSize;
        if (a.count == 0) Fail(label + " has no elements");
        uint64_t end = 0;
        const bool fits = MulAdd(stride, a.count - 1, a.byteOffset, &end) &&
                          !__builtin_add_overflow(end, uint64_t{elementSize}, &end);
        if (!fits || end > bv.byteLength) {
            Fail(label + ": its " + Str(uint64_t{a.count}) + " elements of " +
                 Str(uint64_t{elementSize}) + " bytes (stride " + Str(uint64_t{stride}) +
                 ", byteOffset " + Str(uint64_t{a.byteOffset}) + ") need " +
                 (fits ? Str(end) : std::string("more than 2^64")) + " bytes, beyond the " +
                 Str(uint64_t{bv.byteLength}) + " bytes of " + viewLabel);
        }
        AccessorView view;
        view.index = index;
        view.base = buffer.data.data() + bv.byteOffset + a.byteOffset;
        view.stride = stride;
        view.count = a.count;
        view.componentType = a.componentType;
        return view;
    }

    static glm::dvec3 ReadVec3(const AccessorView& v, size_t i) {
        float f[3];
        std::memcpy(f, v.base + i * v.stride, sizeof(f));
        return glm::dvec3(f[0], f[1], f[2]);
    }

    static uint32_t ReadIndex(const AccessorView& v, size_t i) {
        const unsigned char* p = v.base + i * v.stride;
        switch (v.componentType) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                return *p;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                uint16_t s;
                std::memcpy(&s, p, 2);
                return s;
            }
            default: {
                uint32_t u;
                std::memcpy(&u, p, 4);
                return u;
            }
        }
    }

    void AddPrimitive(int nodeIndex, int meshIndex, int primIndex, const glm::dmat4& world,
                      bool dynamic) {
        const tinygltf::Primitive& prim = model_.meshes[static_cast<size_t>(meshIndex)]
                                              .primitives[static_cast<size_t>(primIndex)];
        const std::string where = MeshLabel(meshIndex, primIndex);
        const int mode = prim.mode;
        if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE ||
            mode == TINYGLTF_MODE_LINE_LOOP || mode == TINYGLTF_MODE_LINE_STRIP) {
            if (skippedPrimitives_.insert({meshIndex, primIndex}).second) {
                Warn(where + ": a " + ModeName(mode) +
                     " primitive, skipped (only triangles are rendered)");
            }
            return;
        }
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            Fail(where + ": unknown mode " + Str(mode));
        }

        const auto position = prim.attributes.find("POSITION");
        if (position == prim.attributes.end()) Fail(where + ": it has no POSITION attribute");
        const AccessorView positions =
            Resolve(position->second, Use::kPosition,
                    AccessorLabel(position->second, "POSITION", meshIndex, primIndex));
        for (const auto& [name, accessor] : prim.attributes) {
            if (accessor < 0 || static_cast<size_t>(accessor) >= model_.accessors.size()) {
                Fail(where + ": its attribute " + name + " refers to accessor " + Str(accessor) +
                     ", which does not exist");
            }
            const size_t count = model_.accessors[static_cast<size_t>(accessor)].count;
            if (count != positions.count) {
                Fail(where + ": its vertex arrays disagree: POSITION (accessor " +
                     Str(position->second) + ") has " + Str(uint64_t{positions.count}) +
                     " elements, " + name + " (accessor " + Str(accessor) + ") has " +
                     Str(uint64_t{count}));
            }
        }
        std::optional<AccessorView> normals;
        if (const auto normal = prim.attributes.find("NORMAL"); normal != prim.attributes.end()) {
            normals = Resolve(normal->second, Use::kNormal,
                              AccessorLabel(normal->second, "NORMAL", meshIndex, primIndex));
        }
        std::optional<AccessorView> indices;
        if (prim.indices >= 0) {
            indices = Resolve(prim.indices, Use::kIndices,
                              AccessorLabel(prim.indices, "indices", meshIndex, primIndex));
        }

        const size_t vertexCount = positions.count;
        const size_t elements = indices ? indices->count : vertexCount;
        const std::string what = indices ? "indices" : "vertices";
        const std::string source =
            " (accessor " + Str(indices ? prim.indices : position->second) + ")";
        if (mode == TINYGLTF_MODE_TRIANGLES && elements % 3 != 0) {
            Fail(where + ": a TRIANGLES primitive needs a multiple of 3 " + what + ", it has " +
                 Str(uint64_t{elements}) + source);
        }
        if (mode != TINYGLTF_MODE_TRIANGLES && elements < 3) {
            Fail(where + ": a " + ModeName(mode) + " primitive needs at least 3 " + what +
                 ", it has " + Str(uint64_t{elements}) + source);
        }

        // The vertex indices, checked against the vertex count.
        std::vector<uint32_t> order(elements);
        if (indices) {
            size_t bad = 0, firstBad = 0;
            for (size_t i = 0; i < elements; ++i) {
                order[i] = ReadIndex(*indices, i);
                if (order[i] >= vertexCount && bad++ == 0) firstBad = i;
            }
            if (bad > 0) {
                Fail(AccessorLabel(prim.indices, "indices", meshIndex, primIndex) + ": index " +
                     Str(uint64_t{order[firstBad]}) + " (at position " + Str(uint64_t{firstBad}) +
                     ") is out of range, the primitive has " + Str(uint64_t{vertexCount}) +
                     " vertices; " + Str(uint64_t{bad}) + " of its " + Str(uint64_t{elements}) +
                     (bad == 1 ? " indices is" : " indices are") + " out of range");
            }
        } else {
            for (size_t i = 0; i < elements; ++i)
                order[i] = static_cast<uint32_t>(i);
        }

        // The file's positions and normals, checked.
        std::vector<glm::dvec3> p(vertexCount);
        {
            size_t bad = 0, firstBad = 0;
            for (size_t i = 0; i < vertexCount; ++i) {
                p[i] = ReadVec3(positions, i);
                const bool finite =
                    std::isfinite(p[i].x) && std::isfinite(p[i].y) && std::isfinite(p[i].z);
                if (!finite && bad++ == 0) firstBad = i;
            }
            if (bad > 0) {
                // Nothing says where such a vertex is: its primitive is left out, and the scene is
                // refused only if nothing else is left to render (Run).
                const std::string why =
                    AccessorLabel(position->second, "POSITION", meshIndex, primIndex) +
                    ": vertex " + Str(uint64_t{firstBad}) + " has a non-finite position " +
                    Vec3Text(p[firstBad]) + "; " + Str(uint64_t{bad}) + " of its " +
                    Str(uint64_t{vertexCount}) +
                    (bad == 1 ? " positions is non-finite" : " positions are non-finite");
                if (skippedPrimitives_.insert({meshIndex, primIndex}).second) {
                    Warn(why + "; " + where + " is left out");
                    leftOut_.push_back(why);
                }
                return;
            }
        }
        std::vector<glm::dvec3> n;
        bool repairNormals = false;
        if (normals) {
            n.resize(vertexCount);
            size_t zero = 0, nonFinite = 0, nonUnit = 0, firstBad = 0;
            for (size_t i = 0; i < vertexCount; ++i) {
                n[i] = ReadVec3(*normals, i);
                const double length = glm::length(n[i]);
                const bool finite =
                    std::isfinite(n[i].x) && std::isfinite(n[i].y) && std::isfinite(n[i].z);
                if (!finite || length == 0.0) {
                    if (zero + nonFinite == 0) firstBad = i;
                    (finite ? zero : nonFinite)++;
                } else if (std::abs(length - 1.0) > 1e-3) {
                    ++nonUnit;
                }
            }
            const std::string label = AccessorLabel(normals->index, "NORMAL", meshIndex, primIndex);
            std::string counts = " of its " + Str(uint64_t{vertexCount}) + " normals";
            const auto are = [](size_t k) { return Str(uint64_t{k}) + (k == 1 ? " is" : " are"); };
            if (zero > 0) counts += ", " + are(zero) + " zero-length";
            if (nonFinite > 0) counts += ", " + are(nonFinite) + " non-finite";
            if (nonUnit > 0) counts += ", " + are(nonUnit) + " not unit length";
            if (zero + nonFinite > 0) {
                repairNormals = true;
                if (repairedNormals_.insert(normals->index).second) {
                    Warn(label + ": vertex " + Str(uint64_t{firstBad}) + " has a " +
                         (std::isfinite(glm::length(n[firstBad])) ? "zero-length" : "non-finite") +
                         " normal " + Vec3Text(n[firstBad]) + ";" + counts +
                         "; the zero-length and non-finite ones are rebuilt from the faces "
                         "around them");
                }
            }
            if (nonUnit > 0 && warnedNormals_.insert(normals->index).second) {
                Warn(label + ": " + Str(uint64_t{nonUnit}) + " of its " +
                     Str(uint64_t{vertexCount}) + " normals are not unit length; renormalised");
            }
        }

        // Triangles in the spec's vertex order, front faces counter-clockwise in world space.
        const glm::dmat3 linear(world);
        const bool mirrored = glm::determinant(linear) < 0.0;
        const size_t triangles = mode == TINYGLTF_MODE_TRIANGLES ? elements / 3 : elements - 2;
        const size_t newVertices = normals ? vertexCount : triangles * 3;
        if (newVertices > kMaxSceneVertices - out_.vertices.size() ||
            triangles * 3 > kMaxSceneIndices - out_.indices.size()) {
            Fail("the scene is too large: " + where + " instanced by " + NodeLabel(nodeIndex) +
                 " takes it past the loader's limit of " + Str(uint64_t{kMaxSceneVertices}) +
                 " vertices and " + Str(uint64_t{kMaxSceneIndices}) + " indices");
        }
        // Corner k of triangle t in the file's winding.
        const auto fileCorner = [&](size_t t, int k) -> uint32_t {
            if (mode == TINYGLTF_MODE_TRIANGLES) return order[3 * t + static_cast<size_t>(k)];
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                // p_t = {v_t, v_(t + 1 + t % 2), v_(t + 2 - t % 2)}
                const size_t odd = t % 2;
                const size_t offsets[3] = {0, 1 + odd, 2 - odd};
                return order[t + offsets[k]];
            }
            // TRIANGLE_FAN: p_t = {v_(t + 1), v_(t + 2), v_0}
            return k == 2 ? order[0] : order[t + 1 + static_cast<size_t>(k)];
        };
        const auto corner = [&](size_t t, int k) -> uint32_t {
            if (mirrored && k > 0) k = 3 - k;  // reverse the winding: (a, c, b)
            return fileCorner(t, k);
        };
        if (repairNormals) {
            // A zero-length or non-finite normal becomes the sum of the faces around its vertex,
            // each weighted by its area (the cross product's length), in the file's space and
            // winding, so that the world transform treats it as it treats the file's normals.
            // A vertex with no face of any area around it (or faces that cancel) gets +Y, as a
            // degenerate triangle's flat normal does.
            std::vector<glm::dvec3> sum(vertexCount, glm::dvec3(0.0));
            for (size_t t = 0; t < triangles; ++t) {
                const uint32_t v[3] = {fileCorner(t, 0), fileCorner(t, 1), fileCorner(t, 2)};
                const glm::dvec3 face = glm::cross(p[v[1]] - p[v[0]], p[v[2]] - p[v[0]]);
                if (!std::isfinite(glm::length(face))) continue;
                for (uint32_t c : v)
                    sum[c] += face;
            }
            for (size_t i = 0; i < vertexCount; ++i) {
                const double length = glm::length(n[i]);
                if (std::isfinite(length) && length > 0.0) continue;
                const double summed = glm::length(sum[i]);
                n[i] = std::isfinite(summed) && summed > 0.0 ? sum[i] / summed
                                                             : glm::dvec3(0.0, 1.0, 0.0);
            }
        }
        const auto toWorld = [&](const glm::dvec3& v) -> glm::vec3 {
            const glm::dvec3 w = glm::dvec3(world * glm::dvec4(v, 1.0));
            const glm::vec3 f(w);
            if (!std::isfinite(f.x) || !std::isfinite(f.y) || !std::isfinite(f.z)) {
                Fail(where + " instanced by " + NodeLabel(nodeIndex) +
                     ": a vertex lands outside the float range in world space " + Vec3Text(w));
            }
            return f;
        };
        const auto put = [](GltfVertex& vertex, const glm::vec3& at, const glm::dvec3& normal) {
            vertex.position[0] = at.x, vertex.position[1] = at.y, vertex.position[2] = at.z;
            vertex.normal[0] = static_cast<float>(normal.x);
            vertex.normal[1] = static_cast<float>(normal.y);
            vertex.normal[2] = static_cast<float>(normal.z);
        };

        GltfDraw draw;
        draw.firstIndex = static_cast<uint32_t>(out_.indices.size());
        draw.indexCount = static_cast<uint32_t>(triangles * 3);
        draw.dynamic = dynamic;
        draw.node = nodeIndex;
        draw.mesh = meshIndex;
        draw.primitive = primIndex;
        const std::string& nodeName = model_.nodes[static_cast<size_t>(nodeIndex)].name;
        draw.nodeName = nodeName.empty() ? "node " + Str(nodeIndex) : nodeName;
        if (prim.material >= 0 && static_cast<size_t>(prim.material) < model_.materials.size()) {
            const tinygltf::Material& material =
                model_.materials[static_cast<size_t>(prim.material)];
            const std::vector<double>& factor = material.pbrMetallicRoughness.baseColorFactor;
            if (factor.size() == 4) {
                for (size_t k = 0; k < 4; ++k) {
                    draw.baseColor[k] = static_cast<float>(std::clamp(factor[k], 0.0, 1.0));
                }
            }
            draw.doubleSided = material.doubleSided;
        }

        const size_t base = out_.vertices.size();
        out_.vertices.resize(base + newVertices);
        out_.indices.reserve(out_.indices.size() + triangles * 3);
        if (normals) {
            const glm::dmat3 normalMatrix = glm::inverseTranspose(linear);
            for (size_t i = 0; i < vertexCount; ++i) {
                const glm::dvec3 wn = normalMatrix * n[i];
                const double length = glm::length(wn);
                if (!std::isfinite(length) || !(length > 0.0)) {
                    Fail(where + " instanced by " + NodeLabel(nodeIndex) + ": vertex " +
                         Str(uint64_t{i}) + "'s normal does not survive the world transform");
                }
                put(out_.vertices[base + i], toWorld(p[i]), wn / length);
            }
            for (size_t t = 0; t < triangles; ++t) {
                for (int k = 0; k < 3; ++k) {
                    out_.indices.push_back(static_cast<uint32_t>(base + corner(t, k)));
                }
            }
        } else {
            for (size_t t = 0; t < triangles; ++t) {
                const glm::vec3 w[3] = {toWorld(p[corner(t, 0)]), toWorld(p[corner(t, 1)]),
                                        toWorld(p[corner(t, 2)])};
                const glm::dvec3 a(w[0]), b(w[1]), c(w[2]);
                glm::dvec3 flat = glm::cross(b - a, c - a);
                const double length = glm::length(flat);
                flat = std::isfinite(length) && length > 0.0 ? flat / length
                                                             : glm::dvec3(0.0, 1.0, 0.0);
                for (int k = 0; k < 3; ++k) {
                    const size_t v = base + 3 * t + static_cast<size_t>(k);
                    put(out_.vertices[v], w[k], flat);
                    out_.indices.push_back(static_cast<uint32_t>(v));
                }
            }
        }
        out_.draws.push_back(std::move(draw));
    }

    void ComputeBounds() {
        if (out_.vertices.empty()) return;
        glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
        for (const GltfVertex& v : out_.vertices) {
            const glm::dvec3 p(v.position[0], v.position[1], v.position[2]);
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        out_.boundsMin = lo;
        out_.boundsMax = hi;
    }
};

// tinygltf drops what it fails to parse in places instead of failing (a primitive, for one), so
// its model is checked to be the JSON's before indices from the JSON are used on it.
void CheckModelMatchesJson(const tinygltf::Model& model, const Json& root) {
    const auto count = [&](const char* name) -> size_t {
        const auto it = root.find(name);
        return it == root.end() ? 0 : it->size();
    };
    const std::pair<const char*, size_t> arrays[] = {
        {"accessors", model.accessors.size()}, {"bufferViews", model.bufferViews.size()},
        {"buffers", model.buffers.size()},     {"cameras", model.cameras.size()},
        {"materials", model.materials.size()}, {"meshes", model.meshes.size()},
        {"nodes", model.nodes.size()},         {"scenes", model.scenes.size()},
        {"images", model.images.size()}};
    for (const auto& [name, size] : arrays) {
        if (size != count(name)) {
            Fail("tinygltf read " + Str(uint64_t{size}) + " " + name + " of the file's " +
                 Str(uint64_t{count(name)}));
        }
    }
    for (size_t m = 0; m < model.meshes.size(); ++m) {
        const size_t expected = root.at("meshes").at(m).at("primitives").size();
        if (model.meshes[m].primitives.size() != expected) {
            Fail("tinygltf read " + Str(uint64_t{model.meshes[m].primitives.size()}) +
                 " primitives of mesh " + Str(uint64_t{m}) + "'s " + Str(uint64_t{expected}));
        }
    }
}

void ImageWarnings(const tinygltf::Model& model, const std::vector<std::string>& paths,
                   const std::string& prefix, std::vector<std::string>* warnings) {
    for (size_t i = 0; i < model.images.size(); ++i) {
        const tinygltf::Image& image = model.images[i];
        std::string what = "image " + Str(uint64_t{i});
        std::string missing;
        if (image.bufferView >= 0) {
            what += " (in bufferView " + Str(image.bufferView) + ")";
        } else if (!image.uri.empty() && image.uri.rfind("data:", 0) == 0) {
            what += " (a data URI)";
        } else if (!image.uri.empty()) {
            what += " (" + QuotedUri(image.uri) + ")";
            std::error_code ec;
            if (!std::filesystem::exists(paths.at(i), ec)) {
                missing = "; its file is missing";
            }
        }
        warnings->push_back(prefix + what + ": texture skipped, the renderer uses no textures" +
                            missing);
    }
}

GltfLoadResult Load(const std::string& path, GltfScene* scene, const GltfLoadOptions& options) {
    GltfLoadResult result;
    const std::string prefix = path + ": ";
    std::vector<std::string> notes;  // warnings without the prefix

    std::vector<unsigned char> bytes;
    std::string detail;
    switch (ReadWholeFile(path, &bytes, &detail)) {
        case ReadStatus::kOk:
            break;
        case ReadStatus::kMissing:
            Fail("no such file");
        case ReadStatus::kDirectory:
            Fail("is a directory, not a glTF file");
        case ReadStatus::kNotRegular:
            Fail("is not a regular file");
        case ReadStatus::kTooLarge:
            Fail("the file is too large (" + detail + " bytes; the loader reads at most " +
                 Str(uint64_t{kMaxFileBytes}) + ")");
        case ReadStatus::kUnreadable:
            Fail("the file cannot be read: " + detail);
    }
    if (bytes.empty()) Fail("the file is empty (0 bytes)");

    const bool glb = LooksLikeGlb(bytes);
    GlbLayout layout;
    if (glb) layout = ParseGlbContainer(bytes, &notes);
    const Json root = glb ? ParseJson(layout.json, layout.jsonSize, true)
                          : ParseJson(bytes.data(), bytes.size(), false);
    SchemaCheck(root).Run();
    const std::string baseDir = GetBaseDir(path);
    TinyGltfFiles files = CheckBuffers(root, baseDir, glb ? &layout : nullptr, options);
    const std::vector<std::string> imagePaths = ImagePaths(root, baseDir, options);
    CheckImageViews(root);

    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks(tinygltf::FsCallbacks{&FsFileExists, &FsExpandFilePath, &FsReadWholeFile,
                                                &FsWriteWholeFile, &files});
    loader.SetImageLoader(&SkipImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool ok =
        glb ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                          static_cast<unsigned int>(layout.length), baseDir)
            : loader.LoadASCIIFromString(&model, &err, &warn,
                                         reinterpret_cast<const char*>(bytes.data()),
                                         static_cast<unsigned int>(bytes.size()), baseDir);
    if (!ok)
        Fail("tinygltf: " +
             (err.empty() ? std::string("it failed without a message") : OneLine(err)));
    AddLines(err, "tinygltf: ", &notes);
    AddLines(warn, "tinygltf: ", &notes);
    CheckModelMatchesJson(model, root);

    for (const std::string& note : notes)
        result.warnings.push_back(prefix + note);
    ImageWarnings(model, imagePaths, prefix, &result.warnings);

    const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
    GltfScene built;
    SceneBuilder(model, &built, &result.warnings, prefix).Build(sceneIndex);
    *scene = std::move(built);
    result.ok = true;
    return result;
}

}  // namespace

GltfLoadResult LoadGltfScene(const std::string& path, GltfScene* scene,
                             const GltfLoadOptions& options) {
    GltfLoadResult result;
    try {
        if (scene == nullptr) Fail("no scene to load into (null pointer)");
        *scene = GltfScene{};
        return Load(path, scene, options);
    } catch (const GltfError& e) {
        result.message = path + ": " + e.what();
    } catch (const std::bad_alloc&) {
        result.message = path + ": out of memory while loading";
    } catch (const std::exception& e) {
        result.message = path + ": " + OneLine(e.what());
    } catch (...) {
        result.message = path + ": unexpected error while loading";
    }
    if (scene != nullptr) *scene = GltfScene{};
    result.ok = false;
    result.warnings.clear();
    return result;
}

}  // namespace hbao::mini
