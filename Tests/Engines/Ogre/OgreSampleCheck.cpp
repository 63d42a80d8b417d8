// Checks the sample's pictures: DIR/without_hbao.png, DIR/with_hbao.png and DIR/ao.png of one
// size; the AO darkens some pixels and never brightens one (it multiplies the colour by at most 1),
// and where the AO is white the two frames are the same.
//   hbao_ogre_png_check DIR
#include <stb_image.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

struct Png {
    int w = 0, h = 0;
    unsigned char* texels = nullptr;
    explicit Png(const std::string& path) {
        int channels = 0;
        texels = stbi_load(path.c_str(), &w, &h, &channels, 4);
        if (texels == nullptr) std::fprintf(stderr, "cannot read %s\n", path.c_str());
    }
    ~Png() { stbi_image_free(texels); }
};

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: hbao_ogre_png_check DIR\n");
        return 2;
    }
    const std::string dir = argv[1];
    const Png without(dir + "/without_hbao.png"), with(dir + "/with_hbao.png"), ao(dir + "/ao.png");
    if (!without.texels || !with.texels || !ao.texels) return 1;
    if (without.w != with.w || without.h != with.h || ao.w != with.w || ao.h != with.h) {
        std::fprintf(stderr, "the three pictures differ in size\n");
        return 1;
    }
    long darkened = 0, brightened = 0, changedUnderWhite = 0;
    const long pixels = long(with.w) * with.h;
    for (long i = 0; i < pixels; ++i) {
        for (int c = 0; c < 3; ++c) {
            const int before = without.texels[4 * i + c], after = with.texels[4 * i + c];
            if (after > before) ++brightened;
            if (after < before) ++darkened;
            if (ao.texels[4 * i] == 255 && after != before) ++changedUnderWhite;
        }
    }
    std::printf(
        "%ld of %ld channel values darkened by the AO, %ld brightened, %ld changed where "
        "the AO is 1\n",
        darkened, 3 * pixels, brightened, changedUnderWhite);
    return darkened > pixels / 20 && brightened == 0 && changedUnderWhite == 0 ? 0 : 1;
}
