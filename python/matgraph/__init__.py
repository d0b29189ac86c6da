"""matgraph: procedural material node graphs evaluated with PyTorch.

Load or build a :class:`Graph`, evaluate it to material maps (``torch.Tensor``, B x C x H x W),
render them, and backpropagate through both to the graph's continuous parameters::

    import matgraph
    g = matgraph.Graph.load("examples/graphs/bricks.json")
    params = g.parameters(requires_grad=True)
    maps = g.evaluate(256, params=params)
    image = matgraph.render(maps)          # 1 x 3 x 256 x 256, differentiable
    image.mean().backward()                # gradients in params[...].grad

See docs/python.md for the whole API.
"""

# torch first: the compiled module converts tensors with torch's own types.
import torch  # noqa: F401  (imported for its side effect)

from ._core import (
    EvalError,
    Error,
    Evaluator,
    Graph,
    IoError,
    Model,
    ModelError,
    OptimizeResult,
    ParseError,
    SbsImportError,
    ValidationError,
    Vocabulary,
    __version__,
    build_dataset,
    check_generated,
    generate,
    generate_materials,
    sample,
    train,
    clean_graph,
    cosine_similarities,
    encode,
    encode_text,
    encoder_names,
    prior,
    prompt_words,
    train_encoder,
    merge_datasets,
    retrieval_recall,
    contact_sheet,
    delinearize,
    evaluate_batch,
    import_sbs,
    import_sbs_report,
    line_plot,
    linearize,
    loss,
    loss_names,
    num_threads,
    optimize,
    parameter_distance,
    perturb_parameters,
    prepare_target,
    read_safetensors,
    read_image,
    render,
    resize_image,
    save_material,
    set_num_threads,
    split_switches,
    topology_id,
    write_image,
    write_safetensors,
)
from ._registry import node_type, node_types
from .dataset import Dataset

# Public names live in `matgraph`, not in the private compiled module (docs, repr, pickling).
Graph.__module__ = __name__
Evaluator.__module__ = __name__
OptimizeResult.__module__ = __name__
Model.__module__ = __name__

__all__ = [
    "__version__",
    # errors
    "Error",
    "ParseError",
    "ValidationError",
    "IoError",
    "EvalError",
    "ModelError",
    "SbsImportError",
    # graphs and evaluation
    "Graph",
    "Evaluator",
    "evaluate_batch",
    "render",
    "node_types",
    "node_type",
    # Substance import
    "import_sbs",
    "import_sbs_report",
    # fitting to a target image
    "optimize",
    "perturb_parameters",
    "parameter_distance",
    "OptimizeResult",
    "loss",
    "loss_names",
    "prepare_target",
    # sequences
    "Vocabulary",
    "linearize",
    "delinearize",
    # generative models
    "Model",
    "train",
    "sample",
    "generate",
    "generate_materials",
    "check_generated",
    # datasets and condition vectors
    "Dataset",
    "build_dataset",
    "clean_graph",
    "split_switches",
    "topology_id",
    "merge_datasets",
    "cosine_similarities",
    "encode",
    "encode_text",
    "encoder_names",
    "prior",
    "prompt_words",
    "train_encoder",
    "retrieval_recall",
    # images and files
    "read_safetensors",
    "write_safetensors",
    "line_plot",
    "read_image",
    "write_image",
    "save_material",
    "resize_image",
    "contact_sheet",
    # runtime
    "set_num_threads",
    "num_threads",
]
