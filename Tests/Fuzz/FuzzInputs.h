// Values for the fuzz targets that fill API structs: raw bits reach every float (NaN, infinities,
// denormals), but almost never a projection that passes the first checks, so most inputs are
// built from a few parameters the way applications build them and then disturbed.
#pragma once

#include <fuzzer/FuzzedDataProvider.h>
#include <hbao/Inputs.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace hbao::fuzz {

// A float that is often one a range check must get right: 0, +-1, the limits of float, a
// denormal, NaN, an infinity; else raw bits or a value of everyday size.
inline float AnyFloat(FuzzedDataProvider& in) {
    static constexpr float kEdges[] = {0.0f,
                                       -0.0f,
                                       1.0f,
                                       -1.0f,
                                       0.5f,
                                       2.0f,
                                       1e-6f,
                                       1e6f,
                                       1e10f,
                                       1e-30f,
                                       1e30f,
                                       FLT_MIN,
                                       FLT_MAX,
                                       -FLT_MAX,
                                       std::numeric_limits<float>::denorm_min(),
                                       std::numeric_limits<float>::infinity(),
                                       -std::numeric_limits<float>::infinity(),
                                       std::numeric_limits<float>::quiet_NaN()};
    switch (in.ConsumeIntegralInRange<int>(0, 3)) {
        case 0:
            return in.PickValueInArray(kEdges);
        case 1:
            return std::bit_cast<float>(in.ConsumeIntegral<uint32_t>());
        default:
            return in.ConsumeFloatingPointInRange<float>(-16.0f, 16.0f);
    }
}

// A float near `around` (a value the caller knows is valid), at its edges, or anything.
inline float FloatNear(FuzzedDataProvider& in, float around) {
    switch (in.ConsumeIntegralInRange<int>(0, 3)) {
        case 0:
            return around;
        case 1:
            return std::nextafter(around, in.ConsumeBool() ? FLT_MAX : -FLT_MAX);
        case 2:
            return around * in.ConsumeFloatingPointInRange<float>(0.0f, 4.0f);
        default:
            return AnyFloat(in);
    }
}

// An enum of `count` values: mostly one of them, sometimes any 32-bit value (the API takes
// integers from the application and must refuse one that names nothing).
template <typename Enum>
Enum AnyEnum(FuzzedDataProvider& in, uint32_t count) {
    static_assert(std::is_same_v<std::underlying_type_t<Enum>, uint32_t>);
    if (in.ConsumeIntegralInRange<int>(0, 7) == 0)
        return static_cast<Enum>(in.ConsumeIntegral<uint32_t>());
    return static_cast<Enum>(in.ConsumeIntegralInRange<uint32_t>(0, count - 1));
}

// A texture side: mostly everyday sizes, sometimes anything a uint32_t holds.
inline uint32_t AnySize(FuzzedDataProvider& in) {
    switch (in.ConsumeIntegralInRange<int>(0, 7)) {
        case 0:
            return in.ConsumeIntegral<uint32_t>();
        case 1:
            return 0;
        default:
            return in.ConsumeIntegralInRange<uint32_t>(1, 4096);
    }
}

// Stores P (row r, column c of the column-vector matrix) in the layout the matrix says.
inline void Store(Matrix4* matrix, int r, int c, float value) {
    matrix->m[matrix->layout == MatrixLayout::RowMajor ? 4 * r + c : 4 * c + r] = value;
}

// A projection as applications build them (perspective or orthographic, either handedness,
// reversed, infinite, off-centre), then with a few elements disturbed; or 16 arbitrary floats.
inline Projection AnyProjection(FuzzedDataProvider& in) {
    Projection p;
    p.matrix.layout = AnyEnum<MatrixLayout>(in, 2);
    p.clipDepthRange = AnyEnum<ClipDepthRange>(in, 2);
    p.ndcYAtFirstRow = AnyEnum<NdcYAtFirstRow>(in, 2);
    p.depthDirection = AnyEnum<DepthDirection>(in, 3);
    const int kind = in.ConsumeIntegralInRange<int>(0, 4);
    if (kind == 0) {
        for (float& v : p.matrix.m)
            v = AnyFloat(in);
        return p;
    }
    for (float& v : p.matrix.m)
        v = 0.0f;
    const bool orthographic = kind == 1;
    const bool reversed = in.ConsumeBool();
    const bool zeroToOne = p.clipDepthRange == ClipDepthRange::ZeroToOne;
    const double g = in.ConsumeBool() ? 1.0 : -1.0;  // right-handed views look down -z
    const double n = FloatNear(in, 0.1f), f = FloatNear(in, 100.0f);
    const double sx = FloatNear(in, 1.5f), sy = FloatNear(in, 2.0f);
    Store(&p.matrix, 0, 0, static_cast<float>(sx));
    Store(&p.matrix, 1, 1, static_cast<float>(sy));
    // Depth d = A + B / w (perspective) or A + B * z (orthographic), with d(near) and d(far) the
    // ends of the clip range, swapped when reversed.
    const double lo = zeroToOne ? 0.0 : -1.0;
    const double dNear = reversed ? 1.0 : lo, dFar = reversed ? lo : 1.0;
    if (orthographic) {
        const double b = (dFar - dNear) / (f - n);
        Store(&p.matrix, 2, 2, static_cast<float>(g * b));
        Store(&p.matrix, 2, 3, static_cast<float>(dNear - b * n));
        Store(&p.matrix, 3, 3, 1.0f);
        Store(&p.matrix, 0, 3, FloatNear(in, 0.0f));
        Store(&p.matrix, 1, 3, FloatNear(in, 0.0f));
    } else {
        const bool infinite = in.ConsumeBool();
        const double b = infinite ? (dNear - dFar) * n : (dNear - dFar) * n * f / (f - n);
        const double A = infinite ? dFar : dFar - b / f;
        // clip.z = g * A * z + B, clip.w = g * z: d = A + B / w.
        Store(&p.matrix, 2, 2, static_cast<float>(g * A));
        Store(&p.matrix, 2, 3, static_cast<float>(b));
        Store(&p.matrix, 3, 2, static_cast<float>(g));
        Store(&p.matrix, 0, 2, FloatNear(in, 0.0f));
        Store(&p.matrix, 1, 2, FloatNear(in, 0.0f));
    }
    for (int disturbed = in.ConsumeIntegralInRange<int>(0, 3); disturbed > 0; --disturbed)
        p.matrix.m[in.ConsumeIntegralInRange<int>(0, 15)] = AnyFloat(in);
    return p;
}

}  // namespace hbao::fuzz
