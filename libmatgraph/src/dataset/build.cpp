// Building a dataset: the global preparation every shard repeats identically (load, clean, split,
// filter, statistics, topology split), then the shard's units (one per base graph: augment,
// evaluate, render, de-duplicate, encode, caption, write a part), in worker threads.
#include <ATen/ATen.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <set>

#include "core/workers.hpp"
#include "dataset/internal.hpp"
#include "matgraph/encode.hpp"
#include "matgraph/eval.hpp"
#include "matgraph/io.hpp"
#include "matgraph/render.hpp"

namespace matgraph {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace dataset_detail {

std::string part_stem(std::int64_t unit, const std::string& base_id) {
  std::string safe;
  for (char c : base_id) safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return fmt::format("{}/{:05d}-{}", kPartsDir, unit, safe);
}

}  // namespace dataset_detail

namespace {

using namespace dataset_detail;

// One split graph ready to be augmented.
struct Prepared {
  Graph graph;
  std::string variant, topology;
  GraphSize size;
  bool val = false;
};

struct Unit {
  std::int64_t index = 0;
  const BaseGraph* base = nullptr;
  std::vector<Prepared> graphs;
};

struct Plan {
  std::vector<BaseGraph> bases;
  std::vector<Unit> units;
  ParamStatistics stats;
  std::vector<SourceProblem> problems;
  json counts = json::object();  // global preparation counts, in pipeline order
  std::int64_t topologies = 0, val_topologies = 0;
};

bool power_of_two(int v) { return v > 0 && (v & (v - 1)) == 0; }

void check_options(const DatasetOptions& o) {
  if (o.sources.empty()) throw Error("dataset build: no sources (give folders or files of .sbs / .json graphs)");
  if (o.out.empty()) throw Error("dataset build: no output folder");
  if (o.variations < 1 || o.variations > 100000)
    throw Error(fmt::format("dataset build: variations {} outside 1..100000", o.variations));
  if (!power_of_two(o.resolution) || o.resolution < 16 || o.resolution > 4096)
    throw Error(fmt::format("dataset build: resolution {} is not a power of two in 16..4096", o.resolution));
  if (!power_of_two(o.image_resolution) || o.image_resolution < 8 || o.image_resolution > o.resolution)
    throw Error(fmt::format("dataset build: image resolution {} is not a power of two in 8..{}", o.image_resolution,
                            o.resolution));
  if (o.jobs < 1 || o.jobs > 256) throw Error(fmt::format("dataset build: jobs {} outside 1..256", o.jobs));
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw Error(fmt::format("dataset build: shard {}/{} is not i/N with 0 <= i < N", o.shard_index, o.shard_count));
  if (!(o.val_fraction >= 0.0 && o.val_fraction < 1.0))
    throw Error(fmt::format("dataset build: val fraction {} outside [0, 1)", o.val_fraction));
  if (!(o.dedup_threshold >= 0.0)) throw Error("dataset build: the de-duplication threshold must be >= 0");
  if (o.batch < 1 || o.batch > 1024) throw Error(fmt::format("dataset build: batch {} outside 1..1024", o.batch));
}

// What the preparation of all base graphs counted (the build record lists them).
struct PrepareCounts {
  std::int64_t cleaned = 0, with_switches = 0, split = 0, within = 0, dropped_outputs = 0, pruned = 0, levels = 0;
};

// Cleans base graph b and splits its switches; returns the split graphs within the size limits
// (recording a problem and returning none when the graph cannot be used).
std::vector<Prepared> prepare_base(const DatasetOptions& o, BaseGraph& b, Plan& p, PrepareCounts& n) {
  std::vector<Prepared> out;
  try {
    CleanupStats cs = clean_graph(b.graph);
    n.dropped_outputs += cs.dropped_outputs;
    n.pruned += cs.pruned_nodes;
    n.levels += cs.pruned_normal_levels;
  } catch (const Error& e) {
    p.problems.push_back({b.source, e.what()});
    return out;
  }
  ++n.cleaned;
  SplitOptions so = o.split;
  so.seed = mix(o.seed, fnv1a(b.id));
  if (!switches_of(b.graph).empty()) ++n.with_switches;
  std::vector<SplitGraph> parts;
  try {
    parts = split_switches(b.graph, so);
  } catch (const Error& e) {
    p.problems.push_back({b.source, fmt::format("switch split: {}", e.what())});
    return out;
  }
  n.split += static_cast<std::int64_t>(parts.size());
  for (auto& s : parts) {
    Prepared pr;
    pr.size = graph_size(s.graph);
    if (!o.limits.admits(pr.size)) continue;
    ++n.within;
    pr.topology = topology_id(s.graph);
    pr.variant = s.label;
    pr.graph = std::move(s.graph);
    p.stats.add(pr.graph);
    out.push_back(std::move(pr));
  }
  return out;
}

// Holds out whole topologies: sorted by a seeded hash, the first val_fraction of them.
std::set<std::string> validation_topologies(const DatasetOptions& o, const std::vector<std::vector<Prepared>>& per_base,
                                            Plan& p) {
  std::set<std::string> topo;
  for (const auto& v : per_base)
    for (const auto& pr : v) topo.insert(pr.topology);
  std::vector<std::pair<std::uint64_t, std::string>> order;
  for (const auto& t : topo) order.emplace_back(mix(o.seed ^ 0x5EEDull, fnv1a(t)), t);
  std::sort(order.begin(), order.end());
  std::size_t n_val = static_cast<std::size_t>(std::ceil(o.val_fraction * static_cast<double>(order.size())));
  if (o.val_fraction > 0.0 && order.size() >= 2) n_val = std::clamp<std::size_t>(n_val, 1, order.size() - 1);
  else n_val = 0;
  std::set<std::string> val;
  for (std::size_t i = 0; i < n_val; ++i) val.insert(order[i].second);
  p.topologies = static_cast<std::int64_t>(order.size());
  p.val_topologies = static_cast<std::int64_t>(n_val);
  return val;
}

Plan prepare(const DatasetOptions& o) {
  Plan p;
  p.bases = load_base_graphs(o.sources, &p.problems, o.lenient_sbs);
  const std::int64_t unreadable = static_cast<std::int64_t>(p.problems.size());
  std::int64_t lenient = 0;
  for (const auto& b : p.bases) lenient += b.lenient ? 1 : 0;
  PrepareCounts n;
  std::vector<std::vector<Prepared>> per_base(p.bases.size());
  for (std::size_t i = 0; i < p.bases.size(); ++i) per_base[i] = prepare_base(o, p.bases[i], p, n);
  const std::set<std::string> val = validation_topologies(o, per_base, p);

  for (std::size_t i = 0; i < p.bases.size(); ++i) {
    if (per_base[i].empty()) continue;
    Unit u;
    u.index = static_cast<std::int64_t>(p.units.size());
    u.base = &p.bases[i];
    u.graphs = std::move(per_base[i]);
    for (auto& pr : u.graphs) pr.val = val.count(pr.topology) > 0;
    p.units.push_back(std::move(u));
  }
  p.counts["source files"] = static_cast<std::int64_t>(p.bases.size()) + unreadable;
  p.counts["imported"] = static_cast<std::int64_t>(p.bases.size());
  p.counts["imported leniently"] = lenient;
  p.counts["with a PBR output"] = n.cleaned;
  p.counts["dropped outputs"] = n.dropped_outputs;
  p.counts["pruned nodes"] = n.pruned;
  p.counts["pruned normal-branch levels"] = n.levels;
  p.counts["graphs with switches"] = n.with_switches;
  p.counts["after switch split"] = n.split;
  p.counts["within size limits"] = n.within;
  p.counts["topologies"] = p.topologies;
  p.counts["validation topologies"] = p.val_topologies;
  return p;
}

json settings_of(const DatasetOptions& o, const Plan& p, const Encoder& enc) {
  json s;
  s["sources"] = o.sources;
  s["variations"] = o.variations;
  s["resolution"] = o.resolution;
  s["image_resolution"] = o.image_resolution;
  s["seed"] = o.seed;
  s["val_fraction"] = o.val_fraction;
  s["dedup_threshold"] = o.dedup_threshold;
  s["batch"] = o.batch;
  s["lenient_sbs"] = o.lenient_sbs;
  s["encoder"] = {{"name", enc.name()}, {"dim", enc.dim()}};
  if (!enc.weights_hash().empty()) s["encoder"]["weights_hash"] = enc.weights_hash();
  s["split"] = {{"min_combinations", o.split.min_combinations}, {"max_exhaustive", o.split.max_exhaustive}};
  s["limits"] = {
      {"max_nodes", o.limits.max_nodes}, {"max_edges", o.limits.max_edges}, {"max_slots", o.limits.max_slots}};
  s["augment"] = {{"alpha_float", o.augment.alpha_float},
                  {"beta_float", o.augment.beta_float},
                  {"alpha_int", o.augment.alpha_int},
                  {"beta_int", o.augment.beta_int},
                  {"min_count", o.augment.min_count}};
  s["vary_seeds"] = o.vary_seeds;
  // What the sources held: a change in any graph makes it a different build.
  std::uint64_t h = fnv1a("inputs");
  for (const auto& u : p.units)
    for (const auto& g : u.graphs) h = fnv1a(g.graph.to_json(), fnv1a(u.base->id, h));
  s["inputs_hash"] = fmt::format("{:016x}", h);
  s["library_version"] = version();
  return s;
}

// The de-duplication features of kept samples, in one growing matrix, so that the mean squared
// difference of a candidate to all of them is one matrix-vector product.
class FeatureBank {
 public:
  void add(const at::Tensor& f) {  // 1 x F
    if (!buf_.defined()) {
      buf_ = at::empty({64, f.size(1)}, f.options());
      sq_ = at::empty({64}, f.options());
    } else if (n_ == buf_.size(0)) {
      buf_ = at::cat({buf_, at::empty_like(buf_)}, 0);
      sq_ = at::cat({sq_, at::empty_like(sq_)}, 0);
    }
    buf_[n_].copy_(f[0]);
    sq_[n_] = f.pow(2).sum();
    ++n_;
  }
  // The smallest mean squared difference to a kept feature (infinity when there is none).
  double min_mse(const at::Tensor& f) const {
    if (n_ == 0) return std::numeric_limits<double>::infinity();
    at::Tensor k = buf_.narrow(0, 0, n_);
    at::Tensor d = (sq_.narrow(0, 0, n_) + f.pow(2).sum() - 2.0 * at::mv(k, f[0])) / static_cast<double>(f.size(1));
    return std::max(0.0, d.min().item<double>());  // (rounding can take an exact repeat below 0)
  }

 private:
  at::Tensor buf_, sq_;
  std::int64_t n_ = 0;
};

struct UnitResult {
  json part;  // the part's summary (counts, graphs)
  std::int64_t samples = 0, train = 0, val = 0, variations = 0;
};

// A part's counts, in the order its summary lists them.
constexpr const char* kUnitCounts[] = {"split graphs rendered",
                                       "split duplicates",
                                       "variations rendered",
                                       "dropped non-finite",
                                       "dropped degenerate",
                                       "dropped duplicates",
                                       "kept"};

// What a unit collects while its graphs are built.
struct UnitState {
  std::map<std::string, std::int64_t> c;  // kUnitCounts
  std::vector<json> lines_train, lines_val;
  std::vector<at::Tensor> cond_train, cond_val, img_train, img_val;
  FeatureBank kept_features;  // dedup features of kept samples
  FeatureBank split_first;    // dedup features of each kept split graph's own values
  json graphs = json::array();
  UnitState() {
    for (const char* k : kUnitCounts) c[k] = 0;
  }
};

// Everything about one unit, from augmentation to its files.
class UnitBuilder {
 public:
  UnitBuilder(const DatasetOptions& o, const Plan& p, const Encoder& enc, const std::string& settings_hash)
      : o_(o), p_(p), enc_(enc), hash_(settings_hash) {}

  using Tick = std::function<bool(std::int64_t, std::int64_t)>;

  // Returns false if cancelled (nothing written). `tick(variations)` reports progress and returns
  // false to cancel.
  bool build(const Unit& u, const Tick& tick, UnitResult& res) const {
    const auto t0 = std::chrono::steady_clock::now();
    const std::uint64_t unit_seed = mix(o_.seed, fnv1a(u.base->id));
    UnitState s;
    for (std::size_t k = 0; k < u.graphs.size(); ++k)
      if (!build_graph(u, k, unit_seed, tick, s)) return false;
    write_part(u, s, t0, res);
    return true;
  }

 private:
  // The variations of split graph k in batches: augment, evaluate, render, filter, keep.
  bool build_graph(const Unit& u, std::size_t k, std::uint64_t unit_seed, const Tick& tick, UnitState& s) const {
    const Prepared& pr = u.graphs[k];
    Evaluator ev(pr.graph);
    EvalOptions eo;
    eo.resolution = o_.resolution;
    std::int64_t kept_here = 0;
    bool split_dup = false;
    for (int start = 0; start < o_.variations && !split_dup; start += o_.batch) {
      const int n = std::min(o_.batch, o_.variations - start);
      const std::vector<Graph> vars = variations(pr, k, start, n, unit_seed);
      Maps maps;
      at::Tensor img;
      {
        at::NoGradGuard ng;
        maps = ev.evaluate(eo, stack_parameters(vars)).with_defaults(n, o_.resolution);
        img = render(maps);
      }
      s.c["variations rendered"] += n;
      const std::vector<std::int64_t> keep = select(maps, img, start, n, s, split_dup);
      if (!keep.empty()) kept_here += store(u, k, vars, maps, img, start, keep, s);
      if (!tick(n, static_cast<std::int64_t>(keep.size()))) return false;
    }
    if (!split_dup) ++s.c["split graphs rendered"];
    s.graphs.push_back(graph_summary(pr, kept_here));
    return true;
  }

  // Variations start .. start + n - 1 of split graph k (variation 0: the graph itself).
  std::vector<Graph> variations(const Prepared& pr, std::size_t k, int start, int n, std::uint64_t unit_seed) const {
    // One random-seed offset per batch (the graph's own values keep theirs).
    const std::int64_t offset =
        o_.vary_seeds ? static_cast<std::int64_t>(
                            mix(unit_seed, mix(k + 1, 0xB47C400ull + static_cast<std::uint64_t>(start))) % 1000000)
                      : 0;
    std::vector<Graph> vars;
    for (int i = 0; i < n; ++i) {
      const int v = start + i;
      vars.push_back(v == 0 ? pr.graph
                            : offset_seeds(augment(pr.graph, p_.stats, o_.augment,
                                                   mix(unit_seed, mix(k + 1, static_cast<std::uint64_t>(v)))),
                                           offset));
    }
    return vars;
  }

  // The batch indices to keep: finite, not degenerate, not a duplicate. Sets split_dup (and stops)
  // when the split graph itself duplicates an earlier split graph.
  std::vector<std::int64_t> select(const Maps& maps, const at::Tensor& img, int start, int n, UnitState& s,
                                   bool& split_dup) const {
    at::Tensor feat = at::cat({maps.basecolor, maps.normal, maps.roughness, maps.metallic}, 1).to(at::kFloat);
    // Maps compared at the build resolution (area-averaged down to 128 px at most, for memory).
    const std::int64_t dr = std::min<std::int64_t>(o_.resolution, 128);
    if (feat.size(-1) != dr) feat = at::adaptive_avg_pool2d(feat, {dr, dr});
    feat = feat.flatten(1);  // n x 8 dr^2
    std::vector<std::int64_t> keep;
    for (int i = 0; i < n; ++i) {
      const int v = start + i;
      at::Tensor f = feat.narrow(0, i, 1);
      if (!at::isfinite(f).all().item<bool>() || !at::isfinite(img.narrow(0, i, 1)).all().item<bool>()) {
        ++s.c["dropped non-finite"];
        continue;
      }
      if (degenerate(maps, img, i)) {
        ++s.c["dropped degenerate"];
        continue;
      }
      if (v == 0) {  // the split graph itself: a duplicate of another split graph drops the whole split
        if (o_.dedup_threshold > 0.0 && s.split_first.min_mse(f) < o_.dedup_threshold) {
          ++s.c["split duplicates"];
          split_dup = true;
          break;
        }
        s.split_first.add(f);
      }
      if (o_.dedup_threshold > 0.0 && s.kept_features.min_mse(f) < o_.dedup_threshold) {
        ++s.c["dropped duplicates"];
        continue;
      }
      s.kept_features.add(f);
      keep.push_back(i);
    }
    return keep;
  }

  // Encodes and captions the kept samples of a batch into the unit's lists; returns how many.
  std::int64_t store(const Unit& u, std::size_t k, const std::vector<Graph>& vars, const Maps& maps,
                     const at::Tensor& img, int start, const std::vector<std::int64_t>& keep, UnitState& s) const {
    const Prepared& pr = u.graphs[k];
    at::Tensor idx = at::tensor(keep, at::kLong);
    at::Tensor kimg = img.index_select(0, idx).to(at::kFloat);
    at::Tensor cond = enc_.encode(kimg);
    at::Tensor small = resize_image(kimg, o_.image_resolution);
    small = at::round(at::clamp(small, 0.0, 1.0) * 255.0).to(at::kByte);
    for (std::size_t j = 0; j < keep.size(); ++j) {
      const int i = static_cast<int>(keep[j]), v = start + i;
      json line;
      line["id"] = fmt::format("{}/{}/{}", u.base->id, k, v);
      line["base_id"] = u.base->id;
      line["topology_id"] = pr.topology;
      line["split"] = pr.val ? "val" : "train";
      line["variant"] = pr.variant;
      line["variation"] = v;
      auto caps = captions(*u.base, vars[static_cast<std::size_t>(i)], maps, i,
                           core_detail::mix(o_.seed, core_detail::fnv1a(line["id"].get<std::string>())));
      line["caption"] = caps.front();
      line["captions"] = caps;
      line["graph"] = json::parse(vars[static_cast<std::size_t>(i)].to_json());
      (pr.val ? s.lines_val : s.lines_train).push_back(std::move(line));
      (pr.val ? s.cond_val : s.cond_train).push_back(cond.narrow(0, static_cast<std::int64_t>(j), 1));
      (pr.val ? s.img_val : s.img_train).push_back(small.narrow(0, static_cast<std::int64_t>(j), 1));
    }
    return static_cast<std::int64_t>(keep.size());
  }

  static json graph_summary(const Prepared& pr, std::int64_t samples) {
    std::map<std::string, int> types;
    for (const Node& nd : pr.graph.nodes()) ++types[nd.type];
    json gj;
    gj["topology_id"] = pr.topology;
    gj["variant"] = pr.variant;
    gj["split"] = pr.val ? "val" : "train";
    gj["nodes"] = pr.size.nodes;
    gj["edges"] = pr.size.edges;
    gj["slots"] = pr.size.slots;
    gj["param_scalars"] = param_scalars(pr.graph);
    gj["types"] = types;
    gj["samples"] = samples;
    return gj;
  }

  // Writes the part's samples (.jsonl), tensors (.safetensors) and, last, its summary (.json).
  void write_part(const Unit& u, UnitState& s, std::chrono::steady_clock::time_point t0, UnitResult& res) const {
    // Train samples first, then validation ones, so a reader maps split indices by counts.
    std::vector<json> lines = std::move(s.lines_train);
    for (auto& l : s.lines_val) lines.push_back(std::move(l));
    std::vector<at::Tensor> conds = std::move(s.cond_train), imgs = std::move(s.img_train);
    conds.insert(conds.end(), s.cond_val.begin(), s.cond_val.end());
    imgs.insert(imgs.end(), s.img_val.begin(), s.img_val.end());
    s.c["kept"] = static_cast<std::int64_t>(lines.size());

    const std::string stem = (fs::path(o_.out) / part_stem(u.index, u.base->id)).string();
    std::string text;
    for (const auto& l : lines) text += l.dump() + "\n";
    write_text_atomic(stem + ".jsonl", text);
    if (!lines.empty())
      write_safetensors(stem + ".safetensors",
                        {{"condition", at::cat(conds, 0).contiguous()}, {"image", at::cat(imgs, 0).contiguous()}},
                        {{"format", "matgraph.dataset.part"}});
    res.samples = static_cast<std::int64_t>(lines.size());
    res.val = static_cast<std::int64_t>(s.lines_val.size());
    res.train = res.samples - res.val;
    res.variations = s.c["variations rendered"];
    json part;
    part["settings_hash"] = hash_;
    part["unit"] = u.index;
    part["base_id"] = u.base->id;
    part["source"] = u.base->source;
    part["category"] = u.base->category;
    part["file"] = part_stem(u.index, u.base->id);
    part["samples"] = res.samples;
    part["train"] = res.train;
    part["val"] = res.val;
    json cj = json::object();
    for (const char* k : kUnitCounts) cj[k] = s.c[k];
    part["counts"] = cj;
    part["graphs"] = s.graphs;
    part["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_text_atomic(stem + ".json", part.dump(1));  // written last: marks the unit done
    res.part = std::move(part);
  }

  static std::int64_t param_scalars(const Graph& g) {
    std::int64_t n = 0;
    for (const Node& nd : g.nodes()) {
      const NodeType* t = Registry::global().find(nd.type);
      if (!t) continue;
      n += 1;  // the node separator
      for (const ParamDef& d : t->params) n += static_cast<std::int64_t>(nd.param(*t, d.name).values.size());
    }
    return n;
  }

  static bool degenerate(const Maps& m, const at::Tensor& img, int i) {
    at::Tensor r = img.narrow(0, i, 1);
    if (r.max().item<double>() < 0.02) return true;                            // an all-black render
    if (m.basecolor.narrow(0, i, 1).max().item<double>() < 0.01) return true;  // black albedo
    for (const at::Tensor& t : {m.basecolor, m.normal, m.roughness, m.metallic}) {
      at::Tensor x = t.narrow(0, i, 1).flatten(2);
      if ((x.amax(2) - x.amin(2)).max().item<double>() > 2e-3) return false;  // something varies
    }
    return true;  // every map constant
  }

  const DatasetOptions& o_;
  const Plan& p_;
  const Encoder& enc_;
  std::string hash_;
};

json read_json_file(const std::string& path) {
  std::string text = read_text(path);
  try {
    return json::parse(text);
  } catch (const std::exception& e) {
    throw ParseError(fmt::format("'{}': {}", path, e.what()));
  }
}

}  // namespace

namespace dataset_detail {

// The manifest of a set of finished parts (used by build and merge).
json make_manifest(const json& build, const std::vector<json>& parts, bool complete) {
  json m;
  m["format"] = "matgraph.dataset";
  m["version"] = kDatasetFormatVersion;
  m["complete"] = complete;
  m["settings"] = build["settings"];
  m["settings_hash"] = build["settings_hash"];
  m["shard"] = build["shard"];
  json counts = build["prepare_counts"];
  std::map<std::string, std::int64_t> sums;
  std::vector<std::string> order;
  std::int64_t samples = 0, train = 0, val = 0;
  for (const auto& p : parts) {
    for (const auto& [k, v] : p["counts"].items()) {
      if (!sums.count(k)) order.push_back(k);
      sums[k] += v.get<std::int64_t>();
    }
    samples += p["samples"].get<std::int64_t>();
    train += p["train"].get<std::int64_t>();
    val += p["val"].get<std::int64_t>();
  }
  for (const auto& k : order) counts[k] = sums[k];
  m["counts"] = counts;
  m["samples"] = samples;
  m["train"] = train;
  m["val"] = val;
  m["problems"] = build["problems"];
  m["param_stats"] = build["param_stats"];
  json units = json::array();
  for (const auto& p : parts) {
    json u = p;
    u.erase("settings_hash");
    units.push_back(std::move(u));
  }
  m["units"] = units;
  return m;
}

json read_json(const std::string& path) { return read_json_file(path); }

void read_counts(const json& m, DatasetCounts& res) {
  for (const auto& [k, v] : m["counts"].items()) {
    res.step_order.push_back(k);
    res.steps[k] = v.get<std::int64_t>();
  }
  res.samples = m["samples"].get<std::int64_t>();
  res.train = m["train"].get<std::int64_t>();
  res.val = m["val"].get<std::int64_t>();
}

}  // namespace dataset_detail

namespace {

json build_record(const DatasetOptions& opts, const Plan& plan, const json& settings, const std::string& hash) {
  json build;
  build["format"] = "matgraph.dataset.build";
  build["settings"] = settings;
  build["settings_hash"] = hash;
  build["shard"] = {{"index", opts.shard_index}, {"count", opts.shard_count}};
  build["prepare_counts"] = plan.counts;
  json probs = json::array();
  for (const auto& pr : plan.problems) probs.push_back({{"source", pr.path}, {"problem", pr.message}});
  build["problems"] = probs;
  build["param_stats"] = json::parse(plan.stats.to_json());
  json unit_list = json::array();
  for (const auto& u : plan.units) unit_list.push_back({{"index", u.index}, {"base_id", u.base->id}});
  build["units"] = unit_list;
  return build;
}

// Creates the output folder and its build record, or checks that the folder holds this very build
// (same settings and shard) so that an interrupted run resumes.
void claim_folder(const DatasetOptions& opts, const json& settings, const std::string& hash, const json& build) {
  const fs::path out(opts.out);
  std::error_code ec;
  fs::create_directories(out / kPartsDir, ec);
  if (ec) throw IoError(fmt::format("cannot create '{}': {}", (out / kPartsDir).string(), ec.message()));
  const std::string build_path = (out / kBuildFile).string();
  if (fs::exists(build_path)) {
    json old = read_json_file(build_path);
    if (old.value("settings_hash", "") != hash || old["shard"] != build["shard"]) {
      std::string what = "the shard";
      for (const auto& [k, v] : settings.items())
        if (!old["settings"].contains(k) || old["settings"][k] != v) {
          what = "setting '" + k + "'";
          break;
        }
      throw Error(fmt::format("'{}' holds a different dataset build ({} differs); use another folder or delete it",
                              opts.out, what));
    }
  } else if (fs::exists(out / kManifest)) {
    throw Error(fmt::format("'{}' holds a merged dataset; build into another folder", opts.out));
  } else {
    write_text_atomic(build_path, build.dump(1));
  }
}

// The shard's units: those still to build, and the parts an earlier, interrupted run finished.
struct Shard {
  std::vector<const Unit*> todo;
  std::map<std::int64_t, json> done;
  std::int64_t var_total = 0, var_done = 0, samples_done = 0;
  std::int64_t units = 0;
};

Shard scan_shard(const DatasetOptions& opts, const Plan& plan, const std::string& hash) {
  const fs::path out(opts.out);
  Shard s;
  for (const auto& u : plan.units) {
    if (u.index % opts.shard_count != opts.shard_index) continue;
    ++s.units;
    const std::int64_t vars = static_cast<std::int64_t>(u.graphs.size()) * opts.variations;
    s.var_total += vars;
    const std::string marker = (out / (part_stem(u.index, u.base->id) + ".json")).string();
    if (fs::exists(marker)) {
      try {
        json pj = read_json_file(marker);
        if (pj.value("settings_hash", "") == hash) {
          s.var_done += pj["counts"]["variations rendered"].get<std::int64_t>();
          s.samples_done += pj["samples"].get<std::int64_t>();
          s.done[u.index] = std::move(pj);
          continue;
        }
      } catch (const Error&) {
      }
    }
    s.todo.push_back(&u);
  }
  if (!s.done.empty()) logger()->info("dataset build: resuming, {} of {} units already built", s.done.size(), s.units);
  return s;
}

// Builds the units still to do on opts.jobs workers, adding their parts to shard.done; stops early
// when the progress callback says so.
void build_units(const DatasetOptions& opts, const Plan& plan, const Encoder& enc, const std::string& hash,
                 Shard& shard, std::chrono::steady_clock::time_point t0) {
  DatasetProgress prog;
  prog.units_total = shard.units;
  prog.units_done = static_cast<std::int64_t>(shard.done.size());
  prog.variations_total = shard.var_total;
  prog.variations_done = shard.var_done;
  prog.samples = shard.samples_done;
  std::mutex mu;
  std::atomic<bool> stop{false};
  UnitBuilder ub(opts, plan, enc, hash);
  auto elapsed = [&t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  // (for_each_parallel gives every worker one intra-op thread whatever the job count, so results
  // do not depend on it)
  core_detail::for_each_parallel(shard.todo.size(), opts.jobs, [&](std::size_t i) {
    const Unit& u = *shard.todo[i];
    try {
      UnitResult r;
      auto tick = [&](std::int64_t vars, std::int64_t kept) {
        std::lock_guard<std::mutex> lock(mu);
        prog.variations_done += vars;
        prog.samples += kept;
        prog.elapsed_s = elapsed();
        if (stop) return false;
        if (opts.progress && !opts.progress(prog)) stop = true;
        return !stop.load();
      };
      if (!ub.build(u, tick, r)) return false;
      std::lock_guard<std::mutex> lock(mu);
      shard.done[u.index] = r.part;
      ++prog.units_done;
      // Variations a split duplicate skipped never ran: count them as done for the ETA.
      prog.variations_done += static_cast<std::int64_t>(u.graphs.size()) * opts.variations - r.variations;
      prog.elapsed_s = elapsed();
      if (opts.progress && !opts.progress(prog)) stop = true;
      return !stop.load();
    } catch (...) {
      stop = true;  // the other workers stop at their next tick
      throw;
    }
  });
}

}  // namespace

DatasetCounts build_dataset(const DatasetOptions& opts) {
  const auto t0 = std::chrono::steady_clock::now();
  check_options(opts);
  auto enc = make_encoder(opts.encoder, EncoderOptions{opts.encoder_weights});
  Plan plan = prepare(opts);
  if (plan.units.empty())
    throw Error("dataset build: no usable base graph in the sources (see the problems listed in the log)");
  const json settings = settings_of(opts, plan, *enc);
  const std::string hash = fmt::format("{:016x}", fnv1a(settings.dump()));
  const json build = build_record(opts, plan, settings, hash);
  claim_folder(opts, settings, hash, build);
  Shard shard = scan_shard(opts, plan, hash);
  build_units(opts, plan, *enc, hash, shard, t0);

  DatasetCounts res;
  res.units_total = shard.units;
  res.units_done = static_cast<std::int64_t>(shard.done.size());
  res.complete = res.units_done == shard.units;
  res.cancelled = !res.complete;
  res.problems = plan.problems;
  std::vector<json> parts;
  for (auto& [i, pj] : shard.done) parts.push_back(pj);
  json m = make_manifest(build, parts, res.complete && opts.shard_count == 1);
  read_counts(m, res);
  if (res.complete) write_text_atomic((fs::path(opts.out) / kManifest).string(), m.dump(1));
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace matgraph
