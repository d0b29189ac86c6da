// Switches (Substance library nodes): switch, switch_grayscale, multi_switch, multi_switch_grayscale.
#include <fmt/format.h>

#include <algorithm>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph {
namespace {

constexpr int kMultiSwitchInputs = 20;  // as many as Substance's Multi Switch offers

// The image of input `slot`, or black (transparent for colour) where it is not connected.
at::Tensor chosen(const NodeContext& c, int slot, bool color) {
  if (c.has(slot)) return c.in(slot);
  return at::zeros({1, color ? 4 : 1, c.res, c.res}, c.options());
}

NodeType make_switch(bool color) {
  NodeType t;
  t.name = color ? "switch" : "switch_grayscale";
  t.category = "filter";
  t.doc = std::string("Switch") + (color ? "" : " (grayscale)") +
          ": passes input_1 through when `switch` is true, input_2 when it is false, unmodified "
          "(an unconnected input gives black).";
  const SlotAccept accept = color ? SlotAccept::Color : SlotAccept::Gray;
  const std::string kind = color ? "Colour" : "Grayscale";
  t.inputs = {def::input("input_1", accept, kind + " image chosen when switch is true."),
              def::input("input_2", accept, kind + " image chosen when switch is false.", false)};
  t.outputs = {def::output(color ? OutputKindRule::Color : OutputKindRule::Gray, "The chosen input.")};
  t.params = {def::boolean("switch", true, "true: input_1; false: input_2.")};
  t.kernel = [color](NodeContext& c) { c.outputs = {chosen(c, c.b("switch") ? 0 : 1, color)}; };
  return t;
}

NodeType make_multi_switch(bool color) {
  NodeType t;
  t.name = color ? "multi_switch" : "multi_switch_grayscale";
  t.category = "filter";
  t.doc = std::string("Multi Switch") + (color ? "" : " (grayscale)") +
          ": passes input number input_selection (1-based, clamped to 1..input_number) through unmodified "
          "(an unconnected input gives black).";
  const SlotAccept accept = color ? SlotAccept::Color : SlotAccept::Gray;
  for (int i = 1; i <= kMultiSwitchInputs; ++i)
    t.inputs.push_back(def::input(fmt::format("input_{}", i), accept, fmt::format("Candidate image {}.", i), i == 1));
  t.outputs = {def::output(color ? OutputKindRule::Color : OutputKindRule::Gray, "The chosen input.")};
  t.params = {def::integer("input_number", 2, 1, kMultiSwitchInputs, "Number of inputs in use."),
              def::integer("input_selection", 1, 1, kMultiSwitchInputs, "The input to pass through, from 1.")};
  t.kernel = [color](NodeContext& c) {
    const std::int64_t n = std::clamp<std::int64_t>(c.i("input_number"), 1, kMultiSwitchInputs);
    const std::int64_t k = std::clamp<std::int64_t>(c.i("input_selection"), 1, n);
    c.outputs = {chosen(c, static_cast<int>(k - 1), color)};
  };
  return t;
}

}  // namespace

MATGRAPH_REGISTER_NODES(switches) {
  registry.add(make_switch(true));
  registry.add(make_switch(false));
  registry.add(make_multi_switch(true));
  registry.add(make_multi_switch(false));
}

}  // namespace matgraph
