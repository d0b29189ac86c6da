// Several captions per sample, drawn from a documented vocabulary (docs/dataset.md, "Captions"):
// the category and its synonyms, structure words read from the node types of the graph, finish,
// colour and scale words read from the maps.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "core/hash.hpp"
#include "dataset/internal.hpp"
#include "matgraph/eval.hpp"

namespace matgraph {
namespace {

// Synonyms a person might use for each category (the first is the plain name).
const std::map<std::string, std::vector<std::string>>& category_synonyms() {
  static const std::map<std::string, std::vector<std::string>> t = {
      {"bricks", {"brick wall", "bricks", "masonry", "brickwork", "brick pattern"}},
      {"tiles", {"tiles", "tiled floor", "tile pattern", "ceramic tiles", "tiling"}},
      {"pavement", {"pavement", "paving stones", "cobblestones", "street paving", "pavers"}},
      {"planks", {"wooden planks", "floorboards", "plank floor", "parquet", "wood boards"}},
      {"bark", {"tree bark", "bark", "bark of a tree"}},
      {"wood", {"wood", "wood grain", "timber", "wooden surface", "lumber"}},
      {"marble", {"marble", "marble stone", "polished marble", "veined stone"}},
      {"granite", {"granite", "speckled stone", "granite stone"}},
      {"concrete", {"concrete", "cement", "concrete wall", "concrete floor"}},
      {"plaster", {"plaster", "stucco", "plaster wall", "rendered wall"}},
      {"sand", {"sand", "sand dunes", "beach sand", "desert sand"}},
      {"soil", {"soil", "dirt", "mud", "ground", "earth"}},
      {"stone", {"stone", "rock", "stone surface", "natural stone"}},
      {"rusted_metal", {"rusted metal", "rust", "corroded steel", "rusty iron", "oxidised metal"}},
      {"metal", {"metal", "steel", "metal plate", "metallic surface", "sheet metal"}},
      {"leather", {"leather", "hide", "leather surface"}},
      {"scales", {"scales", "reptile skin", "scaly skin", "snake skin"}},
      {"fabric", {"fabric", "cloth", "textile", "woven fabric", "material cloth"}},
      {"organic", {"organic surface", "skin", "natural organic texture"}},
      {"other", {"material", "surface", "texture"}},
  };
  return t;
}

// Structure words for node types (a type's prefix up to its variant number counts: "cells_2"
// reads as "cells").
const std::vector<std::pair<std::string, std::string>>& structure_words() {
  static const std::vector<std::pair<std::string, std::string>> t = {
      {"brick_generator", "bricks"},
      {"tile_generator", "tiles"},
      {"tile_sampler", "tiles"},
      {"tile_random", "tiles"},
      {"parquet", "planks"},
      {"weave", "weave"},
      {"mesh", "mesh"},
      {"checker", "checks"},
      {"stripes", "stripes"},
      {"polygon", "hexagons"},
      {"alveolus", "hexagons"},
      {"cells", "cells"},
      {"voronoi", "cells"},
      {"crystal", "cracks"},
      {"creased", "creases"},
      {"scratches", "scratches"},
      {"directional_noise", "streaks"},
      {"directionnal_noise", "streaks"},
      {"anisotropic_noise", "streaks"},
      {"wood_fibers", "grain"},
      {"fibers", "fibres"},
      {"fur", "fibres"},
      {"bnw_spots", "spots"},
      {"gaussian_spots", "spots"},
      {"splatter", "spots"},
      {"dirt", "dirt"},
      {"grunge", "grunge"},
      {"moisture_noise", "stains"},
      {"fluid", "swirls"},
      {"vector_warp", "veins"},
      {"directionalwarp", "veins"},
      {"edge_detect", "edges"},
      {"bevel", "bevelled edges"},
  };
  return t;
}

std::string spaced(std::string s) {
  std::replace(s.begin(), s.end(), '_', ' ');
  std::replace(s.begin(), s.end(), '-', ' ');
  return s;
}

// The spectral centroid of the luminance (cycles per image): where the render's structure sits.
std::string scale_word(const at::Tensor& lum) {
  at::Tensor l = lum - lum.mean();
  at::Tensor p = at::abs(at::fft_rfft2(l)).pow(2);  // H x (W/2+1)
  const std::int64_t h = l.size(0), w = l.size(1);
  at::Tensor fy =
      at::fft_fftfreq(h, 1.0, at::TensorOptions().dtype(at::kFloat)).mul(static_cast<double>(h)).abs().unsqueeze(1);
  at::Tensor fx = at::arange(p.size(1), at::kFloat).unsqueeze(0);
  at::Tensor f = at::sqrt(fy * fy + fx * fx);
  const double total = p.sum().item<double>();
  if (!(total > 1e-9)) return "";
  const double centroid = (p * f).sum().item<double>() / total * 128.0 / static_cast<double>(std::max(h, w));
  if (centroid < 6.0) return "large-scale";
  if (centroid > 22.0) return "fine";
  return "";
}

}  // namespace

const std::vector<std::string>& caption_category_words(const std::string& category) {
  const auto& t = category_synonyms();
  auto it = t.find(category);
  return it != t.end() ? it->second : t.at("other");
}

std::vector<std::string> graph_structure_words(const Graph& g) {
  std::vector<std::string> out;
  for (const Node& n : g.nodes())
    for (const auto& [prefix, word] : structure_words())
      if (n.type.rfind(prefix, 0) == 0 && std::find(out.begin(), out.end(), word) == out.end()) out.push_back(word);
  return out;
}

std::vector<std::string> captions(const BaseGraph& base, const Graph& variation, const Maps& maps, std::int64_t index,
                                  std::uint64_t seed, int count) {
  std::vector<std::string> out;
  out.push_back(caption(base, maps, index));
  if (count <= 1) return out;
  const dataset_detail::MapReading r = dataset_detail::read_maps(maps, index);
  std::vector<std::string> colours;  // the lighter half first: what a person names first
  for (const std::string& w : {r.light_colour, r.dark_colour})
    if (!w.empty() && std::find(colours.begin(), colours.end(), w) == colours.end()) colours.push_back(w);
  std::vector<std::string> finish;
  finish.push_back(r.roughness < 0.3 ? "glossy" : r.roughness < 0.55 ? "satin" : "rough");
  if (r.metallic > 0.5) finish.push_back("metallic");
  finish.push_back(r.tilt > 0.2 ? "bumpy" : r.tilt < 0.04 ? "smooth" : "textured");
  static const std::set<std::string> finish_tags = {"worn",    "dirty",   "painted", "weathered", "polished",
                                                    "rusty",   "cracked", "damaged", "old",       "clean",
                                                    "brushed", "glossy",  "matte",   "peeling",   "scratched"};
  for (const auto& t : base.tags)
    if (finish_tags.count(t) && std::find(finish.begin(), finish.end(), t) == finish.end()) finish.push_back(t);
  std::vector<std::string> structure = graph_structure_words(variation);
  for (const auto& t : base.tags) {
    const std::string s = spaced(t);
    if (!finish_tags.count(s) && std::find(colours.begin(), colours.end(), s) == colours.end() &&
        std::find(structure.begin(), structure.end(), s) == structure.end() && s.size() > 2)
      structure.push_back(s);
  }
  const std::string scale = scale_word(r.luminance);
  const auto& cats = caption_category_words(base.category);
  const std::string name = spaced(base.graph.name.empty() ? base.id : base.graph.name);

  core_detail::SplitMix64 rng(core_detail::mix(seed, static_cast<std::uint64_t>(index)));
  auto pick = [&rng](const std::vector<std::string>& v) -> std::string {
    return v.empty() ? std::string() : v[static_cast<std::size_t>(rng.next() % v.size())];
  };
  auto join_words = [](std::initializer_list<std::string> ws) {
    std::string s;
    for (const auto& w : ws)
      if (!w.empty()) s += (s.empty() ? "" : " ") + w;
    return s;
  };
  for (int i = 1; i < count; ++i) {
    const std::string cat = pick(cats), colour = pick(colours), fin = pick(finish), st = pick(structure);
    std::string c;
    switch (i % 4) {
      case 1: c = join_words({colour, cat}); break;
      case 2: c = join_words({fin, colour, cat}) + (st.empty() ? "" : " with " + st); break;
      case 3: c = join_words({scale, st.empty() ? cat : st}) + (st.empty() ? "" : ", " + cat) + ", " + fin; break;
      default: c = join_words({name}) + ", " + join_words({fin, colour}); break;
    }
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  }
  return out;
}

}  // namespace matgraph
