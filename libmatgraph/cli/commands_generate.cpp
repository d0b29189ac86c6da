// `matgraph generate`: material graphs for an image prompt (or none) with a trained model.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "matgraph/encode.hpp"
#include "matgraph/io.hpp"
#include "matgraph/sampling.hpp"

namespace matgraph::cli {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

struct GenerateArgs {
  std::string image, text, model, out, rank = "auto", encoder_weights;
  int n = 30, res = 256, attempts = 0, batch = 32, candidates = 0;
  std::uint64_t seed = 0;
  double top_p = 0.9;
  double guidance = matgraph::GenerateOptions{}.guidance;
  double param_guidance = matgraph::GenerateOptions{}.param_guidance;
  bool quiet = false;
};

GenerateOptions generate_options(const GenerateArgs& a) {
  GenerateOptions o;
  o.count = a.n;
  o.seed = a.seed;
  o.resolution = a.res;
  o.rank_resolution = std::min(a.res, 128);
  o.top_p = a.top_p;
  o.guidance = a.guidance;
  o.param_guidance = a.param_guidance;
  o.max_attempts = a.attempts;
  o.candidates = a.candidates;
  o.batch = a.batch;
  o.rank = a.rank;
  o.encoder_weights = a.encoder_weights;
  return o;
}

// Writes NN/ (the material folders, closest first), contact_sheet.png and results.json.
void write_generated(const GenerateArgs& a, const GenerateResult& r, const at::Tensor& prompt) {
  fs::create_directories(a.out);
  json summary;
  summary["prompt"] = a.image.empty() ? json(nullptr) : json(a.image);
  summary["text"] = a.text.empty() ? json(nullptr) : json(a.text);
  summary["rank"] = r.rank.empty() ? json(nullptr) : json(r.rank);
  summary["model"] = a.model.empty() ? "default" : a.model;
  summary["seed"] = a.seed;
  summary["sampled"] = r.sampled;
  summary["invalid"] = r.invalid;
  summary["candidates"] = r.candidates;
  summary["sample_seconds"] = r.sample_seconds;
  summary["evaluate_seconds"] = r.evaluate_seconds;
  std::vector<at::Tensor> tiles;
  std::vector<std::string> labels, shows;
  if (prompt.defined()) {
    tiles.push_back(resize_image(rgb_image(prompt).contiguous(), a.res));
    labels.push_back("prompt");
    shows.push_back(a.image);
  } else if (!a.text.empty()) {
    tiles.push_back(text_card(a.text, a.res));
    labels.push_back("text prompt");
    shows.push_back("results.json#text");
  }
  for (std::size_t i = 0; i < r.materials.size(); ++i) {
    const GeneratedMaterial& g = r.materials[i];
    const std::string folder = fmt::format("{:02d}", i + 1);
    save_material((fs::path(a.out) / folder).string(), g.graph, g.maps, g.render);
    json e = {{"rank", i + 1}, {"folder", folder}, {"sample", g.sample}, {"nodes", g.graph.nodes().size()}};
    if (g.distance >= 0) e["distance"] = g.distance;
    if (g.descriptor_distance >= 0) e["descriptor_distance"] = g.descriptor_distance;
    if (g.embedding_similarity >= -1.5) e["embedding_similarity"] = g.embedding_similarity;
    summary["materials"].push_back(e);
    tiles.push_back(g.render);
    labels.push_back(g.distance >= 0 ? fmt::format("#{} d={:.3g}", i + 1, g.distance) : fmt::format("#{}", i + 1));
    shows.push_back(folder + "/render.png");
  }
  summary["invalid_reasons"] = r.invalid_reasons;
  if (!tiles.empty())
    summary["contact_sheet"] = {
        {"file", "contact_sheet.png"},
        {"tiles", write_contact_sheet((fs::path(a.out) / "contact_sheet.png").string(), tiles,
                                      std::min<int>(6, static_cast<int>(tiles.size())), 4, labels, shows)}};
  write_text_atomic((fs::path(a.out) / "results.json").string(), summary.dump(1) + "\n");
}

void run_generate(const GenerateArgs& a) {
  std::unique_ptr<Model> own;
  if (!a.model.empty()) own = std::make_unique<Model>(Model::load(a.model));
  const Model& model = own ? *own : Model::default_model();
  if (!a.image.empty() && !a.text.empty()) throw Error("give --image or --text, not both");
  at::Tensor prompt;
  if (!a.image.empty()) prompt = read_image(a.image);
  if (!a.text.empty()) prompt_words(a.text);  // a clear error before the model loads
  install_interrupt_handler();
  auto line = std::make_shared<ProgressLine>(a.quiet);
  GenerateOptions o = generate_options(a);
  const auto [wanted, total] = generate_budget(o, prompt.defined() || !a.text.empty());
  o.progress = [line, wanted = wanted, total = total](int valid, int sampled) {
    line->show(fmt::format("generate {} {}/{} usable, {} sampled (at most {})",
                           bar(static_cast<double>(valid) / wanted), valid, wanted, sampled, total),
               true);
    return !g_interrupted.load();
  };
  Prompt p;
  p.image = prompt;
  p.text = a.text;
  GenerateResult r = generate(model, p, o);
  line->finish();
  write_generated(a, r, prompt);
  std::cout << fmt::format(
      "{} materials in {} (the closest of {} usable; {} sampled, {} invalid: {:.0f}% valid); sampling {:.2f} s "
      "({:.3f} s per graph), evaluation and ranking {:.2f} s\ncontact sheet: {}\n",
      r.materials.size(), a.out, r.candidates, r.sampled, r.invalid,
      r.sampled ? 100.0 * (r.sampled - r.invalid) / r.sampled : 0.0, r.sample_seconds,
      r.sampled ? r.sample_seconds / r.sampled : 0.0, r.evaluate_seconds,
      (fs::path(a.out) / "contact_sheet.png").string());
  if (static_cast<int>(r.materials.size()) < a.n)
    throw Error(fmt::format("only {} of {} valid materials within {} samples (raise --attempts)", r.materials.size(),
                            a.n, r.sampled));
}

}  // namespace

void add_generate_command(CLI::App& app) {
  auto a = std::make_shared<GenerateArgs>();
  auto* cmd =
      app.add_subcommand("generate", "Generate material graphs for an image or text prompt, or unconditionally");
  cmd->add_option("--image", a->image,
                  "Prompt image (any format OpenImageIO reads); omit both prompts for unconditional generation");
  cmd->add_option("--text", a->text, "Text prompt (\"weathered red bricks\"), read by the learned encoder");
  cmd->add_option("--rank", a->rank,
                  "Ranking against the prompt: learned-embedding cosine, condition-vector distance, both, or auto")
      ->check(CLI::IsMember({"auto", "embedding", "descriptor", "combined"}))
      ->capture_default_str();
  cmd->add_option("--encoder-weights", a->encoder_weights,
                  "Weights of the learned encoder (default: the ones built into the library)");
  cmd->add_option("-n,--count", a->n, "Materials to write (valid ones)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--model", a->model, "Model folder (default: the model built into the library)");
  cmd->add_option("--seed", a->seed, "Random seed (same seed, same graphs)")->capture_default_str();
  cmd->add_option("--res", a->res, "Resolution of the maps and renders")
      ->check(CLI::IsMember({16, 32, 64, 128, 256, 512, 1024, 2048}))
      ->capture_default_str();
  cmd->add_option("--top-p", a->top_p, "Nucleus sampling threshold")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  cmd->add_option("--guidance", a->guidance,
                  "Classifier-free guidance of the structure with --image (1: plain conditional)")
      ->check(CLI::Range(0.0, 20.0))
      ->capture_default_str();
  cmd->add_option("--param-guidance", a->param_guidance,
                  "Classifier-free guidance of the parameters with --image (doubles their cost; negative: --guidance)")
      ->check(CLI::Range(-1.0, 20.0))
      ->capture_default_str();
  cmd->add_option("--candidates", a->candidates,
                  "Usable graphs ranked to pick the N closest (default 2 N with --image, else N)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--attempts", a->attempts, "Graphs sampled at most (default 3 x candidates)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--batch", a->batch, "Graphs sampled together")->check(CLI::Range(1, 1024))->capture_default_str();
  cmd->add_option("-o,--out", a->out, "Output folder")->required();
  cmd->add_flag("-q,--quiet", a->quiet, "No progress line");
  cmd->callback([a] { run_generate(*a); });
}

}  // namespace matgraph::cli
