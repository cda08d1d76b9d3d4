#pragma once
/// \file
/// Shared plumbing of the `ltlc` subcommands: input reading, atomic output,
/// diagnostic rendering and exit codes.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostic.h"
#include "pipeline/source.h"

namespace ltlc::cli {

/// Exit codes of every subcommand (docs/cli.md).
inline constexpr int kExitOk = 0;        ///< yes / pass / realizable
inline constexpr int kExitNegative = 1;  ///< a negative answer (unrealizable, violated, rejected)
inline constexpr int kExitError = 2;     ///< bad input or usage

/// Reads a file, or standard input for "-" (pipeline/source.h).
using pipeline::read_source;

/// Formulas of -f arguments and -F files (pipeline/source.h).
using pipeline::collect_formula_sources;
using pipeline::FormulaSource;

/// Writes `content` to `path` atomically: a temporary file in the same
/// directory, then rename (not synced to disk: cli/common.cpp says why).
/// Returns an error message or empty.
std::string write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// Creates `dir` and writes every file into it atomically, each on its own
/// (a stop between two leaves each file old or new).  Returns an error or empty.
std::string write_files(const std::filesystem::path& dir,
                        const std::vector<std::pair<std::string, std::string>>& files);

/// The same, but the set is published all or none: every file is written to a
/// temporary first, then all are renamed with signals blocked.
std::string write_file_set(const std::filesystem::path& dir,
                           const std::vector<std::pair<std::string, std::string>>& files);

/// Renders diagnostics to stderr: JSON if `json`, else text (coloured on a tty).
void print_diagnostics(const Diagnostics& diags, bool json);

/// The process's command line, kept by main for exec_shared_executable.
void set_command_line(int argc, char** argv);

/// False in the statically linked `ltlc` (no program interpreter): it cannot load
/// shared libraries that use thread-local storage, as NLopt and Open MPI do.
bool can_load_shared_libraries();

/// Replaces the process with `ltlc-shared`, the same program linked with the shared
/// C library (cli/CMakeLists.txt), given the same command line.  Returns only when
/// that fails, with the error message.
std::string exec_shared_executable();

/// `ltlc translate -f formula` with every other option at its default, without
/// CLI11 (cli/main.cpp says when main takes this path).  Returns the exit status.
int run_translate_formula(const char* formula);

/// Each subcommand registers itself on the app; `exit_code` receives its result.
struct Command {
  const char* name;
  void (*add)(CLI::App& app, int& exit_code);
};

/// All subcommands, in pipeline order (cli/commands.cpp).
const std::vector<Command>& commands();

void add_parse_command(CLI::App& app, int& exit_code);
void add_simulate_command(CLI::App& app, int& exit_code);
void add_run_command(CLI::App& app, int& exit_code);
void add_spec_command(CLI::App& app, int& exit_code);
void add_translate_command(CLI::App& app, int& exit_code);
void add_automaton_command(CLI::App& app, int& exit_code);
void add_compile_command(CLI::App& app, int& exit_code);
void add_codegen_command(CLI::App& app, int& exit_code);
void add_check_command(CLI::App& app, int& exit_code);
void add_sweep_command(CLI::App& app, int& exit_code);

}  // namespace ltlc::cli
