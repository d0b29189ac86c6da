// Stage 2: the edge sequence as pointer pairs into the slot list. Inputs are chosen in slot-list
// order (as in the data), never skipping a required one; each output pointer names another node's
// output, closes no cycle, and fits the input's channel kind (grayscale-only inputs take only
// sources that can be grayscale, which pins colour switches and kind-following nodes to grayscale).
#include <fmt/format.h>

#include <bitset>

#include "sampling/internal.hpp"

namespace matgraph::sampling_detail {

namespace {

constexpr std::size_t kMaxNodes = 256;

struct SlotInfo {
  int node = -1, slot = 0;
  bool input = false, required = false;
  SlotAccept accept = SlotAccept::Any;
  OutputKindRule rule = OutputKindRule::FollowInputs;
};

struct EdgeState {
  std::vector<SlotInfo> info;
  std::vector<int> source;                  // per input slot: the output slot feeding it, or -1
  std::vector<std::vector<int>> inputs_of;  // per node: its input slot indices
  std::vector<char> follows;                // per node: has a FollowInputs output
  std::vector<std::bitset<kMaxNodes>> anc, desc;
  int last_in = 1, pending = -1, edges = 0;
  bool done = false;

  bool can_gray(int out) const {
    const SlotInfo& s = info[static_cast<std::size_t>(out)];
    switch (s.rule) {
      case OutputKindRule::Gray: return true;
      case OutputKindRule::Color: return false;
      case OutputKindRule::ColorSwitch: return true;
      case OutputKindRule::FollowInputs: break;
    }
    for (int in : inputs_of[static_cast<std::size_t>(s.node)]) {
      const int src = source[static_cast<std::size_t>(in)];
      if (src >= 0 && info[static_cast<std::size_t>(in)].accept == SlotAccept::Any && !can_gray(src)) return false;
    }
    return true;
  }
  void force_gray(int out, std::vector<char>& must_gray) const {
    const SlotInfo& s = info[static_cast<std::size_t>(out)];
    if (s.rule == OutputKindRule::ColorSwitch) must_gray[static_cast<std::size_t>(s.node)] = 1;
    if (s.rule != OutputKindRule::FollowInputs) return;
    must_gray[static_cast<std::size_t>(s.node)] = 1;
    for (int in : inputs_of[static_cast<std::size_t>(s.node)]) {
      const int src = source[static_cast<std::size_t>(in)];
      if (src >= 0 && info[static_cast<std::size_t>(in)].accept == SlotAccept::Any) force_gray(src, must_gray);
    }
  }
  bool needs_gray(int in, const std::vector<char>& must_gray) const {
    const SlotInfo& s = info[static_cast<std::size_t>(in)];
    return s.accept == SlotAccept::Gray || (s.accept == SlotAccept::Any && follows[static_cast<std::size_t>(s.node)] &&
                                            must_gray[static_cast<std::size_t>(s.node)]);
  }
  void connect(int in, int out) {
    source[static_cast<std::size_t>(in)] = out;
    const auto u = static_cast<std::size_t>(info[static_cast<std::size_t>(out)].node),
               v = static_cast<std::size_t>(info[static_cast<std::size_t>(in)].node);
    std::bitset<kMaxNodes> up = anc[u], down = desc[v];
    up.set(u);
    down.set(v);
    for (std::size_t x = 0; x < anc.size(); ++x) {
      if (down.test(x)) anc[x] |= up;
      if (up.test(x)) desc[x] |= down;
    }
    ++edges;
  }
};

// Sets up the edge state of a draft from its slot list, and adds the slot list (a stub for a
// failed draft) to slot_lists.
void init_edges(Draft& d, EdgeState& s, const Vocabulary& v, const ModelConfig& c, const Registry& reg,
                std::vector<std::vector<SlotEntry>>& slot_lists) {
  if (!d.failed) {
    d.slots = slot_list(d.nodes, v, reg);
    if (static_cast<int>(d.slots.size()) > c.max_slots + 2) d.fail("too many slots");
    if (d.nodes.types.size() - 2 > kMaxNodes) d.fail("too many nodes");
  }
  if (d.failed) {
    slot_lists.push_back({d.slots.empty() ? SlotEntry{} : d.slots[0], SlotEntry{}});
    s.done = true;
    return;
  }
  slot_lists.push_back(d.slots);
  const std::size_t n = d.nodes.types.size() - 2;
  s.info.resize(d.slots.size());
  s.source.assign(d.slots.size(), -1);
  s.inputs_of.resize(n);
  s.follows.assign(n, 0);
  s.anc.resize(n);
  s.desc.resize(n);
  d.must_gray.assign(n, 0);
  for (std::size_t i = 2; i < d.slots.size(); ++i) {
    const SlotEntry& e = d.slots[i];
    const NodeType& nt = reg.at(v.type_name(e.type));
    SlotInfo& si = s.info[i];
    si.node = e.node;
    si.slot = e.slot;
    si.input = e.is_input;
    if (e.is_input) {
      si.accept = nt.inputs[static_cast<std::size_t>(e.slot)].accept;
      si.required = nt.inputs[static_cast<std::size_t>(e.slot)].required;
      s.inputs_of[static_cast<std::size_t>(e.node)].push_back(static_cast<int>(i));
    } else {
      si.rule = nt.outputs[static_cast<std::size_t>(e.slot)].kind;
      if (si.rule == OutputKindRule::FollowInputs) s.follows[static_cast<std::size_t>(e.node)] = 1;
    }
  }
  d.edges = {0};
}

// The pointers the next token may take: on the input side the next inputs up to the first
// required one (and the end, 1, when none is required); on the source side the outputs that close
// no cycle and fit the pending input's channel kind.
std::vector<char> allowed_pointers(const EdgeState& s, const Draft& d, bool input_side, std::int64_t S, int max_edges) {
  const int n_slots = static_cast<int>(d.slots.size());
  std::vector<char> allowed(static_cast<std::size_t>(S), 0);
  if (input_side) {
    int required = -1;
    for (int i = s.last_in + 1; i < n_slots; ++i)
      if (s.info[static_cast<std::size_t>(i)].input && s.info[static_cast<std::size_t>(i)].required) {
        required = i;
        break;
      }
    if (s.edges < max_edges)
      for (int i = s.last_in + 1; i < n_slots && (required < 0 || i <= required); ++i)
        if (s.info[static_cast<std::size_t>(i)].input) allowed[static_cast<std::size_t>(i)] = 1;
    if (required < 0) allowed[1] = 1;
    return allowed;
  }
  const int in_slot = s.pending;
  const auto vnode = static_cast<std::size_t>(s.info[static_cast<std::size_t>(in_slot)].node);
  const bool gray = s.needs_gray(in_slot, d.must_gray);
  for (int j = 2; j < n_slots; ++j) {
    const SlotInfo& sj = s.info[static_cast<std::size_t>(j)];
    if (sj.input) continue;
    const auto u = static_cast<std::size_t>(sj.node);
    if (u == vnode || s.desc[vnode].test(u)) continue;  // feeding v from its own descendant closes a cycle
    if (gray && !s.can_gray(j)) continue;
    allowed[static_cast<std::size_t>(j)] = 1;
  }
  return allowed;
}

// Chooses edge token t + 1 of a draft (from its prefix, else by nucleus sampling over `logits`,
// a row of S floats) and applies it; a draft without a valid choice fails.
void choose_pointer(Draft& d, EdgeState& s, int t, const float* logits, std::int64_t S, int max_edges,
                    const SampleOptions& o) {
  const bool input_side = (t + 1) % 2 == 1;
  const std::vector<char> allowed = allowed_pointers(s, d, input_side, S, max_edges);
  const std::size_t pos = d.edges.size() - 1;  // prefix index of the pointer being chosen
  int choice = -1;
  if (d.prefix && pos < d.prefix->edges.size()) {
    choice = d.prefix->edges[pos];
    if (choice < 0 || choice >= S || !allowed[static_cast<std::size_t>(choice)]) {
      d.fail(fmt::format("edge prefix position {}: pointer {} breaks the validity rules", pos + 1, choice));
      s.done = true;
      return;
    }
  } else {
    choice = nucleus(logits, allowed, o.top_p, o.temperature, d.rng);
  }
  if (choice < 0) {
    d.fail(fmt::format("edge {}: no valid {} slot", (t + 1) / 2, input_side ? "input" : "source"));
    s.done = true;
    return;
  }
  d.edges.push_back(choice);
  if (input_side) {
    if (choice == 1) {
      s.done = true;
      return;
    }
    s.last_in = choice;
    s.pending = choice;
  } else {
    const bool gray = s.needs_gray(s.pending, d.must_gray);
    s.connect(s.pending, choice);
    if (gray) s.force_gray(choice, d.must_gray);
    s.pending = -1;
  }
}

}  // namespace

void sample_edges(const Model& m, const at::Tensor& cond, Batch& b, const SampleOptions& o) {
  const Vocabulary& v = m.vocabulary();
  const ModelConfig& c = m.config();
  const Registry& reg = Registry::global();
  std::vector<EdgeState> states(b.size());
  std::vector<std::vector<SlotEntry>> slot_lists;
  for (std::size_t k = 0; k < b.size(); ++k) init_edges(*b[k], states[k], v, c, reg, slot_lists);
  auto [slots, mask] = slot_tensors(slot_lists);
  const auto B = static_cast<std::int64_t>(b.size());
  const int cap = 2 * c.max_edges + 2;
  DecodeState st = m.begin_edges(cond, B, slots, mask, cap);
  const bool guide = cond.defined() && o.guidance != 1.0;
  DecodeState su = guide ? m.begin_edges({}, B, slots, mask, cap) : DecodeState{};
  const auto S = slots.size(1);
  std::vector<std::size_t> alive(b.size());  // the draft in each row of the decoding states
  for (std::size_t k = 0; k < b.size(); ++k) alive[k] = k;
  for (int t = 0; t + 1 < cap; ++t) {
    if (!drop_finished_rows(
            alive, [&](std::size_t k) { return states[k].done; }, st, guide ? &su : nullptr))
      break;
    EdgeStepInput in;
    for (std::size_t k : alive) in.slot.push_back(states[k].done ? 1 : b[k]->edges.back());
    at::Tensor logits = guided(m.step_edges(st, in), guide ? m.step_edges(su, in) : at::Tensor(), o.guidance);
    for (std::size_t j = 0; j < alive.size(); ++j) {
      const std::size_t k = alive[j];
      if (!states[k].done)
        choose_pointer(*b[k], states[k], t, logits[static_cast<std::int64_t>(j)].data_ptr<float>(), S, c.max_edges, o);
    }
  }
  for (Draft* d : b)
    if (!d->failed && (d->edges.size() < 2 || d->edges.back() != 1))
      d->fail("edge sequence did not end within the edge budget");
}

}  // namespace matgraph::sampling_detail
