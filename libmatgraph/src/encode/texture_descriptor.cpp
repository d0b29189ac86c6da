// The default, weight-free condition encoder: a texture descriptor built from statistics that
// describe materials. Every block is invariant to (circular) translation; the texture blocks work
// on luminance normalised by its mean and spread, so a brighter or dimmer light moves only the
// colour block.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <cmath>

#include "core/hash.hpp"
#include "encode/internal.hpp"
#include "matgraph/losses.hpp"

namespace matgraph::encode_detail {
namespace {

constexpr std::int64_t kSize = 128;  // working resolution
constexpr int kLevels = 5;           // octaves of the gradient energies: spacing 1 .. 16 px
constexpr int kBands = 8;            // radial spectrum bands
constexpr int kAngles = 4;           // angular spectrum bins
constexpr std::int64_t kNetChannels = 12;
constexpr int kNetLayers = 3;
constexpr std::int64_t kGram = kNetChannels * (kNetChannels + 1) / 2;

// Block weights: set so that each block contributes a similar share of the distance between
// different materials, then adjusted by leave-one-out retrieval on a small dataset (docs/dataset.md).
constexpr double kColourWeight = 0.9, kHistWeight = 0.5, kEnergyWeight = 0.65, kSpectrumWeight = 1.0, kGramWeight = 3.0;

// Machine-independent normal draws (splitmix64 + Box-Muller), so the fixed network is the same
// everywhere regardless of the torch version's generators.
std::vector<float> fixed_normals(std::size_t n, std::uint64_t seed) {
  std::vector<float> out(n);
  core_detail::SplitMix64 rng(seed);
  for (std::size_t i = 0; i < n; i += 2) {
    const double u1 = rng.uniform(), u2 = rng.uniform();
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

// 3 x 3 convolution with dilation d and circular padding (shift-equivariant).
at::Tensor circular_conv(const at::Tensor& x, const at::Tensor& w, std::int64_t d) {
  return at::conv2d(at::pad(x, {d, d, d, d}, "circular"), w, at::Tensor(), at::IntArrayRef{1, 1}, at::IntArrayRef{0, 0},
                    at::IntArrayRef{d, d});
}

// A 2 x 2 box average at spacing d (circular): applied at d = 1, 2, 4, ... it gives the octave
// pyramid's smoothing without subsampling, so every level stays exactly shift-equivariant.
at::Tensor box2(const at::Tensor& x, std::int64_t d) {
  at::Tensor h = (x + at::roll(x, {d}, {3})) * 0.5;
  return (h + at::roll(h, {d}, {2})) * 0.5;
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
      throw EvalError(
          fmt::format("encode: expected B x 3 x H x W images of at least 16 px, got {}", fmt::join(x.sizes(), " x ")));
    x = x.narrow(1, 0, 3).to(at::kFloat);
    if (x.size(2) != kSize || x.size(3) != kSize) {
      if (x.size(2) >= kSize && x.size(3) >= kSize) x = at::adaptive_avg_pool2d(x, {kSize, kSize});
      else x = at::upsample_bilinear2d(x, {kSize, kSize}, false);
    }
    return at::clamp(x, 0.0, 1.0);
  }

  // Colour statistics, mostly relative to the mean luminance so that a brighter or dimmer light
  // moves only the first number: mean L; L quantiles and spread over mean L; chromaticity (a, b
  // means and spreads over mean L); chroma over mean L; the chroma-weighted mean hue direction.
  static at::Tensor colour_block(const at::Tensor& L, const at::Tensor& ab) {
    const std::int64_t B = L.size(0);
    at::Tensor l = L.view({B, -1});
    at::Tensor lm = l.mean(1, true), norm = lm + 0.05;
    at::Tensor q = at::quantile(l, at::tensor({0.1, 0.5, 0.9}, L.options()), 1).transpose(0, 1) / norm;
    at::Tensor sd = at::sqrt(l.var(1, false, true) + 1e-10) / norm;
    at::Tensor a = ab.narrow(1, 0, 1).flatten(1), b = ab.narrow(1, 1, 1).flatten(1);
    at::Tensor chroma = at::sqrt(a * a + b * b + 1e-10);
    at::Tensor chrom = at::cat({a.mean(1, true), b.mean(1, true), at::sqrt(a.var(1, false, true) + 1e-10),
                                at::sqrt(b.var(1, false, true) + 1e-10), chroma.mean(1, true)},
                               1) /
                       norm;
    at::Tensor hue = at::stack({a.sum(1), b.sum(1)}, 1) / (chroma.sum(1, true) + 1e-6);  // mean unit hue x chroma share
    return at::cat({lm * 2.0, q, sd, chrom, hue}, 1);                                    // 12
  }

  // Shares of pixels by hue (8 sectors, chromatic pixels) or achromatic, and a luminance histogram.
  static at::Tensor histogram_block(const at::Tensor& L, const at::Tensor& ab) {
    const std::int64_t B = L.size(0);
    at::Tensor a = ab.narrow(1, 0, 1).flatten(1), b = ab.narrow(1, 1, 1).flatten(1);
    at::Tensor chroma = at::sqrt(a * a + b * b);
    at::Tensor sector =
        at::floor(at::remainder(at::atan2(b, a), 2.0 * M_PI) / (2.0 * M_PI) * 8.0).clamp(0, 7).to(at::kLong);
    at::Tensor bin = at::where(chroma > 0.08, sector, at::full_like(sector, 8));
    at::Tensor hue =
        at::zeros({B, 9}, L.options()).scatter_add_(1, bin, at::ones_like(chroma)) / static_cast<double>(a.size(1));
    // Luminance relative to its mean (0 .. 2 in 8 bins), so the histogram does not slide with the light.
    at::Tensor rel = L.flatten(1) / (L.flatten(1).mean(1, true) + 1e-3);
    at::Tensor lbin = at::floor(rel.clamp(0.0, 1.9999) * 4.0).to(at::kLong);
    at::Tensor lum =
        at::zeros({B, 8}, L.options()).scatter_add_(1, lbin, at::ones_like(chroma)) / static_cast<double>(a.size(1));
    return at::cat({hue, lum}, 1);  // 17
  }

  // Log energies of circular derivatives in four orientations and of the Laplacian, per octave.
  static at::Tensor energy_block(at::Tensor Ln) {
    std::vector<at::Tensor> e;
    for (int l = 0; l < kLevels; ++l) {
      const std::int64_t d = std::int64_t{1} << l;  // differences at the level's spacing
      at::Tensor dx = at::roll(Ln, {-d}, {3}) - Ln, dy = at::roll(Ln, {-d}, {2}) - Ln;
      at::Tensor d1 = (dx + dy) * M_SQRT1_2, d2 = (dx - dy) * M_SQRT1_2;
      at::Tensor lap = at::roll(Ln, {d}, {3}) + at::roll(Ln, {-d}, {3}) + at::roll(Ln, {d}, {2}) +
                       at::roll(Ln, {-d}, {2}) - 4.0 * Ln;
      for (const at::Tensor& r : {dx, dy, d1, d2, lap}) e.push_back(at::log(r.pow(2).mean({1, 2, 3}) + 1e-4));
      if (l + 1 < kLevels) Ln = box2(Ln, d);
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
      const std::int64_t d = std::int64_t{1} << l;  // dilation in place of pooling (shift-equivariant)
      x = at::relu(circular_conv(x, weights_[static_cast<std::size_t>(l)], d));
      at::Tensor g = upper(gram_matrix(x));
      g = signed_sqrt(g);
      out.push_back(g / (g.norm(2, {1}, true) + 1e-8) / std::sqrt(static_cast<double>(kNetLayers)));
      if (l + 1 < kNetLayers) x = box2(x, d);
    }
    return at::cat(out, 1);  // 3 x 78
  }

  std::vector<at::Tensor> weights_;
  at::Tensor radius_, angle_;
};

}  // namespace

std::unique_ptr<Encoder> make_texture_descriptor() { return std::make_unique<TextureDescriptor>(); }

}  // namespace matgraph::encode_detail
