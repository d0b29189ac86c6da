// `matgraph retrieve`: the dataset samples nearest to an image or text prompt in the learned
// encoder's space (the seed's retrieval baseline, and the encoder's honest test).
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "matgraph/dataset.hpp"
#include "matgraph/encode.hpp"
#include "matgraph/eval.hpp"
#include "matgraph/io.hpp"
#include "matgraph/render.hpp"

namespace matgraph::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

struct RetrieveArgs {
  std::string image, text, data, out, split = "train", weights;
  int n = 5, res = 256;
};

void run_retrieve(const RetrieveArgs& a) {
  if (a.image.empty() == a.text.empty()) throw Error("retrieve: give --image or --text (one of them)");
  auto enc = make_encoder("learned", EncoderOptions{a.weights});
  at::Tensor prompt, query;
  if (!a.image.empty()) {
    prompt = read_image(a.image);
    prompt = rgb_image(prompt).contiguous();  // grey and alpha prompts read as colour
    query = enc->encode(prompt.unsqueeze(0));
  } else {
    query = enc->encode_text({a.text});
  }
  Dataset ds(a.data, a.split);
  if (ds.size() == 0) throw Error(fmt::format("retrieve: the {} split of '{}' is empty", a.split, a.data));
  at::Tensor keys = ds.embeddings(*enc);
  at::Tensor sim = cosine_similarities(query, keys)[0];
  const std::int64_t k = std::min<std::int64_t>(a.n, sim.size(0));
  auto [vals, idx] = at::topk(sim, k);
  fs::create_directories(a.out);
  json results;
  results["prompt"] = a.image.empty() ? json(nullptr) : json(a.image);
  results["text"] = a.text.empty() ? json(nullptr) : json(a.text);
  results["data"] = a.data;
  results["split"] = a.split;
  results["encoder_weights_hash"] = enc->weights_hash();
  std::vector<at::Tensor> tiles;
  std::vector<std::string> labels, shows;
  tiles.push_back(prompt.defined() ? resize_image(prompt, a.res) : text_card(a.text, a.res));
  labels.push_back(prompt.defined() ? "prompt" : "text prompt");
  shows.push_back(prompt.defined() ? a.image : "results.json#text");
  for (std::int64_t r = 0; r < k; ++r) {
    const std::int64_t i = idx[r].item<std::int64_t>();
    DatasetSample s = ds.at(i);
    EvalOptions eo;
    eo.resolution = a.res;
    Maps maps = evaluate(s.graph, eo);
    at::Tensor rendered = render(maps)[0];
    const std::string folder = fmt::format("{:02d}", r + 1);
    save_material((fs::path(a.out) / folder).string(), s.graph, maps, rendered);
    results["samples"].push_back({{"rank", r + 1},
                                  {"folder", folder},
                                  {"index", i},
                                  {"id", s.id},
                                  {"base_id", s.base_id},
                                  {"caption", s.caption},
                                  {"similarity", vals[r].item<double>()}});
    tiles.push_back(rendered);
    labels.push_back(fmt::format("#{} {:.3f}", r + 1, vals[r].item<double>()));
    shows.push_back(folder + "/render.png");
  }
  results["contact_sheet"] = {
      {"file", "contact_sheet.png"},
      {"tiles", write_contact_sheet((fs::path(a.out) / "contact_sheet.png").string(), tiles,
                                    std::min<int>(6, static_cast<int>(tiles.size())), 4, labels, shows)}};
  write_text_atomic((fs::path(a.out) / "results.json").string(), results.dump(1) + "\n");
  std::cout << fmt::format("{} nearest of {} samples in {}\ncontact sheet: {}\n", k, ds.size(), a.out,
                           (fs::path(a.out) / "contact_sheet.png").string());
}

}  // namespace

void add_retrieve_command(CLI::App& app) {
  auto a = std::make_shared<RetrieveArgs>();
  auto* cmd =
      app.add_subcommand("retrieve", "The dataset samples nearest to an image or text prompt (learned encoder)");
  cmd->add_option("--image", a->image, "Prompt image");
  cmd->add_option("--text", a->text, "Text prompt");
  cmd->add_option("--data", a->data, "Dataset folder")->required();
  cmd->add_option("--split", a->split, "Split searched")
      ->check(CLI::IsMember({"train", "val", "all"}))
      ->capture_default_str();
  cmd->add_option("-n,--count", a->n, "Samples to write")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--res", a->res, "Resolution of the re-evaluated maps and renders")
      ->check(CLI::IsMember({16, 32, 64, 128, 256, 512, 1024, 2048}))
      ->capture_default_str();
  cmd->add_option("--encoder-weights", a->weights, "Weights of the learned encoder (default: built in)");
  cmd->add_option("-o,--out", a->out, "Output folder")->required();
  cmd->callback([a] { run_retrieve(*a); });
}

}  // namespace matgraph::cli
