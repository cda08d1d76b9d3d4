// The list of subcommands, in pipeline order.
#include "cli/common.h"

namespace ltlc::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> kCommands = {
      {"parse", add_parse_command},
      {"spec", add_spec_command},
      {"translate", add_translate_command},
      {"automaton", add_automaton_command},
      {"compile", add_compile_command},
      {"simulate", add_simulate_command},
      {"codegen", add_codegen_command},
      {"check", add_check_command},
      {"run", add_run_command},
      {"sweep", add_sweep_command},
  };
  return kCommands;
}

}  // namespace ltlc::cli
