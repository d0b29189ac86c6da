// Labels on pictures through OpenImageIO's FreeType text renderer.
#include <ATen/ATen.h>

#include <spdlog/spdlog.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cstdio>
#include <cstdlib>

#include "io/text.hpp"
#include "matgraph/core.hpp"

namespace matgraph::io_detail {

std::string find_font() {
  if (const char* env = std::getenv("MATGRAPH_FONT")) return env;
  for (const char* f : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                        "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf"}) {
    if (std::FILE* fp = std::fopen(f, "rb")) {
      std::fclose(fp);
      return f;
    }
  }
  return "";
}

bool draw_text(at::Tensor& image, const std::vector<std::tuple<int, int, std::string>>& texts, int size,
               const char* what) {
  const std::string font = find_font();
  if (font.empty()) {
    logger()->warn("{}: no TrueType font found (install fonts-dejavu-core or set MATGRAPH_FONT); labels left out",
                   what);
    return false;
  }
  const int H = static_cast<int>(image.size(1)), W = static_cast<int>(image.size(2));
  at::Tensor hwc = image.permute({1, 2, 0}).contiguous();
  OIIO::ImageBuf buf(OIIO::ImageSpec(W, H, 3, OIIO::TypeDesc::FLOAT), hwc.data_ptr<float>());
  const float black[3] = {0.05f, 0.05f, 0.05f};
  for (const auto& [x, y, text] : texts)
    if (!OIIO::ImageBufAlgo::render_text(buf, x, y, text, size, font, black)) {
      logger()->warn("{}: cannot draw text with font '{}': {}", what, font, buf.geterror());
      return false;
    }
  image.copy_(hwc.permute({2, 0, 1}));
  return true;
}

}  // namespace matgraph::io_detail
