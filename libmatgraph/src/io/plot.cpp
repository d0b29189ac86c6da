// Line plots (loss curves) drawn straight into a tensor, with labels from io/text.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/text.hpp"
#include "matgraph/core.hpp"
#include "matgraph/io.hpp"

namespace matgraph {

namespace {

struct Canvas {
  at::Tensor img;  // 3 x H x W
  at::TensorAccessor<float, 3> a;
  int W, H;
  explicit Canvas(at::Tensor t)
      : img(std::move(t)),
        a(img.accessor<float, 3>()),
        W(static_cast<int>(img.size(2))),
        H(static_cast<int>(img.size(1))) {}
  void dot(int x, int y, const float* c, int r) {
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const int px = x + dx, py = y + dy;
        if (px < 0 || py < 0 || px >= W || py >= H) continue;
        for (int k = 0; k < 3; ++k) a[k][py][px] = c[k];
      }
  }
  void line(double x0, double y0, double x1, double y1, const float* c, int r) {
    const int n = static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))) + 1;
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      dot(static_cast<int>(std::lround(x0 + (x1 - x0) * t)), static_cast<int>(std::lround(y0 + (y1 - y0) * t)), c, r);
    }
  }
};

std::string tick(double v) {
  if (v == 0) return "0";
  const double a = std::abs(v);
  if (a >= 1e4 || a < 1e-3) return fmt::format("{:.2e}", v);
  return fmt::format("{:.4g}", v);
}

}  // namespace

at::Tensor line_plot(const std::vector<PlotSeries>& series, const std::string& title, bool log_y, int width,
                     int height) {
  if (width < 160 || height < 120 || width > 8192 || height > 8192)
    throw Error(fmt::format("line_plot: size {}x{} outside 160x120..8192x8192", width, height));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::size_t n_max = 0;
  auto usable = [&](double v) { return std::isfinite(v) && (!log_y || v > 0); };
  for (const auto& s : series) {
    n_max = std::max(n_max, s.values.size());
    for (double v : s.values)
      if (usable(v)) {
        const double y = log_y ? std::log10(v) : v;
        lo = std::min(lo, y);
        hi = std::max(hi, y);
      }
  }
  Canvas cv(at::ones({3, height, width}, at::kFloat));
  const int left = 78, right = 16, top = title.empty() ? 14 : 32, bottom = 34;
  const int pw = width - left - right, ph = height - top - bottom;
  const float grey[3] = {0.55f, 0.55f, 0.55f}, light[3] = {0.9f, 0.9f, 0.9f};
  std::vector<std::tuple<int, int, std::string>> texts;
  if (!title.empty()) texts.emplace_back(left, 20, title);
  if (std::isfinite(lo)) {
    if (hi - lo < 1e-12) {
      lo -= 0.5;
      hi += 0.5;
    }
    for (int g = 1; g < 4; ++g) cv.line(left, top + ph * g / 4.0, left + pw, top + ph * g / 4.0, light, 0);
    const double xs = n_max > 1 ? static_cast<double>(pw) / static_cast<double>(n_max - 1) : 0.0;
    static const float palette[][3] = {{0.12f, 0.47f, 0.71f}, {0.84f, 0.15f, 0.16f}, {0.17f, 0.63f, 0.17f},
                                       {1.0f, 0.5f, 0.05f},   {0.58f, 0.4f, 0.74f},  {0.55f, 0.34f, 0.29f}};
    int legend_y = top + 16;
    for (std::size_t si = 0; si < series.size(); ++si) {
      const auto& s = series[si];
      const float* c = palette[si % 6];
      bool have = false;
      double px = 0, py = 0;
      for (std::size_t i = 0; i < s.values.size(); ++i) {
        if (!usable(s.values[i])) {
          have = false;
          continue;
        }
        const double y = log_y ? std::log10(s.values[i]) : s.values[i];
        const double x = left + xs * static_cast<double>(i), yy = top + ph * (hi - y) / (hi - lo);
        if (have) cv.line(px, py, x, yy, c, 1);
        else if (s.values.size() == 1) cv.dot(static_cast<int>(x), static_cast<int>(yy), c, 2);
        px = x;
        py = yy;
        have = true;
      }
      if (!s.label.empty()) {
        cv.line(left + pw - 150, legend_y - 5, left + pw - 126, legend_y - 5, c, 1);
        texts.emplace_back(left + pw - 120, legend_y, s.label);
        legend_y += 18;
      }
    }
    auto label = [&](double y) { return tick(log_y ? std::pow(10.0, y) : y); };
    texts.emplace_back(4, top + 10, label(hi));
    texts.emplace_back(4, top + ph, label(lo));
    texts.emplace_back(left - 4, height - 12, "0");
    texts.emplace_back(left + pw - 40, height - 12, std::to_string(n_max > 0 ? n_max - 1 : 0));
  }
  cv.line(left, top, left, top + ph, grey, 0);
  cv.line(left, top + ph, left + pw, top + ph, grey, 0);
  cv.line(left, top, left + pw, top, grey, 0);
  cv.line(left + pw, top, left + pw, top + ph, grey, 0);
  at::Tensor img = cv.img;
  io_detail::draw_text(img, texts, 13, "line plot");
  return img;
}

at::Tensor bar_chart(const std::vector<std::pair<std::string, double>>& bars, const std::string& title, int width) {
  if (bars.size() > 400) throw Error(fmt::format("bar_chart: {} bars (at most 400)", bars.size()));
  if (width < 240 || width > 8192) throw Error(fmt::format("bar_chart: width {} outside 240..8192", width));
  double hi = 0.0;
  for (const auto& [label, v] : bars) {
    if (!std::isfinite(v) || v < 0.0) throw Error(fmt::format("bar_chart: bar '{}' has value {}", label, v));
    hi = std::max(hi, v);
  }
  const int row = 18, top = title.empty() ? 8 : 30, left = 230, right = 90;
  const int height = top + row * static_cast<int>(std::max<std::size_t>(bars.size(), 1)) + 8;
  Canvas cv(at::ones({3, height, width}, at::kFloat));
  const float bar[3] = {0.12f, 0.47f, 0.71f}, grey[3] = {0.55f, 0.55f, 0.55f};
  std::vector<std::tuple<int, int, std::string>> texts;
  if (!title.empty()) texts.emplace_back(8, 20, title);
  const int pw = width - left - right;
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const int y0 = top + row * static_cast<int>(i);
    const int len = hi > 0 ? static_cast<int>(std::lround(pw * bars[i].second / hi)) : 0;
    for (int y = y0 + 3; y < y0 + row - 3; ++y) cv.line(left, y, left + len, y, bar, 0);
    std::string label = bars[i].first;
    if (label.size() > 34) label = label.substr(0, 33) + "~";
    texts.emplace_back(6, y0 + row - 5, label);
    texts.emplace_back(left + len + 6, y0 + row - 5, tick(bars[i].second));
  }
  cv.line(left, top, left, height - 8, grey, 0);
  at::Tensor img = cv.img;
  io_detail::draw_text(img, texts, 12, "bar chart");
  return img;
}

at::Tensor text_card(const std::string& text, int size) {
  if (size < 16) throw Error("text_card: size must be at least 16");
  at::Tensor img = at::full({3, size, size}, 0.92f);
  const int font = std::max(10, size / 16);
  const std::size_t width = static_cast<std::size_t>(std::max(6, (size - 12) * 2 / font));  // characters per line
  std::vector<std::string> lines;
  std::string line, word;
  auto push_word = [&] {
    if (word.empty()) return;
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    word.clear();
  };
  for (char c : text.substr(0, 2000)) {
    if (c == ' ' || c == '\n' || c == '\t') push_word();
    else word += c;
  }
  push_word();
  if (!line.empty()) lines.push_back(line);
  std::vector<std::tuple<int, int, std::string>> texts;
  const int step = font + font / 3;
  for (std::size_t i = 0; i < lines.size() && static_cast<int>(i + 1) * step + 8 < size; ++i)
    texts.emplace_back(6, 6 + static_cast<int>(i + 1) * step - font / 4, lines[i]);
  io_detail::draw_text(img, texts, font, "text card");
  return img;
}

}  // namespace matgraph
