// `ltlc compile`: spec → automaton → largest non-blocking sub-automaton → Δ,
// written as automaton.hoa, nonblocking.hoa, automaton.dot, delta.json and
// delta.md (docs/synthesis.md).
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "automata/dot.h"
#include "automata/hoa.h"
#include "cli/common.h"
#include "cli/formation_checks.h"
#include "cli/interrupt.h"
#include "cli/load_spec.h"
#include "frontend/spec.h"
#include "synthesis/codegen_pipeline.h"
#include "synthesis/delta_io.h"
#include "synthesis/delta_table.h"
#include "synthesis/nonblocking.h"

namespace ltlc::cli {

namespace {

struct CompileOptions {
  std::string spec;
  std::string out_dir;
  std::string mode = "game";
  std::string policy = "auto";
  bool json = false;
};

// Paper Sec. III: the initial observation vector O_0 is the observers
// evaluated at the start configuration (all controller timers at 0).
synthesis::ObservationBits initial_observations(const spec::Spec& sp,
                                                const synthesis::Signature& sig) {
  std::vector<double> x = sp.start_state();
  std::vector<double> timers(sp.controllers.size(), 0.0);
  synthesis::ObservationBits o = 0;
  for (std::size_t i = 0; i < sig.observation_names.size(); ++i)
    if (const spec::Observer* ob = sp.find_observer(sig.observation_names[i]))
      if (spec::evaluate(ob->expr, x, timers)) o |= synthesis::ObservationBits{1} << i;
  return o;
}

// Writes every file to a temporary in `dir` first, then renames them all, so
// that a failure leaves no partial set of artifacts.
std::string write_set(const std::filesystem::path& dir,
                      const std::vector<std::pair<std::string, std::string>>& files) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create " + dir.string() + ": " + ec.message();
  std::vector<std::filesystem::path> temps;
  std::vector<std::unique_ptr<TempFileGuard>> guards;  // removed if interrupted
  auto cleanup = [&] {
    for (const auto& t : temps) std::filesystem::remove(t, ec);
  };
  for (const auto& [name, content] : files) {
    std::filesystem::path tmp = dir / (".ltlc-compile." + name + ".tmp");
    guards.push_back(std::make_unique<TempFileGuard>(tmp.string()));
    std::string err = write_file_atomic(tmp, content);
    if (!err.empty()) {
      cleanup();
      return err;
    }
    temps.push_back(tmp);
  }
  // No signal between the renames: the set is published all-or-none.
  SignalBlock block;
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::filesystem::rename(temps[i], dir / files[i].first, ec);
    if (ec) {
      cleanup();
      return "cannot write " + (dir / files[i].first).string() + ": " + ec.message();
    }
  }
  return {};
}

int run_checked(const CompileOptions& o, Diagnostics& diags);

// Limits of the explicit Δ table (InvalidArgument) or of the BDD package
// (BddError) are reported as errors, not crashes.
int run(const CompileOptions& o) {
  Diagnostics diags;
  try {
    return run_checked(o, diags);
  } catch (const InvalidArgument& e) {
    diags.error("synthesis-limit", {}, e.what());
  } catch (const automata::BddError& e) {
    diags.error("bdd-error", {}, e.what());
  }
  print_diagnostics(diags, o.json);
  return kExitError;
}

int run_checked(const CompileOptions& o, Diagnostics& diags) {
  std::optional<spec::Spec> sp = load_spec(o.spec, diags);
  if (!sp) {
    print_diagnostics(diags, o.json);
    return kExitError;
  }
  // DESIGN.md item 9: each linear controller's zero set, before anything is written.
  check_formations(*sp, diags);
  if (diags.has_errors()) {
    print_diagnostics(diags, o.json);
    return kExitError;
  }

  // The same chain as simulate, codegen and check (synthesis::compile_task),
  // so delta.json is exactly the table they use.
  synthesis::PipelineOptions popt;
  popt.mode = o.mode == "game" ? synthesis::Mode::Game : synthesis::Mode::Paper;
  if (o.policy == "sticky") popt.policy = synthesis::Policy::Sticky;
  else if (o.policy == "fewest-first") popt.policy = synthesis::Policy::FewestFirst;
  synthesis::PipelineResult pr = synthesis::compile_task(*sp, popt, diags);
  if (pr.status == synthesis::PipelineStatus::Error || !pr.task) {
    print_diagnostics(diags, o.json);
    return kExitError;
  }
  automata::Automaton& aut = pr.task->input;
  synthesis::NonBlocking& nb = pr.task->nb;
  synthesis::DeltaTable& table = pr.task->table;
  synthesis::ObservationBits o0 = initial_observations(*sp, nb.signature);
  if (pr.status == synthesis::PipelineStatus::Ok) table.initial = synthesis::choose_initial(nb, table, o0);
  bool realizable = nb.status == synthesis::Realizability::Realizable && table.initial;
  // Δ's warnings only mean something for a table that will be used.
  Diagnostics warnings;
  if (realizable) warnings = synthesis::delta_warnings(aut, nb, table, table.initial);

  std::vector<std::pair<std::string, std::string>> files = {
      {"automaton.hoa", automata::to_hoa(aut)},
      {"nonblocking.hoa", automata::to_hoa(nb.automaton)},
      {"automaton.dot", automata::to_dot(aut)},
      {"delta.json", synthesis::delta_to_json(nb, table, warnings, &aut, pr.task->state_formulas)},
      {"delta.md", synthesis::delta_to_markdown(nb, table, pr.task->state_formulas)},
  };
  if (std::string err = write_set(o.out_dir, files); !err.empty()) {
    diags.error("io-error", {}, err);
    print_diagnostics(diags, o.json);
    return kExitError;
  }
  diags.append(warnings);

  const synthesis::Signature& sig = nb.signature;
  if (o.json) {
    nlohmann::ordered_json j;
    j["spec"] = sp->name;
    j["status"] = realizable ? "realizable" : "must-refine";
    j["mode"] = synthesis::to_string(nb.mode);
    j["policy"] = synthesis::to_string(table.policy);
    j["automaton"] = {{"states", aut.num_states()},
                      {"edges", aut.num_edges()},
                      {"acceptance_sets", aut.num_acc_sets()},
                      {"deterministic", aut.is_deterministic()}};
    j["kept_states"] = nb.automaton.num_states();
    j["initial_observations"] = synthesis::observation_to_string(sig, o0);
    if (table.initial) j["initial"] = table.state_names[*table.initial];
    else j["initial"] = nullptr;
    j["files"] = nlohmann::ordered_json::array();
    for (const auto& f : files) j["files"].push_back(f.first);
    std::cout << j.dump(2, ' ', false, nlohmann::detail::error_handler_t::replace) << "\n";
  } else {
    std::cout << "spec " << sp->name << ": automaton " << aut.num_states() << " states, "
              << aut.num_edges() << " edges, " << aut.num_acc_sets() << " acceptance sets"
              << (aut.is_deterministic() ? ", deterministic" : "") << "\n";
    std::cout << synthesis::to_string(nb.mode) << " mode: " << nb.automaton.num_states() << " of "
              << aut.num_states() << " states kept\n";
    if (realizable) {
      auto r = synthesis::step(table, *table.initial, o0, 0);
      std::cout << "initial state " << table.state_names[*table.initial] << " under "
                << synthesis::observation_to_string(sig, o0) << ": Δ = "
                << synthesis::controllers_to_string(sig, r.controllers) << " over ("
                << [&] {
                     std::string s;
                     for (std::size_t i = 0; i < sig.controller_names.size(); ++i)
                       s += (i ? ", " : "") + sig.controller_names[i];
                     return s;
                   }()
                << ")\n";
    } else if (nb.status == synthesis::Realizability::Realizable) {
      std::cout << "the specification must be refined: no initial state can activate a label "
                   "under the initial observations "
                << synthesis::observation_to_string(sig, o0) << "\n";
    } else {
      std::cout << synthesis::explain(aut, nb);
    }
    std::cout << "wrote";
    for (const auto& f : files) std::cout << " " << f.first;
    std::cout << " to " << o.out_dir << "\n";
  }
  print_diagnostics(diags, o.json);
  return realizable ? kExitOk : kExitNegative;
}

}  // namespace

void add_compile_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<CompileOptions>();
  CLI::App* sub = app.add_subcommand(
      "compile", "Compile a spec: automaton, largest non-blocking sub-automaton and Δ table");
  sub->add_option("spec", opt->spec, "The spec (.ltlc, or its JSON form; '-' for stdin)")->required();
  sub->add_option("-o,--output", opt->out_dir, "Output directory")->required();
  sub->add_option("--mode", opt->mode,
                  "game (default): solve the GR(1) game, so that every run the environment can "
                  "force is accepting; paper: the paper's non-blocking pruning")
      ->check(CLI::IsMember({"paper", "game"}))
      ->default_str("game");
  sub->add_option("--policy", opt->policy,
                  "Δ choice policy: fewest-first, sticky (keep the current vector while it "
                  "enables an allowed edge), or auto (default: sticky in game mode on tasks with "
                  "acceptance, else fewest-first)")
      ->check(CLI::IsMember({"auto", "fewest-first", "sticky"}))
      ->default_str("auto");
  sub->add_flag("--json", opt->json, "Print the summary as JSON (diagnostics as JSON on stderr)");
  sub->footer(
      "Writes automaton.hoa, nonblocking.hoa, automaton.dot, delta.json (schema ltlc-delta/1)\n"
      "and delta.md into the output directory, all or none.\n"
      "Exit status: 0 realizable, 1 the specification must be refined, 2 bad input or usage.");
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace ltlc::cli
