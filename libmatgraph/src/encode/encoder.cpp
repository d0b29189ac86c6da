// Encoder construction by name, and leave-one-out retrieval measures over condition vectors.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <algorithm>

#include "encode/internal.hpp"

namespace matgraph {

Encoder::~Encoder() = default;

const std::vector<std::string>& encoder_names() {
  static const std::vector<std::string> names = {"texture", "learned", "texture+learned"};
  return names;
}

std::unique_ptr<Encoder> make_encoder(const std::string& name, const EncoderOptions& opts) {
  if (name == "texture" || name.empty()) return encode_detail::make_texture_descriptor();
  if (name == "learned") return encode_detail::make_learned_encoder(opts.weights);
  if (name == "texture+learned") return encode_detail::make_joined_encoder(opts.weights);
  throw ModelError(fmt::format("unknown encoder '{}' (known: {})", name, fmt::join(encoder_names(), ", ")));
}

at::Tensor descriptor_distances(const at::Tensor& queries, const at::Tensor& keys) {
  if (queries.dim() != 2 || keys.dim() != 2 || queries.size(1) != keys.size(1))
    throw EvalError(fmt::format("descriptor_distances: expected Q x D and K x D, got {} and {}",
                                fmt::join(queries.sizes(), " x "), fmt::join(keys.sizes(), " x ")));
  at::Tensor q = queries.to(at::kDouble), k = keys.to(at::kDouble);
  at::Tensor d = q.pow(2).sum(1, true) + k.pow(2).sum(1).unsqueeze(0) - 2.0 * at::mm(q, k.t());
  return d.clamp_min(0.0).to(at::kFloat);
}

std::vector<double> retrieval_recall(const at::Tensor& descriptors, const std::vector<std::int64_t>& labels,
                                     const std::vector<int>& ks) {
  const std::int64_t n = descriptors.dim() == 2 ? descriptors.size(0) : -1;
  if (n < 2 || static_cast<std::int64_t>(labels.size()) != n)
    throw EvalError(
        fmt::format("retrieval_recall: {} descriptors and {} labels (need N x D with N >= 2 and one label each)", n,
                    labels.size()));
  int kmax = 1;
  for (int k : ks) {
    if (k < 1) throw EvalError("retrieval_recall: k must be at least 1");
    kmax = std::max(kmax, k);
  }
  kmax = static_cast<int>(std::min<std::int64_t>(kmax, n - 1));
  at::Tensor lab = at::tensor(labels, at::kLong);
  std::vector<std::int64_t> hits(ks.size(), 0);
  const std::int64_t chunk = 1024;
  for (std::int64_t s = 0; s < n; s += chunk) {
    const std::int64_t m = std::min(chunk, n - s);
    at::Tensor d = descriptor_distances(descriptors.narrow(0, s, m), descriptors);
    d.narrow(1, s, m).diagonal().fill_(std::numeric_limits<float>::infinity());             // leave the query out
    at::Tensor nn = std::get<1>(at::topk(d, kmax, 1, /*largest=*/false, /*sorted=*/true));  // m x kmax
    at::Tensor same = lab.index_select(0, nn.flatten()).view({m, kmax}) == lab.narrow(0, s, m).unsqueeze(1);
    for (std::size_t i = 0; i < ks.size(); ++i) {
      const std::int64_t k = std::min<std::int64_t>(ks[i], kmax);
      hits[i] += same.narrow(1, 0, k).any(1).sum().item<std::int64_t>();
    }
  }
  std::vector<double> out;
  for (std::int64_t h : hits) out.push_back(static_cast<double>(h) / static_cast<double>(n));
  return out;
}

}  // namespace matgraph
