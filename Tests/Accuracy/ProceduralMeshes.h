// Procedural scenes as triangle meshes (GltfScene), so the renderer, HBAO+ and the ray tracer all
// see the same geometry: the time-against-error benchmark's two procedural scenes.
#pragma once

#include "GltfScene.h"

namespace hbao::accuracy {

// A floor and a wall meeting at a right angle, with spheres of several sizes resting on the
// floor at several distances from the wall: creases, contact shadows and curved occluders.
mini::GltfScene SpheresByAWall();
// A 9 x 9 field of boxes of pseudo-random heights on a floor, with narrow alleys between them:
// many parallel creases and deep, narrow gaps.
mini::GltfScene BoxField();

}  // namespace hbao::accuracy
