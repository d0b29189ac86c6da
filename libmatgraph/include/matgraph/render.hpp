#pragma once
// matgraph render: the co-located point-light GGX render of ../shared/reference/rendering.md,
// a differentiable, batched function of the material maps.

#include <ATen/core/Tensor.h>

#include "matgraph/eval.hpp"

namespace matgraph {

/// Which shading model the render uses.
enum class ShadingModel {
  ColocatedGGX,  ///< the anchors' simplified GGX (Fresnel = f0, geometry term x^2)
  CookTorrance,  ///< GGX with Schlick Fresnel and Smith geometry
};

/// Normal map convention of the input normal map.
enum class NormalFormat { DirectX, OpenGL };

/// Render settings; defaults are the anchors' constants.
struct RenderOptions {
  double plane_size = 30.0;         ///< width of the square plane, centred at the origin
  double camera_height = 25.0;      ///< camera = light position (0, 0, h)
  double light_intensity = 3300.0;  ///< per channel, inverse-square fall-off
  double f0 = 0.04;                 ///< dielectric Fresnel reflectance
  NormalFormat normal_format = NormalFormat::DirectX;
  ShadingModel model = ShadingModel::ColocatedGGX;
};

/// Renders maps to an sRGB image B x 3 x H x W in [0,1]. Missing maps take Maps::with_defaults.
/// Throws EvalError if the maps disagree in batch or resolution, or have the wrong channel counts.
MATGRAPH_API at::Tensor render(const Maps& maps, const RenderOptions& opts = {});

}  // namespace matgraph
