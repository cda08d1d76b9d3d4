// The `ltlc` command: one binary, one subcommand per pipeline stage.
#include <iostream>

#include "cli/common.h"
#include "cli/version.h"

int main(int argc, char** argv) {
  CLI::App app{"ltlc: compile multi-robot LTL motion tasks into controllers", "ltlc"};
  app.set_version_flag("--version", std::string("ltlc ") + LTLC_VERSION_STRING);
  app.require_subcommand(1);
  app.footer("Exit status: 0 success, 1 a negative answer, 2 an error (bad input or usage).\n"
             "Run `ltlc SUBCOMMAND --help` for each subcommand.");
  int exit_code = 0;
  for (const ltlc::cli::Command& c : ltlc::cli::commands()) c.add(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : ltlc::cli::kExitError;
  } catch (const std::bad_alloc&) {
    std::cerr << "ltlc: error: out of memory\n";
    return ltlc::cli::kExitError;
  } catch (const std::exception& e) {
    std::cerr << "ltlc: internal error: " << e.what() << "\n";
    return ltlc::cli::kExitError;
  }
  return exit_code;
}
