// Captions for samples: the base graph's words plus colour and surface words read from the maps.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "dataset/internal.hpp"
#include "matgraph/eval.hpp"

namespace matgraph {

std::string colour_words(double r, double g, double b) {
  r = std::clamp(r, 0.0, 1.0);
  g = std::clamp(g, 0.0, 1.0);
  b = std::clamp(b, 0.0, 1.0);
  const double v = std::max({r, g, b}), mn = std::min({r, g, b}), c = v - mn;
  const double s = v > 0.0 ? c / v : 0.0;
  if (v < 0.1) return "black";
  if (s < 0.14 || c < 0.05) {
    if (v > 0.88) return "white";
    if (v > 0.62) return "light grey";
    if (v > 0.32) return "grey";
    return "dark grey";
  }
  double h = 0.0;  // hue in degrees
  if (v == r) h = 60.0 * std::fmod((g - b) / c + 6.0, 6.0);
  else if (v == g) h = 60.0 * ((b - r) / c + 2.0);
  else h = 60.0 * ((r - g) / c + 4.0);
  const std::string shade = v < 0.35 ? "dark " : (v > 0.8 && s < 0.5 ? "light " : "");
  if (h >= 15.0 && h < 55.0 && v < 0.62) return (v < 0.3 ? "dark " : "") + std::string("brown");
  if (h >= 20.0 && h < 60.0 && s < 0.45) return "beige";
  std::string name;
  if (h < 15.0 || h >= 345.0) name = "red";
  else if (h < 40.0) name = "orange";
  else if (h < 68.0) name = "yellow";
  else if (h < 160.0) name = "green";
  else if (h < 200.0) name = "teal";
  else if (h < 255.0) name = "blue";
  else if (h < 290.0) name = "purple";
  else name = "pink";
  return shade + name;
}

namespace dataset_detail {

MapReading read_maps(const Maps& maps, std::int64_t index) {
  Maps m = maps.with_defaults(maps.basecolor.defined() ? maps.basecolor.size(0) : 1,
                              maps.basecolor.defined() ? maps.basecolor.size(-1) : 64);
  MapReading r;
  at::Tensor albedo = m.basecolor.narrow(0, index, 1).squeeze(0).to(at::kFloat);  // 3 x H x W
  r.luminance = albedo[0] * 0.2126 + albedo[1] * 0.7152 + albedo[2] * 0.0722;
  at::Tensor flat = albedo.flatten(1), lum = r.luminance.flatten();
  at::Tensor median = lum.median();
  for (bool dark : {true, false}) {  // the means of the darker and the lighter half of the pixels
    at::Tensor mask = dark ? (lum <= median) : (lum > median);
    if (mask.sum().item<std::int64_t>() == 0) continue;
    at::Tensor mean = flat.index({at::indexing::Slice(), mask}).mean(1);
    (dark ? r.dark_colour : r.light_colour) =
        colour_words(mean[0].item<double>(), mean[1].item<double>(), mean[2].item<double>());
  }
  r.roughness = m.roughness.narrow(0, index, 1).mean().item<double>();
  r.metallic = m.metallic.narrow(0, index, 1).mean().item<double>();
  at::Tensor n = m.normal.narrow(0, index, 1).to(at::kFloat) * 2.0 - 1.0;
  r.tilt = at::sqrt(n.narrow(1, 0, 1).pow(2) + n.narrow(1, 1, 1).pow(2)).mean().item<double>();
  return r;
}

}  // namespace dataset_detail

std::string caption(const BaseGraph& base, const Maps& maps, std::int64_t index) {
  const dataset_detail::MapReading r = dataset_detail::read_maps(maps, index);
  // Two colour words: the darker half's, then the lighter half's (once if they agree).
  std::vector<std::string> colours;
  for (const std::string& w : {r.dark_colour, r.light_colour})
    if (!w.empty() && std::find(colours.begin(), colours.end(), w) == colours.end()) colours.push_back(w);
  std::vector<std::string> surface;
  surface.push_back(r.roughness < 0.3 ? "glossy" : r.roughness < 0.55 ? "satin" : "rough");
  if (r.metallic > 0.5) surface.push_back("metallic");
  else if (r.metallic > 0.15) surface.push_back("partly metallic");
  surface.push_back(r.tilt > 0.2 ? "bumpy" : r.tilt < 0.04 ? "smooth" : "lightly textured");

  std::string name = base.graph.name.empty() ? base.id : base.graph.name;
  std::replace(name.begin(), name.end(), '_', ' ');
  std::replace(name.begin(), name.end(), '-', ' ');
  std::string cat = base.category;
  std::replace(cat.begin(), cat.end(), '_', ' ');
  std::vector<std::string> tags;
  for (const auto& t : base.tags)
    if (name.find(t) == std::string::npos && t != cat && std::find(colours.begin(), colours.end(), t) == colours.end())
      tags.push_back(t);
  std::string out = fmt::format("{}, {}; {}; {}", name, cat, fmt::join(colours, " and "), fmt::join(surface, ", "));
  if (!tags.empty()) out += fmt::format("; {}", fmt::join(tags, ", "));
  return out;
}

}  // namespace matgraph
