// `matgraph optimize`: fit a graph's parameters to a target image and write the fitted material.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "matgraph/io.hpp"
#include "matgraph/optim.hpp"

namespace matgraph::cli {

namespace {

// The optimisation's progress line (shared drawing: cli/progress.hpp).
class ProgressBar {
 public:
  explicit ProgressBar(bool quiet) : line_(quiet) {}
  bool operator()(const OptimizeProgress& p) {
    const double rate = p.elapsed_s > 0 ? p.step / p.elapsed_s : 0.0;
    const double eta = rate > 0 ? (p.steps - p.step) / rate : 0.0;
    line_.show(fmt::format("optimize {} {}/{}  loss {:.5g}  best {:.5g}  {:.1f} steps/s  ETA {}",
                           bar(p.steps ? double(p.step) / p.steps : 1.0), p.step, p.steps, p.loss, p.best_loss, rate,
                           hms(eta)),
               p.step == p.steps || p.step == 1);
    return true;
  }
  void finish() { line_.finish(); }

 private:
  ProgressLine line_;
};

struct OptimizeArgs {
  std::string graph, target, out, loss = "default", vgg;
  int steps = 300, res = 256, save_res = 0, search_rounds = 0, patience = 60;
  double lr = 0.01;
  std::int64_t seed = 0;
  bool lenient = false, quiet = false;
};

OptimizeOptions optimize_options(const OptimizeArgs& a) {
  OptimizeOptions oo;
  oo.steps = a.steps;
  oo.resolution = a.res;
  oo.loss = a.loss;
  oo.loss_options.vgg_weights = a.vgg;
  oo.learning_rate = a.lr;
  oo.search_rounds = a.search_rounds;
  oo.patience = a.patience;
  oo.seed = a.seed;
  return oo;
}

void write_loss_csv(const std::string& path, const std::vector<double>& losses) {
  std::ofstream csv(path);
  csv << "step,loss\n";
  for (std::size_t i = 0; i < losses.size(); ++i) csv << i << "," << fmt::format("{:.8g}", losses[i]) << "\n";
  if (!csv) throw IoError(fmt::format("cannot write '{}'", path));
}

void run_optimize(const OptimizeArgs& a) {
  namespace fs = std::filesystem;
  const Graph g = load_any_graph(a.graph, a.lenient);
  const at::Tensor target = read_image(a.target);
  OptimizeOptions oo = optimize_options(a);
  ProgressBar bar(a.quiet);
  oo.progress = [&bar](const OptimizeProgress& p) { return bar(p); };
  const OptimizeResult r = optimize(g, target, oo);
  bar.finish();

  // The fitted material, and the comparison at the written resolution.
  const int save_res = a.save_res > 0 ? a.save_res : a.res;
  EvalOptions eo;
  eo.resolution = save_res;
  const Maps after = Evaluator(r.graph).evaluate(eo);
  const at::Tensor after_img = render(after);
  const auto files = save_material(a.out, r.graph, after, after_img);
  const at::Tensor before_img = render(Evaluator(g).evaluate(eo));
  const std::string cmp = (fs::path(a.out) / "comparison.png").string();
  const nlohmann::ordered_json sheet_tiles = write_contact_sheet(
      cmp, {prepare_target(target, save_res), before_img, after_img}, 3, 4,
      {"target", fmt::format("before ({:.4g})", r.initial_loss), fmt::format("after ({:.4g})", r.best_loss)},
      {a.target, a.graph, "render.png"});
  const std::string curve = (fs::path(a.out) / "loss.png").string();
  write_image(curve, line_plot({{a.loss + " loss", r.losses}}, "loss per step", /*log_y=*/true));
  write_loss_csv((fs::path(a.out) / "loss.csv").string(), r.losses);
  nlohmann::json rep = {{"graph", a.graph},
                        {"target", a.target},
                        {"loss", a.loss},
                        {"resolution", a.res},
                        {"steps", r.steps},
                        {"initial_loss", r.initial_loss},
                        {"best_loss", r.best_loss},
                        {"best_step", r.best_step},
                        {"early_stopped", r.early_stopped},
                        {"seconds", r.seconds},
                        {"parameters", r.parameters},
                        {"search", r.search_log},
                        {"comparison", {{"file", "comparison.png"}, {"resolution", save_res}, {"tiles", sheet_tiles}}}};
  write_text_atomic((fs::path(a.out) / "report.json").string(), rep.dump(2) + "\n");

  std::cout << fmt::format("optimized {} against {}: loss {:.5g} -> {:.5g} ({:.1f}x) in {} steps, {:.1f} s -> {}\n",
                           a.graph, a.target, r.initial_loss, r.best_loss,
                           r.best_loss > 0 ? r.initial_loss / r.best_loss : 0.0, r.steps, r.seconds, a.out);
  for (const auto& s : r.search_log) std::cout << "  search " << s << "\n";
  std::cout << "  " << cmp << "\n  " << curve << "\n";
  for (const auto& f : files) std::cout << "  " << f << "\n";
}

}  // namespace

void add_optimize_command(CLI::App& app) {
  auto o = std::make_shared<OptimizeArgs>();
  auto* cmd = app.add_subcommand("optimize", "Fit a graph's continuous parameters to a target image (MATch-style)");
  cmd->add_option("graph", o->graph, "Graph file: matgraph JSON or Substance .sbs")->required();
  cmd->add_option("--target", o->target, "Target image (PNG, JPEG, EXR, TIFF; centre square crop is used)")->required();
  cmd->add_option("-o,--out", o->out, "Output directory (created if needed)")->required();
  cmd->add_option("--steps", o->steps, "Gradient steps at most")->check(CLI::Range(0, 1000000))->capture_default_str();
  cmd->add_option("--res", o->res, "Optimisation resolution (power of two, 16..4096)")->capture_default_str();
  cmd->add_option("--save-res", o->save_res, "Resolution of the written maps (default: --res)");
  cmd->add_option("--loss", o->loss, "default (weight-free), vgg (needs --vgg-weights), swd, l1")
      ->check(CLI::IsMember({"default", "vgg", "swd", "l1"}))
      ->capture_default_str();
  cmd->add_option("--vgg-weights", o->vgg, "torchvision vgg19 state dict as safetensors (vgg loss; features for swd)");
  cmd->add_option("--lr", o->lr, "Adam learning rate in the normalised [0,1] space")->capture_default_str();
  cmd->add_option("--search-rounds", o->search_rounds,
                  "Discrete search rounds (seeds, tiling counts) between gradient phases")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option("--patience", o->patience, "Early stop after this many steps without improvement (0: never)")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the search and of the loss")->capture_default_str();
  cmd->add_flag("--lenient", o->lenient, ".sbs only: substitute fallbacks for unsupported nodes");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress bar");
  cmd->callback([o] { run_optimize(*o); });
}

}  // namespace matgraph::cli
