// Python bindings of everything tensor-valued: parameters, evaluation, rendering and image I/O.
// Tensors cross as torch.Tensor without copying. Conversions need the GIL; the computation itself
// runs with the GIL released so that other Python threads keep going.
#include <torch/extension.h>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "matgraph/eval.hpp"
#include "matgraph/io.hpp"
#include "matgraph/render.hpp"
#include "tensor_helpers.hpp"

namespace matgraph_py {

using matgraph::Graph;
using matgraph::Maps;
using matgraph::ParameterSet;

namespace {

// A torch.Tensor as it is; numpy arrays, numbers and lists through torch.as_tensor.
at::Tensor as_tensor(py::handle obj, const std::string& what) {
  if (THPVariable_Check(obj.ptr())) return THPVariable_Unpack(obj.ptr());
  try {
    return py::module_::import("torch").attr("as_tensor")(obj).cast<at::Tensor>();
  } catch (py::error_already_set&) {
    throw py::type_error(what + ": expected a torch.Tensor (or array-like), got " +
                         py::str(py::type::handle_of(obj)).cast<std::string>());
  }
}

std::string key_of(py::handle k, const char* what) {
  if (!py::isinstance<py::str>(k)) throw py::type_error(std::string(what) + " keys must be str");
  return k.cast<std::string>();
}

ParameterSet to_parameters(const py::dict& d) {
  ParameterSet p;
  for (auto item : d) {
    std::string k = key_of(item.first, "parameter");
    at::Tensor t = as_tensor(item.second, "parameter '" + k + "'");
    if (t.dim() == 0) t = t.reshape({1});
    p.values[k] = t;
  }
  return p;
}

py::dict from_parameters(const ParameterSet& p) {
  py::dict d;
  for (const auto& [k, t] : p.values) d[py::str(k)] = t;
  return d;
}

Maps to_maps(const py::dict& d) {
  Maps m;
  for (auto item : d) {
    std::string k = key_of(item.first, "map");
    const auto& u = Maps::usages();
    const matgraph::NodeType* out = matgraph::Registry::global().find("output_" + k);
    if (std::find(u.begin(), u.end(), k) == u.end() && !(out && out->output_usage == k))
      throw py::value_error("unknown map '" + k +
                            "' (expected basecolor, normal, roughness, metallic, height or "
                            "another output usage such as ambientocclusion)");
    at::Tensor t = as_tensor(item.second, "map '" + k + "'");
    if (t.dim() == 3) t = t.unsqueeze(0);  // C x H x W: a batch of one
    m.set(k, t);
  }
  return m;
}

matgraph::EvalOptions eval_options(int res, std::optional<std::int64_t> seed, bool dbl) {
  matgraph::EvalOptions o;
  o.resolution = res;
  o.seed = seed;
  o.precision = dbl ? matgraph::Precision::Float64 : matgraph::Precision::Float32;
  return o;
}

// Defines an evaluation method with the keyword arguments Graph.evaluate / evaluate_all and
// Evaluator.evaluate / evaluate_all share.
template <class Class, class F>
void def_evaluation(Class& cls, const char* name, F&& f, const char* doc) {
  cls.def(name, std::forward<F>(f), py::arg("res") = 512, py::arg("params") = py::none(), py::arg("seed") = py::none(),
          py::arg("double") = false, doc);
}

// Validates and plans (a copy of) a graph, with the GIL released: Evaluator's constructor.
matgraph::Evaluator make_evaluator(const Graph& g) {
  Graph copy = g;  // the Python object may change while the GIL is released
  py::gil_scoped_release nogil;
  return matgraph::Evaluator(std::move(copy));
}

// What Graph.evaluate / evaluate_all and Evaluator.evaluate / evaluate_all share: converts the
// arguments with the GIL, then without it plans (a copy of) `g` unless an evaluator `ev` is given,
// and runs `run(evaluator, options, overrides)`.
template <class Run>
auto run_evaluation(const matgraph::Evaluator* ev, const Graph* g, int res, const std::optional<py::dict>& params,
                    std::optional<std::int64_t> seed, bool dbl, Run run) {
  const auto opts = eval_options(res, seed, dbl);
  const ParameterSet overrides = params ? to_parameters(*params) : ParameterSet{};
  std::optional<Graph> copy;
  if (!ev) copy = *g;  // the Python object may change while the GIL is released
  py::gil_scoped_release nogil;
  if (ev) return run(*ev, opts, overrides);
  return run(matgraph::Evaluator(std::move(*copy)), opts, overrides);
}

py::dict evaluate_maps(const matgraph::Evaluator* ev, const Graph* g, int res, const std::optional<py::dict>& params,
                       std::optional<std::int64_t> seed, bool dbl) {
  return from_maps(run_evaluation(ev, g, res, params, seed, dbl,
                                  [](const auto& e, const auto& o, const auto& p) { return e.evaluate(o, p); }));
}

std::map<std::string, at::Tensor> evaluate_outputs(const matgraph::Evaluator* ev, const Graph* g, int res,
                                                   const std::optional<py::dict>& params,
                                                   std::optional<std::int64_t> seed, bool dbl) {
  return run_evaluation(ev, g, res, params, seed, dbl,
                        [](const auto& e, const auto& o, const auto& p) { return e.evaluate_all(o, p); });
}

matgraph::PixelFormat pixel_format(const std::string& s) {
  if (s == "auto") return matgraph::PixelFormat::Auto;
  if (s == "uint8") return matgraph::PixelFormat::UInt8;
  if (s == "uint16") return matgraph::PixelFormat::UInt16;
  if (s == "half") return matgraph::PixelFormat::Half;
  if (s == "float") return matgraph::PixelFormat::Float32;
  throw py::value_error("format must be 'auto', 'uint8', 'uint16', 'half' or 'float', not '" + s + "'");
}

}  // namespace

py::dict from_maps(const Maps& m) {
  py::dict d;
  for (const auto& u : Maps::usages())
    if (at::Tensor t = m.get(u); t.defined()) d[py::str(u)] = t;
  for (const auto& [u, t] : m.extra)  // outputs outside the PBR workflow (ambientocclusion, ...)
    if (t.defined()) d[py::str(u)] = t;
  return d;
}

void bind_tensors(py::module_& m, GraphClass& graph) {
  graph
      .def(
          "parameters",
          [](const Graph& g, bool requires_grad, bool continuous_only) {
            return from_parameters(matgraph::parameters_of(g, continuous_only, requires_grad));
          },
          py::arg("requires_grad") = false, py::arg("continuous_only") = true,
          "The graph's parameter values as {'node/param': tensor (1, n)}. Continuous ones are float32\n"
          "(autograd leaves with requires_grad); discrete ones (continuous_only=False) are int64.")
      .def(
          "set_parameters",
          [](Graph& g, const py::dict& params, std::int64_t index) {
            matgraph::apply_parameters(g, to_parameters(params), index);
          },
          py::arg("params"), py::arg("index") = 0,
          "Writes parameter values (batch item `index`) back into the graph, clamped to each range and\n"
          "rounded for discrete types.");
  def_evaluation(
      graph, "evaluate",
      [](const Graph& g, int res, const std::optional<py::dict>& params, std::optional<std::int64_t> seed, bool dbl) {
        return evaluate_maps(nullptr, &g, res, params, seed, dbl);
      },
      "Evaluates the graph to {'basecolor', 'normal', 'roughness', 'metallic', 'height'} (those it\n"
      "outputs), each B x C x H x W. `params` overrides values with tensors of shape (n,) or (B, n);\n"
      "B > 1 evaluates B variants at once and the maps keep autograd history to the given tensors.\n"
      "ValidationError for an invalid graph, EvalError for a bad resolution or batch. Plans the graph\n"
      "on every call: matgraph.Evaluator evaluates one graph repeatedly without re-planning it.");
  def_evaluation(
      graph, "evaluate_all",
      [](const Graph& g, int res, const std::optional<py::dict>& params, std::optional<std::int64_t> seed, bool dbl) {
        return evaluate_outputs(nullptr, &g, res, params, seed, dbl);
      },
      "Every node's outputs, keyed 'node:slot', for inspection and thumbnails (arguments as evaluate).");

  py::class_<matgraph::Evaluator> evaluator(
      m, "Evaluator",
      "A graph validated and planned once, for repeated evaluation (any resolution, seed, parameters).\n"
      "It holds its own copy of the graph: later edits of the Graph object do not reach it.");
  evaluator
      .def(py::init(&make_evaluator), py::arg("graph"),
           "Validates and plans a copy of the graph; ValidationError if it does not validate.")
      .def_property_readonly(
          "graph", [](const matgraph::Evaluator& ev) { return Graph(ev.graph()); }, "A copy of the graph it evaluates.")
      .def("__repr__", [](const matgraph::Evaluator& ev) {
        return "<matgraph.Evaluator of graph " + py::repr(py::str(ev.graph().name)).cast<std::string>() + ">";
      });
  def_evaluation(
      evaluator, "evaluate",
      [](const matgraph::Evaluator& ev, int res, const std::optional<py::dict>& params,
         std::optional<std::int64_t> seed, bool dbl) { return evaluate_maps(&ev, nullptr, res, params, seed, dbl); },
      "The maps, as Graph.evaluate returns them (same arguments), without re-planning the graph.");
  def_evaluation(
      evaluator, "evaluate_all",
      [](const matgraph::Evaluator& ev, int res, const std::optional<py::dict>& params,
         std::optional<std::int64_t> seed, bool dbl) { return evaluate_outputs(&ev, nullptr, res, params, seed, dbl); },
      "Every node's outputs keyed 'node:slot', as Graph.evaluate_all returns them.");

  m.def(
      "evaluate_batch",
      [](std::vector<Graph> graphs, int res, std::optional<std::int64_t> seed, bool dbl) {
        const auto opts = eval_options(res, seed, dbl);
        Maps maps;
        {
          py::gil_scoped_release nogil;
          maps = matgraph::evaluate_batch(graphs, opts);
        }
        return from_maps(maps);
      },
      py::arg("graphs"), py::arg("res") = 512, py::arg("seed") = py::none(), py::arg("double") = false,
      "Evaluates graphs of identical structure (any parameter values, discrete ones included) as one\n"
      "batch: maps B x C x H x W with B = len(graphs). EvalError if their structures differ.");

  m.def(
      "render",
      [](const py::dict& maps, double light_intensity, double plane_size, double camera_height,
         const std::string& normal_format, const std::string& model, double f0) {
        matgraph::RenderOptions o;
        o.light_intensity = light_intensity;
        o.plane_size = plane_size;
        o.camera_height = camera_height;
        o.f0 = f0;
        if (normal_format == "directx") o.normal_format = matgraph::NormalFormat::DirectX;
        else if (normal_format == "opengl") o.normal_format = matgraph::NormalFormat::OpenGL;
        else throw py::value_error("normal_format must be 'directx' or 'opengl', not '" + normal_format + "'");
        if (model == "ggx") o.model = matgraph::ShadingModel::ColocatedGGX;
        else if (model == "cook_torrance") o.model = matgraph::ShadingModel::CookTorrance;
        else throw py::value_error("model must be 'ggx' or 'cook_torrance', not '" + model + "'");
        Maps mm = to_maps(maps);
        at::Tensor img;
        {
          py::gil_scoped_release nogil;
          img = matgraph::render(mm, o);
        }
        return img;
      },
      py::arg("maps"), py::arg("light_intensity") = 3300.0, py::arg("plane_size") = 30.0,
      py::arg("camera_height") = 25.0, py::arg("normal_format") = "directx", py::arg("model") = "ggx",
      py::arg("f0") = 0.04,
      "Renders maps (as evaluate returns them; missing ones take defaults) under a co-located point\n"
      "light: an sRGB image B x 3 x H x W in [0, 1], differentiable. EvalError if the maps disagree.");

  m.def(
      "read_image",
      [](const std::filesystem::path& path) {
        at::Tensor t;
        {
          py::gil_scoped_release nogil;
          t = matgraph::read_image(path.string());
        }
        return t;
      },
      py::arg("path"), "Reads an image as float32 C x H x W (integer formats in [0, 1]). IoError on failure.");

  m.def(
      "write_image",
      [](const std::filesystem::path& path, const py::object& image, const std::string& format) {
        at::Tensor t = as_tensor(image, "image");
        const auto fmt = pixel_format(format);
        py::gil_scoped_release nogil;
        matgraph::write_image(path.string(), t, fmt);
      },
      py::arg("path"), py::arg("image"), py::arg("format") = "auto",
      "Writes C x H x W (or 1 x C x H x W) values, C = 1, 3 or 4. format: 'auto' (8-bit for PNG/JPEG/TIFF,\n"
      "float for EXR), 'uint8', 'uint16', 'half' or 'float'. IoError on failure.");

  m.def(
      "save_material",
      [](const std::filesystem::path& dir, const py::dict& maps, py::object render, const std::string& ext,
         const std::string& format, std::int64_t index, py::object graph) {
        Maps mm = to_maps(maps);
        at::Tensor r = render.is_none() ? at::Tensor() : as_tensor(render, "render");
        const auto fmt = pixel_format(format);
        const matgraph::Graph* g = graph.is_none() ? nullptr : &graph.cast<const matgraph::Graph&>();
        std::vector<std::string> written;
        {
          py::gil_scoped_release nogil;
          written = g ? matgraph::save_material(dir.string(), *g, mm, r, ext, fmt, index)
                      : matgraph::save_material(dir.string(), mm, r, ext, fmt, index);
        }
        return written;
      },
      py::arg("dir"), py::arg("maps"), py::arg("render") = py::none(), py::arg("ext") = "png",
      py::arg("format") = "auto", py::arg("index") = 0, py::arg("graph") = py::none(),
      "Writes basecolor, normal, roughness, metallic (defaults where missing), height where present and\n"
      "`render` if given (3 x R x R or B x 3 x R x R) to DIR/NAME.EXT, batch item `index`, and `graph`\n"
      "as DIR/graph.json if given (the folder every CLI command writes); returns the paths written.");

  m.def(
      "resize_image",
      [](const py::object& image, std::int64_t size) {
        at::Tensor t = as_tensor(image, "image");
        py::gil_scoped_release nogil;
        return matgraph::resize_image(t, size);
      },
      py::arg("image"), py::arg("size"),
      "Resizes C x H x W or B x C x H x W to size x size (area filter down, bilinear up).");

  m.def(
      "contact_sheet",
      [](const std::vector<at::Tensor>& images, int columns, int gap, const std::vector<std::string>& labels) {
        py::gil_scoped_release nogil;
        return matgraph::contact_sheet(images, columns, gap, labels);
      },
      py::arg("images"), py::arg("columns"), py::arg("gap") = 4, py::arg("labels") = std::vector<std::string>{},
      "Tiles images (each B x C x H x W, C = 1 or 3) into one 3 x H' x W' sheet, `columns` per row;\n"
      "with labels (one per image), each tile gets its label below it.");
}

}  // namespace matgraph_py
