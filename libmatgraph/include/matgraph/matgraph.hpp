#pragma once
// The whole public C++ API of matgraph, with ATen's tensor operations for working with the maps.
// Library sources include only the area headers they need (compile time).
#include <ATen/ATen.h>

#include "matgraph/core.hpp"
#include "matgraph/dataset.hpp"
#include "matgraph/encode.hpp"
#include "matgraph/eval.hpp"
#include "matgraph/graph.hpp"
#include "matgraph/io.hpp"
#include "matgraph/losses.hpp"
#include "matgraph/models.hpp"
#include "matgraph/optim.hpp"
#include "matgraph/render.hpp"
#include "matgraph/sampling.hpp"
#include "matgraph/sbs.hpp"
#include "matgraph/sequence.hpp"
