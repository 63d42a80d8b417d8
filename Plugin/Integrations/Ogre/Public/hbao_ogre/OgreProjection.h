// How an OGRE camera and the target it renders into map to the library's Projection, for the
// depth OGRE's GL3Plus render system writes:
//
//   Projection::matrix          Frustum::getProjectionMatrixWithRSDepth(): OGRE's Matrix4 maps
//                               column vectors and keeps m[row][column], so MatrixLayout::RowMajor.
//                               It is the matrix without the render texture's flip (below).
//   Projection::clipDepthRange  MinusOneToOne (GL's default clip volume); ZeroToOne where the
//                               render system's reversed-Z buffer is on, which GL3Plus draws with
//                               glClipControl(GL_ZERO_TO_ONE) and the reversed matrix above.
//   Projection::ndcYAtFirstRow  PlusOne for a render texture: GL3Plus negates clip y when it
//                               renders into one (RenderTarget::requiresTextureFlipping), so the
//                               texture's row 0 holds the top of the image; MinusOne for a
//                               window, whose row 0 is its bottom row, as GL's always is.
//   Projection::depthDirection  Reversed with the reversed-Z buffer, else Standard (an
//                               orthographic matrix cannot tell by itself).
#pragma once

#include <hbao/Inputs.h>

namespace Ogre {
class Frustum;
}

namespace hbao::ogre {

Projection ProjectionOf(const Ogre::Frustum& camera, bool renderTargetFlipsY,
                        bool reversedDepthBuffer);

}  // namespace hbao::ogre
