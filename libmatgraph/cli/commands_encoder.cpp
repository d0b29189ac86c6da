// `matgraph encoder train`: the learned image-text encoder from a dataset folder.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "matgraph/models.hpp"

namespace matgraph::cli {

void add_encoder_command(CLI::App& app) {
  auto* enc = app.add_subcommand("encoder", "The learned image-text encoder");
  enc->require_subcommand(1);
  auto o = std::make_shared<EncoderTrainOptions>();
  auto quiet = std::make_shared<bool>(false);
  auto* cmd = enc->add_subcommand("train", "Train the learned encoder on a dataset's renders and captions");
  cmd->add_option("--data", o->data, "Dataset folder (matgraph dataset build; 128 px renders: --image-res 128)")
      ->required();
  cmd->add_option("-o,--out", o->out, "Output folder (weights.safetensors, train_log.csv, loss.png)")->required();
  cmd->add_option("--steps", o->steps, "Optimiser steps")->check(CLI::Range(1, 10000000))->capture_default_str();
  cmd->add_option("--batch", o->batch, "Images per step (half as many base graphs, two samples each)")
      ->check(CLI::Range(4, 4096))
      ->capture_default_str();
  cmd->add_option("--lr", o->lr, "Peak AdamW learning rate (warm-up, cosine decay)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--image-image-weight", o->image_image_weight, "Weight of the image-image term")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--prior-weight", o->prior_weight, "Weight of the prior's regression")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--image-size", o->config.image_size, "Side of the image tower's input")
      ->check(CLI::Range(16, 512))
      ->capture_default_str();
  cmd->add_option("--dim", o->config.dim, "Embedding size")->check(CLI::Range(8, 4096))->capture_default_str();
  cmd->add_option("--validations", o->validations, "Validations (and saves) over the run")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of initialisation, batches and augmentations")->capture_default_str();
  cmd->add_flag("--resume", o->resume, "Continue the interrupted run saved in the output folder");
  cmd->add_flag("-q,--quiet", *quiet, "No progress bar");
  cmd->callback([o, quiet] {
    EncoderTrainOptions opts = *o;
    install_interrupt_handler();
    auto line = std::make_shared<ProgressLine>(*quiet);
    opts.progress = [line](const EncoderTrainProgress& p) {
      if (g_interrupted) return false;
      const double f = static_cast<double>(p.step) / static_cast<double>(std::max<std::int64_t>(1, p.steps));
      const double eta =
          p.step > 0 ? p.seconds / static_cast<double>(p.step) * static_cast<double>(p.steps - p.step) : -1;
      line->show(fmt::format("encoder {} {:3.0f}%  step {}/{}  loss {:.4f}  elapsed {}  ETA {}", bar(f), 100.0 * f,
                             p.step, p.steps, p.loss, hms(p.seconds), hms(eta)),
                 p.step == p.steps);
      return true;
    };
    EncoderTrainReport r = train_encoder(opts);
    line->finish();
    std::cout << fmt::format(
        "steps {}  train loss {:.4f}  val loss {:.4f}  text->image recall@1 {:.3f}  {:.0f} s\nweights: {}\nlog: {}\n"
        "loss curve: {}\n",
        r.steps, r.final_train_loss, r.final_val_loss, r.val_text_recall, r.seconds, r.weights, r.log_csv, r.loss_png);
    if (r.cancelled) {
      std::cout << "interrupted: continue with the same command and --resume\n";
      throw Error("encoder training interrupted");
    }
  });
}

}  // namespace matgraph::cli
