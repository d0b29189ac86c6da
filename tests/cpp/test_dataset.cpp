#include <ATen/ATen.h>
#include <fmt/format.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "matgraph/dataset.hpp"
#include "matgraph/eval.hpp"
#include "support.hpp"

using namespace matgraph;
namespace fs = std::filesystem;

namespace {

int count_type(const Graph& g, const std::string& type) {
  int n = 0;
  for (const Node& node : g.nodes()) n += node.type == type ? 1 : 0;
  return n;
}

// perlin -> levels -> normal -> output_normal; perlin -> blur -> output_height; perlin -> levels2 ->
// gradient -> output_basecolor; uniform -> output_roughness.
Graph cleanup_graph() {
  Graph g;
  g.name = "cleanup";
  g.add_node("noise", "perlin_noise");
  g.add_node("lv_n", "levels");
  g.add_node("nrm", "normal");
  g.add_node("out_n", "output_normal");
  g.add_node("blur_h", "blur");
  g.add_node("out_h", "output_height");
  g.add_node("lv_c", "levels");
  g.add_node("grad", "gradient");
  g.add_node("out_c", "output_basecolor");
  g.add_node("rough", "uniform").params["colorswitch"] = ParamValue::boolean(false);
  g.add_node("out_r", "output_roughness");
  g.connect("noise", "output", "lv_n", "input1");
  g.connect("lv_n", "output", "nrm", "input1");
  g.connect("nrm", "output", "out_n", "input");
  g.connect("noise", "output", "blur_h", "input1");
  g.connect("blur_h", "output", "out_h", "input");
  g.connect("noise", "output", "lv_c", "input1");
  g.connect("lv_c", "output", "grad", "input1");
  g.connect("grad", "output", "out_c", "input");
  g.connect("rough", "output", "out_r", "input");
  return g;
}

// A graph whose basecolor comes from a switch between two colours of one noise, with a second
// switch that picks the roughness source (2 x 2 = 4 combinations).
Graph switch_graph(const std::string& second = "switch_grayscale", int branches = 2) {
  Graph g;
  g.name = "switches";
  g.add_node("noise", "perlin_noise");
  g.add_node("cells", "cells_1");
  g.add_node("red", "gradient").params["gradientrgba"] = ParamValue::array({0, 0.2, 0, 0, 1, 1, 0.9, 0.2, 0.1, 1});
  g.add_node("blue", "gradient").params["gradientrgba"] = ParamValue::array({0, 0, 0, 0.2, 1, 1, 0.1, 0.3, 0.9, 1});
  g.add_node("sw", "switch");
  g.add_node("out_c", "output_basecolor");
  g.connect("noise", "output", "red", "input1");
  g.connect("noise", "output", "blue", "input1");
  g.connect("red", "output", "sw", "input_1");
  g.connect("blue", "output", "sw", "input_2");
  g.connect("sw", "output", "out_c", "input");
  g.add_node("sw2", second);
  if (second == "multi_switch_grayscale") g.set_param("sw2", "input_number", ParamValue::integer(branches));
  g.add_node("out_r", "output_roughness");
  g.connect("noise", "output", "sw2", "input_1");
  g.connect("cells", "output", "sw2", "input_2");
  if (branches >= 3) {
    g.add_node("clouds", "clouds_2");
    g.connect("clouds", "output", "sw2", "input_3");
  }
  g.connect("sw2", "output", "out_r", "input");
  return g;
}

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// A small dataset source: the bundled example graphs copied to a temporary folder.
std::string example_sources() {
  static const std::string dir = [] {
    fs::path d = mgtest::temp_path("_sources");
    fs::create_directories(d);
    for (const auto& name : mgtest::example_names())
      fs::copy_file(mgtest::source_path("examples/graphs/" + name + ".json"), d / (name + ".json"),
                    fs::copy_options::overwrite_existing);
    return d.string();
  }();
  return dir;
}

DatasetOptions small_options(const std::string& out) {
  DatasetOptions o;
  o.sources = {example_sources()};
  o.out = out;
  o.variations = 4;
  o.resolution = 32;
  o.image_resolution = 16;
  o.jobs = 2;
  o.batch = 3;
  o.val_fraction = 0.4;
  o.seed = 7;
  return o;
}

// Every file of a dataset's parts (jsonl and tensors), by name.
std::map<std::string, std::string> part_files(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir / "parts")) {
    const std::string ext = e.path().extension().string();
    if (ext == ".jsonl" || ext == ".safetensors") out[e.path().filename().string()] = read_file(e.path());
  }
  return out;
}

}  // namespace

TEST_CASE("clean-up keeps the PBR outputs, prunes back to front and bypasses levels in the normal branch",
          "[dataset][cleanup]") {
  Graph g = cleanup_graph();
  CleanupStats st = clean_graph(g);
  CHECK(st.dropped_outputs == 1);  // output_height
  CHECK(st.pruned_nodes == 1);     // the blur that fed only the height
  CHECK(st.pruned_normal_levels == 1);
  CHECK(g.find("out_h") == nullptr);
  CHECK(g.find("blur_h") == nullptr);
  CHECK(g.find("lv_n") == nullptr);
  CHECK(g.find("lv_c") != nullptr);  // levels in the colour branch stay
  bool direct = false;
  for (const Edge& e : g.edges()) direct = direct || (e.from_node == "noise" && e.to_node == "nrm");
  CHECK(direct);
  CHECK(check(g).empty());

  // A levels that feeds the normal and the colour branch is not the normal branch's own: it stays.
  Graph shared = cleanup_graph();
  shared.connect("lv_n", "output", "grad", "input1");
  shared.edges().erase(std::remove_if(shared.edges().begin(), shared.edges().end(),
                                      [](const Edge& e) { return e.from_node == "lv_c" && e.to_node == "grad"; }),
                       shared.edges().end());
  st = clean_graph(shared);
  CHECK(st.pruned_normal_levels == 0);
  CHECK(shared.find("lv_n") != nullptr);
  CHECK(shared.find("lv_c") == nullptr);  // now feeds nothing: pruned

  // Nothing but a height output: an error, and the graph is untouched.
  Graph h;
  h.add_node("noise", "perlin_noise");
  h.add_node("out_h", "output_height");
  h.connect("noise", "output", "out_h", "input");
  Graph before = h;
  CHECK_THROWS_AS(clean_graph(h), ValidationError);
  CHECK(h == before);
}

TEST_CASE("switch splitting gives one graph per branch combination", "[dataset][split]") {
  Graph g = switch_graph();
  auto sw = switches_of(g);
  REQUIRE(sw.size() == 2);
  CHECK(sw[0].branches == std::vector<std::string>{"input_1", "input_2"});
  auto parts = split_switches(g);
  REQUIRE(parts.size() == 4);
  std::set<std::string> labels;
  for (const auto& p : parts) {
    labels.insert(p.label);
    CHECK(count_type(p.graph, "switch") + count_type(p.graph, "switch_grayscale") == 0);
    CHECK(check(p.graph).empty());
    // The chosen branch feeds the output; the other gradient is gone.
    CHECK(count_type(p.graph, "gradient") == 1);
  }
  CHECK(labels.size() == 4);

  // 2 x 3 = 6 combinations, all taken (at most max_exhaustive = 8).
  CHECK(split_switches(switch_graph("multi_switch_grayscale", 3)).size() == 6);
  // Beyond max_exhaustive: max(k_b, min_combinations) of them, every branch of every switch used.
  SplitOptions few;
  few.max_exhaustive = 4;
  few.min_combinations = 5;
  auto some = split_switches(switch_graph("multi_switch_grayscale", 3), few);
  CHECK(some.size() == 5);
  std::set<std::string> rough_sources, colours;
  for (const auto& p : some) {
    for (const Edge& e : p.graph.edges())
      if (e.to_node == "out_r") rough_sources.insert(e.from_node);
    colours.insert(p.graph.find("red") ? "red" : "blue");
  }
  CHECK(rough_sources.size() == 3);
  CHECK(colours.size() == 2);
  // With k_b = 7 branches and min 5: 7 combinations.
  Graph wide;
  wide.add_node("ms", "multi_switch_grayscale").params["input_number"] = ParamValue::integer(7);
  for (int i = 1; i <= 7; ++i) {
    const std::string id = fmt::format("n{}", i);
    wide.add_node(id, "perlin_noise").params["scale"] = ParamValue::integer(i);
    wide.connect(id, "output", "ms", fmt::format("input_{}", i));
  }
  wide.add_node("out", "output_roughness");
  wide.connect("ms", "output", "out", "input");
  few.max_exhaustive = 2;
  CHECK(split_switches(wide, few).size() == 7);

  // A switch inside a branch another switch drops makes no difference: its graphs are kept once.
  Graph nested = switch_graph();
  nested.add_node("inner", "switch");
  nested.add_node("green", "gradient").params["gradientrgba"] =
      ParamValue::array({0, 0, 0.2, 0, 1, 1, 0.2, 0.9, 0.1, 1});
  nested.connect("noise", "output", "green", "input1");
  for (Edge& e : nested.edges())
    if (e.from_node == "blue" && e.to_node == "sw") e.from_node = "inner";
  nested.connect("blue", "output", "inner", "input_1");
  nested.connect("green", "output", "inner", "input_2");
  // red/inner x (inner: blue/green) x rough 2: red appears once per rough choice, not twice.
  CHECK(split_switches(nested).size() == 6);

  // No switches: the graph itself.
  auto one = split_switches(mgtest::example("wood"));
  REQUIRE(one.size() == 1);
  CHECK(one[0].label.empty());
}

TEST_CASE("graph sizes, limits and topology ids", "[dataset][topology]") {
  Graph g = cleanup_graph();
  GraphSize s = graph_size(g);
  CHECK(s.nodes == 11);
  CHECK(s.edges == 9);
  // Slots: every input and output of every node.
  int slots = 0;
  for (const Node& n : g.nodes()) {
    const NodeType& t = Registry::global().at(n.type);
    slots += static_cast<int>(t.inputs.size() + t.outputs.size());
  }
  CHECK(s.slots == slots);
  GraphLimits lim;
  CHECK(lim.admits(s));
  lim.max_nodes = 10;
  CHECK_FALSE(lim.admits(s));

  const std::string id = topology_id(g);
  CHECK(id.size() == 16);
  // Renamed nodes, other order, other parameter values: the same topology.
  Graph r;
  for (auto it = g.nodes().rbegin(); it != g.nodes().rend(); ++it) {
    Node& n = r.add_node("x_" + it->id, it->type);
    n.params = it->params;
  }
  for (const Edge& e : g.edges()) r.connect("x_" + e.from_node, e.from_slot, "x_" + e.to_node, e.to_slot);
  r.set_param("x_noise", "scale", ParamValue::integer(9));
  CHECK(topology_id(r) == id);
  // Another connection: another topology.
  Graph c = g;
  for (Edge& e : c.edges())
    if (e.to_node == "grad") e.from_node = "noise";
  CHECK(topology_id(c) != id);
}

TEST_CASE("augmentation draws around each graph's value with the seed's spreads", "[dataset][augment]") {
  // Statistics from graphs whose perlin scale spans 2..20 and whose blend opacity spans 0.1..0.9.
  ParamStatistics stats;
  std::vector<double> scales, opac;
  for (int i = 0; i < 10; ++i) {
    Graph g;
    g.add_node("n", "perlin_noise").params["scale"] = ParamValue::integer(2 + 2 * i);
    g.add_node("b", "blend").params["opacitymult"] = ParamValue::real(0.1 + 0.08 * i);
    scales.push_back(2 + 2 * i);
    opac.push_back(0.1 + 0.08 * i);
    stats.add(g);
  }
  auto sd = [](const std::vector<double>& v) {
    double m = 0, s2 = 0;
    for (double x : v) m += x;
    m /= v.size();
    for (double x : v) s2 += (x - m) * (x - m);
    return std::sqrt(s2 / (v.size() - 1));
  };
  auto e = stats.find("blend", "opacitymult", 0);
  REQUIRE(e);
  CHECK(e->count == 10);
  CHECK(e->std == Approx(sd(opac)).epsilon(1e-9));
  CHECK(stats.find("perlin_noise", "scale", 0)->std == Approx(sd(scales)).epsilon(1e-9));
  // The statistics survive JSON.
  ParamStatistics back = ParamStatistics::from_json(stats.to_json());
  CHECK(back.find("blend", "opacitymult", 0)->std == Approx(e->std).epsilon(1e-9));
  CHECK_THROWS_AS(ParamStatistics::from_json("[1, 2]"), ParseError);

  // One graph augmented many times: Normal(v, beta sigma) for reliable statistics, Uniform((1 +-
  // alpha) v) for a parameter too few graphs used (the blur here).
  Graph g;
  g.add_node("n", "perlin_noise").params["scale"] = ParamValue::integer(10);
  g.add_node("b", "blend").params["opacitymult"] = ParamValue::real(0.5);
  g.add_node("u", "blur").params["intensity"] = ParamValue::real(4.0);
  Graph one;
  one.add_node("u", "blur").params["intensity"] = ParamValue::real(4.0);
  stats.add(one);
  AugmentOptions ao;
  const int N = 4000;
  std::vector<double> o, s, bl;
  const NodeType& blend = Registry::global().at("blend");
  const NodeType& blur = Registry::global().at("blur");
  const NodeType& perlin = Registry::global().at("perlin_noise");
  for (int i = 0; i < N; ++i) {
    Graph a = augment(g, stats, ao, static_cast<std::uint64_t>(i));
    o.push_back(a.find("b")->param(blend, "opacitymult").values[0]);
    s.push_back(a.find("n")->param(perlin, "scale").values[0]);
    bl.push_back(a.find("u")->param(blur, "intensity").values[0]);
    CHECK(s.back() == std::round(s.back()));
  }
  auto mean = [](const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m += x;
    return m / v.size();
  };
  CHECK(mean(o) == Approx(0.5).margin(0.01));
  CHECK(sd(o) == Approx(0.2 * e->std).epsilon(0.06));
  CHECK(mean(s) == Approx(10.0).margin(0.15));
  CHECK(sd(s) == Approx(0.5 * sd(scales)).epsilon(0.08));  // rounding adds a little spread
  CHECK(mean(bl) == Approx(4.0).margin(0.02));
  CHECK(sd(bl) == Approx(0.06 * 4.0 / std::sqrt(3.0)).epsilon(0.06));
  CHECK(*std::min_element(bl.begin(), bl.end()) >= 4.0 * 0.94);
  CHECK(*std::max_element(bl.begin(), bl.end()) <= 4.0 * 1.06);
  // Deterministic for a seed, different across seeds.
  CHECK(augment(g, stats, ao, 5) == augment(g, stats, ao, 5));
  CHECK(augment(g, stats, ao, 5) != augment(g, stats, ao, 6));
}

TEST_CASE("colour words and captions describe the maps", "[dataset][caption]") {
  CHECK(colour_words(0.8, 0.1, 0.1) == "red");
  CHECK(colour_words(0.5, 0.5, 0.5) == "grey");
  CHECK(colour_words(0.02, 0.02, 0.02) == "black");
  CHECK(colour_words(0.95, 0.95, 0.95) == "white");
  CHECK(colour_words(0.4, 0.25, 0.1) == "brown");
  CHECK(colour_words(0.1, 0.2, 0.8) == "blue");
  CHECK(colour_words(0.15, 0.6, 0.2) == "green");
  Graph g = mgtest::example("rusted_metal");
  BaseGraph b;
  b.id = "rusted_metal";
  b.category = "rusted_metal";
  b.tags = {"corrosion", "steel"};
  b.graph = g;
  EvalOptions eo;
  eo.resolution = 64;
  Maps m = evaluate(g, eo);
  std::string c = caption(b, m);
  INFO(c);
  CHECK(c.rfind("rusted metal, rusted metal; ", 0) == 0);
  CHECK(c.find("corrosion") != std::string::npos);
  // Surface words follow the maps.
  Maps shiny = m;
  shiny.roughness = at::full_like(m.roughness, 0.1);
  shiny.metallic = at::ones_like(m.metallic);
  std::string s = caption(b, shiny);
  CHECK(s.find("glossy") != std::string::npos);
  CHECK(s.find("metallic") != std::string::npos);
}

TEST_CASE("the project's base graphs: 30+ named, categorised, tagged materials with switches", "[dataset][sources]") {
  std::vector<SourceProblem> problems;
  auto bases = load_base_graphs({mgtest::source_path("libmatgraph/data/base_graphs")}, &problems);
  for (const auto& p : problems) UNSCOPED_INFO(p.path << ": " << p.message);
  CHECK(problems.empty());
  CHECK(bases.size() >= 30);
  std::set<std::string> categories;
  int with_switches = 0;
  for (const auto& b : bases) {
    INFO(b.id);
    CHECK(b.graph.name == b.id);
    CHECK(!b.graph.description.empty());
    CHECK(b.tags.size() >= 3);
    CHECK(b.category != "other");
    categories.insert(b.category);
    std::set<std::string> usages;
    for (const Node& n : b.graph.nodes()) usages.insert(Registry::global().at(n.type).output_usage);
    for (const char* u : {"basecolor", "normal", "roughness", "metallic"}) CHECK(usages.count(u));
    with_switches += switches_of(b.graph).empty() ? 0 : 1;
  }
  CHECK(categories.size() >= 15);
  CHECK(with_switches >= 10);
  // Problems are reported, not thrown; a missing path is an error.
  fs::path bad = mgtest::temp_path("_badsrc");
  fs::create_directories(bad);
  std::ofstream(bad / "broken.json") << "{ not json";
  problems.clear();
  CHECK(load_base_graphs({bad.string()}, &problems).empty());
  CHECK(problems.size() == 1);
  CHECK_THROWS_AS(load_base_graphs({"/nonexistent/matgraph"}), IoError);
  CHECK(infer_category("Rusty_Metal_Plate") == "rusted_metal");
  CHECK(infer_category("brick_wall_clean") == "bricks");
  CHECK(infer_category("zzz") == "other");
}

TEST_CASE("a dataset build: counts, de-duplication, topology split, readable samples", "[dataset][build]") {
  const fs::path out = mgtest::temp_path("_ds_full");
  fs::remove_all(out);
  DatasetCounts c = build_dataset(small_options(out.string()));
  REQUIRE(c.complete);
  CHECK(c.units_total == 5);
  CHECK(c.steps.at("imported") == 5);
  CHECK(c.steps.at("variations rendered") == 5 * 4);
  CHECK(c.samples == c.steps.at("kept"));
  CHECK(c.samples == c.train + c.val);
  CHECK(c.samples + c.steps.at("dropped duplicates") + c.steps.at("dropped degenerate") +
            c.steps.at("dropped non-finite") ==
        c.steps.at("variations rendered"));
  CHECK(c.val > 0);
  CHECK(c.train > 0);

  Dataset train(out.string(), "train"), val(out.string(), "val"), all(out.string(), "all");
  CHECK(train.size() == c.train);
  CHECK(val.size() == c.val);
  CHECK(all.size() == c.samples);
  std::set<std::string> train_topo, val_topo;
  for (std::int64_t i = 0; i < train.size(); ++i) {
    DatasetSample s = train.at(i);
    CHECK(s.split == "train");
    train_topo.insert(s.topology_id);
    CHECK(s.condition.size(0) == 300);
    CHECK(s.image.sizes() == at::IntArrayRef{3, 16, 16});
    CHECK(check(s.graph).empty());
    CHECK(topology_id(s.graph) == s.topology_id);
    CHECK(!s.caption.empty());
  }
  for (std::int64_t i = 0; i < val.size(); ++i) {
    DatasetSample s = val.at(i);
    CHECK(s.split == "val");
    val_topo.insert(s.topology_id);
  }
  for (const auto& t : val_topo) CHECK(train_topo.count(t) == 0);
  CHECK(all.conditions().size(0) == c.samples);
  CHECK_THROWS_AS(train.at(train.size()), Error);
  CHECK_THROWS_AS(Dataset(out.string(), "test"), Error);

  // A different build into the same folder is refused, naming the setting.
  DatasetOptions other = small_options(out.string());
  other.variations = 5;
  CHECK_THROWS_WITH(build_dataset(other), Catch::Contains("variations"));

  // De-duplication: with (almost) no augmentation every variation repeats the graph's own.
  const fs::path dup = mgtest::temp_path("_ds_dup");
  fs::remove_all(dup);
  DatasetOptions d = small_options(dup.string());
  d.augment.alpha_float = d.augment.beta_float = d.augment.alpha_int = d.augment.beta_int = 1e-6;
  d.vary_seeds = false;
  DatasetCounts dc = build_dataset(d);
  CHECK(dc.samples == 5);  // one per graph
  CHECK(dc.steps.at("dropped duplicates") == 5 * 3);
  // And with the threshold at 0 nothing is a duplicate.
  fs::remove_all(dup);
  d.dedup_threshold = 0.0;
  CHECK(build_dataset(d).samples == 20);
}

TEST_CASE("degenerate variations are dropped", "[dataset][build]") {
  const fs::path src = mgtest::temp_path("_ds_black_src");
  fs::remove_all(src);
  fs::create_directories(src);
  Graph g;
  g.name = "black";
  g.add_node("c", "uniform").params["outputcolor"] = ParamValue::vec({0, 0, 0, 1});
  g.add_node("out", "output_basecolor");
  g.connect("c", "output", "out", "input");
  g.save((src / "black.json").string());
  Graph ok = mgtest::example("wood");
  ok.save((src / "wood.json").string());
  const fs::path out = mgtest::temp_path("_ds_black");
  fs::remove_all(out);
  DatasetOptions o = small_options(out.string());
  o.sources = {src.string()};
  DatasetCounts c = build_dataset(o);
  CHECK(c.steps.at("dropped degenerate") == 4);
  Dataset all(out.string(), "all");
  for (std::int64_t i = 0; i < all.size(); ++i) CHECK(all.at(i).base_id == "wood");
}

TEST_CASE("an interrupted build resumes to the identical result, and shards merge to it", "[dataset][resume]") {
  const fs::path full = mgtest::temp_path("_ds_ref"), cut = mgtest::temp_path("_ds_cut");
  fs::remove_all(full);
  fs::remove_all(cut);
  DatasetCounts ref = build_dataset(small_options(full.string()));
  REQUIRE(ref.complete);

  DatasetOptions o = small_options(cut.string());
  o.jobs = 1;
  o.progress = [](const DatasetProgress& p) { return p.units_done < 2; };  // stop after two units
  DatasetCounts first = build_dataset(o);
  CHECK_FALSE(first.complete);
  CHECK(first.units_done >= 2);
  CHECK(first.units_done < 5);
  CHECK_FALSE(fs::exists(cut / "manifest.json"));
  CHECK_THROWS_AS(Dataset(cut.string()), IoError);
  o.progress = nullptr;
  o.jobs = 2;
  DatasetCounts second = build_dataset(o);
  CHECK(second.complete);
  CHECK(second.samples == ref.samples);
  CHECK(part_files(cut) == part_files(full));

  // Shards 0/2 and 1/2 built apart, then merged: the same parts and counts.
  const fs::path s0 = mgtest::temp_path("_ds_s0"), s1 = mgtest::temp_path("_ds_s1"),
                 merged = mgtest::temp_path("_ds_merged");
  for (const auto& p : {s0, s1, merged}) fs::remove_all(p);
  DatasetOptions a = small_options(s0.string()), b = small_options(s1.string());
  a.shard_index = 0;
  a.shard_count = 2;
  b.shard_index = 1;
  b.shard_count = 2;
  DatasetCounts ca = build_dataset(a);
  CHECK(ca.units_total == 3);
  CHECK_THROWS_WITH(merge_datasets({s0.string()}, merged.string()), Catch::Contains("missing"));
  build_dataset(b);
  CHECK_THROWS_WITH(merge_datasets({s0.string(), s0.string()}, merged.string()), Catch::Contains("twice"));
  DatasetCounts m = merge_datasets({s0.string(), s1.string()}, merged.string());
  CHECK(m.samples == ref.samples);
  CHECK(m.steps == ref.steps);
  CHECK(part_files(merged) == part_files(full));
  CHECK(Dataset(merged.string(), "val").size() == ref.val);
  // Shards of another build do not merge.
  const fs::path alien = mgtest::temp_path("_ds_alien");
  fs::remove_all(alien);
  DatasetOptions x = small_options(alien.string());
  x.seed = 8;
  x.shard_index = 1;
  x.shard_count = 2;
  build_dataset(x);
  fs::remove_all(merged);
  CHECK_THROWS_WITH(merge_datasets({s0.string(), alien.string()}, merged.string()), Catch::Contains("seed"));
}

TEST_CASE("dataset settings are checked", "[dataset][build]") {
  DatasetOptions o = small_options(mgtest::temp_path("_ds_bad"));
  o.resolution = 100;
  CHECK_THROWS_WITH(build_dataset(o), Catch::Contains("power of two"));
  o = small_options(mgtest::temp_path("_ds_bad"));
  o.shard_index = 2;
  o.shard_count = 2;
  CHECK_THROWS_WITH(build_dataset(o), Catch::Contains("shard"));
  o = small_options(mgtest::temp_path("_ds_bad"));
  o.sources = {};
  CHECK_THROWS_WITH(build_dataset(o), Catch::Contains("sources"));
  o = small_options(mgtest::temp_path("_ds_bad"));
  o.encoder = "clip";
  CHECK_THROWS_AS(build_dataset(o), ModelError);
}
