// The pybind11 module `matgraph._core`: exceptions, version, threads and the registry description.
// Graph bindings are in graph.cpp, tensor-valued functions in tensors.cpp.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "matgraph/core.hpp"

namespace py = pybind11;

namespace {

// Exception types live as long as the interpreter: held as leaked references on purpose, so that no
// Python object is released from a static destructor after finalisation.
PyObject* g_error = nullptr;
PyObject* g_parse_error = nullptr;
PyObject* g_validation_error = nullptr;
PyObject* g_io_error = nullptr;
PyObject* g_eval_error = nullptr;
PyObject* g_model_error = nullptr;
PyObject* g_import_error = nullptr;

PyObject* add_exception(py::module_& m, const char* name, PyObject* base, const char* doc) {
  // Named "matgraph.X" (not "matgraph._core.X"): that is where users import them from.
  std::string full = std::string("matgraph.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(full.c_str(), doc, base, nullptr);
  if (!type) throw py::error_already_set();
  m.attr(name) = py::handle(type);  // the module takes its own reference
  return type;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "matgraph's compiled core; import the `matgraph` package instead.";
  // Tensors cross as torch.Tensor, whose Python type must exist before any conversion.
  py::module_::import("torch");

  m.attr("__version__") = matgraph::version();

  g_error = add_exception(m, "Error", PyExc_RuntimeError, "Root of every error matgraph raises.");
  g_parse_error = add_exception(m, "ParseError", g_error,
                                "A file or string could not be parsed (malformed JSON, wrong format version, ...).");
  g_validation_error =
      add_exception(m, "ValidationError", g_error,
                    "A graph breaks a structural rule (cycle, unknown type, bad parameter value, ...).");
  g_io_error = add_exception(m, "IoError", g_error, "Reading or writing a file failed.");
  g_eval_error =
      add_exception(m, "EvalError", g_error, "Evaluation failed (bad resolution, inconsistent parameter batch, ...).");
  g_model_error = add_exception(m, "ModelError", g_error, "A model file is missing, corrupt or of the wrong version.");
  g_import_error = add_exception(m, "SbsImportError", g_error,
                                 "A Substance graph uses node types or parameters matgraph does not implement "
                                 "(strict import); the message lists them.");

  py::register_exception_translator([](std::exception_ptr p) {
    // Most derived first; anything else falls through to the next translator (torch's, pybind11's).
    try {
      if (p) std::rethrow_exception(p);
    } catch (const matgraph::ParseError& e) {
      PyErr_SetString(g_parse_error, e.what());
    } catch (const matgraph::ValidationError& e) {
      PyErr_SetString(g_validation_error, e.what());
    } catch (const matgraph::IoError& e) {
      PyErr_SetString(g_io_error, e.what());
    } catch (const matgraph::EvalError& e) {
      PyErr_SetString(g_eval_error, e.what());
    } catch (const matgraph::ModelError& e) {
      PyErr_SetString(g_model_error, e.what());
    } catch (const matgraph::ImportError& e) {
      PyErr_SetString(g_import_error, e.what());
    } catch (const matgraph::Error& e) {
      PyErr_SetString(g_error, e.what());
    }
  });

  m.def("set_num_threads", &matgraph::set_num_threads, py::arg("n"),
        "Sets the intra-op threads used by evaluation and rendering (process wide); n <= 0 restores the\n"
        "default (MATGRAPH_NUM_THREADS, else the number of cores).");
  m.def("num_threads", &matgraph::num_threads, "The number of intra-op threads in use.");
  m.def(
      "_registry_json", [] { return matgraph::registry_json(); },
      "The registry description as JSON text (what `matgraph nodes --json` prints).");

  auto graph = matgraph_py::bind_graph(m);
  matgraph_py::bind_tensors(m, graph);
  matgraph_py::bind_sbs(m);
  matgraph_py::bind_optim(m);
  matgraph_py::bind_dataset(m);
  matgraph_py::bind_sequence(m);
  matgraph_py::bind_models(m);
}
