// matgraph: command-line front end of the library. Errors print one line and exit non-zero.
#include <fmt/format.h>

#include <iostream>

#include "cli/commands.hpp"
#include "matgraph/core.hpp"

int main(int argc, char** argv) {
  CLI::App app{"matgraph: procedural material node graphs (import, validate, evaluate, render, optimize, datasets)"};
  app.set_version_flag("--version", std::string("matgraph ") + matgraph::version());
  app.require_subcommand(1);
  int threads = 0;
  app.add_option("--threads", threads, "Intra-op threads (default: all cores, or MATGRAPH_NUM_THREADS)")
      ->check(CLI::Range(0, 256));
  matgraph::cli::add_nodes_command(app);
  matgraph::cli::add_validate_command(app);
  matgraph::cli::add_render_command(app);
  matgraph::cli::add_import_command(app);
  matgraph::cli::add_corpus_command(app);
  matgraph::cli::add_optimize_command(app);
  matgraph::cli::add_dataset_command(app);
  matgraph::cli::add_train_command(app);
  matgraph::cli::add_encoder_command(app);
  matgraph::cli::add_retrieve_command(app);
  matgraph::cli::add_generate_command(app);
  app.parse_complete_callback([&] { matgraph::set_num_threads(threads); });
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "matgraph: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const matgraph::Error& e) {
    // Multi-line messages (every validation issue) keep their detail, on one line.
    std::string msg = e.what();
    for (auto& ch : msg)
      if (ch == '\n') ch = ';';
    std::cerr << "matgraph: error: " << msg << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "matgraph: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
