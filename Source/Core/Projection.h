// Projection analysis: turns the application's projection matrix and conventions into what every
// pass needs, in the library's canonical view space: the application's view-space x and y (right
// and up for every usual view matrix) and z pointing forward, so the view depth is positive in
// front of the camera.
//
// The canonical space differs from the application's view space at most by the sign of z, so
// lengths and angles, and so the AO, are the same in both; what it buys is one convention for
// every backend and for the debug normal views, whatever the handedness, clip-depth range or
// texture row order of the application.
#pragma once

#include <hbao/Inputs.h>
#include <hbao/Status.h>

namespace hbao::core {

// The matrix as P[row][column] for column vectors, whatever its memory layout.
struct ColumnVectorMatrix {
    double p[4][4];
};
ColumnVectorMatrix ReadMatrix(const Matrix4& matrix);

struct ProjectionInfo {
    bool orthographic = false;
    bool reversedZ = false;
    double nearPlane = 0.0;  // view depth of the near plane
    double farPlane = 0.0;   // view depth of the far plane; +infinity for an infinite projection

    // Linearisation of a normalised hardware depth d' in [0,1] (after any viewport sub-range):
    // perspective: 1 / viewDepth = depthScale * d' + depthOffset;
    // orthographic: viewDepth = depthScale * d' + depthOffset.
    double depthScale = 0.0;
    double depthOffset = 0.0;

    // Position reconstruction from u, v in [0,1] across the viewport (u right, v down, pixel
    // centres at (x + 0.5) / width) and view depth z:
    // X = (u * uvToViewScale[0] + uvToViewOffset[0]) * k, Y = (v * uvToViewScale[1] +
    // uvToViewOffset[1]) * k, Z = z, with k = z for perspective and 1 for orthographic.
    double uvToViewScale[2] = {0.0, 0.0};
    double uvToViewOffset[2] = {0.0, 0.0};

    // |P11|: pixels per view-space unit at view depth 1 (perspective) or anywhere (orthographic)
    // are |P11| * viewportHeight / 2.
    double verticalScale = 0.0;

    // Canonical = diag(axisSign) * application view space: (1, 1, +-1).
    double axisSign[3] = {1.0, 1.0, 1.0};
};

// Checks the matrix and the conventions and fills info. Accepts perspective and orthographic
// projections, left- or right-handed, [0,1] or [-1,1] clip depth, standard or reversed, finite or
// infinite far plane, off-centre and jittered. Refuses (Status::InvalidProjectionMatrix, with the
// element or property at fault) anything else: non-finite elements, a bottom row that is neither
// (0,0,+-1,0) nor (0,0,0,1), rotation or skew in x/y, oblique near planes, a translated
// perspective frustum, depth that does not vary, a near plane behind the camera.
Result AnalyzeProjection(const Projection& projection, ProjectionInfo* info);

}  // namespace hbao::core
