// Python bindings of the losses and the optimiser (and the safetensors / plot helpers they use).
#include <torch/extension.h>

#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "matgraph/io.hpp"
#include "matgraph/losses.hpp"
#include "matgraph/optim.hpp"
#include "tensor_helpers.hpp"

namespace matgraph_py {

// A path (str / os.PathLike) is read as an image; anything else must be a tensor.
at::Tensor image_arg(py::handle obj, const char* what) {
  if (py::isinstance<py::str>(obj) || py::hasattr(obj, "__fspath__"))
    return matgraph::read_image(py::module_::import("os").attr("fspath")(obj).cast<std::string>());
  if (THPVariable_Check(obj.ptr())) return THPVariable_Unpack(obj.ptr());
  throw py::type_error(std::string(what) + ": expected a path or a torch.Tensor (C x H x W or 1 x C x H x W)");
}

void bind_optim(py::module_& m) {
  py::class_<matgraph::OptimizeResult>(m, "OptimizeResult", "What matgraph.optimize produced.")
      .def_readonly("graph", &matgraph::OptimizeResult::graph, "The input graph with the best parameters found.")
      .def_readonly("losses", &matgraph::OptimizeResult::losses, "The loss of every step.")
      .def_readonly("initial_loss", &matgraph::OptimizeResult::initial_loss, "Loss of the input graph.")
      .def_readonly("best_loss", &matgraph::OptimizeResult::best_loss, "Loss of the fitted graph.")
      .def_readonly("best_step", &matgraph::OptimizeResult::best_step, "The step at which best_loss was reached.")
      .def_readonly("steps", &matgraph::OptimizeResult::steps, "Gradient steps run.")
      .def_readonly("early_stopped", &matgraph::OptimizeResult::early_stopped,
                    "Whether the loss stopped improving for `patience` steps before the last step.")
      .def_readonly("cancelled", &matgraph::OptimizeResult::cancelled, "Whether the progress callback stopped the run.")
      .def_readonly("parameters", &matgraph::OptimizeResult::parameters, "The continuous parameters optimised.")
      .def_readonly("search_log", &matgraph::OptimizeResult::search_log, "Accepted discrete changes.")
      .def_readonly("seconds", &matgraph::OptimizeResult::seconds, "Wall time of the run in seconds.")
      .def("__repr__", [](const matgraph::OptimizeResult& r) {
        return "<OptimizeResult loss " + std::to_string(r.initial_loss) + " -> " + std::to_string(r.best_loss) +
               " in " + std::to_string(r.steps) + " steps>";
      });

  m.def(
      "optimize",
      [](const matgraph::Graph& graph, py::object target, int steps, int res, const std::string& loss,
         std::optional<std::filesystem::path> vgg_weights, double lr, int search_rounds, int search_candidates,
         std::vector<std::string> search_parameters, std::vector<std::string> frozen, int patience, std::int64_t seed,
         py::object progress) {
        matgraph::OptimizeOptions o;
        o.steps = steps;
        o.resolution = res;
        o.loss = loss;
        if (vgg_weights) o.loss_options.vgg_weights = vgg_weights->string();
        o.learning_rate = lr;
        o.search_rounds = search_rounds;
        o.search_candidates = search_candidates;
        o.search_parameters = std::move(search_parameters);
        o.frozen = std::move(frozen);
        o.patience = patience;
        o.seed = seed;
        const bool print = py::isinstance<py::bool_>(progress) && progress.cast<bool>();
        const bool call = !py::isinstance<py::bool_>(progress) && !progress.is_none();
        if (call && !PyCallable_Check(progress.ptr())) throw py::type_error("progress must be a bool or a callable");
        bool interrupted = false;
        o.progress = [&](const matgraph::OptimizeProgress& p) {
          py::gil_scoped_acquire gil;
          if (PyErr_CheckSignals() != 0) {  // Ctrl-C: stop, keep the best so far, re-raise below
            interrupted = true;
            return false;
          }
          if (print && (p.step % 10 == 0 || p.step == p.steps))
            py::print(py::str("optimize {}/{}  loss {:.5g}  best {:.5g}  {:.1f} s")
                          .format(p.step, p.steps, p.loss, p.best_loss, p.elapsed_s),
                      py::arg("file") = py::module_::import("sys").attr("stderr"), py::arg("flush") = true);
          if (call) {
            py::dict d;
            d["step"] = p.step;
            d["steps"] = p.steps;
            d["loss"] = p.loss;
            d["best_loss"] = p.best_loss;
            d["learning_rate"] = p.learning_rate;
            d["elapsed_s"] = p.elapsed_s;
            py::object r = progress(d);
            if (!r.is_none() && !r.cast<bool>()) return false;
          }
          return true;
        };
        at::Tensor t = image_arg(target, "target");
        matgraph::Graph copy = graph;
        matgraph::OptimizeResult r;
        {
          py::gil_scoped_release nogil;
          r = matgraph::optimize(copy, t, o);
        }
        if (interrupted) throw py::error_already_set();
        return r;
      },
      py::arg("graph"), py::arg("target"), py::arg("steps") = 300, py::arg("res") = 256, py::arg("loss") = "default",
      py::arg("vgg_weights") = py::none(), py::arg("lr") = 0.01, py::arg("search_rounds") = 0,
      py::arg("search_candidates") = 4, py::arg("search_parameters") = std::vector<std::string>{},
      py::arg("frozen") = std::vector<std::string>{}, py::arg("patience") = 60, py::arg("seed") = 0,
      py::arg("progress") = false,
      "Fits the graph's continuous parameters so that its render matches `target` (a path or a tensor\n"
      "C x H x W in [0, 1]; its centre square is used) by Adam in a normalised [0, 1] space. `loss` is\n"
      "'default' (weight-free), 'vgg' (needs vgg_weights: torchvision's vgg19 state dict as safetensors),\n"
      "'swd' or 'l1'. search_rounds > 0 also searches random seeds and tiling counts between gradient\n"
      "phases. progress: True prints every 10 steps; a callable gets a dict per step and may return\n"
      "False to stop. Returns an OptimizeResult (graph, losses, initial_loss, best_loss, ...).");

  m.def(
      "perturb_parameters",
      [](const matgraph::Graph& g, double amount, std::int64_t seed, const std::vector<std::string>& frozen) {
        return matgraph::perturb_parameters(g, amount, seed, frozen);
      },
      py::arg("graph"), py::arg("amount"), py::arg("seed") = 0, py::arg("frozen") = std::vector<std::string>{},
      "A copy of the graph whose continuous parameters moved by up to +-amount of their range (uniform,\n"
      "clamped), deterministic for a seed.");
  m.def(
      "parameter_distance",
      [](const matgraph::Graph& a, const matgraph::Graph& b) { return matgraph::parameter_distance(a, b); },
      py::arg("a"), py::arg("b"),
      "Mean absolute difference of two graphs' continuous parameters, each relative to its range.");
  m.def(
      "loss",
      [](const std::string& name, const at::Tensor& image, py::object target, std::optional<std::filesystem::path> vgg,
         std::int64_t seed) {
        matgraph::LossOptions o;
        if (vgg) o.vgg_weights = vgg->string();
        o.seed = seed;
        at::Tensor t = image_arg(target, "target");
        return (*matgraph::make_loss(name, o))(image, t);
      },
      py::arg("name"), py::arg("image"), py::arg("target"), py::arg("vgg_weights") = py::none(), py::arg("seed") = 0,
      "Per-image distance (B) between `image` (B x 3 x H x W or 3 x H x W, sRGB in [0, 1]) and `target`\n"
      "(a tensor or an image path), differentiable in `image`. Names: matgraph.loss_names().");
  m.def("loss_names", &matgraph::loss_names, "The loss names matgraph.loss and matgraph.optimize accept.");
  m.def("prepare_target", &matgraph::prepare_target, py::arg("image"), py::arg("res"),
        "The target as the optimiser sees it: centre square, resized to res, 1 x 3 x res x res.");

  m.def(
      "read_safetensors",
      [](const std::filesystem::path& p, bool with_metadata) -> py::object {
        matgraph::SafeTensors st = matgraph::read_safetensors(p.string());
        py::dict t;
        for (auto& [k, v] : st.tensors) t[py::str(k)] = v;
        if (with_metadata) return py::make_tuple(t, st.metadata);
        return std::move(t);
      },
      py::arg("path"), py::arg("with_metadata") = false,
      "Reads a safetensors file as {name: tensor} (and its metadata dict with with_metadata=True).");
  m.def(
      "write_safetensors",
      [](const std::filesystem::path& p, const std::map<std::string, at::Tensor>& tensors,
         const std::map<std::string, std::string>& metadata) {
        matgraph::write_safetensors(p.string(), tensors, metadata);
      },
      py::arg("path"), py::arg("tensors"), py::arg("metadata") = std::map<std::string, std::string>{},
      "Writes {name: tensor} (and string metadata) as a safetensors file.");
  m.def(
      "line_plot",
      [](const std::map<std::string, std::vector<double>>& series, const std::string& title, bool log_y, int width,
         int height) {
        std::vector<matgraph::PlotSeries> s;
        for (const auto& [k, v] : series) s.push_back({k, v});
        return matgraph::line_plot(s, title, log_y, width, height);
      },
      py::arg("series"), py::arg("title") = "", py::arg("log_y") = false, py::arg("width") = 640,
      py::arg("height") = 400,
      "Draws {label: values} as a line plot, a 3 x height x width tensor (write it with write_image).");
}

}  // namespace matgraph_py
