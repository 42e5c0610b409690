#include "app/commands.h"

#include <cstdio>
#include <exception>
#include <memory>
#include <vector>

#if TCVOL_HAVE_MPI
#include "parallel/ranks.h"
#endif

namespace tcvol {

int runMain(int argc, char** argv) {
  CLI::App app{"tcvol: a time-critical volume viewer (boundary-cell ray casting, parallel projection)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every subcommand");
  std::vector<Command> commands;
  for (auto add : {addRenderCommand, addInfoCommand, addCompareCommand, addBenchCommand, addViewCommand,
                   addBudgetBenchCommand, addConvertCommand, addMovieCommand})
    commands.push_back(add(app));
  // Under mpirun every rank runs this with the same arguments; only rank 0 speaks, and
  // `tcvol render` runs on all of them (app/render_ranks.h). Every rank fails a bad flag alike.
  bool speaks = true;
#if TCVOL_HAVE_MPI
  std::unique_ptr<Ranks> ranks;
  if (Ranks::launched()) {
    ranks = std::make_unique<Ranks>();
    speaks = ranks->rank() == 0;
  }
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return speaks ? app.exit(e) : 0;  // --help
    if (speaks) std::fprintf(stderr, "tcvol: error: %s (see --help)\n", e.what());
    return 2;
  }
  try {
    for (auto& c : commands) {
      if (!*c.sub) continue;
#if TCVOL_HAVE_MPI
      if (ranks && ranks->size() > 1 && c.sub->get_name() != "render")
        throw Error("only 'tcvol render' runs on several processes, not '" + c.sub->get_name() + "'");
#endif
      return c.run();
    }
  } catch (const std::bad_alloc&) {
    if (speaks) std::fprintf(stderr, "tcvol: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    if (speaks) std::fprintf(stderr, "tcvol: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace tcvol
