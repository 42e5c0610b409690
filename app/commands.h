#pragma once
// The tcvol subcommands. Each file app/*_command.cpp registers one subcommand with its
// options and returns the function that runs it. Errors are thrown as tcvol::Error and
// turned into a one-line message and a non-zero exit status by runMain().
#include <functional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "view/options.h"
#include "renderer/frame_stats.h"
#include "renderer/settings.h"

namespace tcvol {

struct Command {
  CLI::App* sub = nullptr;
  std::function<int()> run;
};

int runMain(int argc, char** argv);

Command addRenderCommand(CLI::App& app);
Command addInfoCommand(CLI::App& app);
Command addCompareCommand(CLI::App& app);
Command addBenchCommand(CLI::App& app);
Command addViewCommand(CLI::App& app);
Command addBudgetBenchCommand(CLI::App& app);  // app/budget_bench_command.cpp
Command addConvertCommand(CLI::App& app);      // app/convert_command.cpp
Command addMovieCommand(CLI::App& app);        // app/movie_command.cpp

}  // namespace tcvol
