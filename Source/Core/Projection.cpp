#include "Core/Projection.h"

#include <hbao/HBAO.h>

#include <cmath>
#include <limits>

#include "Core/ResultBuilder.h"

namespace hbao::core {
namespace {

// Negligible beside scale, the largest of the terms the value is added to. Each test takes its
// own scale: a single one for the whole matrix would make a legitimate element (a w term of 1
// beside a focal length of 1e7, a near plane of 1e-6 beside a depth scale of 1) negligible.
bool IsZero(double value, double scale) {
    return std::abs(value) <= 1e-6 * scale;
}

double RowScale(const ColumnVectorMatrix& P, int row) {
    double scale = 0.0;
    for (double v : P.p[row])
        scale = std::max(scale, std::abs(v));
    return scale;
}

// The shaders take 1 / P00 and 1 / P11 in single precision.
bool IsSingular(double value) {
    return value == 0.0 || !std::isfinite(static_cast<float>(2.0 / value));
}

const char* DirectionName(DepthDirection direction) {
    return direction == DepthDirection::Reversed ? "Reversed" : "Standard";
}

}  // namespace

ColumnVectorMatrix ReadMatrix(const Matrix4& matrix) {
    ColumnVectorMatrix result{};
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
            const int index = matrix.layout == MatrixLayout::RowMajor ? 4 * r + c : 4 * c + r;
            result.p[r][c] = matrix.m[index];
        }
    }
    return result;
}

Result AnalyzeProjection(const Projection& projection, ProjectionInfo* info) {
    const Matrix4& matrix = projection.matrix;
    if (matrix.layout != MatrixLayout::RowMajor && matrix.layout != MatrixLayout::ColumnMajor) {
        return Fail(Status::InvalidEnumValue, "projection.matrix.layout = %u",
                    static_cast<unsigned>(matrix.layout));
    }
    if (projection.clipDepthRange != ClipDepthRange::ZeroToOne &&
        projection.clipDepthRange != ClipDepthRange::MinusOneToOne) {
        return Fail(Status::InvalidEnumValue, "projection.clipDepthRange = %u",
                    static_cast<unsigned>(projection.clipDepthRange));
    }
    if (projection.ndcYAtFirstRow != NdcYAtFirstRow::PlusOne &&
        projection.ndcYAtFirstRow != NdcYAtFirstRow::MinusOne) {
        return Fail(Status::InvalidEnumValue, "projection.ndcYAtFirstRow = %u",
                    static_cast<unsigned>(projection.ndcYAtFirstRow));
    }
    if (projection.depthDirection != DepthDirection::Auto &&
        projection.depthDirection != DepthDirection::Standard &&
        projection.depthDirection != DepthDirection::Reversed) {
        return Fail(Status::InvalidEnumValue, "projection.depthDirection = %u",
                    static_cast<unsigned>(projection.depthDirection));
    }
    for (int i = 0; i < 16; ++i) {
        if (!std::isfinite(matrix.m[i])) {
            return Fail(Status::InvalidProjectionMatrix, "projection.matrix.m[%d] is not finite",
                        i);
        }
    }

    ColumnVectorMatrix P = ReadMatrix(matrix);
    if (RowScale(P, 0) == 0.0 && RowScale(P, 1) == 0.0 && RowScale(P, 2) == 0.0 &&
        RowScale(P, 3) == 0.0) {
        return Fail(Status::InvalidProjectionMatrix, "projection.matrix is zero");
    }

    // Row 3 gives w alone, so only its own elements tell which of them is the w term.
    const double row3 = RowScale(P, 3);
    const bool perspective = !IsZero(P.p[3][2], row3) && IsZero(P.p[3][3], row3);
    const bool orthographic = IsZero(P.p[3][2], row3) && !IsZero(P.p[3][3], row3);
    if (row3 == 0.0 || !IsZero(P.p[3][0], row3) || !IsZero(P.p[3][1], row3) ||
        (!perspective && !orthographic)) {
        return Fail(Status::InvalidProjectionMatrix,
                    "projection row 3 is (%.9g, %.9g, %.9g, %.9g); it must be (0, 0, +-1, 0) for a "
                    "perspective or (0, 0, 0, 1) for an orthographic projection, up to a factor",
                    P.p[3][0], P.p[3][1], P.p[3][2], P.p[3][3]);
    }
    // A matrix times a positive factor is the same projection: scale w to +-1 (perspective) or to
    // 1 (orthographic, where the sign of w cancels in the divide as well).
    const double wScale = perspective ? std::abs(P.p[3][2]) : P.p[3][3];
    for (auto& row : P.p)
        for (double& v : row)
            v /= wScale;
    const double row0 = RowScale(P, 0), row1 = RowScale(P, 1), row2 = RowScale(P, 2);

    const double a = P.p[0][0], b = P.p[1][1], e = P.p[2][2], f = P.p[2][3];
    if (IsSingular(a) || IsSingular(b)) {
        return Fail(Status::InvalidProjectionMatrix, "projection P00 = %.9g, P11 = %.9g: singular",
                    a, b);
    }
    // Skew mixes y into x (and x into y): negligible only beside the scale it is mixed into.
    if (!IsZero(P.p[0][1], std::abs(a)) || !IsZero(P.p[1][0], std::abs(b))) {
        return Fail(Status::InvalidProjectionMatrix,
                    "projection P01 = %.9g, P10 = %.9g: rotated or skewed x/y is not supported",
                    P.p[0][1], P.p[1][0]);
    }
    if (!IsZero(P.p[2][0], row2) || !IsZero(P.p[2][1], row2)) {
        return Fail(Status::InvalidProjectionMatrix,
                    "projection P20 = %.9g, P21 = %.9g: oblique near planes are not supported",
                    P.p[2][0], P.p[2][1]);
    }

    const double zNdcScale = projection.clipDepthRange == ClipDepthRange::ZeroToOne ? 1.0 : 2.0;
    const double zNdcOffset = projection.clipDepthRange == ClipDepthRange::ZeroToOne ? 0.0 : -1.0;
    const double rowSign = projection.ndcYAtFirstRow == NdcYAtFirstRow::PlusOne ? 1.0 : -1.0;
    ProjectionInfo out;
    out.orthographic = orthographic;
    double offsetX, offsetY;  // NDC x/y of the view axis

    if (perspective) {
        const double g = P.p[3][2];  // +-1: view depth w = g * z
        if (!IsZero(P.p[0][3], row0) || !IsZero(P.p[1][3], row1)) {
            return Fail(
                Status::InvalidProjectionMatrix,
                "projection P03 = %.9g, P13 = %.9g: a translated perspective frustum is not "
                "supported (bake the translation into the view matrix)",
                P.p[0][3], P.p[1][3]);
        }
        // Any P23 other than 0 makes the depth vary with 1/w; its size beside P22 only places
        // the near plane, which may be at any scale.
        if (f == 0.0) {
            return Fail(Status::InvalidProjectionMatrix,
                        "projection P23 = %.9g: depth does not vary with distance", f);
        }
        // NDC z = e / g + f / w, so 1/w is linear in the stored depth.
        out.reversedZ = f > 0.0;
        out.depthScale = zNdcScale / f;
        out.depthOffset = (zNdcOffset - e / g) / f;
        const double invAt0 = out.depthOffset;
        const double invAt1 = out.depthOffset + out.depthScale;
        const double invNear = out.reversedZ ? invAt1 : invAt0;
        const double invFar = out.reversedZ ? invAt0 : invAt1;
        if (!(invNear > 0.0) || !std::isfinite(1.0 / invNear)) {
            return Fail(Status::InvalidProjectionMatrix,
                        "projection near plane at view depth %.9g is not in front of the camera",
                        1.0 / invNear);
        }
        out.nearPlane = 1.0 / invNear;
        // At or beyond infinity (as some infinite matrices built with an epsilon are): infinite.
        out.farPlane = invFar > 0.0 ? 1.0 / invFar : std::numeric_limits<double>::infinity();
        offsetX = P.p[0][2] / g;
        offsetY = P.p[1][2] / g;
        out.axisSign[2] = g;
    } else {
        if (!IsZero(P.p[0][2], row0) || !IsZero(P.p[1][2], row1)) {
            return Fail(
                Status::InvalidProjectionMatrix,
                "projection P02 = %.9g, P12 = %.9g: an oblique orthographic projection is not "
                "supported",
                P.p[0][2], P.p[1][2]);
        }
        // Any P22 other than 0 makes the depth vary with z; its size beside P23 only places
        // the depth range, which may be at any scale.
        if (e == 0.0) {
            return Fail(Status::InvalidProjectionMatrix,
                        "projection P22 = %.9g: depth does not vary with distance", e);
        }
        if (projection.depthDirection == DepthDirection::Auto) {
            return Fail(Status::InvalidProjectionMatrix,
                        "projection.depthDirection is Auto, but an orthographic matrix cannot "
                        "tell standard from reversed depth: set Standard or Reversed");
        }
        out.reversedZ = projection.depthDirection == DepthDirection::Reversed;
        // NDC z = e * z + f; the view depth grows towards the far plane.
        const double forward = (e > 0.0) != out.reversedZ ? 1.0 : -1.0;
        out.depthScale = forward * zNdcScale / e;
        out.depthOffset = forward * (zNdcOffset - f) / e;
        const double at0 = out.depthOffset;
        const double at1 = out.depthOffset + out.depthScale;
        out.nearPlane = out.reversedZ ? at1 : at0;
        out.farPlane = out.reversedZ ? at0 : at1;
        offsetX = P.p[0][3];
        offsetY = P.p[1][3];
        out.axisSign[2] = forward;
    }

    // Elements of very different sizes (a w term of 1e-22 beside depth terms near 1) can round the
    // near and far planes to one view depth, even in double precision: the stored depth would then
    // not vary with distance.
    if (!(out.farPlane > out.nearPlane)) {
        return Fail(Status::InvalidProjectionMatrix,
                    "projection near plane (view depth %.9g) is not nearer than its far plane "
                    "(%.9g): depth does not vary with distance",
                    out.nearPlane, out.farPlane);
    }

    if (perspective && projection.depthDirection != DepthDirection::Auto) {
        const bool saysReversed = projection.depthDirection == DepthDirection::Reversed;
        if (saysReversed != out.reversedZ) {
            return Fail(Status::InvalidProjectionMatrix,
                        "projection.depthDirection is %s, but the matrix maps the far plane to "
                        "depth %d",
                        DirectionName(projection.depthDirection), out.reversedZ ? 0 : 1);
        }
    }

    // The application's own x and y (right and up in every usual view matrix), so that normals
    // and debug views mean the same on every RHI: X = (ndcX - offsetX) / a * k with ndcX = 2u - 1,
    // Y = (ndcY - offsetY) / b * k with ndcY = rowSign * (1 - 2v).
    out.uvToViewScale[0] = 2.0 / a;
    out.uvToViewOffset[0] = (-1.0 - offsetX) / a;
    out.uvToViewScale[1] = -2.0 * rowSign / b;
    out.uvToViewOffset[1] = (rowSign - offsetY) / b;
    out.verticalScale = std::abs(b);

    *info = out;
    return Success();
}

}  // namespace hbao::core

namespace hbao {

Result GetProjectionDepthRange(const Projection& projection, ProjectionDepthRange* range) {
    if (range == nullptr) return core::Fail(Status::NullArgument, "range is null");
    core::ProjectionInfo info;
    Result result = core::AnalyzeProjection(projection, &info);
    if (!result) return result;
    auto depthAt = [&info](double d) {
        const double linear = info.depthScale * d + info.depthOffset;
        if (info.orthographic) return linear;
        return linear > 0.0 ? 1.0 / linear : std::numeric_limits<double>::infinity();
    };
    range->nearPlane = info.nearPlane;
    range->farPlane = info.farPlane;
    range->viewDepthAtDepth0 = depthAt(0.0);
    range->viewDepthAtDepth1 = depthAt(1.0);
    range->reversedZ = info.reversedZ;
    range->orthographic = info.orthographic;
    return core::Success();
}

}  // namespace hbao
