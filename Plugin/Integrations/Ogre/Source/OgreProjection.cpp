#include <OgreFrustum.h>
#include <hbao_ogre/OgreProjection.h>

namespace hbao::ogre {

Projection ProjectionOf(const Ogre::Frustum& camera, bool renderTargetFlipsY,
                        bool reversedDepthBuffer) {
    Projection projection;
    const Ogre::Matrix4& m = camera.getProjectionMatrixWithRSDepth();
    for (int row = 0; row < 4; ++row) {
        for (int column = 0; column < 4; ++column) {
            projection.matrix.m[4 * row + column] = static_cast<float>(m[row][column]);
        }
    }
    projection.matrix.layout = MatrixLayout::RowMajor;
    projection.clipDepthRange =
        reversedDepthBuffer ? ClipDepthRange::ZeroToOne : ClipDepthRange::MinusOneToOne;
    projection.ndcYAtFirstRow =
        renderTargetFlipsY ? NdcYAtFirstRow::PlusOne : NdcYAtFirstRow::MinusOne;
    // The reversed buffer is the only way OGRE reverses depth, so the direction is known; an
    // orthographic matrix could not tell it by itself.
    projection.depthDirection =
        reversedDepthBuffer ? DepthDirection::Reversed : DepthDirection::Standard;
    return projection;
}

}  // namespace hbao::ogre
