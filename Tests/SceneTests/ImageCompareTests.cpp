// The golden comparison itself: the tolerance's two numbers, the heat map's colours and the
// side-by-side layout of the README's pictures.
#include <gtest/gtest.h>

#include "ImageCompare.h"

namespace hbao::scenetests {
namespace {

Image<Float4> Grey(uint32_t w, uint32_t h, int byte) {
    const float v = float(byte) / 255.0f;
    return Image<Float4>(w, h, 1, Float4{v, v, v, 1.0f});
}

void SetByte(Image<Float4>& image, uint32_t x, uint32_t y, int byte) {
    const float v = float(byte) / 255.0f;
    image.At(x, y) = {v, v, v, 1.0f};
}

TEST(ImageCompare, AllowsFiveOver255AndATenthOfAPercentBeyond) {
    const Tolerance t;                                // 5/255, 0.1 %
    const Image<Float4> golden = Grey(100, 20, 100);  // 2000 pixels: 2 may differ more
    Image<Float4> actual = golden;
    for (uint32_t x = 0; x < 100; ++x)
        SetByte(actual, x, 0, 105);  // within 5/255 everywhere
    Comparison c = Compare(actual, golden, t);
    EXPECT_TRUE(c.Passes(t));
    EXPECT_EQ(c.maxDifference, 5);
    EXPECT_EQ(c.pixelsOver, 0u);

    SetByte(actual, 0, 1, 106);
    SetByte(actual, 1, 1, 200);
    c = Compare(actual, golden, t);
    EXPECT_EQ(c.pixelsOver, 2u);
    EXPECT_EQ(c.maxDifference, 100);
    EXPECT_TRUE(c.Passes(t)) << "2 of 2000 is 0.1 %";
    SetByte(actual, 2, 1, 107);
    EXPECT_FALSE(Compare(actual, golden, t).Passes(t)) << "3 of 2000 is over 0.1 %";
}

TEST(ImageCompare, ComparesEveryColourChannelAndTheSize) {
    const Tolerance t{5, 0.0};
    const Image<Float4> golden = Grey(4, 4, 50);
    Image<Float4> actual = golden;
    actual.At(2, 2).b = 60.0f / 255.0f;
    EXPECT_FALSE(Compare(actual, golden, t).Passes(t));
    EXPECT_FALSE(Compare(Grey(4, 5, 50), golden, t).Passes(t)) << "sizes differ";
}

TEST(ImageCompare, HeatMapIsBlackBlueOrRed) {
    const Tolerance t;
    const Image<Float4> golden = Grey(3, 1, 100);
    Image<Float4> actual = golden;
    SetByte(actual, 1, 0, 103);
    SetByte(actual, 2, 0, 180);
    const Image<Float4> map = DifferenceHeatMap(actual, golden, t);
    EXPECT_EQ(map.At(0, 0).r + map.At(0, 0).g + map.At(0, 0).b, 0.0f);
    EXPECT_GT(map.At(1, 0).b, 0.0f);
    EXPECT_EQ(map.At(1, 0).r, 0.0f);
    EXPECT_EQ(map.At(2, 0).r, 1.0f);
    EXPECT_EQ(map.At(2, 0).b, 0.0f);
}

TEST(ImageCompare, SideBySidePutsTheRightImageAfterTheGap) {
    const Image<Float4> left = Grey(3, 2, 0), right = Grey(2, 2, 128);
    const Image<Float4> both = SideBySide(left, right, 4);
    ASSERT_EQ(both.width, 9u);
    ASSERT_EQ(both.height, 2u);
    EXPECT_EQ(both.At(2, 1).r, 0.0f);
    EXPECT_EQ(both.At(4, 0).r, 1.0f);  // the gap is white
    EXPECT_EQ(both.At(7, 0).r, 128.0f / 255.0f);
    EXPECT_EQ(both.At(8, 1).r, 128.0f / 255.0f);
    EXPECT_EQ(both.At(6, 0).r, 1.0f);
}

}  // namespace
}  // namespace hbao::scenetests
