// Python bindings of the condition encoders and the dataset pipeline (build, merge, reading).
#include <torch/extension.h>

#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bindings.hpp"
#include "matgraph/dataset.hpp"
#include "matgraph/encode.hpp"
#include "matgraph/io.hpp"

namespace matgraph_py {

namespace {

py::dict counts_dict(const matgraph::DatasetCounts& c) {
  py::dict steps;
  for (const auto& k : c.step_order) steps[py::str(k)] = c.steps.at(k);
  py::dict d;
  d["steps"] = steps;
  d["samples"] = c.samples;
  d["train"] = c.train;
  d["val"] = c.val;
  d["units_done"] = c.units_done;
  d["units_total"] = c.units_total;
  d["complete"] = c.complete;
  d["seconds"] = c.seconds;
  py::list probs;
  for (const auto& p : c.problems) probs.append(py::make_tuple(p.path, p.message));
  d["problems"] = probs;
  return d;
}

std::vector<std::string> paths(const std::vector<std::filesystem::path>& v) {
  std::vector<std::string> out;
  for (const auto& p : v) out.push_back(p.string());
  return out;
}

}  // namespace

void bind_dataset(py::module_& m) {
  auto weights_arg = [](py::object w) {
    matgraph::EncoderOptions o;
    if (!w.is_none()) o.weights = py::module_::import("os").attr("fspath")(w).cast<std::string>();
    return o;
  };
  m.def(
      "encode",
      [weights_arg](py::object images, const std::string& encoder, py::object weights) {
        at::Tensor t;
        if (py::isinstance<py::str>(images) || py::hasattr(images, "__fspath__"))
          t = matgraph::read_image(py::module_::import("os").attr("fspath")(images).cast<std::string>());
        else if (THPVariable_Check(images.ptr())) t = THPVariable_Unpack(images.ptr());
        else throw py::type_error("encode: expected an image path or a torch.Tensor (B x 3 x H x W or 3 x H x W)");
        auto enc = matgraph::make_encoder(encoder, weights_arg(weights));
        py::gil_scoped_release nogil;
        return enc->encode(t);
      },
      py::arg("images"), py::arg("encoder") = "texture", py::arg("weights") = py::none(),
      "Condition vectors (B x dim, float32) of images (B x 3 x H x W or 3 x H x W, sRGB in [0, 1]) or of\n"
      "an image file. 'texture' is the weight-free default (translation invariant, robust to lighting);\n"
      "'learned' the image-text encoder (unit vectors; weights: a file, None: the built-in ones).");
  m.def(
      "encode_text",
      [weights_arg](py::object texts, py::object weights) {
        std::vector<std::string> t;
        if (py::isinstance<py::str>(texts)) t.push_back(texts.cast<std::string>());
        else t = texts.cast<std::vector<std::string>>();
        auto enc = matgraph::make_encoder("learned", weights_arg(weights));
        py::gil_scoped_release nogil;
        return enc->encode_text(t);
      },
      py::arg("texts"), py::arg("weights") = py::none(),
      "Learned-encoder embeddings (B x 256, unit length) of a text prompt or a list of them, in the space of\n"
      "encode(images, 'learned'). EvalError for a prompt with no usable words or bytes that are not UTF-8.");
  m.def(
      "prior",
      [weights_arg](py::object texts, const std::string& target, py::object weights) {
        std::vector<std::string> t;
        if (py::isinstance<py::str>(texts)) t.push_back(texts.cast<std::string>());
        else t = texts.cast<std::vector<std::string>>();
        auto enc = matgraph::make_encoder("learned", weights_arg(weights));
        py::gil_scoped_release nogil;
        return enc->prior(t, target);
      },
      py::arg("texts"), py::arg("target") = "texture", py::arg("weights") = py::none(),
      "The learned encoder's prior: condition vectors of the `target` encoder predicted from text prompts.");
  m.def("prompt_words", &matgraph::prompt_words, py::arg("text"),
        "The words of a text prompt as the learned encoder reads them (EvalError for an unusable prompt).");
  m.def(
      "cosine_similarities",
      [](const at::Tensor& q, const at::Tensor& k) {
        py::gil_scoped_release nogil;
        return matgraph::cosine_similarities(q, k);
      },
      py::arg("queries"), py::arg("keys"), "Cosine similarities between rows: Q x K.");
  m.def("encoder_names", &matgraph::encoder_names, "The encoder names matgraph.encode accepts.");
  m.def(
      "retrieval_recall",
      [](const at::Tensor& d, const std::vector<std::int64_t>& labels, const std::vector<int>& ks) {
        py::gil_scoped_release nogil;
        return matgraph::retrieval_recall(d, labels, ks);
      },
      py::arg("descriptors"), py::arg("labels"), py::arg("ks") = std::vector<int>{1, 5},
      "Leave-one-out recall@k: the share of rows whose k nearest other rows include one of the same label.");

  m.def(
      "build_dataset",
      [](const std::vector<std::filesystem::path>& sources, const std::filesystem::path& out, int variations, int res,
         int image_res, int jobs, std::pair<int, int> shard, std::uint64_t seed, double val_fraction,
         double dedup_threshold, int batch, bool lenient_sbs, const std::string& encoder, py::object progress,
         const std::optional<std::filesystem::path>& encoder_weights) {
        matgraph::DatasetOptions o;
        if (encoder_weights) o.encoder_weights = encoder_weights->string();
        o.sources = paths(sources);
        o.out = out.string();
        o.variations = variations;
        o.resolution = res;
        o.image_resolution = image_res;
        o.jobs = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        o.shard_index = shard.first;
        o.shard_count = shard.second;
        o.seed = seed;
        o.val_fraction = val_fraction;
        o.dedup_threshold = dedup_threshold;
        o.batch = batch;
        o.lenient_sbs = lenient_sbs;
        o.encoder = encoder;
        const bool print = py::isinstance<py::bool_>(progress) && progress.cast<bool>();
        const bool call = !py::isinstance<py::bool_>(progress) && !progress.is_none();
        if (call && !PyCallable_Check(progress.ptr())) throw py::type_error("progress must be a bool or a callable");
        bool interrupted = false;
        std::int64_t last_units = -1;
        o.progress = [&](const matgraph::DatasetProgress& p) {
          py::gil_scoped_acquire gil;
          if (PyErr_CheckSignals() != 0) {
            interrupted = true;
            return false;
          }
          if (print && p.units_done != last_units) {
            last_units = p.units_done;
            py::print(py::str("dataset units {}/{}  samples {}  {:.0f} s")
                          .format(p.units_done, p.units_total, p.samples, p.elapsed_s),
                      py::arg("file") = py::module_::import("sys").attr("stderr"), py::arg("flush") = true);
          }
          if (call) {
            py::dict d;
            d["units_done"] = p.units_done;
            d["units_total"] = p.units_total;
            d["samples"] = p.samples;
            d["variations_done"] = p.variations_done;
            d["variations_total"] = p.variations_total;
            d["elapsed_s"] = p.elapsed_s;
            py::object r = progress(d);
            if (!r.is_none() && !r.cast<bool>()) return false;
          }
          return true;
        };
        matgraph::DatasetCounts c;
        {
          py::gil_scoped_release nogil;
          c = matgraph::build_dataset(o);
        }
        if (interrupted) throw py::error_already_set();
        return counts_dict(c);
      },
      py::arg("sources"), py::arg("out"), py::arg("variations") = 100, py::arg("res") = 256, py::arg("image_res") = 64,
      py::arg("jobs") = 0, py::arg("shard") = std::pair<int, int>{0, 1}, py::arg("seed") = 0,
      py::arg("val_fraction") = 0.1, py::arg("dedup_threshold") = 0.01, py::arg("batch") = 8,
      py::arg("lenient_sbs") = true, py::arg("encoder") = "texture", py::arg("progress") = false,
      py::arg("encoder_weights") = py::none(),
      "Builds (or resumes) a dataset from folders or files of .sbs / .json graphs into `out`, as\n"
      "`matgraph dataset build`. shard=(i, N) builds every N-th unit from i. progress: True prints a line per\n"
      "unit; a callable gets a dict and may return False to stop (the folder stays resumable). Returns the\n"
      "counts: {'steps': {step: count}, 'samples', 'train', 'val', 'complete', 'problems', ...}.");
  m.def(
      "merge_datasets",
      [](const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out) {
        return counts_dict(matgraph::merge_datasets(paths(shards), out.string()));
      },
      py::arg("shards"), py::arg("out"),
      "Merges the shard folders of one build into `out` (as `matgraph dataset merge`).");

  m.def(
      "clean_graph",
      [](const matgraph::Graph& g) {
        matgraph::Graph c = g;
        matgraph::clean_graph(c);
        return c;
      },
      py::arg("graph"),
      "A copy with only the basecolor, normal, roughness and metallic outputs, nodes that reach none of\n"
      "them removed and levels in the normal branch bypassed (the dataset's clean-up). ValidationError if\n"
      "no PBR output is left.");
  m.def(
      "split_switches",
      [](const matgraph::Graph& g, int min_combinations, int max_exhaustive, std::uint64_t seed) {
        matgraph::SplitOptions o;
        o.min_combinations = min_combinations;
        o.max_exhaustive = max_exhaustive;
        o.seed = seed;
        py::list out;
        for (auto& sg : matgraph::split_switches(g, o)) out.append(py::make_tuple(std::move(sg.graph), sg.label));
        return out;
      },
      py::arg("graph"), py::arg("min_combinations") = 5, py::arg("max_exhaustive") = 8, py::arg("seed") = 0,
      "One (graph, label) per switch-branch combination (docs/dataset.md), each cleaned.");
  m.def("topology_id", &matgraph::topology_id, py::arg("graph"),
        "A 16-hex-digit id of the graph's structure (types and connections, not ids or values).");

  py::class_<matgraph::Dataset>(m, "_DatasetReader", "The C++ reader behind matgraph.Dataset.")
      .def(py::init([](const std::filesystem::path& dir, const std::string& split) {
             return matgraph::Dataset(dir.string(), split);
           }),
           py::arg("dir"), py::arg("split") = "train", "Opens one split ('train', 'val' or 'all') of a dataset folder.")
      .def("__len__", &matgraph::Dataset::size, "The number of samples of the split.")
      .def(
          "get",
          [](const matgraph::Dataset& d, std::int64_t i) {
            matgraph::DatasetSample s;
            {
              py::gil_scoped_release nogil;
              s = d.at(i);
            }
            py::dict out;
            out["graph"] = py::cast(std::move(s.graph));
            out["condition"] = s.condition;
            out["image"] = s.image;
            out["caption"] = s.caption;
            out["captions"] = s.captions;
            out["base_id"] = s.base_id;
            out["topology_id"] = s.topology_id;
            out["split"] = s.split;
            out["variant"] = s.variant;
            out["variation"] = s.variation;
            out["id"] = s.id;
            return out;
          },
          py::arg("index"), "Sample `index` as a dict (graph, condition, image, caption, ids).")
      .def("manifest", &matgraph::Dataset::manifest_json, "The dataset's manifest.json text.")
      .def(
          "conditions",
          [](const matgraph::Dataset& d) {
            py::gil_scoped_release nogil;
            return d.conditions();
          },
          "Every condition vector of the split, N x dim.")
      .def("base_ids", &matgraph::Dataset::base_ids, "The base graph id of every sample of the split.")
      .def("topology_ids", &matgraph::Dataset::topology_ids, "The topology id of every sample of the split.")
      .def("captions", &matgraph::Dataset::captions, "The captions of every sample of the split (a list each).")
      .def(
          "images",
          [](const matgraph::Dataset& d) {
            py::gil_scoped_release nogil;
            return d.images();
          },
          "Every stored render of the split, N x 3 x S x S uint8.");
}

}  // namespace matgraph_py
