// `matgraph train`: the three generative models from a dataset folder.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "matgraph/models.hpp"

namespace matgraph::cli {

namespace {

struct TrainArgs {
  TrainOptions o;
  std::string model = "all";
  std::string keep = "best";
  int node_epochs = 0, edge_epochs = 0, param_epochs = 0;
  std::vector<std::string> block_dropout;
  bool quiet = false;
};

// "BEGIN:END:P" -> a ConditionBlockDropout (range checks: train()).
ConditionBlockDropout parse_block_dropout(const std::string& s) {
  ConditionBlockDropout d;
  char c1 = 0, c2 = 0;
  std::istringstream in(s);
  if (!(in >> d.begin >> c1 >> d.end >> c2 >> d.p) || c1 != ':' || c2 != ':' || !(in >> std::ws).eof())
    throw CLI::ValidationError("--condition-block-dropout", "expected BEGIN:END:P (e.g. 300:556:0.5), got '" + s + "'");
  return d;
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto a = std::make_shared<TrainArgs>();
  auto* cmd = app.add_subcommand("train", "Train the node, edge and parameter models on a dataset (teacher forcing)");
  cmd->add_option("--data", a->o.data, "Dataset folder (matgraph dataset build)")->required();
  cmd->add_option("-o,--out", a->o.out, "Model folder (created; an existing one keeps its vocabulary and other parts)")
      ->required();
  cmd->add_option("--model", a->model, "Which model to train")
      ->check(CLI::IsMember({"nodes", "edges", "params", "all"}))
      ->capture_default_str();
  cmd->add_option("--epochs", a->o.epochs, "Epochs per model")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--node-epochs", a->node_epochs, "Epochs of the node model (default: --epochs)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--edge-epochs", a->edge_epochs, "Epochs of the edge model (default: --epochs)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--param-epochs", a->param_epochs, "Epochs of the parameter model (default: --epochs)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--batch", a->o.batch, "Sequences per step")->check(CLI::Range(1, 4096))->capture_default_str();
  cmd->add_option("--lr", a->o.lr, "Peak AdamW learning rate (warm-up, cosine decay)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--condition-lr-scale", a->o.condition_lr_scale, "Learning-rate multiplier of the condition MLPs")
      ->check(CLI::Range(1e-6, 1000.0))
      ->capture_default_str();
  cmd->add_option("--keep", a->keep,
                  "Weights kept at each validation: the lowest validation loss so far, or the latest")
      ->check(CLI::IsMember({"best", "last"}))
      ->capture_default_str();
  cmd->add_option("--validations", a->o.validations_per_epoch,
                  "Validations per epoch (the weights of --keep are saved)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--condition-block-dropout", a->block_dropout,
                  "BEGIN:END:P: in a share P of the training samples, condition numbers [BEGIN, END) read their "
                  "training mean, so that each part of a joined condition is learned on its own (repeatable)");
  cmd->add_option("--init", a->o.init,
                  "Start a new model folder from this model (widened to a longer joined condition, e.g. texture -> "
                  "texture+learned)");
  cmd->add_option("--max-samples", a->o.max_samples, "Train on a random subset of this many samples (0: all)")
      ->capture_default_str();
  cmd->add_option(
         "--max-steps", a->o.max_steps,
         "Stop each part after this many steps, validating there (0: all epochs; the schedule still spans them)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--seed", a->o.seed, "Seed of initialisation, shuffling and condition dropout")
      ->capture_default_str();
  cmd->add_flag("--resume", a->o.resume, "Continue the interrupted run saved in the model folder");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar");
  cmd->callback([a] {
    TrainOptions o = a->o;
    if (a->model != "all") o.parts = {model_part_from_string(a->model)};
    if (a->node_epochs) o.part_epochs[ModelPart::Nodes] = a->node_epochs;
    if (a->edge_epochs) o.part_epochs[ModelPart::Edges] = a->edge_epochs;
    if (a->param_epochs) o.part_epochs[ModelPart::Params] = a->param_epochs;
    o.keep_best = a->keep == "best";
    std::string blocks;
    for (const std::string& b : a->block_dropout) {
      o.condition_block_dropout.push_back(parse_block_dropout(b));
      blocks += " --condition-block-dropout " + b;
    }
    o.threads = 0;  // the global --threads setting, which main applies
    o.command = "matgraph train --data " + o.data + " --out " + o.out + " --model " + a->model +
                fmt::format(" --epochs {}", o.epochs) +
                (a->node_epochs ? fmt::format(" --node-epochs {}", a->node_epochs) : "") +
                (a->edge_epochs ? fmt::format(" --edge-epochs {}", a->edge_epochs) : "") +
                (a->param_epochs ? fmt::format(" --param-epochs {}", a->param_epochs) : "") +
                fmt::format(" --batch {} --lr {} --validations {}", o.batch, o.lr, o.validations_per_epoch) +
                (o.max_samples ? fmt::format(" --max-samples {}", o.max_samples) : "") +
                (o.init.empty() ? "" : " --init " + o.init) + blocks +
                (o.max_steps ? fmt::format(" --max-steps {}", o.max_steps) : "") +
                (o.condition_lr_scale != 1.0 ? fmt::format(" --condition-lr-scale {}", o.condition_lr_scale) : "") +
                (o.keep_best ? "" : " --keep last") + fmt::format(" --seed {}", o.seed);
    install_interrupt_handler();
    auto line = std::make_shared<ProgressLine>(a->quiet);
    o.progress = [line](const TrainProgress& p) {
      if (g_interrupted) return false;
      const double f = p.steps ? static_cast<double>(p.step) / static_cast<double>(p.steps) : 1.0;
      line->show(
          fmt::format("train {:<6} {} {:3.0f}%  epoch {}/{}  step {}/{}  loss {:.4f}  val {}  elapsed {}  ETA {}",
                      to_string(p.part), bar(f), 100.0 * f, p.epoch, p.epochs, p.step, p.steps, p.loss,
                      p.val_loss >= 0 ? fmt::format("{:.4f}", p.val_loss) : std::string("-"), hms(p.elapsed_s),
                      hms(p.eta_s)),
          p.step == p.steps);
      return true;
    };
    TrainReport r = train(o);
    line->finish();
    for (const auto& p : r.parts)
      std::cout << fmt::format(
          "{:<6}  epochs {:>3}  steps {:>7}  sequences {:>6} train / {:>5} val  best val loss {:.4f}  {:.0f} s\n",
          to_string(p.part), p.epochs, p.steps, p.train_sequences, p.val_sequences, p.best_val_loss, p.seconds);
    std::cout << fmt::format("model: {}\nlog: {}\nloss curve: {}\ntotal {:.0f} s\n", o.out, r.log_csv, r.loss_png,
                             r.seconds);
    if (r.cancelled) {
      std::cout << "interrupted: continue with the same command and --resume\n";
      throw Error("training interrupted");
    }
  });
}

}  // namespace matgraph::cli
