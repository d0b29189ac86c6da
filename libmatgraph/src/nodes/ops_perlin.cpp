// Periodic Perlin noise as one pass per image, forward and backward (a custom autograd function):
// the lattice is regular, so each column's cell, offset and fade weight and each row's are computed
// once, and every pixel reads its four corner gradients. Bit for bit what ops::perlin_reference
// computes with ATen's elementwise operations (same operations in the same order, in the same
// precision), at a fraction of the passes and without their saved intermediates.
#include <ATen/Dispatch.h>
#include <ATen/Parallel.h>
#include <torch/csrc/autograd/custom_function.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "nodes/ops.hpp"

namespace matgraph::ops {
namespace {

// One axis of the lattice at the pixel centres: cell (wrapped), next cell, offset in the cell and
// its quintic fade, as the reference computes them.
template <typename T>
struct Axis {
  std::vector<std::int64_t> i0, i1;
  std::vector<T> f, w;
  Axis(std::int64_t res, std::int64_t cells) : i0(res), i1(res), f(res), w(res) {
    const T c = static_cast<T>(cells), r = static_cast<T>(res);
    for (std::int64_t k = 0; k < res; ++k) {
      const T u = (static_cast<T>(k) + static_cast<T>(0.5)) / r;
      const T x = u * c;
      const T x0 = std::floor(x);
      f[k] = x - x0;
      const T t = f[k];
      w[k] = t * t * t * (t * (t * static_cast<T>(6.0) - static_cast<T>(15.0)) + static_cast<T>(10.0));
      auto wrapped = [&](T v) { return static_cast<std::int64_t>(v - std::floor(v / c) * c); };
      i0[k] = wrapped(x0);
      i1[k] = wrapped(x0 + static_cast<T>(1.0));
    }
  }
};

template <typename T>
void perlin_forward(const T* gx, const T* gy, std::int64_t B, std::int64_t table_batch, std::int64_t res,
                    std::int64_t cells, T* out) {
  const Axis<T> ax(res, cells), ay(res, cells);
  const std::int64_t n = cells * cells;
  at::parallel_for(0, B * res, 16, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t row = begin; row < end; ++row) {
      const std::int64_t b = row / res, y = row % res;
      const T* tx = gx + (table_batch == 1 ? 0 : b * n);
      const T* ty = gy + (table_batch == 1 ? 0 : b * n);
      const std::int64_t r0 = ay.i0[y] * cells, r1 = ay.i1[y] * cells;
      const T fy = ay.f[y], wy = ay.w[y], fy1 = fy - static_cast<T>(1.0);
      T* o = out + row * res;
      for (std::int64_t x = 0; x < res; ++x) {
        const std::int64_t c0 = ax.i0[x], c1 = ax.i1[x];
        const T fx = ax.f[x], wx = ax.w[x], fx1 = fx - static_cast<T>(1.0);
        const T a = tx[r0 + c0] * fx + ty[r0 + c0] * fy;
        const T bq = tx[r0 + c1] * fx1 + ty[r0 + c1] * fy;
        const T cq = tx[r1 + c0] * fx + ty[r1 + c0] * fy1;
        const T d = tx[r1 + c1] * fx1 + ty[r1 + c1] * fy1;
        const T n0 = a + (bq - a) * wx, n1 = cq + (d - cq) * wx;
        o[x] = n0 + (n1 - n0) * wy;
      }
    }
  });
}

// Gradients of the lattice tables (accumulated in double) from the output's gradient g.
template <typename T>
void perlin_backward(const T* g, std::int64_t B, std::int64_t table_batch, std::int64_t res, std::int64_t cells, T* dgx,
                     T* dgy) {
  const Axis<T> ax(res, cells), ay(res, cells);
  const std::int64_t n = cells * cells;
  std::vector<std::vector<double>> acc(static_cast<std::size_t>(B), std::vector<double>(2 * n, 0.0));
  at::parallel_for(0, B, 1, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t b = begin; b < end; ++b) {
      double* sx = acc[static_cast<std::size_t>(b)].data();
      double* sy = sx + n;
      for (std::int64_t y = 0; y < res; ++y) {
        const std::int64_t r0 = ay.i0[y] * cells, r1 = ay.i1[y] * cells;
        const double fy = ay.f[y], wy = ay.w[y], fy1 = fy - 1.0;
        const T* gr = g + (b * res + y) * res;
        for (std::int64_t x = 0; x < res; ++x) {
          const double gv = gr[x];
          if (gv == 0.0) continue;
          const std::int64_t c0 = ax.i0[x], c1 = ax.i1[x];
          const double fx = ax.f[x], wx = ax.w[x], fx1 = fx - 1.0;
          const double w00 = gv * (1.0 - wx) * (1.0 - wy), w01 = gv * wx * (1.0 - wy);
          const double w10 = gv * (1.0 - wx) * wy, w11 = gv * wx * wy;
          sx[r0 + c0] += w00 * fx;
          sy[r0 + c0] += w00 * fy;
          sx[r0 + c1] += w01 * fx1;
          sy[r0 + c1] += w01 * fy;
          sx[r1 + c0] += w10 * fx;
          sy[r1 + c0] += w10 * fy1;
          sx[r1 + c1] += w11 * fx1;
          sy[r1 + c1] += w11 * fy1;
        }
      }
    }
  });
  // A table shared by the whole batch gets the sum over the batch.
  for (std::int64_t b = 0; b < B; ++b) {
    const std::int64_t t = table_batch == 1 ? 0 : b;
    const double* s = acc[static_cast<std::size_t>(b)].data();
    for (std::int64_t k = 0; k < n; ++k) {
      dgx[t * n + k] += static_cast<T>(s[k]);
      dgy[t * n + k] += static_cast<T>(s[n + k]);
    }
  }
}

struct PerlinFunction : public torch::autograd::Function<PerlinFunction> {
  static at::Tensor forward(torch::autograd::AutogradContext* ctx, const at::Tensor& gx, const at::Tensor& gy,
                            std::int64_t batch, std::int64_t res, std::int64_t cells) {
    at::Tensor tx = gx.contiguous(), ty = gy.contiguous();
    at::Tensor out = at::empty({batch, 1, res, res}, gx.options());
    AT_DISPATCH_FLOATING_TYPES(gx.scalar_type(), "perlin", [&] {
      perlin_forward<scalar_t>(tx.data_ptr<scalar_t>(), ty.data_ptr<scalar_t>(), batch, tx.size(0), res, cells,
                               out.data_ptr<scalar_t>());
    });
    ctx->saved_data["table_batch"] = tx.size(0);
    ctx->saved_data["res"] = res;
    ctx->saved_data["cells"] = cells;
    return out;
  }

  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    const std::int64_t table_batch = ctx->saved_data["table_batch"].toInt();
    const std::int64_t res = ctx->saved_data["res"].toInt(), cells = ctx->saved_data["cells"].toInt();
    at::Tensor g = grads[0].contiguous();
    const std::int64_t B = g.size(0);
    at::Tensor dgx = at::zeros({table_batch, cells * cells}, g.options()), dgy = at::zeros_like(dgx);
    AT_DISPATCH_FLOATING_TYPES(g.scalar_type(), "perlin_backward", [&] {
      perlin_backward<scalar_t>(g.data_ptr<scalar_t>(), B, table_batch, res, cells, dgx.data_ptr<scalar_t>(),
                                dgy.data_ptr<scalar_t>());
    });
    return {dgx, dgy, at::Tensor(), at::Tensor(), at::Tensor()};
  }
};

}  // namespace

bool reference_kernels() {
  const char* env = std::getenv("MATGRAPH_REFERENCE_KERNELS");
  return env && std::strcmp(env, "1") == 0;
}

at::Tensor perlin(std::int64_t res, std::int64_t cells, const at::Tensor& angles, const at::TensorOptions& o) {
  if (reference_kernels()) return perlin_reference(res, cells, angles, o);
  at::Tensor a = angles.to(o.dtype());
  return PerlinFunction::apply(at::cos(a), at::sin(a), a.size(0), res, cells);
}

}  // namespace matgraph::ops
