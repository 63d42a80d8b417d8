// A glTF 2.0 scene (.gltf or .glb, read with tinygltf) flattened for the mini-engine's renderer:
// every triangle of the default scene in world space, one draw per primitive instance, and the
// file's cameras with their world transforms. Loading checks everything the renderer relies on
// (accessor bounds, index range, finite values, an acyclic node graph) and refuses a file it
// cannot read or repair with a message naming the file and the element, so a broken scene never
// reaches the GPU.
//
// What the loader does beyond the fields below:
// - Only triangles are kept: TRIANGLES as they are, TRIANGLE_STRIP and TRIANGLE_FAN converted to
//   lists (the glTF spec's vertex order); POINTS and LINE* primitives are skipped with a warning.
// - Every triangle is counter-clockwise seen from its front in world space: where a node's world
//   transform mirrors (negative determinant) the loader reverses the winding, as the spec says.
// - Where a primitive has no NORMAL, every triangle gets its own three vertices with the flat
//   normal of the world-space triangle (+Y for a degenerate triangle, which is kept).
// - Repairs, each listed as a warning naming the accessor and the counts (once per accessor): a
//   zero-length or non-finite normal is rebuilt from the faces around its vertex, weighted by
//   their areas, in the file's space (+Y where no face around it has any area); a normal not of
//   unit length is renormalised; a primitive with a non-finite position is left out. A scene is
//   refused for such data only when nothing renderable is left; a file with no geometry at all
//   still loads, empty.
// - Required extensions the loader does not implement (KHR_draco_mesh_compression,
//   KHR_mesh_quantization, EXT_meshopt_compression, ...) are refused; material and texture
//   extensions are ignored. Textures are never loaded (a warning per image).
// - A scene is limited to 2^26 vertices and 3 * 2^26 indices, so instancing cannot run the
//   process out of memory; a larger scene is refused with a message.
// - Buffer and image uris are RFC 3986 URI-references, as glTF 2.0 says: a relative path is
//   percent-decoded (only %XX; '+' is a plus sign) and read from the glTF file's folder alone,
//   never the current directory. A uri that would read another file than it names is refused: a
//   NUL character (raw or %00), a malformed % sequence, a query or a fragment, a scheme other
//   than data: and file:, a host. So is one that leaves the folder (../, an absolute path, a
//   file: URI, a symbolic link pointing out of it) unless GltfLoadOptions allows it.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace hbao::mini {

struct GltfVertex {
    float position[3];  // world space, metres as the file gives them
    float normal[3];    // world space, unit length (flat normals computed where the file has none)
};

// One primitive instance: indices [firstIndex, firstIndex + indexCount) of GltfScene::indices,
// which index GltfScene::vertices directly (no vertex offset).
struct GltfDraw {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    float baseColor[4] = {1.0f, 1.0f, 1.0f, 1.0f};  // the material's baseColorFactor
    // The node or one of its ancestors has "extras": {"hbao": {"dynamic": true}}: left out of
    // the second depth layer, which holds the static geometry only.
    bool dynamic = false;
    std::string nodeName;  // the node's name, or "node N" where it has none
    // Where it comes from: glTF node, mesh and primitive indices, and the material's doubleSided
    // (false where the primitive has no material).
    int node = -1, mesh = -1, primitive = -1;
    bool doubleSided = false;
};

// A camera of the file, instanced by a node of the scene (GltfScene::cameras lists them in the
// depth-first order of the scene's nodes). glTF cameras look down their -Z axis with +Y up.
struct GltfCamera {
    std::string name;  // the camera's name, else its node's name, else "camera N"
    // The node's world transform with scale and shear removed: its Z axis is the node's (so the
    // camera looks down the node's -Z), its Y axis the node's made orthogonal to Z, X = Y x Z
    // (right-handed even where the node mirrors); the translation is the node's.
    glm::dmat4 cameraToWorld{1.0};
    bool orthographic = false;
    double yfov = 0.0;         // perspective: vertical field of view, radians
    double aspectRatio = 0.0;  // perspective: 0 when the file leaves it to the viewport
    double znear = 0.0;
    double zfar = 0.0;              // perspective: 0 means infinite
    double xmag = 0.0, ymag = 0.0;  // orthographic half extents
    int node = -1, camera = -1;     // glTF node and camera indices
};

struct GltfScene {
    std::vector<GltfVertex> vertices;
    std::vector<uint32_t> indices;
    std::vector<GltfDraw> draws;
    std::vector<GltfCamera> cameras;
    glm::dvec3 boundsMin{0.0}, boundsMax{0.0};  // of every vertex; both 0 when empty
    size_t TriangleCount() const { return indices.size() / 3; }
    bool Empty() const { return indices.empty(); }
};

struct GltfLoadResult {
    bool ok = false;
    // On failure: "PATH: what is wrong, where" (e.g. "...: accessor 2 (indices of mesh 0
    // primitive 0): index 25 is out of range, the primitive has 24 vertices").
    std::string message;
    // Things skipped that do not stop rendering (points and lines primitives, textures), each
    // "PATH: ...".
    std::vector<std::string> warnings;
};

struct GltfLoadOptions {
    // Lets buffer and image uris name files outside the glTF file's folder. Off, a scene from
    // elsewhere cannot make the loader read (or, through its warnings, probe) arbitrary files.
    bool allowFilesOutsideSceneFolder = false;
};

// Loads the file at path (.gltf or .glb, told apart by the GLB magic "glTF", not the extension)
// into *scene, which is left empty on failure. Never throws.
GltfLoadResult LoadGltfScene(const std::string& path, GltfScene* scene,
                             const GltfLoadOptions& options = {});

}  // namespace hbao::mini
