// train_encoder: the learned image-text encoder, trained contrastively on a dataset's renders and
// captions (symmetric InfoNCE image-text, image-image between two samples of one base graph under
// photo-like augmentations) with the prior regressing the dataset's condition vectors.
#include <ATen/ATen.h>
#include <ATen/CPUGeneratorImpl.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/adam.hpp"
#include "core/hash.hpp"
#include "matgraph/dataset.hpp"
#include "matgraph/encode.hpp"
#include "matgraph/io.hpp"
#include "matgraph/models.hpp"

namespace matgraph {
namespace fs = std::filesystem;
namespace {

using core_detail::SplitMix64;

// The samples of one split, grouped by base graph.
struct Split {
  at::Tensor images;      // N x 3 x S x S uint8
  at::Tensor conditions;  // N x C
  std::vector<std::vector<std::string>> captions;
  std::vector<std::int64_t> group;                 // base graph index of each sample
  std::vector<std::vector<std::int64_t>> members;  // samples of each base graph
};

Split load_split(const std::string& dir, const std::string& which) {
  Dataset ds(dir, which);
  Split s;
  s.images = ds.images();
  s.conditions = ds.conditions();
  s.captions = ds.captions();
  std::map<std::string, std::int64_t> ids;
  for (const std::string& b : ds.base_ids()) {
    auto it = ids.emplace(b, static_cast<std::int64_t>(ids.size())).first;
    s.group.push_back(it->second);
  }
  s.members.resize(ids.size());
  for (std::size_t i = 0; i < s.group.size(); ++i)
    s.members[static_cast<std::size_t>(s.group[i])].push_back(static_cast<std::int64_t>(i));
  return s;
}

double uniform(SplitMix64& r, double a, double b) { return a + (b - a) * r.uniform(); }

// One photo-like view of a stored render (3 x S x S uint8) at `size` px.
at::Tensor augment_view(const at::Tensor& img_u8, std::int64_t size, SplitMix64& r, bool strong) {
  at::Tensor x = img_u8.to(at::kFloat) / 255.0;  // 3 x S x S
  const std::int64_t s = x.size(1);
  // Crop (35-100 % of the side: the scale a photo shows the material at varies), rotate, flip.
  const std::int64_t side =
      strong ? std::max<std::int64_t>(16, static_cast<std::int64_t>(s * uniform(r, 0.35, 1.0))) : s;
  const std::int64_t y0 = static_cast<std::int64_t>(r.next() % static_cast<std::uint64_t>(s - side + 1));
  const std::int64_t x0 = static_cast<std::int64_t>(r.next() % static_cast<std::uint64_t>(s - side + 1));
  x = x.narrow(1, y0, side).narrow(2, x0, side);
  x = resize_image(x.contiguous(), size);
  if (!strong) return x;
  const int k = static_cast<int>(r.next() % 4);
  if (k) x = at::rot90(x, k, {1, 2});
  if (r.uniform() < 0.5) x = x.flip({2});
  // Light: intensity, a gradient across the view (another light position), vignetting; in linear light.
  at::Tensor lin = x.clamp_min(0.0).pow(2.2);
  const double ang = uniform(r, 0.0, 6.283185307179586), slope = uniform(r, -0.5, 0.5);
  at::Tensor t = at::linspace(-1.0, 1.0, size, at::kFloat);
  at::Tensor ramp = std::cos(ang) * t.view({1, size}) + std::sin(ang) * t.view({size, 1});
  at::Tensor light = (1.0 + slope * ramp).clamp_min(0.2) * uniform(r, 0.5, 1.7);
  if (r.uniform() < 0.5) {
    at::Tensor rr = t.view({1, size}).pow(2) + t.view({size, 1}).pow(2);
    light = light * (1.0 - uniform(r, 0.0, 0.35) * rr);
  }
  lin = lin * light.unsqueeze(0);
  // White balance.
  lin = lin * at::tensor({static_cast<float>(uniform(r, 0.85, 1.15)), 1.0f, static_cast<float>(uniform(r, 0.85, 1.15))})
                  .view({3, 1, 1});
  x = lin.clamp(0.0, 1.0).pow(1.0 / 2.2);
  // Colour: saturation, contrast, gamma.
  at::Tensor grey = (x[0] * 0.2126 + x[1] * 0.7152 + x[2] * 0.0722).unsqueeze(0);
  x = grey + (x - grey) * uniform(r, 0.5, 1.4);
  const at::Tensor mean = x.mean();
  x = (mean + (x - mean) * uniform(r, 0.7, 1.3)).clamp(0.0, 1.0);
  x = x.pow(uniform(r, 0.75, 1.35));
  // Camera: blur, resolution loss (as JPEG and resampling lose detail), noise.
  if (r.uniform() < 0.3) {
    at::Tensor k3 = at::tensor({0.25f, 0.5f, 0.25f});
    at::Tensor w = (k3.view({3, 1}) * k3.view({1, 3})).view({1, 1, 3, 3}).repeat({3, 1, 1, 1});
    x = at::conv2d(at::pad(x.unsqueeze(0), {1, 1, 1, 1}, "replicate"), w, at::Tensor(), at::IntArrayRef{1, 1},
                   at::IntArrayRef{0, 0}, at::IntArrayRef{1, 1}, 3)
            .squeeze(0);
  }
  if (r.uniform() < 0.25) {
    const std::int64_t low = std::max<std::int64_t>(16, static_cast<std::int64_t>(size * uniform(r, 0.5, 0.8)));
    x = resize_image(resize_image(x.contiguous(), low), size);
  }
  if (r.uniform() < 0.5) {
    at::Tensor noise = at::empty_like(x);
    noise.normal_(0.0, uniform(r, 0.0, 0.04), at::detail::createCPUGenerator(r.next()));
    x = x + noise;
  }
  return x.clamp(0.0, 1.0);
}

// -log of the probability mass that each row's softmax puts on its positives.
at::Tensor multi_positive_nce(const at::Tensor& logits, const at::Tensor& positive) {
  at::Tensor lse = at::logsumexp(logits, 1);
  at::Tensor pos = at::logsumexp(logits.masked_fill(positive.logical_not(), -1e9), 1);
  return (lse - pos).mean();
}

struct Batch {
  at::Tensor images;  // B x 3 x S x S (prepared)
  std::vector<std::string> texts;
  at::Tensor positive;   // B x B bool: same base graph
  at::Tensor condition;  // B x C
};

Batch make_batch(const Split& s, int batch, std::int64_t size, std::uint64_t seed, bool strong) {
  SplitMix64 r(seed);
  const std::int64_t groups = static_cast<std::int64_t>(s.members.size());
  const int pairs = std::max(1, batch / 2);
  // Distinct base graphs where there are enough (shuffled afresh for each cycle through them).
  std::vector<std::int64_t> order(static_cast<std::size_t>(groups));
  for (std::int64_t i = 0; i < groups; ++i) order[static_cast<std::size_t>(i)] = i;
  std::vector<std::int64_t> chosen;
  while (static_cast<int>(chosen.size()) < pairs) {
    for (std::int64_t i = groups - 1; i > 0; --i)
      std::swap(order[static_cast<std::size_t>(i)],
                order[static_cast<std::size_t>(r.next() % static_cast<std::uint64_t>(i + 1))]);
    for (std::int64_t g : order)
      if (static_cast<int>(chosen.size()) < pairs) chosen.push_back(g);
  }
  Batch b;
  std::vector<at::Tensor> imgs, conds;
  std::vector<std::int64_t> grp;
  for (std::int64_t g : chosen) {
    const auto& m = s.members[static_cast<std::size_t>(g)];
    for (int v = 0; v < 2; ++v) {
      const std::int64_t i = m[static_cast<std::size_t>(r.next() % m.size())];
      imgs.push_back(augment_view(s.images[i], size, r, strong));
      conds.push_back(s.conditions[i]);
      const auto& caps = s.captions[static_cast<std::size_t>(i)];
      b.texts.push_back(caps.empty() ? std::string("material")
                                     : caps[static_cast<std::size_t>(r.next() % caps.size())]);
      grp.push_back(g);
    }
  }
  b.images = at::stack(imgs);
  b.condition = at::stack(conds).to(at::kFloat);
  at::Tensor gt = at::tensor(grp, at::kLong);
  b.positive = gt.unsqueeze(1) == gt.unsqueeze(0);
  return b;
}

struct Losses {
  at::Tensor total;
  double image_text = 0, image_image = 0, prior = 0;
};

Losses losses(const LearnedEncoderNet& net, const Batch& b, const EncoderTrainOptions& o, const at::Tensor& cmean,
              const at::Tensor& cstd) {
  at::Tensor zi = net.embed_images(b.images), zt = net.embed_texts(b.texts);
  at::Tensor scale = net.logit_scale().clamp_max(100.0);
  at::Tensor it = scale * at::mm(zi, zt.t());
  at::Tensor l_it = 0.5 * (multi_positive_nce(it, b.positive) + multi_positive_nce(it.t(), b.positive));
  const std::int64_t n = zi.size(0);
  at::Tensor eye = at::eye(n, at::kBool);
  at::Tensor ii = (scale * at::mm(zi, zi.t())).masked_fill(eye, -1e9);
  at::Tensor l_ii = multi_positive_nce(ii, b.positive.logical_and(eye.logical_not()));
  Losses L;
  L.total = l_it + o.image_image_weight * l_ii;
  L.image_text = l_it.item<double>();
  L.image_image = l_ii.item<double>();
  if (net.config().prior_dim > 0) {
    at::Tensor target = (b.condition - cmean) / cstd;
    at::Tensor l_p = (net.prior_standardised(zt.detach()) - target).pow(2).mean();
    L.total = L.total + o.prior_weight * l_p;
    L.prior = l_p.item<double>();
  }
  return L;
}

struct Row {
  std::int64_t step;
  double lr, train, image_text, image_image, prior, val, val_recall, elapsed;
};

// Text-to-image recall@1 by base graph over a fixed set of validation samples.
double text_recall(const LearnedEncoderNet& net, const Batch& vb) {
  at::Tensor s = at::mm(net.embed_texts(vb.texts), net.embed_images(vb.images).t());
  at::Tensor nn = s.argmax(1);
  at::Tensor hit = vb.positive.gather(1, nn.unsqueeze(1));
  return hit.to(at::kFloat).mean().item<double>();
}

}  // namespace

EncoderTrainReport train_encoder(const EncoderTrainOptions& o) {
  using Clock = std::chrono::steady_clock;
  if (o.data.empty() || o.out.empty()) throw Error("train_encoder: data and out must be set");
  if (o.steps < 1 || o.batch < 4) throw Error("train_encoder: steps must be positive and batch at least 4");
  const ScopedNumThreads threads(o.threads);  // for this call only; 0 keeps the caller's setting

  Dataset probe(o.data, "train");
  const auto manifest = nlohmann::json::parse(probe.manifest_json());
  const std::string target = manifest.value("encoder", std::string("texture"));
  Split train = load_split(o.data, "train");
  if (train.members.size() < 2) throw Error(fmt::format("train_encoder: '{}' has fewer than two base graphs", o.data));
  Split val;
  bool has_val = false;
  try {
    val = load_split(o.data, "val");
    has_val = val.members.size() >= 2;
  } catch (const Error&) {
  }

  fs::create_directories(o.out);
  const fs::path state_path = fs::path(o.out) / "train_state.safetensors";
  LearnedEncoderConfig cfg = o.config;
  cfg.prior_target = target;
  cfg.prior_dim = train.conditions.size(1);
  LearnedEncoderNet net(cfg, o.seed);
  at::Tensor cmean = train.conditions.mean(0), cstd = train.conditions.std(0).clamp_min(1e-6);
  net.set_prior_statistics(cmean, cstd);

  std::vector<std::string> names;
  std::vector<at::Tensor> ps;
  for (auto& [k, v] : net.parameters()) {
    names.push_back(k);
    ps.push_back(v);
  }
  core_detail::Adam adam(ps, {});
  std::int64_t start = 0;
  std::vector<Row> rows;
  if (o.resume) {
    if (!fs::exists(state_path))
      throw Error(fmt::format("train_encoder: nothing to resume in '{}' (no train_state.safetensors)", o.out));
    SafeTensors st = read_safetensors(state_path.string());
    at::NoGradGuard ng;
    for (std::size_t i = 0; i < names.size(); ++i) {
      for (auto [prefix, dst] :
           {std::pair<const char*, at::Tensor*>{"p.", &adam.params[i]}, {"m.", &adam.m[i]}, {"v.", &adam.v[i]}}) {
        auto it = st.tensors.find(prefix + names[i]);
        if (it == st.tensors.end() || it->second.sizes() != dst->sizes())
          throw Error(fmt::format("train_encoder: the saved state in '{}' does not match these settings", o.out));
        dst->copy_(it->second);
      }
    }
    start = std::stoll(st.metadata.at("step"));
    adam.t = start;
    // The log of the steps done (its header line does not parse as a row).
    std::istringstream log(read_text((fs::path(o.out) / "train_log.csv").string()));
    for (std::string line; std::getline(log, line);) {
      Row r{};
      if (std::sscanf(line.c_str(), "%ld,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &r.step, &r.lr, &r.train, &r.image_text,
                      &r.image_image, &r.prior, &r.val, &r.val_recall, &r.elapsed) == 9 &&
          r.step <= start)
        rows.push_back(r);
    }
  }

  // A fixed validation batch (no photo augmentation beyond the crop: the held-out renders as they are).
  Batch vb;
  if (has_val)
    vb = make_batch(val, std::min<int>(256, 2 * static_cast<int>(val.members.size()) * 4), cfg.image_size,
                    core_detail::mix(o.seed, 77), false);
  const int every = std::max<int>(1, o.steps / std::max(1, o.validations));
  EncoderTrainReport rep;
  const auto t0 = Clock::now();
  double elapsed0 = rows.empty() ? 0.0 : rows.back().elapsed;
  double run_loss = 0, run_it = 0, run_ii = 0, run_p = 0;
  int run_n = 0;
  auto save = [&](std::int64_t step) {
    std::map<std::string, at::Tensor> st;
    for (std::size_t i = 0; i < names.size(); ++i) {
      st["p." + names[i]] = adam.params[i].detach().contiguous();
      st["m." + names[i]] = adam.m[i].contiguous();
      st["v." + names[i]] = adam.v[i].contiguous();
    }
    write_safetensors(state_path.string(), st, {{"step", std::to_string(step)}, {"format", "matgraph.encoder_state"}});
    std::map<std::string, at::Tensor> half;  // float16: half the size, embeddings within ~1e-3
    for (const auto& [k, v] : net.state()) half[k] = v.to(at::kHalf).contiguous();
    write_safetensors((fs::path(o.out) / "weights.safetensors").string(), half, net.metadata());
    std::string csv = "step,lr,train_loss,image_text,image_image,prior,val_loss,val_text_recall1,elapsed_s\n";
    for (const Row& r : rows)
      csv += fmt::format("{},{:.3g},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.4f},{:.1f}\n", r.step, r.lr, r.train,
                         r.image_text, r.image_image, r.prior, r.val, r.val_recall, r.elapsed);
    rep.log_csv = (fs::path(o.out) / "train_log.csv").string();
    write_text_atomic(rep.log_csv, csv);
    std::vector<PlotSeries> series{{"train", {}}, {"validation", {}}};
    for (const Row& r : rows) {
      series[0].values.push_back(r.train);
      series[1].values.push_back(r.val > 0 ? r.val : std::nan(""));
    }
    rep.loss_png = (fs::path(o.out) / "loss.png").string();
    try {
      write_image(rep.loss_png, line_plot(series, "encoder loss per validation", false));
    } catch (const Error& e) {
      logger()->warn("could not draw the loss curve: {}", e.what());
    }
  };

  std::int64_t step = start;
  for (; step < o.steps; ++step) {
    const double warm = std::min(1.0, static_cast<double>(step + 1) / std::max(1.0, 0.05 * o.steps));
    const double lr = o.lr * warm * (0.1 + 0.9 * 0.5 * (1.0 + std::cos(3.141592653589793 * step / o.steps)));
    Batch b =
        make_batch(train, o.batch, cfg.image_size, core_detail::mix(o.seed, static_cast<std::uint64_t>(step)), true);
    for (at::Tensor& p : adam.params) p.mutable_grad() = at::Tensor();
    Losses L = losses(net, b, o, cmean, cstd);
    L.total.backward();
    {
      at::NoGradGuard ng;
      double sq = 0;
      for (at::Tensor& p : adam.params)
        if (p.grad().defined()) sq += p.grad().pow(2).sum().item<double>();
      const double norm = std::sqrt(sq);
      if (o.clip > 0 && norm > o.clip)
        for (at::Tensor& p : adam.params)
          if (p.grad().defined()) p.mutable_grad().mul_(o.clip / norm);
    }
    adam.step(lr, o.weight_decay);
    run_loss += L.total.item<double>();
    run_it += L.image_text;
    run_ii += L.image_image;
    run_p += L.prior;
    ++run_n;
    const bool validate = (step + 1) % every == 0 || step + 1 == o.steps;
    if (validate) {
      Row r{};
      r.step = step + 1;
      r.lr = lr;
      r.train = run_loss / run_n;
      r.image_text = run_it / run_n;
      r.image_image = run_ii / run_n;
      r.prior = run_p / run_n;
      run_loss = run_it = run_ii = run_p = 0;
      run_n = 0;
      if (has_val) {
        at::NoGradGuard ng;
        r.val = losses(net, vb, o, cmean, cstd).total.item<double>();
        r.val_recall = text_recall(net, vb);
      }
      r.elapsed = elapsed0 + std::chrono::duration<double>(Clock::now() - t0).count();
      rows.push_back(r);
      save(step + 1);
      logger()->info(
          "encoder step {}/{}: train {:.4f} (image-text {:.3f}, image-image {:.3f}, prior {:.3f}), val {:.4f}, "
          "text->image recall@1 {:.3f}",
          r.step, o.steps, r.train, r.image_text, r.image_image, r.prior, r.val, r.val_recall);
    }
    if (o.progress) {
      EncoderTrainProgress pr;
      pr.step = step + 1;
      pr.steps = o.steps;
      pr.loss = L.total.item<double>();
      pr.seconds = elapsed0 + std::chrono::duration<double>(Clock::now() - t0).count();
      if (!o.progress(pr)) {
        save(step + 1);
        rep.cancelled = true;
        ++step;
        break;
      }
    }
  }
  rep.steps = step;
  rep.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  rep.weights = (fs::path(o.out) / "weights.safetensors").string();
  if (!rows.empty()) {
    rep.final_train_loss = rows.back().train;
    rep.final_val_loss = rows.back().val;
    rep.val_text_recall = rows.back().val_recall;
  }
  return rep;
}

}  // namespace matgraph
