// The command line's own camera (--eye, --target, --up, --fovy): the view it gives, the clip
// planes around the scene, and every bad combination refused naming the option.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "CommandLine.h"

namespace hbao::mini {
namespace {

GltfScene Courtyard() {
    GltfScene scene;
    std::string error;
    EXPECT_TRUE(LoadScene(BundledScenePath(), &scene, &error)) << error;
    return scene;
}

glm::dvec3 InView(const ViewCamera& c, const glm::dvec3& world) {
    return glm::dvec3(c.view * glm::dvec4(world, 1.0));
}

TEST(CommandLineCamera, LooksFromTheEyeAtTheTargetWithItsUpAndFieldOfView) {
    const GltfScene scene = Courtyard();
    MainOptions o;
    o.eye = "1,3,-8";
    o.target = "1,1,4";
    o.up = "0,0,1";  // not +Y: the view's +Y leans towards +Z
    o.fovy = "45";
    ViewCamera c;
    std::string error;
    ASSERT_TRUE(ChooseCommandLineCamera(scene, o, 16.0 / 9.0, &c, &error)) << error;
    EXPECT_EQ(c.name, "command line");
    EXPECT_EQ(c.source, "--eye 1,3,-8 --target 1,1,4 --up 0,0,1 --fovy 45");
    EXPECT_LT(glm::length(InView(c, {1, 3, -8})), 1e-9) << "the eye is the view's origin";
    const glm::dvec3 target = InView(c, {1, 1, 4});
    EXPECT_LT(std::abs(target.x) + std::abs(target.y), 1e-9) << "the target is straight ahead";
    EXPECT_LT(target.z, 0.0) << "down -Z";
    EXPECT_GT(InView(c, glm::dvec3(1, 3, -8) + glm::dvec3(0, 0, 1)).y, 0.0) << "+Z is up";
    EXPECT_NEAR(std::abs(c.projection[1][1]), 1.0 / std::tan(glm::radians(45.0) / 2.0), 1e-9);
    EXPECT_NEAR(c.projection[0][0], std::abs(c.projection[1][1]) / (16.0 / 9.0), 1e-9);
    // The whole scene between the clip planes: every corner of its bounds maps to a depth in
    // [0, 1] wherever it is in front of the eye.
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p((corner & 1) ? scene.boundsMax.x : scene.boundsMin.x,
                           (corner & 2) ? scene.boundsMax.y : scene.boundsMin.y,
                           (corner & 4) ? scene.boundsMax.z : scene.boundsMin.z);
        const glm::dvec4 clip = c.projection * glm::dvec4(InView(c, p), 1.0);
        if (clip.w <= 0.0) continue;
        EXPECT_GE(clip.z / clip.w, 0.0) << "corner " << corner << " beyond the far plane";
        EXPECT_LE(clip.z / clip.w, 1.0) << "corner " << corner << " before the near plane";
    }
}

// The scene's vertices in normalised device coordinates of a camera.
std::vector<glm::dvec3> VerticesInNdc(const GltfScene& scene, const ViewCamera& c) {
    std::vector<glm::dvec3> out;
    for (const GltfVertex& v : scene.vertices) {
        const glm::dvec3 p(v.position[0], v.position[1], v.position[2]);
        const glm::dvec4 clip = c.projection * glm::dvec4(InView(c, p), 1.0);
        out.emplace_back(glm::dvec3(clip) / clip.w);
    }
    return out;
}

// The automatic camera frames the scene: every vertex inside 90 % of the frame and one on that
// edge, from the front (+Z for glTF's Y up), upright for the up axis it is given.
TEST(AutoCamera, FillsNinetyPercentOfTheFrameFromTheFrontUpright) {
    const GltfScene scene = Courtyard();
    for (const glm::dvec3& up : {glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)}) {
        for (double aspect : {16.0 / 9.0, 0.5}) {
            const ViewCamera c = AutoCamera(scene, aspect, up);
            double widest = 0.0;
            for (const glm::dvec3& ndc : VerticesInNdc(scene, c)) {
                EXPECT_LE(std::abs(ndc.x), 0.9 + 1e-9);
                EXPECT_LE(std::abs(ndc.y), 0.9 + 1e-9);
                EXPECT_GE(ndc.z, 0.0);
                EXPECT_LE(ndc.z, 1.0);
                widest = std::max({widest, std::abs(ndc.x), std::abs(ndc.y)});
            }
            EXPECT_NEAR(widest, 0.9, 1e-6) << "a vertex touches 90 % of the frame";
            const glm::dvec3 centre = (scene.boundsMin + scene.boundsMax) * 0.5;
            EXPECT_NEAR(glm::dot(glm::normalize(c.eye - centre), up), 0.5, 1e-9) << "30 degrees up";
            // Upright: the up axis points up the image (NDC y grows downwards here).
            const glm::dvec4 a = c.projection * glm::dvec4(InView(c, centre), 1.0);
            const glm::dvec4 b = c.projection * glm::dvec4(InView(c, centre + 0.1 * up), 1.0);
            EXPECT_LT(b.y / b.w, a.y / a.w);
            if (up.y == 1.0) {
                EXPECT_GT(c.eye.z, centre.z) << "glTF's front faces +Z";
            } else {
                EXPECT_LT(c.eye.y, centre.y) << "a Z-up scene's front faces -Y";
            }
        }
    }
}

TEST(CommandLineCamera, UpTurnsTheAutomaticCamera) {
    const GltfScene scene = Courtyard();
    MainOptions o;
    o.camera = "auto";
    o.up = "0,0,1";
    ViewCamera c;
    std::string error;
    ASSERT_TRUE(ChooseCommandLineCamera(scene, o, 1.5, &c, &error)) << error;
    EXPECT_EQ(c.source, "the automatic camera, --camera auto --up 0,0,1");
    const ViewCamera expected = AutoCamera(scene, 1.5, {0, 0, 1});
    EXPECT_EQ(c.view, expected.view);
}

TEST(CommandLineCamera, WithoutItTheCameraOptionChooses) {
    const GltfScene scene = Courtyard();
    MainOptions o;
    o.camera = "figure";
    ViewCamera c;
    std::string error;
    ASSERT_TRUE(ChooseCommandLineCamera(scene, o, 1.5, &c, &error)) << error;
    EXPECT_EQ(c.name, "figure");
}

TEST(CommandLineCamera, BadCombinationsAreRefusedNamingTheOption) {
    const GltfScene scene = Courtyard();
    struct Case {
        const char *eye, *target, *up, *fovy, *camera, *message;
    };
    const Case cases[] = {
        {"0,1,2", "", "", "", "", "--eye needs --target: the command line's camera is both"},
        {"", "0,1,2", "", "", "", "--target needs --eye"},
        {"", "", "0,0,1", "", "",
         "--up turns the command line's camera (--eye, --target) or the automatic one (--camera "
         "auto), not --camera 0 (the file's first)"},
        {"", "", "0,0,1", "", "figure", "not --camera figure"},
        {"", "", "0,0,0", "", "auto", "--up 0,0,0: the up direction must not be zero"},
        {"", "", "", "30", "", "--fovy shapes the command line's camera"},
        {"0,3,-8", "0,1,4", "", "", "overview",
         "--camera overview and --eye/--target both choose the camera: give one of them"},
        {"1,2", "0,0,0", "", "", "", "--eye 1,2: expected three finite numbers, x,y,z"},
        {"0,0,0", "0,0,nan", "", "", "", "--target 0,0,nan: expected three finite numbers"},
        {"0,0,0", "1,2,3,4", "", "", "", "--target 1,2,3,4: expected three finite numbers"},
        {"0,3,-8", "0,3,-8", "", "", "", "the camera needs a target apart from its eye"},
        {"0,0,0", "0,0,5", "0,0,1", "", "", "--up 0,0,1: the up direction must not be zero or"},
        {"0,0,0", "0,0,5", "0,0,0", "", "", "--up 0,0,0: the up direction must not be zero"},
        {"0,0,0", "0,0,5", "", "180", "", "--fovy 180: expected degrees between 0 and 180"},
        {"0,0,0", "0,0,5", "", "0", "", "--fovy 0: expected degrees"},
        {"0,0,0", "0,0,5", "", "wide", "", "--fovy wide: expected degrees"},
    };
    for (const Case& k : cases) {
        MainOptions o;
        o.eye = k.eye;
        o.target = k.target;
        o.up = k.up;
        o.fovy = k.fovy;
        o.camera = k.camera;
        ViewCamera c;
        std::string error;
        EXPECT_FALSE(ChooseCommandLineCamera(scene, o, 1.5, &c, &error)) << k.message;
        EXPECT_NE(error.find(k.message), std::string::npos) << error;
    }
}

}  // namespace
}  // namespace hbao::mini
