// The default, weight-free condition encoder: a texture descriptor built from statistics that
// describe materials. Every block is invariant to (circular) translation; the texture blocks work
// on luminance normalised by its mean and spread, so a brighter or dimmer light moves only the
// colour block.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <cmath>

#include "encode/internal.hpp"
#include "matgraph/losses.hpp"

namespace matgraph::encode_detail {
namespace {

constexpr std::int64_t kSize = 128;     // working resolution
constexpr int kLevels = 5;              // pyramid levels for the gradient energies: 128 .. 8 px
constexpr int kBands = 8;               // radial spectrum bands
constexpr int kAngles = 4;              // angular spectrum bins
constexpr std::int64_t kNetChannels = 12;
constexpr int kNetLayers = 3;
constexpr std::int64_t kGram = kNetChannels * (kNetChannels + 1) / 2;

// Block weights: each block's typical spread across materials is brought to a similar size, with
// colour counted twice (the blocks were weighed on the dataset of issue 5; see docs/dataset.md).
constexpr double kColourWeight = 4.0, kHistWeight = 1.5, kEnergyWeight = 0.25, kSpectrumWeight = 0.25,
                 kGramWeight = 1.0;

// Machine-independent normal draws (splitmix64 + Box-Muller), so the fixed network is the same
// everywhere regardless of the torch version's generators.
std::vector<float> fixed_normals(std::size_t n, std::uint64_t seed) {
  std::vector<float> out(n);
  std::uint64_t s = seed;
  auto next = [&s]() {
    s += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = s;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (static_cast<double>(z >> 11) + 0.5) / 9007199254740992.0;
  };
  for (std::size_t i = 0; i < n; i += 2) {
    const double u1 = next(), u2 = next();
    const double r = std::sqrt(-2.0 * std::log(u1));
    out[i] = static_cast<float>(r * std::cos(6.283185307179586 * u2));
    if (i + 1 < n) out[i + 1] = static_cast<float>(r * std::sin(6.283185307179586 * u2));
  }
  return out;
}

at::Tensor conv_weights(std::int64_t out_c, std::int64_t in_c, std::uint64_t seed) {
  std::vector<float> w = fixed_normals(static_cast<std::size_t>(out_c * in_c * 9), seed);
  at::Tensor t = at::from_blob(w.data(), {out_c, in_c, 3, 3}, at::kFloat).clone();
  return t * static_cast<float>(std::sqrt(2.0 / static_cast<double>(in_c * 9)));  // He scaling
}

at::Tensor circular_conv(const at::Tensor& x, const at::Tensor& w) {
  return at::conv2d(at::pad(x, {1, 1, 1, 1}, "circular"), w);
}

// The upper triangle (diagonal included) of B x C x C matrices: B x C(C+1)/2.
at::Tensor upper(const at::Tensor& m) {
  const std::int64_t c = m.size(1);
  at::Tensor idx = at::triu_indices(c, c, 0, at::kLong);
  return m.index({at::indexing::Slice(), idx[0], idx[1]});
}

at::Tensor signed_sqrt(const at::Tensor& x) { return at::sign(x) * at::sqrt(x.abs() + 1e-12); }

class TextureDescriptor final : public Encoder {
 public:
  TextureDescriptor() {
    std::int64_t in_c = 3;
    for (int l = 0; l < kNetLayers; ++l) {
      weights_.push_back(conv_weights(kNetChannels, in_c, 0x6D67746578ull + static_cast<std::uint64_t>(l)));
      in_c = kNetChannels;
    }
    // Radial frequency (cycles per tile) and angle of every FFT bin, for the spectrum blocks.
    at::Tensor f = at::fft_fftfreq(kSize, 1.0, at::TensorOptions().dtype(at::kFloat)) * static_cast<double>(kSize);
    at::Tensor fy = f.view({kSize, 1}).expand({kSize, kSize}), fx = f.view({1, kSize}).expand({kSize, kSize});
    radius_ = at::sqrt(fx * fx + fy * fy);
    angle_ = at::remainder(at::atan2(fy, fx), M_PI);
  }
  std::string name() const override { return "texture"; }
  std::int64_t dim() const override { return kDim; }

  at::Tensor encode(const at::Tensor& images) const override {
    at::Tensor x = prepare(images);  // B x 3 x 128 x 128
    at::Tensor lab = srgb_to_lab(x);
    at::Tensor L = lab.narrow(1, 0, 1) / 100.0, ab = lab.narrow(1, 1, 2) / 100.0;
    const std::int64_t B = x.size(0);
    std::vector<at::Tensor> blocks;
    blocks.push_back(colour_block(L, ab) * kColourWeight);
    blocks.push_back(histogram_block(L, ab) * kHistWeight);
    at::Tensor sd = at::sqrt(L.var({2, 3}, /*unbiased=*/false, /*keepdim=*/true) + 1e-8);
    at::Tensor Ln = (L - L.mean({2, 3}, true)) / (sd + 0.02);
    blocks.push_back(energy_block(Ln) * (kEnergyWeight / std::sqrt(static_cast<double>(kLevels * 5))));
    blocks.push_back(spectrum_block(Ln) * (kSpectrumWeight / std::sqrt(static_cast<double>(kBands + kAngles))));
    blocks.push_back(gram_block(lab, sd) * kGramWeight);
    at::Tensor d = at::cat(blocks, 1).to(at::kFloat).contiguous();
    TORCH_CHECK(d.size(0) == B && d.size(1) == kDim, "texture descriptor has ", d.size(1), " numbers, expected ", kDim);
    return d;
  }

  static constexpr std::int64_t kDim = 12 + 17 + kLevels * 5 + kBands + kAngles + kGram * kNetLayers;

 private:
  static at::Tensor prepare(const at::Tensor& images) {
    at::Tensor x = images;
    if (x.dim() == 3) x = x.unsqueeze(0);
    if (x.dim() != 4 || (x.size(1) != 3 && x.size(1) != 4) || x.size(2) < 16 || x.size(3) < 16)
      throw EvalError(fmt::format("encode: expected B x 3 x H x W images of at least 16 px, got {}",
                                  fmt::join(x.sizes(), " x ")));
    x = x.narrow(1, 0, 3).to(at::kFloat);
    if (x.size(2) != kSize || x.size(3) != kSize) {
      if (x.size(2) >= kSize && x.size(3) >= kSize)
        x = at::adaptive_avg_pool2d(x, {kSize, kSize});
      else
        x = at::upsample_bilinear2d(x, {kSize, kSize}, false);
    }
    return at::clamp(x, 0.0, 1.0);
  }

  // Lab means and spreads, luminance quantiles, mean chroma and the chroma-weighted mean hue.
  static at::Tensor colour_block(const at::Tensor& L, const at::Tensor& ab) {
    const std::int64_t B = L.size(0);
    at::Tensor lab = at::cat({L, ab}, 1).flatten(2);  // B x 3 x N
    at::Tensor mean = lab.mean(2), sd = at::sqrt(lab.var(2, false) + 1e-10);
    at::Tensor q = at::quantile(L.view({B, -1}), at::tensor({0.1, 0.5, 0.9}, L.options()), 1).transpose(0, 1);
    at::Tensor a = ab.narrow(1, 0, 1).flatten(1), b = ab.narrow(1, 1, 1).flatten(1);
    at::Tensor chroma = at::sqrt(a * a + b * b + 1e-10);
    at::Tensor hue = at::stack({a.sum(1), b.sum(1)}, 1) / (chroma.sum(1, true) + 1e-6);  // mean unit hue x chroma share
    return at::cat({mean, sd, q, chroma.mean(1, true), hue}, 1);  // 12
  }

  // Shares of pixels by hue (8 sectors, chromatic pixels) or achromatic, and a luminance histogram.
  static at::Tensor histogram_block(const at::Tensor& L, const at::Tensor& ab) {
    const std::int64_t B = L.size(0);
    at::Tensor a = ab.narrow(1, 0, 1).flatten(1), b = ab.narrow(1, 1, 1).flatten(1);
    at::Tensor chroma = at::sqrt(a * a + b * b);
    at::Tensor sector = at::floor(at::remainder(at::atan2(b, a), 2.0 * M_PI) / (2.0 * M_PI) * 8.0).clamp(0, 7).to(at::kLong);
    at::Tensor bin = at::where(chroma > 0.08, sector, at::full_like(sector, 8));
    at::Tensor hue = at::zeros({B, 9}, L.options()).scatter_add_(1, bin, at::ones_like(chroma)) / static_cast<double>(a.size(1));
    at::Tensor lbin = at::floor(L.flatten(1).clamp(0.0, 0.9999) * 8.0).to(at::kLong);
    at::Tensor lum = at::zeros({B, 8}, L.options()).scatter_add_(1, lbin, at::ones_like(chroma)) / static_cast<double>(a.size(1));
    return at::cat({hue, lum}, 1);  // 17
  }

  // Log energies of circular derivatives in four orientations and of the Laplacian, per octave.
  static at::Tensor energy_block(at::Tensor Ln) {
    std::vector<at::Tensor> e;
    for (int l = 0; l < kLevels; ++l) {
      at::Tensor dx = at::roll(Ln, {-1}, {3}) - Ln, dy = at::roll(Ln, {-1}, {2}) - Ln;
      at::Tensor d1 = (dx + dy) * M_SQRT1_2, d2 = (dx - dy) * M_SQRT1_2;
      at::Tensor lap = at::roll(Ln, {1}, {3}) + at::roll(Ln, {-1}, {3}) + at::roll(Ln, {1}, {2}) + at::roll(Ln, {-1}, {2}) - 4.0 * Ln;
      for (const at::Tensor& r : {dx, dy, d1, d2, lap}) e.push_back(at::log(r.pow(2).mean({1, 2, 3}) + 1e-4));
      if (l + 1 < kLevels) Ln = at::avg_pool2d(Ln, {2, 2});
    }
    return at::stack(e, 1);  // 25
  }

  // Log mean power in octave-spaced radial bands, and the share of power per orientation.
  at::Tensor spectrum_block(const at::Tensor& Ln) const {
    at::Tensor p = at::abs(at::fft_fft2(Ln.squeeze(1))).pow(2) / static_cast<double>(kSize * kSize);  // B x H x W
    std::vector<at::Tensor> out;
    for (int k = 0; k < kBands; ++k) {
      const double lo = std::pow(2.0, 6.0 * k / kBands), hi = std::pow(2.0, 6.0 * (k + 1) / kBands);
      at::Tensor m = ((radius_ >= lo) & (radius_ < hi)).to(p.scalar_type());
      out.push_back(at::log((p * m).sum({1, 2}) / m.sum().clamp_min(1.0) + 1e-6));
    }
    at::Tensor mid = ((radius_ >= 4.0) & (radius_ < 64.0)).to(p.scalar_type());
    at::Tensor total = (p * mid).sum({1, 2}) + 1e-8;
    for (int k = 0; k < kAngles; ++k) {
      const double lo = M_PI * k / kAngles, hi = M_PI * (k + 1) / kAngles;
      at::Tensor m = ((angle_ >= lo) & (angle_ < hi)).to(p.scalar_type()) * mid;
      out.push_back((p * m).sum({1, 2}) / total * static_cast<double>(kAngles));
    }
    return at::stack(out, 1);  // 12
  }

  // Gram matrices of a fixed random network on Lab with the mean removed and the luminance spread
  // normalised; signed square roots, each layer's block scaled to unit length.
  at::Tensor gram_block(const at::Tensor& lab, const at::Tensor& sd) const {
    at::Tensor x = lab / 100.0;
    x = x - x.mean({2, 3}, true);
    x = x / (sd + 0.02);
    std::vector<at::Tensor> out;
    for (int l = 0; l < kNetLayers; ++l) {
      x = at::relu(circular_conv(x, weights_[static_cast<std::size_t>(l)]));
      at::Tensor g = upper(gram_matrix(x));
      g = signed_sqrt(g);
      out.push_back(g / (g.norm(2, {1}, true) + 1e-8) / std::sqrt(static_cast<double>(kNetLayers)));
      if (l + 1 < kNetLayers) x = at::avg_pool2d(x, {2, 2});
    }
    return at::cat(out, 1);  // 3 x 78
  }

  std::vector<at::Tensor> weights_;
  at::Tensor radius_, angle_;
};

}  // namespace

std::unique_ptr<Encoder> make_texture_descriptor() { return std::make_unique<TextureDescriptor>(); }

}  // namespace matgraph::encode_detail
