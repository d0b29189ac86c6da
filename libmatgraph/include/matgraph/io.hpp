#pragma once
// matgraph image I/O through OpenImageIO: PNG, JPEG, EXR, TIFF (and whatever else OIIO reads).

#include <ATen/core/Tensor.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "matgraph/eval.hpp"

namespace matgraph {

/// Sample format of a written file.
enum class PixelFormat {
  Auto,  ///< by extension: 8-bit for PNG/JPEG/TIFF, 32-bit float for EXR
  UInt8,
  UInt16,   ///< PNG, TIFF
  Half,     ///< EXR
  Float32,  ///< EXR, TIFF
};

/// Reads an image as a float32 tensor C x H x W (C = 1..4). Integer formats map to [0,1]; float
/// formats are returned as stored. Throws IoError naming the file on failure.
MATGRAPH_API at::Tensor read_image(const std::string& path);

/// Writes C x H x W or 1 x C x H x W (C = 1, 3 or 4) values; integer formats clamp to [0,1].
/// Throws IoError on failure or on a format the file type cannot hold.
MATGRAPH_API void write_image(const std::string& path, const at::Tensor& image, PixelFormat fmt = PixelFormat::Auto);

/// Resizes C x H x W or B x C x H x W to size x size (area filter when shrinking, bilinear when growing).
MATGRAPH_API at::Tensor resize_image(const at::Tensor& image, std::int64_t size);

/// Where contact_sheet puts one tile: its top-left corner and its side, in pixels of the sheet.
struct SheetTile {
  std::int64_t x = 0, y = 0, size = 0;
};

/// The tile rectangles of a contact sheet of `count` tiles of side `tile_size` (the largest image's
/// height), `columns` per row, `gap` pixels apart, with or without labels: the layout contact_sheet
/// draws, so that a caller can record which tile shows what. Error if count or tile_size < 1.
MATGRAPH_API std::vector<SheetTile> contact_sheet_layout(std::int64_t count, std::int64_t tile_size, int columns,
                                                         int gap, bool labelled);

/// Tiles images (B x C x H x W, C = 1 or 3) into one 3 x H' x W' contact sheet, `columns` per row.
/// With labels (one per image), each tile gets its label written below it (DejaVu Sans from
/// fonts-dejavu-core, or the TrueType file in MATGRAPH_FONT; without a font the labels are left
/// out and a warning is logged). Tiles are as large as the largest image; `layout`, if given, receives
/// where each image's tile is (contact_sheet_layout), for a results file that says which tile shows what.
MATGRAPH_API at::Tensor contact_sheet(const std::vector<at::Tensor>& images, int columns, int gap = 4,
                                      const std::vector<std::string>& labels = {},
                                      std::vector<SheetTile>* layout = nullptr);

/// A colour image from one of 1 (grey), 2 (grey + alpha), 3 or 4 (colour + alpha) channels:
/// 3 x H x W (C x H x W in) or B x 3 x H x W (B x C x H x W in), alpha dropped, grey repeated.
/// EvalError for another channel count or rank.
MATGRAPH_API at::Tensor rgb_image(const at::Tensor& image);

/// A size x size picture of a text (a text prompt's tile on a contact sheet): the words wrapped
/// onto lines, near-black on light grey (no text without a font; a warning is logged then).
MATGRAPH_API at::Tensor text_card(const std::string& text, int size);

/// Writes a material to `dir` (created if needed): basecolor, normal, roughness, metallic (defaults
/// where missing), height where present, and `render` if defined, as NAME.EXT; batch item `index`.
/// `render` is 3 x R x R (one image) or B x 3 x R x R (the batch of the maps, or 1) at the maps'
/// resolution R. Returns the paths written. IoError on failure or on a render of another shape
/// (a 1-channel or wrongly sized render is refused, never written as something else).
MATGRAPH_API std::vector<std::string> save_material(const std::string& dir, const Maps& maps, const at::Tensor& render,
                                                    const std::string& ext = "png", PixelFormat fmt = PixelFormat::Auto,
                                                    std::int64_t index = 0);

/// Writes a whole material folder: `graph` as graph.json, then everything the overload above writes.
/// Every command that writes a material (render, generate, optimize, ...) writes it through this one
/// function, so the folders cannot drift apart. Returns the paths written (graph.json first).
MATGRAPH_API std::vector<std::string> save_material(const std::string& dir, const Graph& graph, const Maps& maps,
                                                    const at::Tensor& render, const std::string& ext = "png",
                                                    PixelFormat fmt = PixelFormat::Auto, std::int64_t index = 0);

/// The contents of a safetensors file (https://huggingface.co/docs/safetensors): named tensors
/// and the string metadata of the header's `__metadata__` entry.
struct SafeTensors {
  std::map<std::string, at::Tensor> tensors;
  std::map<std::string, std::string> metadata;
};

/// Reads a safetensors file. Tensors keep their stored dtype (F64, F32, F16, BF16, I64, I32, I16,
/// I8, U8, BOOL). IoError if the file cannot be read; ParseError naming the file and the problem
/// for anything malformed (truncated, a header that is not JSON, offsets outside the data, a size
/// that disagrees with the shape, an unknown dtype, overlapping tensors).
MATGRAPH_API SafeTensors read_safetensors(const std::string& path);
/// The same from bytes in memory (an embedded file); `name_for_errors` names it in messages.
MATGRAPH_API SafeTensors parse_safetensors(const void* bytes, std::size_t size, const std::string& name_for_errors);

/// Writes tensors (any of the dtypes above, made contiguous) and metadata as a safetensors file,
/// atomically (a temporary file renamed into place). IoError on failure.
MATGRAPH_API void write_safetensors(const std::string& path, const std::map<std::string, at::Tensor>& tensors,
                                    const std::map<std::string, std::string>& metadata = {});

/// Writes a text file atomically (a temporary beside it, then rename); IoError on failure.
MATGRAPH_API void write_text_atomic(const std::string& path, const std::string& text);
/// Reads a whole file; IoError if it cannot be read.
MATGRAPH_API std::string read_text(const std::string& path);

/// One curve of a line plot.
struct PlotSeries {
  std::string label;
  std::vector<double> values;  ///< y at x = 0, 1, 2, ...; non-finite values are skipped
};

/// Draws curves (a loss curve, say) into a 3 x height x width picture: axes, min/max tick labels,
/// a legend when any series has a label, a log-scaled y axis when `log_y` (values <= 0 skipped).
MATGRAPH_API at::Tensor line_plot(const std::vector<PlotSeries>& series, const std::string& title = "",
                                  bool log_y = false, int width = 640, int height = 400);

/// Draws one horizontal bar per (label, value) into a 3 x H x W picture (H grows with the number of
/// bars: 18 px each), the value written after each bar: node-type frequencies, histograms.
/// Error if a value is negative or not finite, or there are more than 400 bars.
MATGRAPH_API at::Tensor bar_chart(const std::vector<std::pair<std::string, double>>& bars,
                                  const std::string& title = "", int width = 720);

}  // namespace matgraph
