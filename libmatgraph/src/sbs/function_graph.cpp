// The <dynamicValue> evaluator. A function graph is a small DAG of paramNodes, each a function of
// its connected inputs (identifier -> connRef) and constant funcDatas; `rootnode` is the result.
// Every node is evaluated at most once (memoised, iterative depth-first), so hostile graphs cost
// time linear in their size; errors are values, so an untaken `ifelse` branch may fail harmlessly.
#include "sbs/function_graph.hpp"
#include "core/hash.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace matgraph::sbs {

namespace {

struct Fail {
  std::string why;
  bool located = false;  // already names its paramNode (an input's failure passed on)
};

struct PNode {
  std::string uid, function;
  std::vector<std::pair<std::string, std::string>> conns;  // identifier -> connRef uid
  std::vector<int> srcs;                                   // resolved indices, -1 when missing
  pugi::xml_node xml;
};

struct Entry {
  bool ok = false;
  Value v;
  std::string error;
};

// "const_float3" with prefix "const_float" -> 3; -1 when the name does not match.
int suffix_width(const std::string& f, const char* prefix) {
  std::size_t n = std::strlen(prefix);
  if (f.compare(0, n, prefix) != 0) return -1;
  if (f.size() == n) return 1;
  if (f.size() != n + 1 || f[n] < '1' || f[n] > '4') return -1;
  return f[n] - '0';
}

bool numeric(const Value& v) { return v.kind != ValueKind::String && !v.v.empty(); }

// Converts to a kind and width: extra components dropped, missing ones zero.
Value fit(const Value& v, ValueKind kind, int width, const std::string& what) {
  if (kind == ValueKind::String) {
    if (v.kind != ValueKind::String) throw Fail{fmt::format("{}: expected a string, got {}", what, describe(v))};
    return v;
  }
  if (!numeric(v)) throw Fail{fmt::format("{}: expected a number, got {}", what, describe(v))};
  Value out;
  out.kind = kind;
  out.v.assign(width, 0.0);
  for (int i = 0; i < width && i < v.width(); ++i) {
    double x = v.v[i];
    if (kind == ValueKind::Int) x = std::trunc(x);
    if (kind == ValueKind::Bool) x = x != 0.0 ? 1.0 : 0.0;
    out.v[i] = x;
  }
  return out;
}

pugi::xml_node func_data(const PNode& n) {
  pugi::xml_node first;
  for (pugi::xml_node d = n.xml.child("funcDatas").child("funcData"); d; d = d.next_sibling("funcData")) {
    if (!first) first = d;
    if (child_v(d, "name") == n.function) return d;
  }
  return first;
}

bool func_constant(const PNode& n, Value& out) {
  pugi::xml_node d = func_data(n);
  if (!d) return false;
  return parse_constant_child(d.child("constantValue"), fmt::format("paramNode {} ({}) funcData", n.uid, n.function),
                              out);
}

template <class F>
Value componentwise(const Value& a, const Value& b, F f, const std::string& fn) {
  if (!numeric(a) || !numeric(b))
    throw Fail{fmt::format("'{}' needs numbers, got {} and {}", fn, describe(a), describe(b))};
  int wa = a.width(), wb = b.width();
  if (wa != wb && wa != 1 && wb != 1)
    throw Fail{fmt::format("'{}' of {} and {}: widths differ", fn, describe(a), describe(b))};
  int w = std::max(wa, wb);
  Value out;
  out.kind = (a.kind == ValueKind::Float || b.kind == ValueKind::Float) ? ValueKind::Float : ValueKind::Int;
  out.v.resize(w);
  for (int i = 0; i < w; ++i) out.v[i] = f(a.v[wa == 1 ? 0 : i], b.v[wb == 1 ? 0 : i], out.kind == ValueKind::Int);
  return out;
}

template <class F>
Value unary(const Value& a, F f, const std::string& fn, bool keep_int) {
  if (!numeric(a)) throw Fail{fmt::format("'{}' needs a number, got {}", fn, describe(a))};
  Value out;
  out.kind = (keep_int && a.kind != ValueKind::Float) ? ValueKind::Int : ValueKind::Float;
  for (double x : a.v) out.v.push_back(f(x));
  return out;
}

template <class F>
Value compare(const Value& a, const Value& b, F f, const std::string& fn) {
  Value c = componentwise(
      a, b, [&](double x, double y, bool) { return f(x, y) ? 1.0 : 0.0; }, fn);
  bool all = std::all_of(c.v.begin(), c.v.end(), [](double x) { return x != 0.0; });
  return Value::boolean(all);
}

bool truthy(const Value& v, const std::string& fn) {
  if (!numeric(v)) throw Fail{fmt::format("'{}': condition is {}, not a bool", fn, describe(v))};
  return v.v[0] != 0.0;
}

const char* const kFunctions[] = {
    "abs",          "add",          "and",          "cartesian",  "ceil",         "const_bool",   "const_float1",
    "const_float2", "const_float3", "const_float4", "const_int1", "const_int2",   "const_int3",   "const_int4",
    "const_string", "cos",          "div",          "eq",         "exp",          "floor",        "get_bool",
    "get_float1",   "get_float2",   "get_float3",   "get_float4", "get_integer1", "get_integer2", "get_integer3",
    "get_integer4", "get_string",   "gt",           "gteq",       "ifelse",       "lerp",         "log",
    "lt",           "lteq",         "max",          "min",        "mod",          "mul",          "neg",
    "not",          "noteq",        "or",           "pow",        "rand",         "sin",          "sqrt",
    "swizzle1",     "swizzle2",     "swizzle3",     "swizzle4",   "tan",          "tofloat",      "tofloat2",
    "tofloat3",     "tofloat4",     "toint1",       "toint2",     "toint3",       "toint4",       "vector2",
    "vector3",      "vector4",
};

class Evaluator {
 public:
  Evaluator(std::vector<PNode>& nodes, const FunctionContext& ctx, FunctionUse& use)
      : nodes_(nodes), ctx_(ctx), use_(use) {}

  // The value of node i from the already computed entries of its inputs.
  Value compute(int i, const std::vector<Entry>& memo) {
    const PNode& n = nodes_[static_cast<std::size_t>(i)];
    const std::string& f = n.function;
    Value out;
    if (leaf(n, out) || arithmetic(n, memo, out) || logic(n, memo, out) || vectors(n, memo, out)) return out;
    if (f == "rand") return random(n, memo);
    throw Fail{fmt::format("unknown function '{}'", f.size() > 40 ? f.substr(0, 40) + "..." : f)};
  }

 private:
  // The value feeding input `id` of n.
  const Value& input(const PNode& n, const std::vector<Entry>& memo, const char* id) const {
    for (std::size_t k = 0; k < n.conns.size(); ++k) {
      if (n.conns[k].first != id) continue;
      int s = n.srcs[k];
      if (s < 0) throw Fail{fmt::format("input '{}' refers to missing paramNode {}", id, n.conns[k].second)};
      const Entry& e = memo[s];
      if (!e.ok) throw Fail{e.error, true};
      return e.v;
    }
    throw Fail{fmt::format("input '{}' is not connected", id)};
  }

  // Constants and parameter reads; false for other functions.
  bool leaf(const PNode& n, Value& out) {
    const std::string& f = n.function;
    int w;
    if ((w = suffix_width(f, "const_float")) > 0) out = constant(n, ValueKind::Float, w);
    else if ((w = suffix_width(f, "const_int")) > 0) out = constant(n, ValueKind::Int, w);
    else if (f == "const_bool") out = constant(n, ValueKind::Bool, 1);
    else if (f == "const_string") out = constant(n, ValueKind::String, 0);
    else if ((w = suffix_width(f, "get_float")) > 0) out = get(n, ValueKind::Float, w);
    else if ((w = suffix_width(f, "get_integer")) > 0) out = get(n, ValueKind::Int, w);
    else if (f == "get_bool") out = get(n, ValueKind::Bool, 1);
    else if (f == "get_string") out = get(n, ValueKind::String, 0);
    else return false;
    return true;
  }

  // Component-wise arithmetic and the unary math functions; false for other functions.
  bool arithmetic(const PNode& n, const std::vector<Entry>& memo, Value& out) const {
    const std::string& f = n.function;
    auto in = [&](const char* id) -> const Value& { return input(n, memo, id); };
    auto bin = [&](auto op) { return componentwise(in("a"), in("b"), op, f); };
    if (f == "add") out = bin([](double a, double b, bool) { return a + b; });
    else if (f == "sub") out = bin([](double a, double b, bool) { return a - b; });
    else if (f == "mul") out = bin([](double a, double b, bool) { return a * b; });
    else if (f == "div")
      out = bin([](double a, double b, bool ints) {
        if (b == 0.0) throw Fail{"division by zero"};
        return ints ? std::trunc(a / b) : a / b;
      });
    else if (f == "mod")
      out = bin([](double a, double b, bool) {
        if (b == 0.0) throw Fail{"modulo by zero"};
        return a - b * std::floor(a / b);
      });
    else if (f == "max") out = bin([](double a, double b, bool) { return std::max(a, b); });
    else if (f == "min") out = bin([](double a, double b, bool) { return std::min(a, b); });
    else if (f == "pow") out = bin([](double a, double b, bool) { return std::pow(a, b); });
    else if (f == "abs")
      out = unary(
          in("a"), [](double x) { return std::fabs(x); }, f, true);
    else if (f == "neg")
      out = unary(
          in("a"), [](double x) { return -x; }, f, true);
    else if (f == "floor")
      out = unary(
          in("a"), [](double x) { return std::floor(x); }, f, false);
    else if (f == "ceil")
      out = unary(
          in("a"), [](double x) { return std::ceil(x); }, f, false);
    else if (f == "sqrt")
      out = unary(
          in("a"), [](double x) { return std::sqrt(x); }, f, false);
    else if (f == "cos")
      out = unary(
          in("a"), [](double x) { return std::cos(x); }, f, false);
    else if (f == "sin")
      out = unary(
          in("a"), [](double x) { return std::sin(x); }, f, false);
    else if (f == "tan")
      out = unary(
          in("a"), [](double x) { return std::tan(x); }, f, false);
    else if (f == "exp")
      out = unary(
          in("a"), [](double x) { return std::exp(x); }, f, false);
    else if (f == "log")
      out = unary(
          in("a"), [](double x) { return std::log(x); }, f, false);
    else if (f == "lerp") {
      const Value &a = in("a"), &b = in("b"), &x = in("x");
      Value d = componentwise(
          b, a, [](double p, double q, bool) { return p - q; }, f);
      Value s = componentwise(
          d, x, [](double p, double q, bool) { return p * q; }, f);
      out = componentwise(
          a, s, [](double p, double q, bool) { return p + q; }, f);
      out.kind = ValueKind::Float;
    } else {
      return false;
    }
    return true;
  }

  // Comparisons, boolean logic and ifelse; false for other functions.
  bool logic(const PNode& n, const std::vector<Entry>& memo, Value& out) const {
    const std::string& f = n.function;
    auto in = [&](const char* id) -> const Value& { return input(n, memo, id); };
    if (f == "eq")
      out = compare(
          in("a"), in("b"), [](double a, double b) { return a == b; }, f);
    else if (f == "noteq")
      out = Value::boolean(!compare(
                                in("a"), in("b"), [](double a, double b) { return a == b; }, f)
                                .v[0]);
    else if (f == "gt")
      out = compare(
          in("a"), in("b"), [](double a, double b) { return a > b; }, f);
    else if (f == "gteq")
      out = compare(
          in("a"), in("b"), [](double a, double b) { return a >= b; }, f);
    else if (f == "lt")
      out = compare(
          in("a"), in("b"), [](double a, double b) { return a < b; }, f);
    else if (f == "lteq")
      out = compare(
          in("a"), in("b"), [](double a, double b) { return a <= b; }, f);
    else if (f == "and") out = Value::boolean(truthy(in("a"), f) && truthy(in("b"), f));
    else if (f == "or") out = Value::boolean(truthy(in("a"), f) || truthy(in("b"), f));
    else if (f == "not") out = Value::boolean(!truthy(in("a"), f));
    else if (f == "ifelse") out = truthy(in("condition"), f) ? in("ifpath") : in("elsepath");
    else return false;
    return true;
  }

  // Conversions, vector construction, swizzles and polar to cartesian; false for other functions.
  bool vectors(const PNode& n, const std::vector<Entry>& memo, Value& out) const {
    const std::string& f = n.function;
    auto in = [&](const char* id) -> const Value& { return input(n, memo, id); };
    int w;
    if (f == "tofloat") out = fit(in("value"), ValueKind::Float, 1, f);
    else if ((w = suffix_width(f, "tofloat")) > 0) out = fit(in("value"), ValueKind::Float, w, f);
    else if ((w = suffix_width(f, "toint")) > 0) out = fit(in("value"), ValueKind::Int, w, f);
    else if ((w = suffix_width(f, "vector")) > 1) {
      const Value& a = in("componentsin");  // (first: its error is the one reported)
      out = vector_of(a, in("componentslast"), w, f);
    } else if ((w = suffix_width(f, "swizzle")) > 0) out = swizzle(n, in("vector"), w);
    else if (f == "cartesian") {
      const Value &rho = in("rho"), &theta = in("theta");
      if (!numeric(rho) || !numeric(theta)) throw Fail{"'cartesian' needs numbers"};
      out = Value::floats({rho.v[0] * std::cos(theta.v[0]), rho.v[0] * std::sin(theta.v[0])});
    } else {
      return false;
    }
    return true;
  }

  static Value vector_of(const Value& a, const Value& b, int w, const std::string& f) {
    if (!numeric(a) || !numeric(b)) throw Fail{fmt::format("'{}' needs numbers", f)};
    Value out;
    out.kind = (a.kind == ValueKind::Float || b.kind == ValueKind::Float) ? ValueKind::Float : ValueKind::Int;
    out.v = a.v;
    out.v.insert(out.v.end(), b.v.begin(), b.v.end());
    if (out.width() < w)
      throw Fail{fmt::format("'{}' of {} and {} gives {} components", f, describe(a), describe(b), out.width())};
    out.v.resize(w);
    return out;
  }

  static Value swizzle(const PNode& n, const Value& v, int w) {
    if (!numeric(v)) throw Fail{"'swizzle' needs numbers"};
    std::vector<double> idx = {0, 1, 2, 3};
    Value c;
    if (func_constant(n, c) && numeric(c)) idx = c.v;
    Value out;
    out.kind = v.kind;
    for (int k = 0; k < w; ++k) {
      double ix = k < static_cast<int>(idx.size()) ? idx[k] : k;
      if (ix < 0 || ix >= v.width() || ix != std::floor(ix))
        throw Fail{fmt::format("swizzle index {:g} is outside {}", ix, describe(v))};
      out.v.push_back(v.v[static_cast<int>(ix)]);
    }
    return out;
  }

  // A number in [0, scale) from the graph seed, the parameter's salt and the node's uid.
  Value random(const PNode& n, const std::vector<Entry>& memo) {
    double scale = 1.0;
    if (std::any_of(n.conns.begin(), n.conns.end(), [&](const auto& c) { return c.first == "a"; })) {
      const Value& a = input(n, memo, "a");
      if (!numeric(a)) throw Fail{"'rand' needs a number"};
      scale = a.v[0];
    }
    use_.rand = true;
    std::uint64_t h = core_detail::splitmix64(static_cast<std::uint64_t>(ctx_.seed) ^
                                              core_detail::splitmix64(ctx_.salt ^ core_detail::fnv1a(n.uid)));
    double u = static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
    return Value::floats({u * scale});
  }

  Value constant(const PNode& n, ValueKind kind, int width) {
    Value c;
    if (!func_constant(n, c)) {  // Substance leaves default (zero) constants out
      if (kind == ValueKind::String) return Value::string("");
      return fit(Value::floats({0.0}), kind, width, n.function);
    }
    return fit(c, kind, width, n.function);
  }

  Value get(const PNode& n, ValueKind kind, int width) {
    Value name;
    if (!func_constant(n, name) || name.kind != ValueKind::String || name.s.empty())
      throw Fail{fmt::format("'{}' names no parameter", n.function)};
    const std::string& id = name.s;
    if (!id.empty() && id[0] == '$') {
      Value b;
      if (id == "$size") b = Value::floats({std::ldexp(1.0, ctx_.sizelog2[0]), std::ldexp(1.0, ctx_.sizelog2[1])});
      else if (id == "$sizelog2") b = Value::floats({double(ctx_.sizelog2[0]), double(ctx_.sizelog2[1])});
      else if (id == "$randomseed") b = Value::ints({static_cast<double>(ctx_.seed)});
      else if (id == "$normalformat") b = Value::ints({0.0});
      else if (id == "$time") b = Value::floats({0.0});
      else throw Fail{fmt::format("unknown built-in '{}'", id.size() > 40 ? id.substr(0, 40) + "..." : id)};
      use_.builtins.insert(id);
      return fit(b, kind, width, n.function);
    }
    const Value* found = nullptr;
    if (ctx_.inputs) {
      auto it = ctx_.inputs->find(id);
      if (it != ctx_.inputs->end()) found = &it->second;
    }
    if (!found)
      throw Fail{fmt::format("the graph has no input parameter '{}'", id.size() > 40 ? id.substr(0, 40) + "..." : id)};
    return fit(*found, kind, width, fmt::format("'{}' of '{}'", n.function, id));
  }

  std::vector<PNode>& nodes_;
  const FunctionContext& ctx_;
  FunctionUse& use_;
};

}  // namespace

const std::set<std::string>& supported_functions() {
  static const std::set<std::string> s(std::begin(kFunctions), std::end(kFunctions));
  return s;
}

namespace {

// The paramNodes of a function graph with their inputs resolved (uid -> index in `index`);
// an error message when the graph is malformed.
std::string parse_nodes(const pugi::xml_node& dv, std::vector<PNode>& nodes, std::map<std::string, int>& index) {
  for (pugi::xml_node p = dv.child("paramNodes").child("paramNode"); p; p = p.next_sibling("paramNode")) {
    if (static_cast<int>(nodes.size()) >= kMaxFunctionNodes) {
      return fmt::format("the function graph has more than {} nodes", kMaxFunctionNodes);
    }
    PNode n;
    n.uid = child_v(p, "uid");
    n.function = child_v(p, "function");
    n.xml = p;
    for (pugi::xml_node c = p.child("connections").child("connection"); c; c = c.next_sibling("connection")) {
      if (n.conns.size() >= 16) break;
      n.conns.emplace_back(child_v(c, "identifier"), child_v(c, "connRef"));
    }
    if (n.uid.empty() || !index.emplace(n.uid, static_cast<int>(nodes.size())).second) {
      return n.uid.empty() ? "a paramNode has no uid" : fmt::format("paramNode uid {} appears twice", n.uid);
    }
    nodes.push_back(std::move(n));
  }
  for (auto& n : nodes)
    for (const auto& c : n.conns) {
      auto it = index.find(c.second);
      n.srcs.push_back(it == index.end() ? -1 : it->second);
    }
  return {};
}

}  // namespace

FunctionResult evaluate_function(const pugi::xml_node& dv, const FunctionContext& ctx, FunctionUse& use) {
  FunctionResult res;
  std::string root = child_v(dv, "rootnode");
  if (root.empty()) {
    res.error = "the function graph has no <rootnode>";
    return res;
  }
  std::vector<PNode> nodes;
  std::map<std::string, int> index;
  res.error = parse_nodes(dv, nodes, index);
  if (!res.error.empty()) return res;
  auto r = index.find(root);
  if (r == index.end()) {
    res.error = fmt::format("the root paramNode {} does not exist", root.size() > 20 ? root.substr(0, 20) : root);
    return res;
  }

  Evaluator ev(nodes, ctx, use);
  enum State : char { Unvisited, Visiting, Done };
  std::vector<State> state(nodes.size(), Unvisited);
  std::vector<Entry> memo(nodes.size());
  std::vector<std::pair<int, bool>> stack{{r->second, false}};
  while (!stack.empty()) {
    auto [i, expanded] = stack.back();
    if (state[i] == Done) {
      stack.pop_back();
      continue;
    }
    if (!expanded) {
      state[i] = Visiting;
      stack.back().second = true;
      for (int s : nodes[i].srcs) {
        if (s < 0 || state[s] == Done) continue;
        if (state[s] == Visiting) {
          res.error = fmt::format("the function graph has a cycle through paramNode {}", nodes[s].uid);
          return res;
        }
        stack.emplace_back(s, false);
      }
      continue;
    }
    stack.pop_back();
    Entry& e = memo[i];
    try {
      e.v = ev.compute(i, memo);
      e.ok = true;
      for (double x : e.v.v)
        if (!std::isfinite(x)) throw Fail{"the result is not a finite number"};
    } catch (const Fail& f) {
      e.ok = false;
      e.error = f.located ? f.why : fmt::format("{} (paramNode {}, '{}')", f.why, nodes[i].uid, nodes[i].function);
    }
    state[i] = Done;
  }
  const Entry& e = memo[r->second];
  res.ok = e.ok;
  res.value = e.v;
  res.error = e.error;
  return res;
}

}  // namespace matgraph::sbs
