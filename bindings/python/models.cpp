// Python bindings of the models area (Model, train) and the sampling area (sample, generate).
#include <torch/extension.h>

#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "bindings.hpp"
#include "matgraph/models.hpp"
#include "matgraph/sampling.hpp"
#include "tensor_helpers.hpp"

namespace matgraph_py {

namespace {

using matgraph::Model;
using matgraph::ModelPart;

// A model argument: None (the default model), a folder path, or a Model.
const Model& model_arg(py::handle obj, std::unique_ptr<Model>& own) {
  if (obj.is_none()) return Model::default_model();
  if (py::isinstance<Model>(obj)) return obj.cast<const Model&>();
  if (py::isinstance<py::str>(obj) || py::hasattr(obj, "__fspath__")) {
    own = std::make_unique<Model>(Model::load(py::module_::import("os").attr("fspath")(obj).cast<std::string>()));
    return *own;
  }
  throw py::type_error("model: expected None (the default model), a model folder or a matgraph.Model");
}

std::vector<ModelPart> parts_arg(const std::string& s) {
  if (s == "all") return {ModelPart::Nodes, ModelPart::Edges, ModelPart::Params};
  return {matgraph::model_part_from_string(s)};
}

}  // namespace

void bind_models(py::module_& m) {
  py::class_<Model>(m, "Model", "A trained (or new) set of the three generative models with its vocabulary.")
      .def_static(
          "load", [](const std::filesystem::path& p) { return Model::load(p.string()); }, py::arg("folder"),
          "Loads a model folder (config.json + weights.safetensors); ModelError if it is missing or corrupt.")
      .def_static(
          "default", [] { return &Model::default_model(); }, py::return_value_policy::reference,
          "The default model built into the library.")
      .def(
          "save", [](const Model& self, const std::filesystem::path& p) { self.save(p.string()); }, py::arg("folder"),
          "Writes the model folder (config.json + weights.safetensors) that Model.load reads.")
      .def_property_readonly("encoder", &Model::encoder, "Name of the condition encoder the model reads.")
      .def_property_readonly("condition_dim", &Model::condition_dim, "Length of the condition vectors the model reads.")
      .def_property_readonly("encoder_weights_hash", &Model::encoder_weights_hash,
                             "Weights hash of the encoder the model was trained on ('' for a weight-free one).")
      .def_property_readonly("vocabulary", &Model::vocabulary, py::return_value_policy::copy,
                             "A copy of the model's Vocabulary.")
      .def(
          "trained",
          [](const Model& self, const std::string& part) {
            return self.trained(matgraph::model_part_from_string(part));
          },
          py::arg("part"), "Whether 'nodes', 'edges' or 'params' has trained weights.")
      .def(
          "num_parameters",
          [](const Model& self, const std::string& part) {
            return self.num_parameters(matgraph::model_part_from_string(part));
          },
          py::arg("part"), "The number of weights of 'nodes', 'edges' or 'params'.")
      .def_property_readonly("training_info", &Model::training_info, "JSON text: how the model was trained.")
      .def("__repr__", [](const Model& self) {
        return "<matgraph.Model encoder=" + self.encoder() + " types=" + std::to_string(self.vocabulary().num_types()) +
               ">";
      });

  m.def(
      "train_encoder",
      [](const std::filesystem::path& data, const std::filesystem::path& out, int steps, int batch, double lr,
         double image_image_weight, double prior_weight, int image_size, int validations, bool resume,
         std::uint64_t seed, py::object progress) {
        matgraph::EncoderTrainOptions o;
        o.data = data.string();
        o.out = out.string();
        o.steps = steps;
        o.batch = batch;
        o.lr = lr;
        o.image_image_weight = image_image_weight;
        o.prior_weight = prior_weight;
        o.config.image_size = image_size;
        o.validations = validations;
        o.resume = resume;
        o.seed = seed;
        o.threads = matgraph::num_threads();
        if (!progress.is_none())
          o.progress = [progress](const matgraph::EncoderTrainProgress& p) {
            py::gil_scoped_acquire gil;
            py::dict d;
            d["step"] = p.step;
            d["steps"] = p.steps;
            d["loss"] = p.loss;
            d["elapsed_s"] = p.seconds;
            py::object r = progress(d);
            return r.is_none() || r.cast<bool>();
          };
        matgraph::EncoderTrainReport r;
        {
          py::gil_scoped_release nogil;
          r = matgraph::train_encoder(o);
        }
        py::dict d;
        d["steps"] = r.steps;
        d["seconds"] = r.seconds;
        d["final_train_loss"] = r.final_train_loss;
        d["final_val_loss"] = r.final_val_loss;
        d["val_text_recall"] = r.val_text_recall;
        d["weights"] = r.weights;
        d["log_csv"] = r.log_csv;
        d["loss_png"] = r.loss_png;
        d["cancelled"] = r.cancelled;
        return d;
      },
      py::arg("data"), py::arg("out"), py::kw_only(), py::arg("steps") = 1500, py::arg("batch") = 128,
      py::arg("lr") = 2e-3, py::arg("image_image_weight") = 1.0, py::arg("prior_weight") = 1.0,
      py::arg("image_size") = 64, py::arg("validations") = 10, py::arg("resume") = false, py::arg("seed") = 0,
      py::arg("progress") = py::none(),
      "Trains the learned image-text encoder on a dataset (its renders, captions and condition vectors) into\n"
      "`out` (weights.safetensors, train_log.csv, loss.png); resumable. progress(dict) returning False stops.\n"
      "Returns a dict of the run's figures.");
  m.def(
      "train",
      [](const std::filesystem::path& data, const std::filesystem::path& out, const std::string& model, int epochs,
         std::optional<int> node_epochs, std::optional<int> edge_epochs, std::optional<int> param_epochs, int batch,
         double lr, bool resume, std::int64_t max_samples, std::uint64_t seed, int validations, py::object progress,
         double condition_lr_scale, const std::string& keep, std::int64_t max_steps,
         const std::optional<std::filesystem::path>& init,
         const std::vector<std::tuple<std::int64_t, std::int64_t, double>>& condition_block_dropout) {
        matgraph::TrainOptions o;
        if (init) o.init = init->string();
        for (const auto& [b, e, p] : condition_block_dropout) o.condition_block_dropout.push_back({b, e, p});
        o.data = data.string();
        o.out = out.string();
        o.parts = parts_arg(model);
        o.epochs = epochs;
        if (node_epochs) o.part_epochs[ModelPart::Nodes] = *node_epochs;
        if (edge_epochs) o.part_epochs[ModelPart::Edges] = *edge_epochs;
        if (param_epochs) o.part_epochs[ModelPart::Params] = *param_epochs;
        o.batch = batch;
        o.lr = lr;
        o.resume = resume;
        o.max_samples = max_samples;
        o.seed = seed;
        o.validations_per_epoch = validations;
        o.condition_lr_scale = condition_lr_scale;
        if (keep != "best" && keep != "last")
          throw matgraph::Error("train: keep must be 'best' or 'last', got '" + keep + "'");
        o.keep_best = keep == "best";
        o.max_steps = max_steps;
        o.threads = matgraph::num_threads();
        o.command = "matgraph.train(...)";
        if (!progress.is_none())
          o.progress = [progress](const matgraph::TrainProgress& p) {
            py::gil_scoped_acquire gil;
            py::dict d;
            d["part"] = matgraph::to_string(p.part);
            d["epoch"] = p.epoch;
            d["epochs"] = p.epochs;
            d["step"] = p.step;
            d["steps"] = p.steps;
            d["loss"] = p.loss;
            d["val_loss"] = p.val_loss;
            d["best_val_loss"] = p.best_val_loss;
            d["elapsed_s"] = p.elapsed_s;
            d["eta_s"] = p.eta_s;
            py::object r = progress(d);
            return r.is_none() || r.cast<bool>();
          };
        matgraph::TrainReport r;
        {
          py::gil_scoped_release nogil;
          r = matgraph::train(o);
        }
        py::dict d;
        py::list parts;
        for (const auto& p : r.parts) {
          py::dict e;
          e["part"] = matgraph::to_string(p.part);
          e["epochs"] = p.epochs;
          e["steps"] = p.steps;
          e["train_sequences"] = p.train_sequences;
          e["val_sequences"] = p.val_sequences;
          e["best_val_loss"] = p.best_val_loss;
          e["final_train_loss"] = p.final_train_loss;
          e["seconds"] = p.seconds;
          parts.append(e);
        }
        d["parts"] = parts;
        d["log_csv"] = r.log_csv;
        d["loss_png"] = r.loss_png;
        d["seconds"] = r.seconds;
        d["cancelled"] = r.cancelled;
        return d;
      },
      py::arg("data"), py::arg("out"), py::kw_only(), py::arg("model") = "all", py::arg("epochs") = 4,
      py::arg("node_epochs") = py::none(), py::arg("edge_epochs") = py::none(), py::arg("param_epochs") = py::none(),
      py::arg("batch") = 64, py::arg("lr") = 1e-3, py::arg("resume") = false, py::arg("max_samples") = 0,
      py::arg("seed") = 0, py::arg("validations") = 2, py::arg("progress") = py::none(),
      py::arg("condition_lr_scale") = 1.0, py::arg("keep") = "best", py::arg("max_steps") = 0,
      py::arg("init") = py::none(),
      py::arg("condition_block_dropout") = std::vector<std::tuple<std::int64_t, std::int64_t, double>>{},
      "Trains 'nodes', 'edges', 'params' or 'all' on a dataset folder into a model folder (best validation\n"
      "checkpoint, or keep='last' for the latest; train_log.csv, loss.png). init: a model folder a new `out` starts\n"
      "from (widened to a longer joined condition such as texture -> texture+learned). condition_block_dropout:\n"
      "[(begin, end, p)]: in a share p of the training samples those condition numbers read their mean.\n"
      "progress(dict) may return False to stop "
      "(resume=True continues).\n"
      "Returns a dict with one entry per part (losses, steps, seconds).");

  m.def(
      "sample",
      [](py::object condition, int n, py::object model, std::uint64_t seed, double top_p, double temperature, int batch,
         py::object prefix, const std::string& keep, double guidance, double param_guidance) {
        std::unique_ptr<Model> own;
        const Model& mm = model_arg(model, own);
        std::vector<matgraph::GraphPrefix> prefixes;
        if (!prefix.is_none()) {
          const matgraph::PrefixKeep k = matgraph::prefix_keep_from_string(keep);
          if (py::isinstance<matgraph::Graph>(prefix)) {
            prefixes.push_back(matgraph::prefix_of(prefix.cast<const matgraph::Graph&>(), mm.vocabulary(), k));
          } else {
            for (py::handle g : prefix) {
              if (!py::isinstance<matgraph::Graph>(g))
                throw py::type_error("prefix: expected a Graph or a list of Graphs");
              prefixes.push_back(matgraph::prefix_of(g.cast<const matgraph::Graph&>(), mm.vocabulary(), k));
            }
          }
        }
        at::Tensor c;
        if (!condition.is_none())
          c = THPVariable_Check(condition.ptr()) ? THPVariable_Unpack(condition.ptr())
                                                 : throw py::type_error("condition: expected a torch.Tensor or None");
        matgraph::SampleOptions o;
        o.count = n;
        o.seed = seed;
        o.top_p = top_p;
        o.temperature = temperature;
        o.batch = batch;
        o.prefixes = std::move(prefixes);
        o.guidance = guidance;
        o.param_guidance = param_guidance;
        std::vector<matgraph::SampledGraph> s;
        {
          py::gil_scoped_release nogil;
          s = matgraph::sample_graphs(mm, c, o);
        }
        py::list out;
        for (auto& g : s) out.append(g.ok ? py::cast(std::move(g.graph)) : py::object(py::none()));
        py::list errors;
        for (auto& g : s) errors.append(g.error);
        return py::make_tuple(out, errors);
      },
      py::arg("condition") = py::none(), py::kw_only(), py::arg("n") = 30, py::arg("model") = py::none(),
      py::arg("seed") = 0, py::arg("top_p") = 0.9, py::arg("temperature") = 1.0, py::arg("batch") = 32,
      py::arg("prefix") = py::none(), py::arg("keep") = "structure", py::arg("guidance") = 1.0,
      py::arg("param_guidance") = 1.0,
      "Samples n graphs for a condition vector (dim or n x dim; None: unconditional). Returns (graphs, errors):\n"
      "a graph is None where sampling hit a dead end, and errors[i] says why. No evaluation or ranking.\n"
      "prefix: a Graph (or one per sample) whose part named by keep is kept: 'nodes' (edges and parameters\n"
      "are sampled), 'structure' (nodes and edges: new parameters) or 'all'.");

  auto gen = [](py::object image, int n, py::object model, std::uint64_t seed, int resolution, double top_p,
                int attempts, int batch, int candidates, double guidance, double param_guidance, py::object text,
                const std::string& rank, py::object encoder_weights) {
    std::unique_ptr<Model> own;
    const Model& mm = model_arg(model, own);
    matgraph::Prompt prompt;
    if (!image.is_none()) {
      prompt.image = image_arg(image, "image");
      if (prompt.image.dim() == 4 && prompt.image.size(0) == 1) prompt.image = prompt.image[0];
    }
    if (!text.is_none()) {
      if (!py::isinstance<py::str>(text)) throw py::type_error("generate: text must be a str");
      prompt.text = text.cast<std::string>();
      if (prompt.text.empty()) throw matgraph::EvalError("text prompt: the prompt is empty");
    }
    matgraph::GenerateOptions o;
    o.rank = rank;
    if (!encoder_weights.is_none())
      o.encoder_weights = py::module_::import("os").attr("fspath")(encoder_weights).cast<std::string>();
    o.count = n;
    o.seed = seed;
    o.resolution = resolution;
    o.rank_resolution = std::min(resolution, 128);
    o.top_p = top_p;
    o.max_attempts = attempts;
    o.candidates = candidates;
    o.batch = batch;
    o.guidance = guidance;
    o.param_guidance = param_guidance;
    py::gil_scoped_release nogil;
    return matgraph::generate(mm, prompt, o);
  };
  m.def(
      "generate",
      [gen](py::object image, int n, py::object model, std::uint64_t seed, int resolution, double top_p, int attempts,
            int batch, int candidates, double guidance, double param_guidance, py::object text, const std::string& rank,
            py::object encoder_weights) {
        matgraph::GenerateResult r = gen(image, n, model, seed, resolution, top_p, attempts, batch, candidates,
                                         guidance, param_guidance, text, rank, encoder_weights);
        py::list out;
        for (auto& g : r.materials) out.append(py::cast(std::move(g.graph)));
        return out;
      },
      py::arg("image") = py::none(), py::kw_only(), py::arg("n") = 30, py::arg("model") = py::none(),
      py::arg("seed") = 0, py::arg("resolution") = 256, py::arg("top_p") = 0.9, py::arg("attempts") = 0,
      py::arg("batch") = 32, py::arg("candidates") = 0, py::arg("guidance") = matgraph::GenerateOptions{}.guidance,
      py::arg("param_guidance") = matgraph::GenerateOptions{}.param_guidance, py::arg("text") = py::none(),
      py::arg("rank") = "auto", py::arg("encoder_weights") = py::none(),
      "Generates n valid material graphs for an image prompt (path or 3 x H x W tensor in [0, 1]; None:\n"
      "unconditional), closest to the prompt first: the n closest of `candidates` usable ones (0: 2 n with\n"
      "a prompt, n without). model: None (the default), a folder or a matgraph.Model. guidance: classifier-free\n"
      "guidance weight of the structure with a prompt (1: plain conditional sampling), param_guidance that of\n"
      "the parameters (negative: the same as guidance). text: a text prompt instead of the image (read by the\n"
      "learned encoder). rank: 'auto', 'embedding' (learned-encoder cosine), 'descriptor' (condition-vector\n"
      "distance) or 'combined'. encoder_weights: the learned encoder's weights file (None: built in).");
  m.def(
      "generate_materials",
      [gen](py::object image, int n, py::object model, std::uint64_t seed, int resolution, double top_p, int attempts,
            int batch, int candidates, double guidance, double param_guidance, py::object text, const std::string& rank,
            py::object encoder_weights) {
        matgraph::GenerateResult r = gen(image, n, model, seed, resolution, top_p, attempts, batch, candidates,
                                         guidance, param_guidance, text, rank, encoder_weights);
        py::list mats;
        for (auto& g : r.materials) {
          py::dict d;
          d["graph"] = py::cast(std::move(g.graph));
          d["maps"] = from_maps(g.maps);
          d["render"] = g.render;
          d["distance"] = g.distance;
          d["descriptor_distance"] = g.descriptor_distance;
          d["embedding_similarity"] = g.embedding_similarity;
          d["sample"] = g.sample;
          mats.append(d);
        }
        py::dict d;
        d["materials"] = mats;
        d["sampled"] = r.sampled;
        d["invalid"] = r.invalid;
        d["candidates"] = r.candidates;
        d["invalid_reasons"] = r.invalid_reasons;
        d["sample_seconds"] = r.sample_seconds;
        d["evaluate_seconds"] = r.evaluate_seconds;
        d["rank"] = r.rank;
        d["condition"] = r.condition.defined() ? py::cast(r.condition) : py::none();
        return d;
      },
      py::arg("image") = py::none(), py::kw_only(), py::arg("n") = 30, py::arg("model") = py::none(),
      py::arg("seed") = 0, py::arg("resolution") = 256, py::arg("top_p") = 0.9, py::arg("attempts") = 0,
      py::arg("batch") = 32, py::arg("candidates") = 0, py::arg("guidance") = matgraph::GenerateOptions{}.guidance,
      py::arg("param_guidance") = matgraph::GenerateOptions{}.param_guidance, py::arg("text") = py::none(),
      py::arg("rank") = "auto", py::arg("encoder_weights") = py::none(),
      "Like generate, with every material's maps, render and descriptor distance, and the sampling counts.");
  m.def(
      "check_generated",
      [](const matgraph::Graph& g, int res) {
        py::gil_scoped_release nogil;
        return matgraph::check_generated(g, res);
      },
      py::arg("graph"), py::arg("resolution") = 128,
      "'' if the graph validates and evaluates to finite maps that are not all constant; otherwise why not.");
}

}  // namespace matgraph_py
