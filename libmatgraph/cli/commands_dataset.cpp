// `matgraph dataset build | merge | stats`: the dataset pipeline from the command line.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <random>
#include <thread>

#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "matgraph/dataset.hpp"
#include "matgraph/encode.hpp"
#include "matgraph/io.hpp"
#include "matgraph/losses.hpp"

namespace matgraph::cli {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// The build's progress line (shared drawing and Ctrl-C flag: cli/progress.hpp).
class BuildBar {
 public:
  explicit BuildBar(bool quiet) : line_(quiet) {}
  bool operator()(const DatasetProgress& p) {
    if (g_interrupted) return false;
    if (first_) {
      start_done_ = p.variations_done;
      first_ = false;
    }
    const double frac =
        p.variations_total ? static_cast<double>(p.variations_done) / static_cast<double>(p.variations_total) : 1.0;
    const double rate = p.elapsed_s > 0 ? static_cast<double>(p.variations_done - start_done_) / p.elapsed_s : 0.0;
    const double eta = rate > 0 ? static_cast<double>(p.variations_total - p.variations_done) / rate : -1.0;
    line_.show(fmt::format("dataset {} {:3.0f}%  units {}/{}  samples {}  {:.1f} renders/s  elapsed {}  ETA {}",
                           bar(frac), 100.0 * frac, p.units_done, p.units_total, p.samples, rate, hms(p.elapsed_s),
                           eta < 0 ? "?" : hms(eta)),
               p.units_done == p.units_total);
    return true;
  }
  void finish() { line_.finish(); }

 private:
  ProgressLine line_;
  bool first_ = true;
  std::int64_t start_done_ = 0;
};

void print_counts(const DatasetCounts& c) {
  for (const auto& k : c.step_order) std::cout << fmt::format("  {:<30} {:>9}\n", k, c.steps.at(k));
  std::cout << fmt::format("  {:<30} {:>9}\n  {:<30} {:>9}\n  {:<30} {:>9}\n", "samples", c.samples, "train", c.train,
                           "val", c.val);
}

std::pair<int, int> parse_shard(const std::string& s) {
  const auto slash = s.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    const int i = std::stoi(s.substr(0, slash)), n = std::stoi(s.substr(slash + 1));
    if (n < 1 || i < 0 || i >= n) throw std::out_of_range("range");
    return {i, n};
  } catch (const std::exception&) {
    throw Error(fmt::format("--shard '{}' is not i/N with 0 <= i < N (e.g. 0/4)", s));
  }
}

void add_build(CLI::App& parent) {
  struct Opts {
    std::vector<std::string> sources;
    std::string out, shard = "0/1", encoder = "texture", encoder_weights;
    int variations = 100, res = 256, image_res = 64, jobs = 0, batch = 8;
    std::uint64_t seed = 0;
    double val = 0.1, dedup = 0.01;
    bool quiet = false, strict = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = parent.add_subcommand("build", "Build (or resume) a dataset from .sbs and .json base graphs");
  cmd->add_option("--sources", o->sources, "Folders (searched recursively) or files of .sbs / .json graphs")
      ->required();
  cmd->add_option("-o,--out", o->out, "Dataset folder (an interrupted build there resumes)")->required();
  cmd->add_option("--variations", o->variations, "Parameter sets per split graph (the first is the graph's own)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--res", o->res, "Evaluation and render resolution")->capture_default_str();
  cmd->add_option("--image-res", o->image_res, "Stored render size")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "Worker threads (default: all cores)")->check(CLI::Range(0, 256));
  cmd->add_option("--shard", o->shard,
                  "Build only shard i of N (units i, i+N, ...); merge the shards with `dataset merge`")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the split, augmentation and validation choice")->capture_default_str();
  cmd->add_option("--val", o->val, "Share of topologies held out for validation")
      ->check(CLI::Range(0.0, 0.99))
      ->capture_default_str();
  cmd->add_option("--dedup", o->dedup, "Mean squared map difference below which a sample is a duplicate")
      ->capture_default_str();
  cmd->add_option("--batch", o->batch, "Variations evaluated together")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  cmd->add_option("--encoder", o->encoder, "Condition encoder")->capture_default_str();
  cmd->add_option("--encoder-weights", o->encoder_weights,
                  "Weights file of a learned encoder (default: the embedded weights)");
  cmd->add_flag("--strict-sbs", o->strict, "Skip .sbs files that import only with fallbacks");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress bar");
  cmd->callback([o] {
    DatasetOptions d;
    d.sources = o->sources;
    d.out = o->out;
    d.variations = o->variations;
    d.resolution = o->res;
    d.image_resolution = o->image_res;
    d.jobs = o->jobs > 0 ? o->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::tie(d.shard_index, d.shard_count) = parse_shard(o->shard);
    d.seed = o->seed;
    d.val_fraction = o->val;
    d.dedup_threshold = o->dedup;
    d.batch = o->batch;
    d.encoder = o->encoder;
    d.encoder_weights = o->encoder_weights;
    d.lenient_sbs = !o->strict;
    BuildBar bar(o->quiet);
    d.progress = [&bar](const DatasetProgress& p) { return bar(p); };
    install_interrupt_handler();
    DatasetCounts c;
    try {
      c = build_dataset(d);
    } catch (...) {
      bar.finish();
      throw;
    }
    bar.finish();
    for (const auto& p : c.problems) std::cerr << "  skipped " << p.path << ": " << p.message << "\n";
    if (!c.complete) {
      std::cout << fmt::format("interrupted: {} of {} units built in {}; run the same command again to resume\n",
                               c.units_done, c.units_total, o->out);
      throw Error("dataset build interrupted");
    }
    std::cout << fmt::format("built {} samples ({} train, {} val) from {} units in {:.1f} s -> {}{}\n", c.samples,
                             c.train, c.val, c.units_total, c.seconds, o->out,
                             d.shard_count > 1
                                 ? fmt::format(" (shard {}/{}: merge all shards with `matgraph dataset merge`)",
                                               d.shard_index, d.shard_count)
                                 : "");
    print_counts(c);
  });
}

void add_merge(CLI::App& parent) {
  struct Opts {
    std::vector<std::string> shards;
    std::string out;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = parent.add_subcommand("merge", "Merge the shard folders of one build into one dataset");
  cmd->add_option("shards", o->shards, "Shard folders (all N shards of one build)")->required();
  cmd->add_option("-o,--out", o->out, "New dataset folder")->required();
  cmd->callback([o] {
    DatasetCounts c = merge_datasets(o->shards, o->out);
    std::cout << fmt::format("merged {} shards: {} samples ({} train, {} val) -> {}\n", o->shards.size(), c.samples,
                             c.train, c.val, o->out);
    print_counts(c);
  });
}

// Histogram bins of width `w` as bar-chart rows ("40-49").
std::vector<std::pair<std::string, double>> histogram(const std::vector<std::pair<std::int64_t, std::int64_t>>& values,
                                                      std::int64_t w) {
  std::map<std::int64_t, double> bins;
  for (const auto& [v, n] : values) bins[v / w] += static_cast<double>(n);
  std::vector<std::pair<std::string, double>> out;
  if (bins.empty()) return out;
  for (std::int64_t b = bins.begin()->first; b <= bins.rbegin()->first; ++b)
    out.emplace_back(fmt::format("{}-{}", b * w, b * w + w - 1), bins.count(b) ? bins[b] : 0.0);
  return out;
}

// The files `dataset stats` writes, in the order it lists them.
struct StatsFiles {
  fs::path out;
  std::vector<std::string> written;
  void save(const std::string& name, const at::Tensor& img) {
    const std::string p = (out / name).string();
    write_image(p, img);
    written.push_back(p);
  }
};

// Bar charts of node types, categories and sequence lengths, per graph weighted by the samples
// each split graph kept; prints the categories.
void write_figures(const json& m, StatsFiles& files) {
  std::map<std::string, double> types, categories;
  std::vector<std::pair<std::int64_t, std::int64_t>> nodes, node_seq, edge_seq, param_seq;
  for (const auto& u : m["units"]) {
    categories[u.value("category", "other")] += u["samples"].get<double>();
    for (const auto& g : u["graphs"]) {
      const std::int64_t n = g["samples"].get<std::int64_t>();
      if (n == 0) continue;
      for (const auto& [t, c] : g["types"].items()) types[t] += c.get<double>() * static_cast<double>(n);
      nodes.emplace_back(g["nodes"].get<std::int64_t>(), n);
      node_seq.emplace_back(g["nodes"].get<std::int64_t>() + 2, n);
      edge_seq.emplace_back(2 * g["edges"].get<std::int64_t>() + 2, n);
      param_seq.emplace_back(g["param_scalars"].get<std::int64_t>() + 2, n);
    }
  }
  std::vector<std::pair<std::string, double>> tv(types.begin(), types.end());
  std::sort(tv.begin(), tv.end(),
            [](auto& a, auto& b) { return a.second > b.second || (a.second == b.second && a.first < b.first); });
  if (tv.size() > 60) tv.resize(60);
  std::vector<std::pair<std::string, double>> cv(categories.begin(), categories.end());
  std::sort(cv.begin(), cv.end(), [](auto& a, auto& b) { return a.second > b.second; });
  std::cout << "  categories (samples):";
  for (const auto& [c, n] : cv) std::cout << fmt::format(" {} {:.0f},", c, n);
  std::cout << "\n";
  if (!tv.empty()) files.save("node_types.png", bar_chart(tv, "node types: occurrences over all samples (top 60)"));
  if (!cv.empty()) files.save("categories.png", bar_chart(cv, "samples per category"));
  if (!nodes.empty()) {
    files.save("nodes_per_graph.png", bar_chart(histogram(nodes, 5), "nodes per graph (samples)"));
    files.save("sequence_nodes.png", bar_chart(histogram(node_seq, 5), "node sequence length, tokens (samples)"));
    files.save("sequence_edges.png", bar_chart(histogram(edge_seq, 10), "edge sequence length, tokens (samples)"));
    files.save("sequence_params.png",
               bar_chart(histogram(param_seq, 50), "parameter sequence length, tokens (samples)"));
  }
}

// A contact sheet of `count` random samples (in dataset order); the report records which sample
// ("sample I": index I of the split "all") each tile shows.
void write_sample_sheet(const Dataset& all, int count, std::mt19937_64& rng, StatsFiles& files, json& report) {
  const std::int64_t n = all.size();
  std::vector<std::int64_t> idx(static_cast<std::size_t>(n));
  std::iota(idx.begin(), idx.end(), 0);
  std::shuffle(idx.begin(), idx.end(), rng);
  idx.resize(static_cast<std::size_t>(std::min<std::int64_t>(n, count)));
  std::sort(idx.begin(), idx.end());
  std::vector<at::Tensor> imgs;
  std::vector<std::string> labels, shows;
  for (std::int64_t i : idx) {
    DatasetSample s = all.at(i);
    imgs.push_back(resize_image(s.image, 128));
    labels.push_back(s.base_id.substr(0, 20));
    shows.push_back(fmt::format("sample {}", i));
  }
  const fs::path path = files.out / "contact_sheet.png";
  report["contact_sheet"] = {{"file", "contact_sheet.png"},
                             {"tiles", write_contact_sheet(path.string(), imgs, 8, 4, labels, shows)}};
  files.written.push_back(path.string());
}

// The encoder's leave-one-out retrieval recall over (at most `max` random) samples, labelled by
// base graph; printed and added to the report.
void report_retrieval(const Dataset& all, const json& m, std::int64_t max, std::mt19937_64& rng, json& report) {
  const std::int64_t n = all.size();
  at::Tensor cond = all.conditions();
  std::vector<std::string> ids = all.base_ids();
  std::vector<std::int64_t> pick(static_cast<std::size_t>(n));
  std::iota(pick.begin(), pick.end(), 0);
  if (n > max) {
    std::shuffle(pick.begin(), pick.end(), rng);
    pick.resize(static_cast<std::size_t>(max));
    std::sort(pick.begin(), pick.end());
  }
  std::map<std::string, std::int64_t> label_of;
  std::vector<std::int64_t> labels;
  for (std::int64_t i : pick)
    labels.push_back(label_of.emplace(ids[static_cast<std::size_t>(i)], label_of.size()).first->second);
  at::Tensor sel = cond.index_select(0, at::tensor(pick, at::kLong));
  auto r = retrieval_recall(sel, labels, {1, 5});
  std::cout << fmt::format(
      "  encoder '{}' retrieval over {} samples ({} base graphs): recall@1 {:.3f}, recall@5 {:.3f}\n",
      m["settings"]["encoder"]["name"].get<std::string>(), pick.size(), label_of.size(), r[0], r[1]);
  report["retrieval"] = {{"encoder", m["settings"]["encoder"]},
                         {"samples", pick.size()},
                         {"base_graphs", label_of.size()},
                         {"recall_at_1", r[0]},
                         {"recall_at_5", r[1]}};
}

void add_stats(CLI::App& parent) {
  struct Opts {
    std::string dir, out;
    int sheet = 48;
    std::int64_t recall_max = 30000;
    std::uint64_t seed = 0;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd =
      parent.add_subcommand("stats", "Print a dataset's counts; write plots, a contact sheet and retrieval figures");
  cmd->add_option("dir", o->dir, "Dataset folder")->required();
  cmd->add_option("-o,--out", o->out, "Folder for the plots (default: DIR/stats)");
  cmd->add_option("--sheet", o->sheet, "Random samples on the contact sheet")
      ->check(CLI::Range(0, 400))
      ->capture_default_str();
  cmd->add_option("--recall-max", o->recall_max, "Measure retrieval on at most this many samples (0: skip)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed for the sample choices")->capture_default_str();
  cmd->callback([o] {
    Dataset all(o->dir, "all");
    const json m = json::parse(all.manifest_json());
    StatsFiles files{o->out.empty() ? fs::path(o->dir) / "stats" : fs::path(o->out), {}};
    std::error_code ec;
    fs::create_directories(files.out, ec);
    if (ec) throw IoError(fmt::format("cannot create '{}': {}", files.out.string(), ec.message()));
    json report;
    std::cout << fmt::format("dataset {}: {} samples ({} train, {} val), {} units, format version {}\n", o->dir,
                             m["samples"].get<std::int64_t>(), m["train"].get<std::int64_t>(),
                             m["val"].get<std::int64_t>(), m["units"].size(), m["version"].get<int>());
    for (const auto& [k, v] : m["counts"].items())
      std::cout << fmt::format("  {:<30} {:>9}\n", k, v.get<std::int64_t>());
    report["counts"] = m["counts"];
    write_figures(m, files);
    std::mt19937_64 rng(o->seed);
    if (o->sheet > 0 && all.size() > 0) write_sample_sheet(all, o->sheet, rng, files, report);
    if (o->recall_max > 1 && all.size() > 1) report_retrieval(all, m, o->recall_max, rng, report);
    report["samples"] = m["samples"];
    report["train"] = m["train"];
    report["val"] = m["val"];
    const std::string rp = (files.out / "stats.json").string();
    std::ofstream(rp) << report.dump(2) << "\n";
    files.written.push_back(rp);
    for (const auto& w : files.written) std::cout << "  " << w << "\n";
  });
}

}  // namespace

void add_dataset_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("dataset", "Build, merge and inspect datasets of rendered graph variations");
  cmd->require_subcommand(1);
  add_build(*cmd);
  add_merge(*cmd);
  add_stats(*cmd);
}

}  // namespace matgraph::cli
