// The learned image-text encoder's networks on ATen: the image tower, the text tower (hashed words
// and character trigrams), the prior, and their weights file.
#include <ATen/ATen.h>
#include <ATen/CPUGeneratorImpl.h>
#include <fmt/format.h>

#include <cmath>

#include "core/hash.hpp"
#include "matgraph/encode.hpp"

namespace matgraph {
namespace {

constexpr const char* kFormat = "matgraph.learned_encoder";
constexpr int kFormatVersion = 1;
constexpr std::int64_t kGroups = 8;

std::vector<std::int64_t> parse_ints(const std::string& s) {
  std::vector<std::int64_t> out;
  std::size_t i = 0;
  while (i < s.size()) {
    std::size_t j = s.find(',', i);
    if (j == std::string::npos) j = s.size();
    out.push_back(std::stoll(s.substr(i, j - i)));
    i = j + 1;
  }
  return out;
}

// The hashed ids of one word: the word itself and its character trigrams of "<word>".
void word_ids(const std::string& w, std::int64_t buckets, std::vector<std::int64_t>& ids, std::vector<float>& weights,
              float weight) {
  const std::string padded = "<" + w + ">";
  std::vector<std::int64_t> grams;
  for (std::size_t i = 0; i + 3 <= padded.size(); ++i)
    grams.push_back(static_cast<std::int64_t>(core_detail::fnv1a(padded.substr(i, 3), core_detail::kFnvOffset ^ 3) %
                                              static_cast<std::uint64_t>(buckets)));
  ids.push_back(static_cast<std::int64_t>(core_detail::fnv1a(w) % static_cast<std::uint64_t>(buckets)));
  weights.push_back(weight * 0.5f);
  for (std::int64_t g : grams) {
    ids.push_back(g);
    weights.push_back(weight * 0.5f / static_cast<float>(grams.size()));
  }
}

}  // namespace

struct LearnedEncoderNet::Impl {
  LearnedEncoderConfig config;
  std::map<std::string, at::Tensor> params;
  at::Tensor prior_mean, prior_std;

  at::Tensor& p(const std::string& name) {
    auto it = params.find(name);
    if (it == params.end()) throw ModelError(fmt::format("learned encoder: no tensor '{}'", name));
    return it->second;
  }
  const at::Tensor& p(const std::string& name) const { return const_cast<Impl*>(this)->p(name); }

  // Every learnable tensor's shape, by name.
  std::map<std::string, std::vector<std::int64_t>> shapes() const {
    std::map<std::string, std::vector<std::int64_t>> s;
    const auto& c = config;
    std::int64_t in = 3;
    for (std::size_t i = 0; i < c.widths.size(); ++i) {
      const std::int64_t w = c.widths[i];
      const std::string st = fmt::format("img.s{}.", i);
      s[st + "down.w"] = {w, in, 3, 3};
      s[st + "down.b"] = {w};
      s[st + "down.g"] = {w};
      s[st + "down.beta"] = {w};
      s[st + "res.w"] = {w, w, 3, 3};
      s[st + "res.b"] = {w};
      s[st + "res.g"] = {w};
      s[st + "res.beta"] = {w};
      in = w;
    }
    s["img.proj.w"] = {c.dim, 2 * in};
    s["img.proj.b"] = {c.dim};
    s["txt.emb"] = {c.text_buckets, c.text_width};
    s["txt.fc1.w"] = {c.dim, c.text_width};
    s["txt.fc1.b"] = {c.dim};
    s["txt.fc2.w"] = {c.dim, c.dim};
    s["txt.fc2.b"] = {c.dim};
    if (c.prior_dim > 0) {
      s["prior.fc1.w"] = {c.prior_hidden, c.dim};
      s["prior.fc1.b"] = {c.prior_hidden};
      s["prior.fc2.w"] = {c.prior_hidden, c.prior_hidden};
      s["prior.fc2.b"] = {c.prior_hidden};
      s["prior.out.w"] = {c.prior_dim, c.prior_hidden};
      s["prior.out.b"] = {c.prior_dim};
    }
    s["logit_scale"] = {1};
    return s;
  }

  void init(std::uint64_t seed) {
    at::Generator gen = at::detail::createCPUGenerator(seed);
    for (const auto& [name, shape] : shapes()) {
      at::Tensor t = at::empty(shape, at::kFloat);
      const std::string last = name.substr(name.rfind('.') + 1);
      if (name == "logit_scale") t.fill_(std::log(1.0 / 0.07));
      else if (last == "b" || last == "beta") t.zero_();
      else if (last == "g") t.fill_(1.0);
      else if (name == "txt.emb") t.normal_(0.0, 0.1, gen);
      else {
        std::int64_t fan_in = 1;
        for (std::size_t k = 1; k < shape.size(); ++k) fan_in *= shape[k];
        t.normal_(0.0, std::sqrt(2.0 / static_cast<double>(fan_in)), gen);
        if (name.find(".res.w") != std::string::npos) t.mul_(0.3);  // residual branches start small
      }
      t.set_requires_grad(true);
      params[name] = t;
    }
    if (config.prior_dim > 0) {
      prior_mean = at::zeros({config.prior_dim}, at::kFloat);
      prior_std = at::ones({config.prior_dim}, at::kFloat);
    }
  }

  at::Tensor conv_gn(const at::Tensor& x, const std::string& n, std::int64_t stride) const {
    at::Tensor y = at::conv2d(x, p(n + ".w"), p(n + ".b"), {stride, stride}, {1, 1});
    const std::int64_t groups = std::min<std::int64_t>(kGroups, y.size(1));
    return at::gelu(at::group_norm(y, groups, p(n + ".g"), p(n + ".beta"), 1e-5));
  }
};

LearnedEncoderNet::LearnedEncoderNet(const LearnedEncoderConfig& config, std::uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  if (config.widths.empty() || config.dim < 1 || config.text_buckets < 1 || config.text_width < 1 ||
      config.image_size < 16 || (config.prior_dim > 0 && config.prior_hidden < 1))
    throw ModelError("learned encoder: invalid sizes");
  impl_->config = config;
  impl_->init(seed);
}

LearnedEncoderNet::~LearnedEncoderNet() = default;
LearnedEncoderNet::LearnedEncoderNet(LearnedEncoderNet&&) noexcept = default;
LearnedEncoderNet& LearnedEncoderNet::operator=(LearnedEncoderNet&&) noexcept = default;

const LearnedEncoderConfig& LearnedEncoderNet::config() const { return impl_->config; }
std::map<std::string, at::Tensor>& LearnedEncoderNet::parameters() { return impl_->params; }
const std::map<std::string, at::Tensor>& LearnedEncoderNet::parameters() const { return impl_->params; }

std::map<std::string, at::Tensor> LearnedEncoderNet::state() const {
  std::map<std::string, at::Tensor> out;
  for (const auto& [k, v] : impl_->params) out[k] = v.detach().contiguous();
  if (impl_->config.prior_dim > 0) {
    out["prior.target_mean"] = impl_->prior_mean.contiguous();
    out["prior.target_std"] = impl_->prior_std.contiguous();
  }
  return out;
}

std::map<std::string, std::string> LearnedEncoderNet::metadata() const {
  const auto& c = impl_->config;
  return {{"format", kFormat},
          {"version", std::to_string(kFormatVersion)},
          {"image_size", std::to_string(c.image_size)},
          {"widths", fmt::format("{}", fmt::join(c.widths, ","))},
          {"text_buckets", std::to_string(c.text_buckets)},
          {"text_width", std::to_string(c.text_width)},
          {"dim", std::to_string(c.dim)},
          {"prior_target", c.prior_target},
          {"prior_dim", std::to_string(c.prior_dim)},
          {"prior_hidden", std::to_string(c.prior_hidden)}};
}

LearnedEncoderNet LearnedEncoderNet::from_safetensors(const SafeTensors& st, const std::string& where) {
  auto meta = [&](const std::string& k) -> const std::string& {
    auto it = st.metadata.find(k);
    if (it == st.metadata.end()) throw ParseError(fmt::format("{}: no '{}' in the metadata", where, k));
    return it->second;
  };
  if (meta("format") != kFormat) throw ParseError(fmt::format("{}: not a learned encoder weights file", where));
  LearnedEncoderConfig c;
  try {
    if (std::stoi(meta("version")) > kFormatVersion)
      throw ParseError(fmt::format("{}: encoder format version {} is newer than this library reads ({})", where,
                                   meta("version"), kFormatVersion));
    c.image_size = std::stoll(meta("image_size"));
    c.widths = parse_ints(meta("widths"));
    c.text_buckets = std::stoll(meta("text_buckets"));
    c.text_width = std::stoll(meta("text_width"));
    c.dim = std::stoll(meta("dim"));
    c.prior_target = meta("prior_target");
    c.prior_dim = std::stoll(meta("prior_dim"));
    c.prior_hidden = std::stoll(meta("prior_hidden"));
  } catch (const std::logic_error& e) {
    throw ParseError(fmt::format("{}: malformed metadata ({})", where, e.what()));
  }
  LearnedEncoderNet net(c, 0);
  for (auto& [name, t] : net.impl_->params) {
    auto it = st.tensors.find(name);
    if (it == st.tensors.end()) throw ParseError(fmt::format("{}: tensor '{}' is missing", where, name));
    if (it->second.sizes() != t.sizes())
      throw ParseError(fmt::format("{}: tensor '{}' is {}, expected {}", where, name,
                                   fmt::join(it->second.sizes(), "x"), fmt::join(t.sizes(), "x")));
    at::Tensor v = it->second.to(at::kFloat).clone();
    if (!at::isfinite(v).all().item<bool>())
      throw ParseError(fmt::format("{}: tensor '{}' is not finite", where, name));
    t = v.set_requires_grad(true);
  }
  if (c.prior_dim > 0) {
    at::Tensor mean, sd;
    for (const char* k : {"prior.target_mean", "prior.target_std"}) {
      auto it = st.tensors.find(k);
      if (it == st.tensors.end() || it->second.numel() != c.prior_dim)
        throw ParseError(fmt::format("{}: tensor '{}' with {} values expected", where, k, c.prior_dim));
      (std::string(k) == "prior.target_mean" ? mean : sd) = it->second.to(at::kFloat).flatten().clone();
    }
    net.set_prior_statistics(mean, sd);
  }
  return net;
}

at::Tensor LearnedEncoderNet::prepare(const at::Tensor& images) const {
  if (images.dim() != 4 || (images.size(1) != 3 && images.size(1) != 4) || images.size(2) < 16 || images.size(3) < 16)
    throw EvalError(fmt::format("learned encoder: expected B x 3 x H x W images of at least 16 px, got {}",
                                fmt::join(images.sizes(), " x ")));
  at::Tensor x = images.narrow(1, 0, 3).to(at::kFloat);
  const std::int64_t h = x.size(2), w = x.size(3), side = std::min(h, w);
  x = x.narrow(2, (h - side) / 2, side).narrow(3, (w - side) / 2, side);
  x = at::nan_to_num(x, 0.0, 1.0, 0.0).clamp(0.0, 1.0);
  return resize_image(x.contiguous(), impl_->config.image_size);
}

at::Tensor LearnedEncoderNet::embed_images(const at::Tensor& prepared) const {
  const Impl& m = *impl_;
  at::Tensor x = (prepared - 0.5) * 4.0;
  for (std::size_t i = 0; i < m.config.widths.size(); ++i) {
    const std::string st = fmt::format("img.s{}.", i);
    x = m.conv_gn(x, st + "down", 2);
    x = x + m.conv_gn(x, st + "res", 1);
  }
  at::Tensor mean = x.mean({2, 3});
  at::Tensor spread = at::sqrt(x.var({2, 3}, /*unbiased=*/false) + 1e-6);
  at::Tensor e = at::linear(at::cat({mean, spread}, 1), m.p("img.proj.w"), m.p("img.proj.b"));
  return e / e.norm(2, 1, true).clamp_min(1e-8);
}

at::Tensor LearnedEncoderNet::embed_texts(const std::vector<std::string>& texts) const {
  const Impl& m = *impl_;
  if (texts.empty()) throw EvalError("learned encoder: no text prompts");
  std::vector<std::int64_t> ids, offsets;
  std::vector<float> weights;
  for (const std::string& t : texts) {
    offsets.push_back(static_cast<std::int64_t>(ids.size()));
    const std::vector<std::string> words = prompt_words(t);
    for (const std::string& w : words) word_ids(w, m.config.text_buckets, ids, weights, 1.0f / words.size());
  }
  at::Tensor idx = at::tensor(ids, at::kLong), off = at::tensor(offsets, at::kLong);
  at::Tensor wts = at::tensor(weights, at::kFloat);
  at::Tensor bag = std::get<0>(at::embedding_bag(m.p("txt.emb"), idx, off, false, /*mode sum*/ 0, false, wts));
  at::Tensor h = at::gelu(at::linear(bag, m.p("txt.fc1.w"), m.p("txt.fc1.b")));
  at::Tensor e = at::linear(h, m.p("txt.fc2.w"), m.p("txt.fc2.b"));
  return e / e.norm(2, 1, true).clamp_min(1e-8);
}

at::Tensor LearnedEncoderNet::prior_standardised(const at::Tensor& text_embeddings) const {
  const Impl& m = *impl_;
  if (m.config.prior_dim <= 0) throw ModelError("learned encoder: these weights hold no prior");
  at::Tensor h = at::gelu(at::linear(text_embeddings, m.p("prior.fc1.w"), m.p("prior.fc1.b")));
  h = h + at::gelu(at::linear(h, m.p("prior.fc2.w"), m.p("prior.fc2.b")));
  return at::linear(h, m.p("prior.out.w"), m.p("prior.out.b"));
}

at::Tensor LearnedEncoderNet::prior(const at::Tensor& text_embeddings) const {
  return prior_standardised(text_embeddings) * impl_->prior_std + impl_->prior_mean;
}

void LearnedEncoderNet::set_prior_statistics(const at::Tensor& mean, const at::Tensor& std) {
  const std::int64_t d = impl_->config.prior_dim;
  if (d <= 0 || mean.numel() != d || std.numel() != d)
    throw ModelError(fmt::format("learned encoder: prior statistics need {} values each", d));
  impl_->prior_mean = mean.to(at::kFloat).flatten().clone();
  impl_->prior_std = std.to(at::kFloat).flatten().clamp_min(1e-6).clone();
}

at::Tensor LearnedEncoderNet::logit_scale() const { return impl_->p("logit_scale").exp(); }

std::string LearnedEncoderNet::weights_hash() const {
  std::uint64_t h = core_detail::kFnvOffset;
  for (const auto& [k, v] : state()) {
    h = core_detail::fnv1a(k, h);
    at::Tensor c = v.to(at::kFloat).contiguous();
    h = core_detail::fnv1a(std::string_view(static_cast<const char*>(c.data_ptr()), c.numel() * sizeof(float)), h);
  }
  return fmt::format("{:016x}", h);
}

at::Tensor cosine_similarities(const at::Tensor& queries, const at::Tensor& keys) {
  if (queries.dim() != 2 || keys.dim() != 2 || queries.size(1) != keys.size(1))
    throw EvalError(fmt::format("cosine_similarities: expected Q x D and K x D, got {} and {}",
                                fmt::join(queries.sizes(), " x "), fmt::join(keys.sizes(), " x ")));
  at::Tensor q = queries.to(at::kFloat), k = keys.to(at::kFloat);
  q = q / q.norm(2, 1, true).clamp_min(1e-12);
  k = k / k.norm(2, 1, true).clamp_min(1e-12);
  return at::mm(q, k.t());
}

}  // namespace matgraph
