// The learned image-text encoder: prompt words, the networks and their weights file, training
// (deterministic, resumable), the built-in weights, and text prompts through generation.
#include <ATen/ATen.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "matgraph/matgraph.hpp"
#include "support.hpp"

using namespace matgraph;
namespace fs = std::filesystem;

namespace {

at::Tensor render_of(const std::string& name, int res = 128) {
  EvalOptions o;
  o.resolution = res;
  return render(evaluate(mgtest::example(name), o));
}

LearnedEncoderConfig small_encoder() {
  LearnedEncoderConfig c;
  c.image_size = 32;
  c.widths = {8, 16};
  c.text_buckets = 64;
  c.text_width = 16;
  c.dim = 24;
  c.prior_target = "texture";
  c.prior_dim = 300;
  c.prior_hidden = 32;
  return c;
}

bool has_builtin_encoder() {
  try {
    make_encoder("learned");
    return true;
  } catch (const ModelError&) {
    return false;
  }
}

}  // namespace

TEST_CASE("prompt words: lowercase words, UTF-8 checked, clear errors for unusable prompts", "[encode][text]") {
  CHECK(prompt_words("Weathered RED bricks, 2 rows!") ==
        std::vector<std::string>{"weathered", "red", "bricks", "2", "rows"});
  CHECK(prompt_words("  oak\tplanks\n") == std::vector<std::string>{"oak", "planks"});
  // Other scripts stay inside words; typographic punctuation separates.
  CHECK(prompt_words("pierre \u00e9maill\u00e9e\u2014bleu") ==
        std::vector<std::string>{"pierre", "\u00e9maill\u00e9e", "bleu"});
  CHECK(prompt_words("\u6728\u76ee") == std::vector<std::string>{"\u6728\u76ee"});
  CHECK_THROWS_WITH(prompt_words(""), Catch::Contains("empty"));
  CHECK_THROWS_WITH(prompt_words(" \t\n "), Catch::Contains("empty"));
  CHECK_THROWS_WITH(prompt_words("!!! ... ???"), Catch::Contains("no word"));
  CHECK_THROWS_WITH(prompt_words("red \xff bricks"), Catch::Contains("UTF-8"));
  CHECK_THROWS_WITH(prompt_words("red \xc3"), Catch::Contains("UTF-8"));            // cut sequence
  CHECK_THROWS_WITH(prompt_words("\xc0\xaf"), Catch::Contains("UTF-8"));            // overlong
  CHECK_THROWS_WITH(prompt_words("\xed\xa0\x80"), Catch::Contains("UTF-8"));        // surrogate
  CHECK_THROWS_WITH(prompt_words(std::string("a\0b", 3)), Catch::Contains("NUL"));  // embedded NUL
  // A 100 kB prompt is read up to its first kMaxPromptWords words.
  std::string big;
  for (int i = 0; i < 20000; ++i) big += "stone ";
  CHECK(prompt_words(big).size() == kMaxPromptWords);
}

TEST_CASE("the learned encoder's networks: unit vectors, weights files round-trip, bad files refused",
          "[encode][learned]") {
  LearnedEncoderNet net(small_encoder(), 5);
  at::NoGradGuard ng;
  at::Tensor imgs = at::cat({render_of("bricks", 64), render_of("wood", 64)}, 0);
  at::Tensor e = net.embed_images(net.prepare(imgs));
  REQUIRE(e.sizes() == at::IntArrayRef{2, 24});
  CHECK(at::allclose(e.norm(2, 1), at::ones({2}), 1e-4, 1e-5));
  at::Tensor t = net.embed_texts({"red bricks", "oak planks"});
  CHECK(t.sizes() == at::IntArrayRef{2, 24});
  CHECK(at::allclose(t.norm(2, 1), at::ones({2}), 1e-4, 1e-5));
  CHECK_FALSE(at::allclose(t[0], t[1]));
  CHECK(net.prior(t).sizes() == at::IntArrayRef{2, 300});
  CHECK_THROWS_AS(net.embed_texts({"red", "   "}), EvalError);
  CHECK_THROWS_AS(net.prepare(at::rand({1, 3, 8, 8})), EvalError);
  CHECK_THROWS_AS(net.prepare(at::rand({3, 64, 64})), EvalError);
  // Non-square images use their centred square; RGBA is accepted.
  CHECK(net.prepare(at::rand({1, 4, 40, 90})).sizes() == at::IntArrayRef{1, 3, 32, 32});

  const fs::path file = mgtest::temp_path("_enc.safetensors");
  write_safetensors(file.string(), net.state(), net.metadata());
  auto enc = make_encoder("learned", {file.string()});
  CHECK(enc->name() == "learned");
  CHECK(enc->dim() == 24);
  CHECK(enc->has_text());
  CHECK(enc->prior_target() == "texture");
  CHECK(enc->weights_hash() == net.weights_hash());
  CHECK(enc->weights_hash().size() == 16);
  CHECK(at::allclose(enc->encode(imgs), e, 1e-5, 1e-6));
  CHECK(at::allclose(enc->encode_text({"red bricks", "oak planks"}), t, 1e-5, 1e-6));
  CHECK(enc->prior({"red bricks"}, "texture").sizes() == at::IntArrayRef{1, 300});
  CHECK_THROWS_AS(enc->prior({"red bricks"}, "clip"), ModelError);
  // The texture descriptor reads no text.
  CHECK_THROWS_AS(make_encoder("texture")->encode_text({"red"}), ModelError);
  CHECK_FALSE(make_encoder("texture")->has_text());

  // Another seed, other weights, another hash.
  CHECK(LearnedEncoderNet(small_encoder(), 6).weights_hash() != net.weights_hash());
  // A missing tensor, a wrong shape, a non-finite value, foreign files: errors naming the file.
  auto st = net.state();
  auto meta = net.metadata();
  auto broken = st;
  broken.erase("txt.emb");
  write_safetensors(file.string(), broken, meta);
  CHECK_THROWS_WITH(make_encoder("learned", {file.string()}), Catch::Contains("txt.emb"));
  broken = st;
  broken["img.proj.w"] = at::zeros({3, 3});
  write_safetensors(file.string(), broken, meta);
  CHECK_THROWS_WITH(make_encoder("learned", {file.string()}), Catch::Contains("img.proj.w"));
  broken = st;
  broken["txt.fc1.b"] = at::full_like(st["txt.fc1.b"], std::nan(""));
  write_safetensors(file.string(), broken, meta);
  CHECK_THROWS_WITH(make_encoder("learned", {file.string()}), Catch::Contains("not finite"));
  write_safetensors(file.string(), st, {{"format", "something else"}});
  CHECK_THROWS_AS(make_encoder("learned", {file.string()}), ParseError);
  CHECK_THROWS_AS(make_encoder("learned", {(file.string() + ".missing")}), IoError);
}

TEST_CASE("encoder training: finite losses, deterministic, resumes to the same weights", "[encode][learned][train]") {
  const fs::path data = mgtest::temp_path("_enc_data");
  fs::remove_all(data);
  DatasetOptions d;
  d.sources = {mgtest::source_path("examples/graphs")};
  d.out = data.string();
  d.variations = 4;
  d.resolution = 32;
  d.image_resolution = 32;
  d.val_fraction = 0.3;
  build_dataset(d);
  Dataset ds(data.string(), "train");
  // Several captions per sample are stored, the first the plain caption.
  const auto all_caps = ds.captions();
  REQUIRE(static_cast<std::int64_t>(all_caps.size()) == ds.size());
  for (std::int64_t i = 0; i < ds.size(); ++i) {
    const auto& caps = all_caps[static_cast<std::size_t>(i)];
    REQUIRE(caps.size() >= 2);
    CHECK(caps[0] == ds.at(i).caption);
    CHECK(caps == ds.at(i).captions);
  }
  CHECK(ds.images().size(0) == ds.size());
  CHECK(static_cast<std::int64_t>(ds.topology_ids().size()) == ds.size());

  auto run = [&](const fs::path& out, int steps, bool resume, int stop_after) {
    EncoderTrainOptions o;
    o.data = data.string();
    o.out = out.string();
    o.steps = steps;
    o.batch = 8;
    o.validations = 2;
    o.resume = resume;
    o.config = small_encoder();
    int calls = 0;
    o.progress = [&](const EncoderTrainProgress& p) {
      CHECK(std::isfinite(p.loss));
      return stop_after <= 0 || ++calls < stop_after;
    };
    return train_encoder(o);
  };
  const fs::path a = mgtest::temp_path("_enc_a"), b = mgtest::temp_path("_enc_b");
  fs::remove_all(a);
  fs::remove_all(b);
  EncoderTrainReport ra = run(a, 4, false, 0);
  CHECK_FALSE(ra.cancelled);
  CHECK(ra.steps == 4);
  CHECK(std::isfinite(ra.final_train_loss));
  CHECK(fs::exists(a / "train_log.csv"));
  CHECK(fs::exists(a / "loss.png"));
  // Interrupted after 2 steps, then resumed: the same weights as the run without a break.
  EncoderTrainReport rb = run(b, 4, false, 2);
  CHECK(rb.cancelled);
  CHECK(rb.steps == 2);
  rb = run(b, 4, true, 0);
  CHECK(rb.steps == 4);
  auto wa = read_safetensors((a / "weights.safetensors").string()),
       wb = read_safetensors((b / "weights.safetensors").string());
  for (const auto& [k, v] : wa.tensors) CHECK(at::equal(v, wb.tensors.at(k)));
  // The trained weights load as an encoder whose prior predicts the dataset's vectors.
  auto enc = make_encoder("learned", {(a / "weights.safetensors").string()});
  CHECK(enc->prior({"bricks"}, "texture").size(1) == 300);
  // The dataset's embeddings are computed once and kept.
  at::Tensor e1 = ds.embeddings(*enc);
  CHECK(e1.sizes() == at::IntArrayRef{ds.size(), enc->dim()});
  CHECK(fs::exists(data / "embeddings"));
  CHECK(at::equal(ds.embeddings(*enc), e1));
  CHECK_THROWS_AS(run(mgtest::temp_path("_enc_none"), 4, true, 0), Error);  // nothing to resume
}

TEST_CASE("the built-in learned encoder reads what a render and a text show", "[encode][learned][builtin]") {
  if (!has_builtin_encoder()) {
    WARN("built without embedded learned-encoder weights: skipped");
    return;
  }
  auto enc = make_encoder("learned");
  at::Tensor imgs = at::cat({render_of("bricks"), render_of("wood"), render_of("marble")}, 0);
  at::Tensor e = enc->encode(imgs);
  at::Tensor t = enc->encode_text({"red brick wall", "wood grain", "white marble with veins"});
  at::Tensor s = cosine_similarities(t, e);  // texts x images
  INFO(s);
  // Each text is closest to its own render among the three.
  for (int i = 0; i < 3; ++i) CHECK(s[i].argmax().item<std::int64_t>() == i);
  // Text embedding: fast, deterministic, robust to case and punctuation.
  CHECK(at::allclose(enc->encode_text({"Red brick wall!"}), t.narrow(0, 0, 1), 1e-6, 1e-6));
}

TEST_CASE("text prompts through generation; bad prompts and rankings are clear errors", "[sampling][text]") {
  if (!has_builtin_encoder()) {
    WARN("built without embedded learned-encoder weights: skipped");
    return;
  }
  const Model& m = Model::default_model();
  GenerateOptions o;
  o.count = 2;
  o.candidates = 4;
  o.resolution = 32;
  o.rank_resolution = 32;
  o.batch = 4;
  Prompt p;
  p.text = "red brick wall";
  GenerateResult r = generate(m, p, o);
  REQUIRE(r.materials.size() == 2);
  CHECK(r.rank == "embedding");
  CHECK(r.condition.sizes() == at::IntArrayRef{1, m.condition_dim()});
  for (const auto& g : r.materials) {
    CHECK(g.embedding_similarity >= -1.0);
    CHECK(g.embedding_similarity <= 1.0);
    CHECK(g.distance == Approx(1.0 - g.embedding_similarity));
  }
  CHECK(r.materials[0].embedding_similarity >= r.materials[1].embedding_similarity);
  // The same seed, the same graphs.
  CHECK(generate(m, p, o).materials[0].graph.to_json() == r.materials[0].graph.to_json());
  // Ranking by both orders, and by the condition vectors.
  o.rank = "combined";
  CHECK(generate(m, p, o).rank == "combined");
  o.rank = "descriptor";
  GenerateResult rd = generate(m, p, o);
  CHECK(rd.materials[0].descriptor_distance >= 0);
  CHECK(rd.materials[0].descriptor_distance <= rd.materials[1].descriptor_distance);
  o.rank = "closest";
  CHECK_THROWS_WITH(generate(m, p, o), Catch::Contains("unknown ranking"));
  o.rank = "auto";
  Prompt bad;
  bad.text = "   ";
  CHECK_THROWS_AS(generate(m, bad, o), EvalError);
  bad.text = "\xff\xfe";
  CHECK_THROWS_AS(generate(m, bad, o), EvalError);
  Prompt both;
  both.text = "bricks";
  both.image = render_of("bricks", 32)[0];
  CHECK_THROWS_WITH(generate(m, both, o), Catch::Contains("not both"));
  Prompt img;
  img.image = at::full({3, 64, 64}, std::nan(""));
  CHECK_THROWS_AS(generate(m, img, o), EvalError);
  img.image = at::rand({3, 1, 1});
  CHECK_THROWS_WITH(generate(m, img, o), Catch::Contains("at least 16"));
  // A grey prompt (with or without alpha) is read as colour.
  img.image = render_of("marble", 64)[0].mean(0, true);
  CHECK(generate(m, img, o).materials.size() == 2);
  img.image = at::cat({img.image, at::ones_like(img.image)}, 0);
  CHECK(generate(m, img, o).materials.size() == 2);
}
