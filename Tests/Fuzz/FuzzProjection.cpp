// Projection analysis on any matrix and conventions: refused with InvalidEnumValue or
// InvalidProjectionMatrix and a detail, or accepted with the planes and the linearisation finite
// and consistent with each other.
#include <hbao/HBAO.h>

#include <cmath>
#include <cstring>

#include "Core/Projection.h"
#include "FuzzCheck.h"
#include "FuzzInputs.h"

namespace {

void CheckDetail(const hbao::Result& r) {
    FUZZ_CHECK(std::memchr(r.detail, '\0', sizeof(r.detail)) != nullptr, "detail not terminated");
    if (!r.Ok()) FUZZ_CHECK(r.detail[0] != '\0', "%s without a detail", hbao::StatusName(r.status));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    FuzzedDataProvider in(data, size);
    const hbao::Projection projection = hbao::fuzz::AnyProjection(in);

    hbao::ProjectionDepthRange range;
    const hbao::Result r = hbao::GetProjectionDepthRange(projection, &range);
    CheckDetail(r);
    hbao::core::ProjectionInfo info;
    const hbao::Result analysed = hbao::core::AnalyzeProjection(projection, &info);
    FUZZ_CHECK(analysed.status == r.status && std::strcmp(analysed.detail, r.detail) == 0,
               "GetProjectionDepthRange: %s (%s); AnalyzeProjection: %s (%s)",
               hbao::StatusName(r.status), r.detail, hbao::StatusName(analysed.status),
               analysed.detail);
    if (!r.Ok()) {
        FUZZ_CHECK(r.status == hbao::Status::InvalidEnumValue ||
                       r.status == hbao::Status::InvalidProjectionMatrix,
                   "refused with %s (%s)", hbao::StatusName(r.status), r.detail);
        return 0;
    }

    const auto finite = [](double v) { return std::isfinite(v); };
    FUZZ_CHECK(finite(info.depthScale) && info.depthScale != 0.0 && finite(info.depthOffset),
               "linearisation %g * d + %g", info.depthScale, info.depthOffset);
    for (int i = 0; i < 2; ++i) {
        FUZZ_CHECK(finite(info.uvToViewScale[i]) && info.uvToViewScale[i] != 0.0 &&
                       finite(info.uvToViewOffset[i]),
                   "uvToView[%d] = %g * uv + %g", i, info.uvToViewScale[i], info.uvToViewOffset[i]);
    }
    FUZZ_CHECK(finite(info.verticalScale) && info.verticalScale > 0.0, "verticalScale %g",
               info.verticalScale);
    FUZZ_CHECK(std::abs(info.axisSign[2]) == 1.0, "axisSign[2] = %g", info.axisSign[2]);
    FUZZ_CHECK(range.orthographic == info.orthographic && range.reversedZ == info.reversedZ &&
                   range.nearPlane == info.nearPlane && range.farPlane == info.farPlane,
               "GetProjectionDepthRange disagrees with AnalyzeProjection");
    if (info.orthographic) {
        FUZZ_CHECK(
            finite(range.nearPlane) && finite(range.farPlane) && range.nearPlane < range.farPlane,
            "orthographic near %g, far %g", range.nearPlane, range.farPlane);
    } else {
        FUZZ_CHECK(
            finite(range.nearPlane) && range.nearPlane > 0.0 && range.farPlane > range.nearPlane,
            "perspective near %g, far %g", range.nearPlane, range.farPlane);
    }
    // The stored depths 0 and 1 are the near and far planes, swapped when reversed.
    const double at0 = range.reversedZ ? range.farPlane : range.nearPlane;
    const double at1 = range.reversedZ ? range.nearPlane : range.farPlane;
    const auto same = [](double a, double b) {
        return a == b || std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
    };
    FUZZ_CHECK(same(range.viewDepthAtDepth0, at0) && same(range.viewDepthAtDepth1, at1),
               "depth 0 at %g, 1 at %g; near %g, far %g, reversed %d", range.viewDepthAtDepth0,
               range.viewDepthAtDepth1, range.nearPlane, range.farPlane, range.reversedZ);
    return 0;
}
