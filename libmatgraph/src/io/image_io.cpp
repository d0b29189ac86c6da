// Image files through OpenImageIO.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <spdlog/spdlog.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <tuple>

#include "io/text.hpp"
#include "matgraph/io.hpp"

namespace matgraph {

namespace {

std::string extension(const std::string& path) {
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return "";
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return e;
}

}  // namespace

at::Tensor read_image(const std::string& path) {
  // Alpha in material maps is data, not coverage: never let OIIO (un)premultiply it.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) throw IoError(fmt::format("cannot read image '{}': {}", path, OIIO::geterror()));
  const OIIO::ImageSpec& spec = in->spec();
  const std::int64_t W = spec.width, H = spec.height, C = spec.nchannels;
  if (W <= 0 || H <= 0 || C <= 0 || W > 16384 || H > 16384)
    throw IoError(fmt::format("image '{}' has an unsupported size {}x{}x{}", path, W, H, C));
  at::Tensor hwc = at::empty({H, W, C}, at::kFloat);
  if (!in->read_image(0, 0, 0, static_cast<int>(C), OIIO::TypeDesc::FLOAT, hwc.data_ptr<float>()))
    throw IoError(fmt::format("failed reading image '{}': {}", path, in->geterror()));
  in->close();
  at::Tensor chw = hwc.permute({2, 0, 1}).contiguous();
  return C > 4 ? chw.narrow(0, 0, 4).contiguous() : chw;
}

void write_image(const std::string& path, const at::Tensor& image, PixelFormat fmt) {
  at::Tensor img = image.detach();
  if (img.dim() == 4) {
    if (img.size(0) != 1)
      throw IoError(fmt::format("write_image '{}': batch of {} images; write them one by one", path, img.size(0)));
    img = img[0];
  }
  if (img.dim() == 2) img = img.unsqueeze(0);
  if (img.dim() != 3 || img.size(0) < 1 || img.size(0) > 4)
    throw IoError(fmt::format("write_image '{}': expected C x H x W with 1 to 4 channels", path));
  const std::string ext = extension(path);
  if (fmt == PixelFormat::Auto) fmt = (ext == "exr" || ext == "hdr") ? PixelFormat::Float32 : PixelFormat::UInt8;
  const bool is_exr = ext == "exr";
  if (is_exr && (fmt == PixelFormat::UInt8 || fmt == PixelFormat::UInt16))
    throw IoError(fmt::format("write_image '{}': EXR holds half or float samples, not integers", path));
  if ((ext == "png" || ext == "jpg" || ext == "jpeg") && (fmt == PixelFormat::Half || fmt == PixelFormat::Float32))
    throw IoError(fmt::format("write_image '{}': {} holds integer samples only", path, ext));
  if ((ext == "jpg" || ext == "jpeg") && fmt == PixelFormat::UInt16)
    throw IoError(fmt::format("write_image '{}': JPEG is 8-bit only", path));
  OIIO::TypeDesc td = OIIO::TypeDesc::UINT8;
  switch (fmt) {
    case PixelFormat::UInt16: td = OIIO::TypeDesc::UINT16; break;
    case PixelFormat::Half: td = OIIO::TypeDesc::HALF; break;
    case PixelFormat::Float32: td = OIIO::TypeDesc::FLOAT; break;
    default: break;
  }
  if (fmt == PixelFormat::UInt8 || fmt == PixelFormat::UInt16) img = at::clamp(img, 0.0, 1.0);
  if ((ext == "jpg" || ext == "jpeg") && img.size(0) == 4) img = img.narrow(0, 0, 3);  // JPEG has no alpha
  const std::int64_t C = img.size(0), H = img.size(1), W = img.size(2);
  at::Tensor hwc = img.to(at::kFloat).permute({1, 2, 0}).contiguous();
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw IoError(fmt::format("cannot write '{}': no writer for this file type ({})", path, OIIO::geterror()));
  OIIO::ImageSpec spec(static_cast<int>(W), static_cast<int>(H), static_cast<int>(C), td);
  if (ext == "jpg" || ext == "jpeg") spec.attribute("Compression", "jpeg:95");
  if (C == 4) spec.attribute("oiio:UnassociatedAlpha", 1);
  if (!out->open(path, spec)) throw IoError(fmt::format("cannot write '{}': {}", path, out->geterror()));
  if (!out->write_image(OIIO::TypeDesc::FLOAT, hwc.data_ptr<float>()))
    throw IoError(fmt::format("failed writing '{}': {}", path, out->geterror()));
  if (!out->close()) throw IoError(fmt::format("failed closing '{}': {}", path, out->geterror()));
}

at::Tensor rgb_image(const at::Tensor& image) {
  const std::int64_t c = image.dim() == 3 ? image.size(0) : image.dim() == 4 ? image.size(1) : -1;
  if (c < 1 || c > 4)
    throw EvalError(fmt::format("expected a C x H x W or B x C x H x W image with 1 to 4 channels, got {}",
                                fmt::join(image.sizes(), " x ")));
  const std::int64_t ch = image.dim() - 3;  // the channel dimension
  if (c >= 3) return image.narrow(ch, 0, 3);
  std::vector<std::int64_t> shape(image.sizes().begin(), image.sizes().end());
  shape[static_cast<std::size_t>(ch)] = 3;
  return image.narrow(ch, 0, 1).expand(shape);
}

at::Tensor resize_image(const at::Tensor& image, std::int64_t size) {
  const bool batched = image.dim() == 4;
  at::Tensor x = batched ? image : image.unsqueeze(0);
  if (x.size(2) == size && x.size(3) == size) return image;
  at::Tensor y = (x.size(2) >= size && x.size(3) >= size) ? at::adaptive_avg_pool2d(x, {size, size})
                                                          : at::upsample_bilinear2d(x, {size, size}, false);
  return batched ? y : y[0];
}

namespace {

int sheet_text_size(std::int64_t tile_size) {
  return static_cast<int>(std::clamp<std::int64_t>(tile_size / 12, 10, 18));
}

}  // namespace

std::vector<SheetTile> contact_sheet_layout(std::int64_t count, std::int64_t tile_size, int columns, int gap,
                                            bool labelled) {
  if (count < 1 || tile_size < 1)
    throw Error(
        fmt::format("contact_sheet_layout: {} tiles of {} px (need at least one tile of 1 px)", count, tile_size));
  if (gap < 0) throw Error(fmt::format("contact_sheet_layout: negative gap {}", gap));
  const std::int64_t cols = std::max<std::int64_t>(1, std::min<std::int64_t>(columns, count));
  const std::int64_t label_h = labelled ? sheet_text_size(tile_size) + 8 : 0;
  const std::int64_t cell_h = tile_size + label_h;
  std::vector<SheetTile> tiles(static_cast<std::size_t>(count));
  for (std::int64_t i = 0; i < count; ++i)
    tiles[static_cast<std::size_t>(i)] = {gap + (i % cols) * (tile_size + gap), gap + (i / cols) * (cell_h + gap),
                                          tile_size};
  return tiles;
}

at::Tensor contact_sheet(const std::vector<at::Tensor>& images, int columns, int gap,
                         const std::vector<std::string>& labels, std::vector<SheetTile>* layout_out) {
  if (images.empty()) throw Error("contact_sheet: no images");
  if (!labels.empty() && labels.size() != images.size())
    throw Error(fmt::format("contact_sheet: {} labels for {} images", labels.size(), images.size()));
  std::vector<at::Tensor> tiles;
  std::int64_t size = 0;
  for (const auto& im : images) {
    at::Tensor x = im.detach().to(at::kFloat);
    if (x.dim() == 4) x = x[0];
    if (x.size(0) == 1) x = x.expand({3, x.size(1), x.size(2)});
    if (x.size(0) == 4) x = x.narrow(0, 0, 3);
    size = std::max(size, x.size(1));
    tiles.push_back(x);
  }
  const std::int64_t n = static_cast<std::int64_t>(tiles.size());
  const std::vector<SheetTile> layout = contact_sheet_layout(n, size, columns, gap, !labels.empty());
  const int text_size = sheet_text_size(size);
  std::int64_t width = 0, height = 0;
  for (const SheetTile& t : layout) {
    width = std::max(width, t.x + t.size + gap);
    height = std::max(height, t.y + t.size + (labels.empty() ? 0 : text_size + 8) + gap);
  }
  at::Tensor sheet = at::ones({3, height, width}, at::kFloat);
  std::vector<std::tuple<int, int, std::string>> texts;
  for (std::int64_t i = 0; i < n; ++i) {
    at::Tensor t = resize_image(tiles[i], size);
    const SheetTile& box = layout[static_cast<std::size_t>(i)];
    sheet.narrow(1, box.y, size).narrow(2, box.x, size).copy_(t);
    if (!labels.empty()) {
      std::string text = labels[i];
      const std::size_t max_chars = static_cast<std::size_t>(std::max<std::int64_t>(4, size * 2 / text_size));
      if (text.size() > max_chars) text = text.substr(0, max_chars - 2) + "..";
      texts.emplace_back(static_cast<int>(box.x + 2), static_cast<int>(box.y + size + text_size + 2), text);
    }
  }
  if (!texts.empty()) io_detail::draw_text(sheet, texts, text_size, "contact sheet");
  if (layout_out) *layout_out = layout;
  return sheet;
}

}  // namespace matgraph

#include <filesystem>

namespace matgraph {

namespace {

// One batch item of a map or render: B x C x R x R gives item `index` (item 0 when B is 1),
// an unbatched C x R x R is the image itself.
at::Tensor batch_item(const at::Tensor& t, std::int64_t index) {
  return t.dim() == 3 ? t : t[t.size(0) == 1 ? 0 : index];
}

void check_render(const at::Tensor& render, std::int64_t B, std::int64_t R) {
  if (!render.defined()) return;
  const bool single = render.dim() == 3 && render.size(0) == 3;
  const bool batch = render.dim() == 4 && render.size(1) == 3 && (render.size(0) == 1 || render.size(0) == B);
  if ((!single && !batch) || render.size(-1) != R || render.size(-2) != R)
    throw IoError(
        fmt::format("save_material: the render must be 3 x {1} x {1} or {0} x 3 x {1} x {1} (the maps' batch and "
                    "resolution), got {2}",
                    B, R, fmt::join(render.sizes(), " x ")));
}

}  // namespace

std::vector<std::string> save_material(const std::string& dir, const Maps& maps, const at::Tensor& render,
                                       const std::string& ext, PixelFormat fmt, std::int64_t index) {
  namespace fs = std::filesystem;
  std::int64_t R = -1, B = 1;
  for (const auto& u : Maps::usages()) {
    at::Tensor t = maps.get(u);
    if (t.defined()) {
      R = t.size(2);
      B = std::max(B, t.size(0));
    }
  }
  if (R < 0) throw IoError("save_material: the material has no maps");
  if (index < 0 || index >= B) throw IoError(fmt::format("save_material: batch item {} of a batch of {}", index, B));
  check_render(render, B, R);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("cannot create directory '{}': {}", dir, ec.message()));
  Maps full = maps.with_defaults(B, R);
  std::vector<std::string> written;
  auto put = [&](const std::string& name, const at::Tensor& t) {
    if (!t.defined()) return;
    std::string path = (fs::path(dir) / (name + "." + ext)).string();
    write_image(path, batch_item(t, index), fmt);
    written.push_back(path);
  };
  for (const auto& u : Maps::usages()) put(u, full.get(u));
  put("render", render);
  return written;
}

std::vector<std::string> save_material(const std::string& dir, const Graph& graph, const Maps& maps,
                                       const at::Tensor& render, const std::string& ext, PixelFormat fmt,
                                       std::int64_t index) {
  namespace fs = std::filesystem;
  std::vector<std::string> rest = save_material(dir, maps, render, ext, fmt, index);
  const std::string path = (fs::path(dir) / "graph.json").string();
  graph.save(path);
  rest.insert(rest.begin(), path);
  return rest;
}

}  // namespace matgraph
