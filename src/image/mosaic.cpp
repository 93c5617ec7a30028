#include "image/mosaic.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.h"

namespace iamatree::image {
namespace {

constexpr int kGap = 4;  // pixels of background between tiles

// Label band height: readable at 640x360 and at 4K alike.
int band_height(int tile_height) { return std::max(18, tile_height / 14); }

int label_size(const std::string& label, int band, int tile_width, const std::string& font) {
    int size = std::max(8, band * 7 / 10);
    while (size > 6) {
        const OIIO::ROI r = OIIO::ImageBufAlgo::text_size(label, size, font);
        if (!r.defined() || r.width() + size / 3 <= tile_width) break;
        --size;
    }
    return size;
}

}  // namespace

std::string label_font_path() {
    for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                          "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf"}) {
        std::error_code ec;
        if (std::filesystem::is_regular_file(p, ec)) return p;
    }
    throw_input_error("", 0,
                      "no font for the mosaic labels (expected DejaVu Sans: apt-get install "
                      "fonts-dejavu-core, or run tools/install-deps.sh)");
}

Rgb8Image compose_mosaic(const std::vector<MosaicTile>& tiles) {
    IAT_CHECK(!tiles.empty());
    const int tile_h = tiles.front().display.height;
    int width = -kGap;
    for (const MosaicTile& t : tiles) {
        IAT_CHECK(t.display.channels == 3);
        if (t.display.height != tile_h)
            throw_input_error("", 0,
                              "mosaic tiles differ in height (" + std::to_string(tile_h) + " vs " +
                                  std::to_string(t.display.height) + ")");
        width += t.display.width + kGap;
    }
    const int band = band_height(tile_h);
    const int height = band + tile_h;
    const std::string font = label_font_path();

    OIIO::ImageBuf buf(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
    const float background[3] = {0.08f, 0.08f, 0.08f};
    OIIO::ImageBufAlgo::fill(buf, background);
    const float text_colour[3] = {1.0f, 1.0f, 1.0f};
    int x0 = 0;
    for (const MosaicTile& t : tiles) {
        const OIIO::ImageSpec spec(t.display.width, t.display.height, 3, OIIO::TypeDesc::FLOAT);
        const OIIO::ImageBuf tile(spec, const_cast<float*>(t.display.pixels.data()));
        OIIO::ImageBufAlgo::paste(buf, x0, band, 0, 0, tile);
        // The largest size (up to 70% of the band) at which the label fits its tile; the text
        // is clipped to the tile's band so a long label never runs into the next tile.
        const int size = label_size(t.label, band, t.display.width, font);
        const OIIO::ROI band_roi(x0, x0 + t.display.width, 0, band, 0, 1, 0, 3);
        if (!OIIO::ImageBufAlgo::render_text(buf, x0 + size / 3, band - band / 4, t.label, size,
                                             font, text_colour,
                                             OIIO::ImageBufAlgo::TextAlignX::Left,
                                             OIIO::ImageBufAlgo::TextAlignY::Baseline, 0, band_roi))
            throw_input_error(SourceLoc{font}, "cannot draw a label: " + buf.geterror());
        x0 += t.display.width + kGap;
    }

    Rgb8Image out{width, height,
                  std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3)};
    std::vector<float> pixels(out.rgb.size());
    buf.get_pixels(OIIO::ROI(0, width, 0, height, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT,
                   pixels.data());
    for (std::size_t i = 0; i < pixels.size(); ++i)
        out.rgb[i] =
            static_cast<std::uint8_t>(std::lround(std::clamp(pixels[i], 0.0f, 1.0f) * 255.0f));
    return out;
}

}  // namespace iamatree::image
