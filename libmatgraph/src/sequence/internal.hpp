#pragma once
// Internal to the sequence area: the name-sorted parameter list of a type, shared by linearize
// and delinearize so both walk parameters in one order.
#include <vector>

#include "matgraph/sequence.hpp"

namespace matgraph::sequence_detail {

/// A type's parameters sorted by name (the seed's fixed order).
std::vector<const ParamDef*> sorted_params(const NodeType& t);

/// Number of values of a fixed-size parameter (everything but FloatArray).
inline int fixed_width(const ParamDef& d) {
  return d.type == ParamType::Int || d.type == ParamType::FloatVec ? std::max(d.width, 1) : 1;
}

}  // namespace matgraph::sequence_detail
