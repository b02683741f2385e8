#pragma once
#include <CLI/CLI.hpp>

namespace seatpan::cli {
// Each subcommand registers itself and its callback on the top-level app.
void register_modes(CLI::App& app);
void register_stht(CLI::App& app);
void register_pressure(CLI::App& app);
void register_comfort(CLI::App& app);
void register_sweep(CLI::App& app);
void register_optimize(CLI::App& app);
void register_export(CLI::App& app);
void register_report(CLI::App& app);
}  // namespace seatpan::cli
