"""Datasets of rendered graph variations (docs/dataset.md), readable with torch's DataLoader.

    ds = matgraph.Dataset("data/ds", split="train")
    s = ds[0]          # {'graph': Graph, 'condition': Tensor, 'caption': str, 'image': Tensor, ...}
    loader = torch.utils.data.DataLoader(ds, batch_size=32, shuffle=True,
                                         collate_fn=matgraph.Dataset.collate, num_workers=2)
"""
from __future__ import annotations

import json
import os
from typing import Any, Dict, List

import torch
import torch.utils.data

from . import _core


class Dataset(torch.utils.data.Dataset):
    """The samples of one split ("train", "val" or "all") of a dataset folder.

    ``ds[i]`` is a dict with ``graph`` (a :class:`matgraph.Graph`), ``condition`` (float32 tensor of
    the encoder's length), ``image`` (3 x S x S render in [0, 1]), ``caption``, ``captions``, ``base_id``,
    ``topology_id``, ``split``, ``variant`` (the switch choices), ``variation`` and ``id``.
    The reader opens lazily in each process, so the object pickles into DataLoader workers.
    """

    def __init__(self, dir: "str | os.PathLike[str]", split: str = "train") -> None:
        """Opens split ``split`` of the dataset folder ``dir``; IoError if it is not a dataset."""
        self.dir = os.fspath(dir)
        self.split = split
        self._reader = None
        reader = self._open()
        self._len = len(reader)
        self.manifest: Dict[str, Any] = json.loads(reader.manifest())

    def _open(self) -> "_core._DatasetReader":
        if self._reader is None:
            self._reader = _core._DatasetReader(self.dir, self.split)
        return self._reader

    def __getstate__(self) -> Dict[str, Any]:
        state = dict(self.__dict__)
        state["_reader"] = None  # reopened in the worker
        return state

    def __len__(self) -> int:
        return self._len

    def __getitem__(self, index: int) -> Dict[str, Any]:
        if not isinstance(index, int):
            index = int(index)
        if index < 0:
            index += self._len
        if index < 0 or index >= self._len:
            raise IndexError(f"sample {index} out of range: the {self.split} split has {self._len}")
        return self._open().get(index)

    def conditions(self) -> torch.Tensor:
        """Every condition vector of the split, N x dim."""
        return self._open().conditions()

    def base_ids(self) -> List[str]:
        """The base graph of every sample of the split."""
        return self._open().base_ids()

    def topology_ids(self) -> List[str]:
        """The topology id of every sample of the split."""
        return self._open().topology_ids()

    def captions(self) -> List[List[str]]:
        """Every sample's captions (the first is ``caption``; older datasets: one each)."""
        return self._open().captions()

    def images(self) -> torch.Tensor:
        """Every stored render of the split, N x 3 x S x S uint8."""
        return self._open().images()

    @property
    def counts(self) -> Dict[str, int]:
        """How many graphs or samples each pipeline step kept (from the manifest)."""
        return dict(self.manifest.get("counts", {}))

    @staticmethod
    def collate(batch: List[Dict[str, Any]]) -> Dict[str, Any]:
        """DataLoader collate_fn: stacks ``condition`` and ``image``, keeps the rest as lists."""
        out: Dict[str, Any] = {}
        for key in batch[0]:
            values = [b[key] for b in batch]
            out[key] = torch.stack(values) if isinstance(values[0], torch.Tensor) else values
        return out

    def __repr__(self) -> str:
        return f"<matgraph.Dataset {self.dir!r} split={self.split!r} samples={self._len}>"
