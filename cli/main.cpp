// The `ltlc` command: one binary, one subcommand per pipeline stage.
#include <iostream>
#include <string_view>

#include "cli/common.h"
#include "cli/heap_prefault.h"
#include "cli/interrupt.h"
#include "cli/version.h"

namespace {

// `ltlc translate -f FORMULA` and `ltlc translate --formula FORMULA`, one formula
// and nothing else (a formula that starts with '-' is left to CLI11): the
// command-line shape of every one-formula translation, which runs without
// building the command line's parser.  Start-up time: CLI11's `translate`
// options and the main app (26 options, their strings and validators) were
// 0.35 M of the 0.79 M instructions of `ltlc translate -f p` and much of the
// code and heap it touched (docs/benchmarks.md, "Start-up").  The options are
// the defaults CLI11 would leave, so the output is the same bytes (ctest
// `TranslateFastPath.*` compares both ways of asking).
bool is_single_formula_translation(int argc, char** argv) {
  if (argc != 4) return false;
  const std::string_view flag(argv[2]);
  return std::string_view(argv[1]) == "translate" && (flag == "-f" || flag == "--formula") &&
         argv[3][0] != '\0' && argv[3][0] != '-';
}

// What main says of an exception that ends a command (inside a catch block): out of
// memory is a plain error, anything else a bug to report.
int report_exception() {
  try {
    throw;
  } catch (const std::bad_alloc&) {
    std::cerr << "ltlc: error: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "ltlc: internal error: " << e.what() << "\n";
  }
  return ltlc::cli::kExitError;
}

}  // namespace

int main(int argc, char** argv) {
  ltlc::cli::set_command_line(argc, argv);
  if (is_single_formula_translation(argc, argv)) {
    ltlc::cli::install_interrupt_handlers(false);
    ltlc::cli::prefault_heap_top();
    try {
      return ltlc::cli::run_translate_formula(argv[3]);
    } catch (...) {
      return report_exception();
    }
  }
  CLI::App app{"ltlc: compile multi-robot LTL motion tasks into controllers", "ltlc"};
  app.set_version_flag("--version", std::string("ltlc ") + LTLC_VERSION_STRING);
  app.require_subcommand(1);
  app.footer("Exit status: 0 success, 1 a negative answer, 2 an error (bad input or usage).\n"
             "Run `ltlc SUBCOMMAND --help` for each subcommand.");
  // --timeout and --json are known before any work starts: the handlers
  // render their message in the requested format.
  bool json = false;
  for (int i = 1; i < argc; ++i) json = json || std::string_view(argv[i]) == "--json";
  ltlc::cli::install_interrupt_handlers(json);
  app.add_option_function<double>(
         "--timeout", [](double s) { ltlc::cli::start_timeout(s); },
         "Stop with error `timeout` (exit 2) after SECONDS of wall-clock time; accepted "
         "before or after the subcommand")
      ->type_name("SECONDS")
      ->check(CLI::PositiveNumber);
  app.fallthrough();
  int exit_code = 0;
  // Start-up time: building the options of all subcommands costs as much as
  // translating a small formula, so only the subcommand named on the command
  // line is built; all of them when none is named or help is asked for (the
  // help lists every subcommand).
  const ltlc::cli::Command* named = nullptr;
  bool help = false;
  for (int i = 1; i < argc; ++i) {
    std::string_view arg(argv[i]);
    help = help || arg == "-h" || arg == "--help" || arg == "--help-all";
    for (const ltlc::cli::Command& c : ltlc::cli::commands())
      if (!named && arg == c.name) named = &c;
  }
  for (const ltlc::cli::Command& c : ltlc::cli::commands())
    if (help || !named || named == &c) c.add(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : ltlc::cli::kExitError;
  } catch (...) {
    return report_exception();
  }
  return exit_code;
}
