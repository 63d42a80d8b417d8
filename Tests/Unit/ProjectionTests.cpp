// Projection analysis for every convention the library accepts, and a refusal for each kind of
// matrix it does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/gtc/matrix_access.hpp>
#include <glm/matrix.hpp>
#include <ostream>
#include <string>

#include "Core/Projection.h"
#include "ProceduralScene.h"

namespace hbao {
namespace {

using scenes::Camera;
using scenes::Convention;

struct Projected {
    double u, v;       // viewport coordinates in [0,1], v down
    double stored;     // the depth buffer value in [0,1]
    double viewDepth;  // the distance along the view axis
    glm::dvec3 view;   // the application's view-space position
};

Projected Project(const Camera& camera, const glm::dvec3& world) {
    const glm::dvec4 view = camera.view * glm::dvec4(world, 1.0);
    const glm::dvec4 clip = camera.projection * view;
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    Projected p;
    p.u = 0.5 * (ndc.x + 1.0);
    p.v = camera.ndcYAtFirstRow == NdcYAtFirstRow::PlusOne ? 0.5 * (1.0 - ndc.y)
                                                           : 0.5 * (ndc.y + 1.0);
    p.stored = camera.clipDepthRange == ClipDepthRange::ZeroToOne ? ndc.z : 0.5 * ndc.z + 0.5;
    p.viewDepth = camera.orthographic ? std::abs(view.z) : clip.w;
    p.view = glm::dvec3(view);
    return p;
}

struct ConventionCase {
    const char* name;
    Convention convention;
    bool reversed;
    bool infinite;
};

// gtest prints parameters in test names; the name is what a reader wants.
void PrintTo(const ConventionCase& c, std::ostream* os) {
    *os << c.name;
}

class ProjectionConventions
    : public ::testing::TestWithParam<std::tuple<ConventionCase, MatrixLayout>> {};

TEST_P(ProjectionConventions, LinearisesAndReconstructsExactly) {
    const auto& [c, layout] = GetParam();
    const double nearPlane = 0.1, farPlane = 100.0;
    const Camera camera =
        scenes::LookAt(c.convention, {1, 2, -5}, {0, 0, 3}, 60.0, 16.0 / 9.0, nearPlane, farPlane);
    core::ProjectionInfo info;
    const Result r = core::AnalyzeProjection(scenes::ToProjection(camera, layout), &info);
    ASSERT_TRUE(r.Ok()) << r.detail;
    EXPECT_EQ(info.reversedZ, c.reversed);
    EXPECT_EQ(info.orthographic, c.convention == Convention::Orthographic);
    EXPECT_NEAR(info.nearPlane, nearPlane, 1e-6);
    if (c.infinite) {
        EXPECT_TRUE(std::isinf(info.farPlane));
    } else {
        EXPECT_NEAR(info.farPlane, farPlane, farPlane * 1e-4);
    }

    // Points across the frustum: the linearised stored depth gives the view depth, and the
    // reconstructed position is the application's view position up to the sign of each axis.
    const glm::dvec3 points[] = {{0, 0, 3}, {2, 1, 8}, {-3, -1, 20}, {0.5, 3, 1}, {-1, 0.2, 60}};
    for (const glm::dvec3& world : points) {
        const Projected p = Project(camera, world);
        const double linear = info.depthScale * p.stored + info.depthOffset;
        const double z = info.orthographic ? linear : 1.0 / linear;
        EXPECT_NEAR(z, p.viewDepth, 1e-4 * p.viewDepth) << c.name;
        const double k = info.orthographic ? 1.0 : z;
        const glm::dvec3 canonical((p.u * info.uvToViewScale[0] + info.uvToViewOffset[0]) * k,
                                   (p.v * info.uvToViewScale[1] + info.uvToViewOffset[1]) * k, z);
        for (int axis = 0; axis < 2; ++axis) {
            EXPECT_NEAR(canonical[axis], info.axisSign[axis] * p.view[axis], 1e-4 * p.viewDepth)
                << c.name << " axis " << axis;
        }
        EXPECT_NEAR(info.axisSign[2] * p.view.z, z, 1e-4 * p.viewDepth) << c.name;
    }
    // Only z may change sign: x and y are the application's own axes in every convention.
    EXPECT_EQ(info.axisSign[0], 1.0);
    EXPECT_EQ(info.axisSign[1], 1.0);
}

INSTANTIATE_TEST_SUITE_P(
    AllConventions, ProjectionConventions,
    ::testing::Combine(
        ::testing::Values(ConventionCase{"D3D", Convention::D3D, false, false},
                          ConventionCase{"GL", Convention::GL, false, false},
                          ConventionCase{"Vulkan", Convention::Vulkan, false, false},
                          ConventionCase{"ReversedZ", Convention::ReversedZ, true, false},
                          ConventionCase{"InfiniteFar", Convention::InfiniteFar, false, true},
                          ConventionCase{"ReversedInfinite", Convention::ReversedInfinite, true,
                                         true},
                          ConventionCase{"Orthographic", Convention::Orthographic, false, false}),
        ::testing::Values(MatrixLayout::ColumnMajor, MatrixLayout::RowMajor)),
    [](const auto& testInfo) {
        return std::string(std::get<0>(testInfo.param).name) +
               (std::get<1>(testInfo.param) == MatrixLayout::RowMajor ? "_RowMajor"
                                                                      : "_ColumnMajor");
    });

// Off-centre and TAA-jittered frusta: the original ignored these terms; positions must still be
// exact.
TEST(Projection, OffCentreAndJitteredFrustaReconstructExactly) {
    Camera camera = scenes::LookAt(Convention::D3D, {0, 1, -5}, {0, 0, 0}, 60, 1.5, 0.1, 50);
    const glm::dmat4 offCentre = glm::frustumLH_ZO(-0.03, 0.09, -0.05, 0.04, 0.1, 50.0);
    glm::dmat4 jittered = camera.projection;
    jittered[2][0] += 0.7 / 640.0;  // P02: half-pixel-scale jitter as TAA adds it
    jittered[2][1] -= 0.4 / 360.0;  // P12
    for (const glm::dmat4& projection : {offCentre, jittered}) {
        camera.projection = projection;
        core::ProjectionInfo info;
        ASSERT_TRUE(core::AnalyzeProjection(scenes::ToProjection(camera), &info).Ok());
        for (const glm::dvec3& world : {glm::dvec3(0.3, 0.2, 1.0), glm::dvec3(-1, 0.5, 4)}) {
            const Projected p = Project(camera, world);
            const double z = 1.0 / (info.depthScale * p.stored + info.depthOffset);
            const double x = (p.u * info.uvToViewScale[0] + info.uvToViewOffset[0]) * z;
            const double y = (p.v * info.uvToViewScale[1] + info.uvToViewOffset[1]) * z;
            EXPECT_NEAR(x, p.view.x, 1e-5);
            EXPECT_NEAR(y, p.view.y, 1e-5);
            EXPECT_NEAR(z, p.view.z, 1e-4);
        }
    }
}

TEST(Projection, ScaledMatrixIsTheSameProjection) {
    const Camera camera = scenes::LookAt(Convention::GL, {0, 1, -5}, {0, 0, 0}, 60, 1, 0.5, 40);
    Camera scaled = camera;
    scaled.projection = camera.projection * 3.0;
    core::ProjectionInfo a, b;
    ASSERT_TRUE(core::AnalyzeProjection(scenes::ToProjection(camera), &a).Ok());
    ASSERT_TRUE(core::AnalyzeProjection(scenes::ToProjection(scaled), &b).Ok());
    EXPECT_NEAR(a.nearPlane, b.nearPlane, 1e-6);
    EXPECT_NEAR(a.farPlane, b.farPlane, 1e-3);
    EXPECT_NEAR(a.depthScale, b.depthScale, 1e-6);
    EXPECT_NEAR(a.uvToViewOffset[1], b.uvToViewOffset[1], 1e-6);
}

TEST(Projection, DepthRangeQueryOfReverseInfinite) {
    const Camera camera =
        scenes::LookAt(Convention::ReversedInfinite, {0, 1, -5}, {0, 0, 0}, 60, 1, 0.25, 0);
    ProjectionDepthRange range;
    ASSERT_TRUE(GetProjectionDepthRange(scenes::ToProjection(camera), &range).Ok());
    EXPECT_TRUE(range.reversedZ);
    EXPECT_FALSE(range.orthographic);
    EXPECT_TRUE(std::isinf(range.viewDepthAtDepth0));
    EXPECT_NEAR(range.viewDepthAtDepth1, 0.25, 1e-6);
    EXPECT_NEAR(range.nearPlane, 0.25, 1e-6);
    EXPECT_TRUE(std::isinf(range.farPlane));
    EXPECT_EQ(GetProjectionDepthRange(scenes::ToProjection(camera), nullptr).status,
              Status::NullArgument);
}

TEST(Projection, OrthographicDepthRangeQuery) {
    Camera camera = scenes::LookAt(Convention::Orthographic, {0, 5, 0}, {0, 0, 0.01}, 0, 1, 1, 9);
    ProjectionDepthRange range;
    ASSERT_TRUE(GetProjectionDepthRange(scenes::ToProjection(camera), &range).Ok());
    EXPECT_TRUE(range.orthographic);
    EXPECT_NEAR(range.viewDepthAtDepth0, 1.0, 1e-6);
    EXPECT_NEAR(range.viewDepthAtDepth1, 9.0, 1e-5);
    // The same matrix declared reversed reads depth the other way round.
    camera.depthDirection = DepthDirection::Reversed;
    ASSERT_TRUE(GetProjectionDepthRange(scenes::ToProjection(camera), &range).Ok());
    EXPECT_TRUE(range.reversedZ);
}

// A world of any scale: the matrix's elements differ by many orders of magnitude, and every
// depth, the near and far planes and the reconstructed positions must still come out right.
struct WorldScale {
    const char* name;
    double nearPlane, farPlane;
};

// gtest prints parameters in test names; the name is what a reader wants.
void PrintTo(const WorldScale& w, std::ostream* os) {
    *os << w.name;
}

class ProjectionAtWorldScale
    : public ::testing::TestWithParam<std::tuple<ConventionCase, WorldScale, MatrixLayout>> {};

TEST_P(ProjectionAtWorldScale, IsAcceptedAndLinearisesExactly) {
    const auto& [c, world, layout] = GetParam();
    const double n = world.nearPlane, f = world.farPlane;
    // The camera looks down +z from the origin; the orthographic view is as wide as the depth
    // range is deep, so that x and y are on the world's scale too.
    const Camera camera =
        scenes::LookAt(c.convention, {0, 0, 0}, {0, 0, 1}, 60.0, 1.5, n, c.infinite ? 0.0 : f, f);
    core::ProjectionInfo info;
    const Result r = core::AnalyzeProjection(scenes::ToProjection(camera, layout), &info);
    ASSERT_TRUE(r.Ok()) << r.detail;
    EXPECT_EQ(info.reversedZ, c.reversed);
    EXPECT_NEAR(info.nearPlane, n, 1e-4 * n);
    if (c.infinite) {
        EXPECT_TRUE(std::isinf(info.farPlane));
    } else {
        EXPECT_NEAR(info.farPlane, f, 1e-4 * f);
    }
    for (const double t : {1.5, 10.0, 300.0, 900.0}) {
        const double depth = n * t;
        const glm::dvec3 point(0.2 * depth, -0.1 * depth, depth);
        const Projected p = Project(camera, point);
        const double linear = info.depthScale * p.stored + info.depthOffset;
        const double z = info.orthographic ? linear : 1.0 / linear;
        EXPECT_NEAR(z, p.viewDepth, 1e-3 * p.viewDepth) << c.name << " at depth " << depth;
        const double k = info.orthographic ? 1.0 : z;
        EXPECT_NEAR((p.u * info.uvToViewScale[0] + info.uvToViewOffset[0]) * k, p.view.x,
                    1e-3 * depth);
        EXPECT_NEAR((p.v * info.uvToViewScale[1] + info.uvToViewOffset[1]) * k, p.view.y,
                    1e-3 * depth);
    }
}

INSTANTIATE_TEST_SUITE_P(
    LargeAndSmallWorlds, ProjectionAtWorldScale,
    ::testing::Combine(
        ::testing::Values(ConventionCase{"D3D", Convention::D3D, false, false},
                          ConventionCase{"GL", Convention::GL, false, false},
                          ConventionCase{"Vulkan", Convention::Vulkan, false, false},
                          ConventionCase{"ReversedZ", Convention::ReversedZ, true, false},
                          ConventionCase{"InfiniteFar", Convention::InfiniteFar, false, true},
                          ConventionCase{"ReversedInfinite", Convention::ReversedInfinite, true,
                                         true},
                          ConventionCase{"Orthographic", Convention::Orthographic, false, false}),
        ::testing::Values(WorldScale{"Large", 1e6, 1e9}, WorldScale{"Small", 1e-6, 1e-3}),
        ::testing::Values(MatrixLayout::ColumnMajor, MatrixLayout::RowMajor)),
    [](const auto& testInfo) {
        return std::string(std::get<0>(testInfo.param).name) + "_" +
               std::get<1>(testInfo.param).name +
               (std::get<2>(testInfo.param) == MatrixLayout::RowMajor ? "_RowMajor"
                                                                      : "_ColumnMajor");
    });

// Elements more than 1e6 times the w term: a focal length of a 1e-6 rad field of view, and an
// off-centre term of a frustum far off the view axis.
TEST(Projection, ElementsFarLargerThanTheWTermAreAccepted) {
    const double fov = 1e-6;  // radians
    const glm::dmat4 matrices[] = {
        glm::perspectiveLH_ZO(fov, 1.0, 0.1, 100.0),
        glm::perspectiveLH_ZO(fov, 1.0, 1e6, 1e9),
        glm::frustumLH_ZO(2e6 - 1.0, 2e6 + 1.0, -1.0, 1.0, 1.0, 100.0),
    };
    for (const glm::dmat4& projection : matrices) {
        Camera camera = scenes::LookAt(Convention::D3D, {0, 0, 0}, {0, 0, 1}, 60, 1, 0.1, 50);
        camera.projection = projection;
        core::ProjectionInfo info;
        const Result r = core::AnalyzeProjection(scenes::ToProjection(camera), &info);
        ASSERT_TRUE(r.Ok()) << r.detail;
        // A point on the frustum's own axis, at three times the near plane.
        const double z = 3.0 * info.nearPlane;
        const glm::dvec4 clipCentre = glm::inverse(projection) * glm::dvec4(0.1, -0.2, 0.5, 1.0);
        const glm::dvec3 onAxis =
            glm::dvec3(clipCentre) / clipCentre.w * (z / (clipCentre.z / clipCentre.w));
        const Projected p = Project(camera, onAxis);
        const double depth = 1.0 / (info.depthScale * p.stored + info.depthOffset);
        EXPECT_NEAR(depth, z, 1e-4 * z);
        const double x = (p.u * info.uvToViewScale[0] + info.uvToViewOffset[0]) * depth;
        const double y = (p.v * info.uvToViewScale[1] + info.uvToViewOffset[1]) * depth;
        EXPECT_NEAR(x, onAxis.x, 1e-4 * std::max(std::abs(onAxis.x), z * fov));
        EXPECT_NEAR(y, onAxis.y, 1e-4 * std::max(std::abs(onAxis.y), z * fov));
    }
}

// A refusal prints the elements as they are, so that it never reads as the shape it asks for.
TEST(Projection, RefusalPrintsTheElementsExactly) {
    Camera camera = scenes::LookAt(Convention::D3D, {0, 0, 0}, {0, 0, 1}, 60, 1, 0.1, 50);
    camera.projection[3][3] = 1e-5;  // P33 beside P32 = 1: neither shape
    core::ProjectionInfo info;
    const Result r = core::AnalyzeProjection(scenes::ToProjection(camera), &info);
    EXPECT_EQ(r.status, Status::InvalidProjectionMatrix);
    EXPECT_NE(std::string(r.detail).find("(0, 0, 1, 9.99999975e-06)"), std::string::npos)
        << r.detail;
}

struct BadMatrixCase {
    const char* name;
    void (*mutate)(glm::dmat4& m, Projection& p);
    Status status;
    const char* detail;
};

// gtest prints parameters in test names; the name is what a reader wants.
void PrintTo(const BadMatrixCase& c, std::ostream* os) {
    *os << c.name;
}

class BadProjection : public ::testing::TestWithParam<BadMatrixCase> {};

TEST_P(BadProjection, IsRefusedWithItsReason) {
    const BadMatrixCase& c = GetParam();
    Camera camera = scenes::LookAt(Convention::D3D, {0, 1, -5}, {0, 0, 0}, 60, 1, 0.1, 50);
    glm::dmat4 m = camera.projection;
    Projection p = scenes::ToProjection(camera);
    c.mutate(m, p);
    if (m != camera.projection) p.matrix = scenes::ToMatrix4(m);  // the case changed the matrix
    core::ProjectionInfo info;
    const Result r = core::AnalyzeProjection(p, &info);
    EXPECT_EQ(r.status, c.status) << r.detail;
    EXPECT_NE(std::string(r.detail).find(c.detail), std::string::npos) << r.detail;
}

INSTANTIATE_TEST_SUITE_P(
    EveryReason, BadProjection,
    ::testing::Values(
        BadMatrixCase{"NaN", [](glm::dmat4&, Projection& p) { p.matrix.m[0] = std::nanf(""); },
                      Status::InvalidProjectionMatrix, "m[0] is not finite"},
        BadMatrixCase{"Zero", [](glm::dmat4& m, Projection&) { m = glm::dmat4(0.0); },
                      Status::InvalidProjectionMatrix, "is zero"},
        BadMatrixCase{"BottomRowNeither", [](glm::dmat4& m, Projection&) { m[3][3] = 1.0; },
                      Status::InvalidProjectionMatrix, "row 3"},
        BadMatrixCase{"BottomRowX", [](glm::dmat4& m, Projection&) { m[0][3] = 0.5; },
                      Status::InvalidProjectionMatrix, "row 3"},
        BadMatrixCase{"Skew", [](glm::dmat4& m, Projection&) { m[1][0] = 0.3; },
                      Status::InvalidProjectionMatrix, "P01"},
        BadMatrixCase{"Oblique", [](glm::dmat4& m, Projection&) { m[0][2] = 0.2; },
                      Status::InvalidProjectionMatrix, "oblique"},
        BadMatrixCase{"Translated", [](glm::dmat4& m, Projection&) { m[3][0] = 0.2; },
                      Status::InvalidProjectionMatrix, "translated"},
        BadMatrixCase{"SingularX", [](glm::dmat4& m, Projection&) { m[0][0] = 0.0; },
                      Status::InvalidProjectionMatrix, "singular"},
        BadMatrixCase{"FlatDepth", [](glm::dmat4& m, Projection&) { m[3][2] = 0.0; },
                      Status::InvalidProjectionMatrix, "depth does not vary"},
        BadMatrixCase{
            "NearBehindCamera",
            [](glm::dmat4& m, Projection&) { m[2][2] = -0.5; },  // NDC z < 0 for all z > 0
            Status::InvalidProjectionMatrix, "not in front of the camera"},
        // P22 so far beyond the w term that 1/w at stored depth 0 and at 1 round to one double.
        BadMatrixCase{"NearPlaneMeetsFarPlane", [](glm::dmat4& m, Projection&) { m[2][2] = 1e17; },
                      Status::InvalidProjectionMatrix, "is not nearer than its far plane"},
        BadMatrixCase{
            "DirectionContradicts",
            [](glm::dmat4&, Projection& p) { p.depthDirection = DepthDirection::Reversed; },
            Status::InvalidProjectionMatrix, "depthDirection is Reversed"},
        BadMatrixCase{"OrthographicWithoutDirection",
                      [](glm::dmat4& m, Projection&) {
                          m = glm::orthoLH_ZO(-1.0, 1.0, -1.0, 1.0, 0.1, 10.0);
                      },
                      Status::InvalidProjectionMatrix, "cannot tell"},
        BadMatrixCase{"ObliqueOrthographic",
                      [](glm::dmat4& m, Projection& p) {
                          m = glm::orthoLH_ZO(-1.0, 1.0, -1.0, 1.0, 0.1, 10.0);
                          m[2][0] = 0.3;
                          p.depthDirection = DepthDirection::Standard;
                      },
                      Status::InvalidProjectionMatrix, "oblique orthographic"},
        BadMatrixCase{
            "BadLayout",
            [](glm::dmat4&, Projection& p) { p.matrix.layout = static_cast<MatrixLayout>(7); },
            Status::InvalidEnumValue, "layout"},
        BadMatrixCase{
            "BadClipRange",
            [](glm::dmat4&, Projection& p) { p.clipDepthRange = static_cast<ClipDepthRange>(9); },
            Status::InvalidEnumValue, "clipDepthRange"},
        BadMatrixCase{
            "BadNdcY",
            [](glm::dmat4&, Projection& p) { p.ndcYAtFirstRow = static_cast<NdcYAtFirstRow>(9); },
            Status::InvalidEnumValue, "ndcYAtFirstRow"},
        BadMatrixCase{
            "BadDirection",
            [](glm::dmat4&, Projection& p) { p.depthDirection = static_cast<DepthDirection>(9); },
            Status::InvalidEnumValue, "depthDirection"}),
    [](const auto& testInfo) { return std::string(testInfo.param.name); });

}  // namespace
}  // namespace hbao
