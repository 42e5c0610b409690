#include "app/commands.h"

#include <cstdio>
#include <exception>
#include <vector>

namespace tcvol {

int runMain(int argc, char** argv) {
  CLI::App app{"tcvol: a time-critical volume viewer (boundary-cell ray casting, parallel projection)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every subcommand");
  std::vector<Command> commands;
  for (auto add : {addRenderCommand, addInfoCommand, addCompareCommand, addBenchCommand, addViewCommand,
                   addBudgetBenchCommand, addConvertCommand, addMovieCommand})
    commands.push_back(add(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::fprintf(stderr, "tcvol: error: %s (see --help)\n", e.what());
    return 2;
  }
  try {
    for (auto& c : commands)
      if (*c.sub) return c.run();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "tcvol: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tcvol: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace tcvol
