// `seatpan`: the whole pipeline in-process, no DDS needed. Exit codes: 0 success, 1 solver failure,
// 2 invalid input (the message on stderr names the offending option or field).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "closest_name.hpp"
#include "commands.hpp"
#include "seatpan/app/job.hpp"
#include "seatpan/fe/process_policy.hpp"

int main(int argc, char** argv) {
  seatpan::fe::apply_process_policy();  // heap policy, SuiteSparse allocator: before any FE work
  CLI::App app{"seatpan: seat-pan angle optimisation with a finite element model of the seated spine"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "seatpan " SEATPAN_VERSION);
  seatpan::cli::register_modes(app);
  seatpan::cli::register_stht(app);
  seatpan::cli::register_pressure(app);
  seatpan::cli::register_comfort(app);
  seatpan::cli::register_sweep(app);
  seatpan::cli::register_optimize(app);
  seatpan::cli::register_export(app);
  seatpan::cli::register_report(app);
  // The first word that is not an option names the subcommand; CLI11 would only say it "was not expected".
  std::vector<std::string> names;
  for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  if (argc > 1 && argv[1][0] != '-' && std::find(names.begin(), names.end(), argv[1]) == names.end()) {
    const auto near = seatpan::cli::closest_name(argv[1], names);
    std::fprintf(stderr, "seatpan: unknown command '%s'%s; run 'seatpan --help' for the list\n", argv[1],
                 near ? (" (did you mean '" + *near + "'?)").c_str() : "");
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const seatpan::app::JobCancelled& e) {
    std::fprintf(stderr, "seatpan: cancelled: %s\n", e.what());
    return 1;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "seatpan: invalid input: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatpan: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
