#include "cli/commands.hpp"

#include <ATen/ATen.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <iostream>

#include "matgraph/matgraph.hpp"

namespace matgraph::cli {

namespace {

std::string accept_name(SlotAccept a) {
  return a == SlotAccept::Gray ? "gray" : a == SlotAccept::Color ? "color" : "any";
}

}  // namespace

nlohmann::ordered_json write_contact_sheet(const std::string& path, const std::vector<at::Tensor>& images, int columns,
                                           int gap, const std::vector<std::string>& labels,
                                           const std::vector<std::string>& shows) {
  if (shows.size() != images.size())
    throw Error(fmt::format("contact sheet: {} descriptions for {} images", shows.size(), images.size()));
  std::vector<SheetTile> layout;
  write_image(path, contact_sheet(images, columns, gap, labels, &layout));
  nlohmann::ordered_json tiles = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < layout.size(); ++i)
    tiles.push_back({{"label", labels.empty() ? "" : labels[i]},
                     {"shows", shows[i]},
                     {"x", layout[i].x},
                     {"y", layout[i].y},
                     {"size", layout[i].size}});
  return tiles;
}

void add_nodes_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("nodes", "List the node types of the registry");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print the whole registry as JSON (slots, parameters, defaults, ranges, docs)");
  cmd->callback([json] {
    const Registry& reg = Registry::global();
    if (*json) {
      std::cout << registry_json(reg);
      return;
    }
    for (const NodeType* t : reg.types()) {
      std::vector<std::string> ins, params;
      for (const auto& s : t->inputs) ins.push_back(s.name + ":" + accept_name(s.accept) + (s.required ? "" : "?"));
      for (const auto& p : t->params) params.push_back(p.name);
      std::cout << fmt::format("{:<22} {:<11} in[{}] params[{}]\n", t->name, t->category, fmt::join(ins, " "),
                               fmt::join(params, " "));
    }
    std::cout << fmt::format("{} node types\n", reg.size());
  });
}

void add_validate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check a graph file; exit 0 when it is valid");
  auto path = std::make_shared<std::string>();
  cmd->add_option("graph", *path, "Graph JSON file")->required();
  cmd->callback([path] {
    Graph g = Graph::load(*path);
    validate(g);
    std::cout << fmt::format("{}: valid ({} nodes, {} edges)\n", *path, g.nodes().size(), g.edges().size());
  });
}

void add_render_command(CLI::App& app) {
  struct Opts {
    std::string graph, out, format = "png";
    int res = 512;
    bool lenient = false, profile = false;
    std::optional<std::int64_t> seed;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("render", "Evaluate a graph and write its maps and a render");
  cmd->add_option("graph", o->graph, "Graph file: matgraph JSON, or a Substance .sbs (imported on the fly)")
      ->required();
  cmd->add_option("-o,--out", o->out, "Output directory (created if needed)")->required();
  cmd->add_flag("--lenient", o->lenient, ".sbs only: substitute fallbacks for unsupported nodes instead of failing");
  cmd->add_option("--res", o->res, "Resolution: a power of two from 16 to 4096")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Graph random seed (default: the graph's own)");
  cmd->add_flag("--profile", o->profile,
                "Also print the 15 slowest nodes (forward time, after one warm-up evaluation)");
  cmd->add_option("--format", o->format, "png (8-bit), png16, exr (float), tif (8-bit), tif16")
      ->check(CLI::IsMember({"png", "png16", "exr", "tif", "tif16"}))
      ->capture_default_str();
  cmd->callback([o] {
    Graph g = load_any_graph(o->graph, o->lenient);
    EvalOptions eo;
    eo.resolution = o->res;
    eo.seed = o->seed;
    auto t0 = std::chrono::steady_clock::now();
    Evaluator ev(g);
    Maps maps = ev.evaluate(eo);
    at::Tensor img = render(maps);
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (o->profile) {
      std::map<std::string, double> timings;
      EvalOptions po = eo;
      po.timings = &timings;
      ev.evaluate(po);
      std::vector<std::pair<double, std::string>> rows;
      double total = 0;
      for (const auto& [id, t] : timings) {
        rows.emplace_back(t, id);
        total += t;
      }
      std::sort(rows.rbegin(), rows.rend());
      std::cout << fmt::format("profile at {} px: {:.1f} ms in {} nodes\n", o->res, total * 1e3, rows.size());
      for (std::size_t i = 0; i < rows.size() && i < 15; ++i) {
        const Node* n = g.find(rows[i].second);
        std::cout << fmt::format("  {:8.2f} ms  {:5.1f} %  {} ({})\n", rows[i].first * 1e3, 100 * rows[i].first / total,
                                 rows[i].second, n ? n->type : "?");
      }
    }
    std::string ext = o->format.substr(0, 3);
    PixelFormat pf = o->format == "exr"                               ? PixelFormat::Float32
                     : (o->format == "png16" || o->format == "tif16") ? PixelFormat::UInt16
                                                                      : PixelFormat::UInt8;
    auto files = save_material(o->out, g, maps, img, ext, pf);
    std::cout << fmt::format("rendered {} at {} px in {:.2f} s -> {}\n", o->graph, o->res, secs, o->out);
    for (const auto& f : files) std::cout << "  " << f << "\n";
  });
}

}  // namespace matgraph::cli
