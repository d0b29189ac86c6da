// `matgraph import` and `matgraph corpus`: Substance graphs in, matgraph graphs and a coverage report out.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "matgraph/matgraph.hpp"

namespace matgraph::cli {

namespace fs = std::filesystem;

namespace {

bool has_extension(const std::string& path, const char* ext) {
  std::string e = fs::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e == ext;
}

void print_report(const SbsImportReport& r, std::ostream& os) {
  for (const auto& s : r.substitutions) os << "  substituted: " << s << "\n";
  for (const auto& n : r.notes) os << "  note: " << n << "\n";
  if (!r.missing_node_types.empty()) os << "  missing node types: " << fmt::format("{}", fmt::join(r.missing_node_types, ", ")) << "\n";
  if (!r.missing_params.empty()) os << "  missing parameters: " << fmt::format("{}", fmt::join(r.missing_params, ", ")) << "\n";
}

}  // namespace

Graph load_any_graph(const std::string& path, bool lenient) {
  if (!has_extension(path, ".sbs")) return Graph::load(path);
  SbsImportOptions o;
  o.lenient = lenient;
  SbsImport imp = import_sbs(path, o);
  if (!imp.imported) {
    throw ImportError(fmt::format("{}: strict import failed: missing node types [{}], missing parameters [{}] "
                                  "(use --lenient to substitute fallbacks)",
                                  path, fmt::join(imp.report.missing_node_types, ", "),
                                  fmt::join(imp.report.missing_params, ", ")));
  }
  if (!imp.report.substitutions.empty())
    std::cerr << fmt::format("{}: imported with {} substitutions\n", path, imp.report.substitutions.size());
  return imp.graph;
}

void add_import_command(CLI::App& app) {
  struct Opts {
    std::string in, out;
    bool lenient = false, quiet = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("import", "Import a Substance .sbs graph as matgraph JSON; exit 0 only when it imports");
  cmd->add_option("sbs", o->in, "Substance .sbs file")->required();
  cmd->add_option("-o,--out", o->out, "Graph JSON file to write")->required();
  cmd->add_flag("--lenient", o->lenient, "Substitute documented fallbacks for unsupported nodes and report each");
  cmd->add_flag("-q,--quiet", o->quiet, "Print only the summary line");
  cmd->callback([o] {
    SbsImportOptions so;
    so.lenient = o->lenient;
    SbsImport imp = import_sbs(o->in, so);
    if (!o->quiet) print_report(imp.report, std::cout);
    if (!imp.imported) {
      throw ImportError(fmt::format("{}: not imported (strict): {} missing node types [{}], {} missing parameters",
                                    o->in, imp.report.missing_node_types.size(),
                                    fmt::join(imp.report.missing_node_types, ", "), imp.report.missing_params.size()));
    }
    validate(imp.graph);
    imp.graph.save(o->out);
    std::cout << fmt::format("{} -> {}: {} nodes, {} edges, {} substitutions\n", o->in, o->out, imp.graph.nodes().size(),
                             imp.graph.edges().size(), imp.report.substitutions.size());
  });
}

void add_corpus_command(CLI::App& app) {
  struct Opts {
    std::string dir, out;
    int res = 256;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand(
      "corpus", "Import (strict, then lenient) and render every .sbs in DIR; write report.md, report.json, "
                "contact_sheet.png and renders/ into REPORT_DIR");
  cmd->add_option("dir", o->dir, "Folder of .sbs files")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--out", o->out, "Report folder (created if needed)")->required();
  cmd->add_option("--res", o->res, "Render resolution")->capture_default_str();
  cmd->callback([o] {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(o->dir))
      if (e.is_regular_file() && has_extension(e.path().string(), ".sbs")) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw IoError(fmt::format("no .sbs files in '{}'", o->dir));
    fs::create_directories(fs::path(o->out) / "renders");

    struct Row {
      std::string name, status, error;
      std::size_t nodes = 0, substitutions = 0;
      bool parsed = false, strict = false, rendered = false;
      std::vector<std::string> missing;
      double seconds = 0;
    };
    std::vector<Row> rows;
    std::vector<at::Tensor> renders;
    std::vector<std::string> labels, shows;
    std::map<std::string, int> missing_count;
    auto t_all = std::chrono::steady_clock::now();
    for (const auto& f : files) {
      Row row;
      row.name = f.stem().string();
      auto t0 = std::chrono::steady_clock::now();
      try {
        SbsImport strict = import_sbs(f.string());
        row.parsed = true;
        row.strict = strict.imported;
        row.missing = strict.report.missing_node_types;
        for (const auto& p : strict.report.missing_params) row.missing.push_back("param " + p);
        for (const auto& m : strict.report.missing_node_types) ++missing_count[m];
        SbsImport use = strict;
        if (!strict.imported) {
          SbsImportOptions lo;
          lo.lenient = true;
          use = import_sbs(f.string(), lo);
        }
        row.nodes = use.graph.nodes().size();
        row.substitutions = use.report.substitutions.size();
        EvalOptions eo;
        eo.resolution = o->res;
        at::Tensor img = render(evaluate(use.graph, eo));
        if (!at::isfinite(img).all().item<bool>()) throw EvalError("render has NaN or infinite values");
        write_image((fs::path(o->out) / "renders" / (row.name + ".png")).string(), img);
        renders.push_back(img);
        labels.push_back(fmt::format("{}{}", row.name, row.strict ? "" : " (lenient)"));
        shows.push_back(f.string());
        row.rendered = true;
        row.status = row.strict ? "strict" : "lenient";
      } catch (const std::exception& e) {
        row.status = "failed";
        row.error = e.what();
        auto nl = row.error.find('\n');
        if (nl != std::string::npos) row.error = row.error.substr(0, nl);
      }
      row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cout << fmt::format("{:<45} {:<8} {:>4} nodes {:>3} missing  {:.1f} s\n", row.name, row.status, row.nodes,
                               row.missing.size(), row.seconds);
      rows.push_back(std::move(row));
    }
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_all).count();
    const auto count = [&](auto pred) { return std::count_if(rows.begin(), rows.end(), pred); };
    const long parsed = count([](const Row& r) { return r.parsed; });
    const long strict = count([](const Row& r) { return r.strict; });
    const long rendered = count([](const Row& r) { return r.rendered; });

    std::ofstream md(fs::path(o->out) / "report.md");
    md << "# Corpus report\n\n";
    md << fmt::format("`matgraph corpus {} -o {} --res {}` (matgraph {}): {} files, {} parse, {} import strictly, "
                      "{} render (strict or lenient), {:.0f} s in all.\n\n",
                      o->dir, o->out, o->res, version(), rows.size(), parsed, strict, rendered, total);
    md << "![contact sheet](contact_sheet.png)\n\n";
    md << "| graph | nodes | strict import | rendered | substitutions | missing node types / parameters |\n";
    md << "| --- | --- | --- | --- | --- | --- |\n";
    for (const auto& r : rows)
      md << fmt::format("| {} | {} | {} | {} | {} | {} |\n", r.name, r.nodes, r.strict ? "yes" : "no",
                        r.rendered ? r.status : "no: " + r.error, r.substitutions, fmt::join(r.missing, ", "));
    std::vector<std::pair<std::string, int>> top(missing_count.begin(), missing_count.end());
    std::sort(top.begin(), top.end(), [](const auto& a, const auto& b) { return a.second != b.second ? a.second > b.second : a.first < b.first; });
    md << "\n## Missing node types, by number of graphs that need them\n\n| node type | graphs |\n| --- | --- |\n";
    for (const auto& [t, n] : top) md << fmt::format("| {} | {} |\n", t, n);

    nlohmann::ordered_json js;
    js["files"] = rows.size();
    js["parsed"] = parsed;
    js["strict"] = strict;
    js["rendered"] = rendered;
    for (const auto& r : rows)
      js["graphs"].push_back({{"name", r.name}, {"status", r.status}, {"nodes", r.nodes}, {"strict", r.strict},
                              {"missing", r.missing}, {"substitutions", r.substitutions}, {"error", r.error}});
    if (!renders.empty())
      js["contact_sheet"] = {{"file", "contact_sheet.png"},
                             {"resolution", o->res},
                             {"tiles", write_contact_sheet((fs::path(o->out) / "contact_sheet.png").string(), renders, 8, 6, labels, shows)}};
    std::ofstream(fs::path(o->out) / "report.json") << js.dump(2) << "\n";
    std::cout << fmt::format("{} files: {} parse, {} strict imports, {} rendered -> {}/report.md\n", rows.size(), parsed,
                             strict, rendered, o->out);
  });
}

}  // namespace matgraph::cli
