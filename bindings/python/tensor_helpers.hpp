#pragma once
// Tensor-side helpers shared by the `_core` translation units that include torch.
#include <torch/extension.h>

#include "matgraph/eval.hpp"

namespace matgraph_py {

namespace py = pybind11;

/// A path (str / os.PathLike) read as an image, or a torch.Tensor as it is; TypeError otherwise.
at::Tensor image_arg(py::handle obj, const char* what);
/// The maps as {usage: tensor}.
py::dict from_maps(const matgraph::Maps& m);

}  // namespace matgraph_py
