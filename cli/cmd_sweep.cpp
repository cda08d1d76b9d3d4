// `ltlc sweep`: a Monte Carlo campaign over one compiled task (docs/sweep.md): sampled
// starts, parameters and noise, all cores, runs.jsonl / summary.json / report.html /
// failures/sample_<i>.ltlc.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include "cli/common.h"
#include "cli/load_spec.h"
#include "cli/stage_output.h"
#include "cli/sweep_mpi.h"
#include "frontend/diagnostic_codes.h"
#include "pipeline/compile.h"
#include "pipeline/falsify.h"
#include "pipeline/sweep.h"
#include "pipeline/sweep_output.h"
#include "verify/report.h"

namespace ltlc::cli {

namespace {

namespace fs = std::filesystem;

struct SweepCliOptions {
  std::string spec;
  std::string out_dir;
  StageOptions stage;
  std::uint64_t samples = 0;
  std::uint64_t seed = 0;
  unsigned jobs = 0;
  std::string starts = "free";
  std::string start_box;
  double min_separation = 0;
  std::uint32_t start_tries = 1000;
  std::string headings = "free";
  std::string heading_range;
  std::vector<std::string> vary;
  std::optional<double> observation_noise, disturbance, jitter;
  std::string isolation = "processes";
  double sample_timeout = 0;
  bool mpi = false;
  std::string falsify;
  bool keep_specs = false;
  bool resume = false;
  bool json = false;
  bool quiet = false;
};

bool parse_box(const std::string& text, pipeline::StartSampling& s) {
  std::array<double, 4> v{};
  std::istringstream in(text);
  std::string item;
  std::size_t k = 0;
  while (std::getline(in, item, ',')) {
    if (k == 4) return false;
    char* end = nullptr;
    v[k] = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v[k])) return false;
    ++k;
  }
  if (k != 4) return false;
  s.x0 = v[0];
  s.x1 = v[1];
  s.y0 = v[2];
  s.y1 = v[3];
  return true;
}

// "LO,HI": two finite numbers (radians).
bool parse_heading_range(const std::string& text, pipeline::HeadingSampling& h) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) return false;
  const std::string a = text.substr(0, comma), b = text.substr(comma + 1);
  char* end = nullptr;
  h.lo = std::strtod(a.c_str(), &end);
  if (a.empty() || *end != '\0' || !std::isfinite(h.lo)) return false;
  h.hi = std::strtod(b.c_str(), &end);
  return !b.empty() && *end == '\0' && std::isfinite(h.hi);
}

// Progress on a terminal: samples done, rate, ETA.
struct Progress {
  bool enabled = false;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last{};
  std::uint64_t resumed = 0;
  void operator()(std::uint64_t done, std::uint64_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (done != total && now - last < std::chrono::milliseconds(200)) return;
    last = now;
    const double s = std::chrono::duration<double>(now - start).count();
    const double rate = s > 0 ? static_cast<double>(done - resumed) / s : 0;
    const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0;
    std::fprintf(stderr, "\r  sweep: %llu / %llu samples, %.1f runs/s, ETA %.0f s   ",
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total),
                 rate, eta);
    std::fflush(stderr);
  }
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool same_inputs(const pipeline::SampleInputs& a, const pipeline::SampleInputs& b) {
  return a.index == b.index && a.start == b.start && a.headings == b.headings &&
         a.parameters == b.parameters && a.noise_seed == b.noise_seed &&
         a.start_rejections == b.start_rejections;
}

int run(const SweepCliOptions& o) {
  Diagnostics diags;
  auto fail = [&](const DiagnosticCode& code, const std::string& msg) {
    diags.error(code, {}, msg);
    print_diagnostics(diags, o.json);
    return kExitError;
  };
  // Under mpirun every rank runs this command; without --mpi each would run the whole
  // campaign into the same directory, so the launch itself asks for MPI.
  const bool wants_mpi = o.mpi || launched_as_mpi_ranks();
  // NLopt and the MPI module are shared libraries, which the statically linked
  // `ltlc` cannot load: ltlc-shared runs this command instead, from the start.
  if (((wants_mpi && mpi_available()) || !o.falsify.empty()) && !can_load_shared_libraries())
    return fail(diag::io_error, exec_shared_executable());
  std::unique_ptr<MpiSession> mpi;
  if (wants_mpi) {
    if (!mpi_available()) {
      return fail(diag::sweep_mpi_unavailable,
                  std::string(o.mpi ? "--mpi was given"
                                    : "this process is one of several MPI "
                                      "ranks") +
                      ", but this ltlc was built without MPI: configure with -DLTLC_MPI=ON "
                      "(Debian: libopenmpi-dev), or run without mpirun");
    }
    try {
      mpi = std::make_unique<MpiSession>();
    } catch (const std::exception& e) {
      return fail(diag::sweep_mpi_error, e.what());
    }
  }
  const bool rank0 = !mpi || mpi->rank() == 0;
  // The campaign's overrides: --set, then the noise options.
  std::vector<std::string> sets = o.stage.sets;
  if (o.observation_noise)
    sets.push_back("observation_noise=" + format_number(*o.observation_noise));
  if (o.disturbance) sets.push_back("disturbance=" + format_number(*o.disturbance));
  if (o.jitter) sets.push_back("sampling_jitter=" + format_number(*o.jitter));
  std::optional<spec::Spec> sp = load_stage_spec(o.spec, sets, diags, o.json);
  if (!sp) return kExitError;

  pipeline::SweepOptions so;
  so.samples = o.samples;
  so.seed = o.seed;
  so.base_overrides = sets;
  so.lookahead = !o.stage.no_lookahead;
  so.starts.mode = o.starts == "spec"  ? pipeline::StartSampling::Mode::Spec
                   : o.starts == "box" ? pipeline::StartSampling::Mode::Box
                                       : pipeline::StartSampling::Mode::Free;
  if (!o.start_box.empty()) {
    so.starts.mode = pipeline::StartSampling::Mode::Box;
    if (!parse_box(o.start_box, so.starts)) {
      return fail(
          diag::sweep_start_box,
          "--start-box expects X0,X1,Y0,Y1 (four finite numbers), got '" + o.start_box + "'");
    }
  } else if (so.starts.mode == pipeline::StartSampling::Mode::Box) {
    return fail(diag::sweep_bad_option, "--starts box needs --start-box X0,X1,Y0,Y1");
  }
  so.headings.mode = o.headings == "spec"    ? pipeline::HeadingSampling::Mode::Spec
                     : o.headings == "range" ? pipeline::HeadingSampling::Mode::Range
                                             : pipeline::HeadingSampling::Mode::Free;
  if (!o.heading_range.empty()) {
    so.headings.mode = pipeline::HeadingSampling::Mode::Range;
    if (!parse_heading_range(o.heading_range, so.headings)) {
      return fail(diag::sweep_bad_option,
                  "--heading-range expects LO,HI (two finite numbers of radians), got '" +
                      o.heading_range + "'");
    }
  } else if (so.headings.mode == pipeline::HeadingSampling::Mode::Range) {
    return fail(diag::sweep_bad_option, "--headings range needs --heading-range LO,HI");
  }
  so.starts.min_separation = o.min_separation;
  so.starts.max_tries = o.start_tries;
  for (const std::string& v : o.vary) {
    std::string err;
    std::optional<pipeline::VariedParameter> p = pipeline::parse_varied_parameter(v, err);
    if (!p) {
      diags.error(diag::sweep_bad_option, {}, err);
      continue;
    }
    so.vary.push_back(*p);
  }
  if (!(o.sample_timeout >= 0) || !std::isfinite(o.sample_timeout)) {
    diags.error(diag::sweep_bad_option, {},
                "--sample-timeout must be a finite number of seconds >= 0, got " +
                    format_number(o.sample_timeout));
  } else if (o.sample_timeout > 0 && o.isolation == "threads") {
    diags.error(diag::sweep_bad_option, {},
                "--sample-timeout needs --isolation processes: a thread that runs too long "
                "cannot be stopped");
  }
  std::optional<pipeline::FalsifyMetric> metric;
  if (!o.falsify.empty()) {
    metric = pipeline::falsify_metric_from_string(o.falsify);
    if (!metric) {
      diags.error(diag::sweep_falsify_metric, {},
                  "--falsify: unknown metric '" + o.falsify +
                      "' (known: " + pipeline::falsify_metric_names() + ")");
    } else if (so.starts.mode == pipeline::StartSampling::Mode::Spec && so.vary.empty() &&
               (so.headings.mode == pipeline::HeadingSampling::Mode::Spec ||
                !sp->has_unicycles())) {
      diags.error(diag::sweep_falsify_metric, {},
                  "--falsify needs a space to search: sampled starts (--starts free or box), "
                  "sampled headings (robots with 'dynamics unicycle') or --vary");
    } else if (*metric == pipeline::FalsifyMetric::MinObstacleClearance && sp->obstacles.empty()) {
      diags.error(diag::sweep_falsify_metric, {},
                  "--falsify min_obstacle_clearance: the spec has no obstacles");
    } else if (o.mpi) {
      diags.error(diag::sweep_bad_option, {},
                  "--falsify runs its search in one process: drop --mpi");
    }
  }
  // Option errors are reported together with those prepare_sweep finds below.
  const bool bad_vary = diags.has_errors();

  const pipeline::Compiled compiled = pipeline::compile(*sp, compile_options(o.stage), diags);
  if (compiled.status == synthesis::PipelineStatus::Unrealizable) {
    print_diagnostics(diags, o.json);
    std::cout << "the specification must be refined:\n" << compiled.explanation;
    return kExitNegative;
  }
  if (!compiled.task) {
    print_diagnostics(diags, o.json);
    return kExitError;
  }
  std::optional<pipeline::Sweep> sweep = pipeline::prepare_sweep(*sp, *compiled.task, so, diags);
  if (!sweep || bad_vary) {
    print_diagnostics(diags, o.json);
    return kExitError;
  }

  std::error_code ec;
  if (rank0) fs::create_directories(o.out_dir, ec);
  if (ec) return fail(diag::io_error, "cannot create '" + o.out_dir + "': " + ec.message());
  const fs::path dir(o.out_dir);
  pipeline::SweepRunOptions ro;
  ro.jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  ro.isolation = o.isolation == "threads" ? pipeline::SweepIsolation::Threads
                                          : pipeline::SweepIsolation::Processes;
  ro.sample_timeout = o.sample_timeout;
  if (rank0 && o.resume && fs::exists(dir / "runs.jsonl")) {
    std::istringstream in(read_text(dir / "runs.jsonl"));
    std::string line;
    std::size_t lineno = 0;
    std::set<std::uint64_t> seen;
    while (std::getline(in, line)) {
      ++lineno;
      if (line.empty()) continue;
      std::string err;
      std::optional<pipeline::SampleResult> r = pipeline::parse_sample_json_line(line, err);
      const std::string where = (dir / "runs.jsonl").string() + ":" + std::to_string(lineno);
      if (!r) return fail(diag::sweep_resume_mismatch, where + ": not a sweep record: " + err);
      if (r->inputs.index >= sweep->inputs.size() ||
          !same_inputs(r->inputs, sweep->inputs[r->inputs.index]) ||
          !seen.insert(r->inputs.index).second) {
        return fail(diag::sweep_resume_mismatch,
                    where + ": sample " + std::to_string(r->inputs.index) +
                        " is not a sample of this campaign (other spec, seed, --samples or "
                        "sampling options); remove the directory or drop --resume");
      }
      ro.done.push_back(std::move(*r));
    }
  }
  Progress progress;
  progress.enabled = !o.quiet && ::isatty(STDERR_FILENO);
  progress.resumed = ro.done.size();
  if (progress.enabled)
    ro.progress = [&progress](std::uint64_t d, std::uint64_t t) { progress(d, t); };
  std::string checkpoint_error;
  ro.checkpoint = [&](const std::vector<const pipeline::SampleResult*>& sofar) {
    std::string s;
    for (const pipeline::SampleResult* r : sofar) s += pipeline::sample_json_line(*sp, *r) + "\n";
    if (std::string err = write_file_atomic(dir / "runs.jsonl", s); !err.empty()) {
      checkpoint_error = err;
    }
  };
  std::vector<pipeline::SampleResult> results;
  if (mpi) {
    if (!mpi->all_ready(true)) return kExitError;  // another rank reported the error
    try {
      results = run_sweep_mpi(*sweep, ro, *mpi);
    } catch (const std::exception& e) {
      return fail(diag::sweep_mpi_error, e.what());
    }
    if (!rank0) return kExitOk;
  } else {
    results = pipeline::run_sweep(*sweep, ro);
  }
  if (progress.enabled) std::fprintf(stderr, "\r%70s\r", "");
  if (!checkpoint_error.empty()) return fail(diag::io_error, checkpoint_error);

  // Falsification: the search with the same number of simulations as the random
  // samples above, whose worst case it is compared with.
  std::optional<pipeline::FalsifyResult> falsified;
  pipeline::FalsifyOptions fo;
  std::string worst_name, worst_text;
  if (metric) {
    fo.metric = *metric;
    fo.budget = o.samples;
    fo.seed = o.seed;
    falsified = pipeline::falsify(*sweep, fo);
    if (!falsified->evaluations.empty()) {
      worst_text = pipeline::falsify_spec_file(*sweep, fo, *falsified, worst_name);
    }
  }

  // The outputs: every file on its own atomically (runs.jsonl first: resume reads it).
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("runs.jsonl", pipeline::runs_jsonl(*sp, results));
  files.emplace_back("summary.json", pipeline::sweep_summary_json(*sweep, results));
  const auto plots = pipeline::sweep_plots(*sweep, results);
  for (const auto& [name, svg] : plots) files.emplace_back(name, svg);
  std::string report = pipeline::sweep_report_html(*sweep, results, plots);
  if (falsified) {
    files.emplace_back("falsify.json",
                       pipeline::falsify_json(*sweep, fo, *falsified, results, worst_name));
    std::string evals;
    for (const pipeline::SampleResult& r : falsified->evaluations) {
      evals += pipeline::sample_json_line(*sp, r) + "\n";
    }
    files.emplace_back("falsify_evaluations.jsonl", evals);
    if (!worst_name.empty()) files.emplace_back(worst_name, worst_text);
    const std::size_t body = report.rfind("</body>");
    std::string text = pipeline::falsify_text(*sweep, fo, *falsified, results, worst_name);
    report.insert(body, "<h2>Falsification</h2>\n<pre>" + verify::xml_escape(text) + "</pre>\n");
  }
  files.emplace_back("report.html", report);
  if (std::string err = write_files(dir, files); !err.empty()) return fail(diag::io_error, err);
  std::vector<std::pair<std::string, std::string>> failures, samples;
  std::set<std::string> failure_names;
  for (const pipeline::SampleResult& r : results) {
    if (!pipeline::is_failure(r) && !o.keep_specs) continue;
    std::string name;
    std::string text = pipeline::sample_spec_file(*sweep, r.inputs, name);
    if (pipeline::is_failure(r)) {
      failures.emplace_back(name, text);
      failure_names.insert(name);
    }
    if (o.keep_specs) samples.emplace_back(name, std::move(text));
  }
  // Failures of an earlier campaign in this directory would read as this one's.
  if (fs::is_directory(dir / "failures")) {
    for (const auto& e : fs::directory_iterator(dir / "failures")) {
      const std::string n = e.path().filename().string();
      if (n.rfind("sample_", 0) == 0 && !failure_names.count(n)) fs::remove(e.path(), ec);
    }
  }
  if (!failures.empty()) {
    if (std::string err = write_files(dir / "failures", failures); !err.empty()) {
      return fail(diag::io_error, err);
    }
  }
  if (!samples.empty()) {
    if (std::string err = write_files(dir / "samples", samples); !err.empty()) {
      return fail(diag::io_error, err);
    }
  }
  print_diagnostics(diags, o.json);
  if (o.json) {
    std::cout << files[1].second;
  } else {
    std::cout << pipeline::sweep_summary_text(*sweep, results);
    if (falsified) {
      std::cout << pipeline::falsify_text(*sweep, fo, *falsified, results, worst_name);
    }
    std::cout << "wrote runs.jsonl, summary.json, report.html";
    if (falsified) std::cout << ", falsify.json, " << worst_name;
    if (!failures.empty()) std::cout << ", " << failures.size() << " files in failures/";
    std::cout << " to " << o.out_dir << "\n";
  }
  return failures.empty() ? kExitOk : kExitNegative;
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<SweepCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "sweep",
      "Monte Carlo campaign: simulate one compiled spec from many sampled starts, parameters "
      "and noise on all cores (docs/sweep.md)");
  sub->add_option("spec", opt->spec, "The task spec (.ltlc, or its JSON form)")->required();
  sub->add_option("-o,--output", opt->out_dir, "Output directory (created if needed)")->required();
  sub->add_option("--samples", opt->samples, "Number of samples N")->required();
  sub->add_option("--seed", opt->seed, "Seed S: sample i depends only on (S, i)")->default_str("0");
  sub->add_option("-j,--jobs", opt->jobs, "Threads (default: all cores)");
  sub->add_option("--starts", opt->starts,
                  "free: uniform in the free workspace; box: uniform in --start-box; spec: the "
                  "spec's starts")
      ->check(CLI::IsMember({"free", "box", "spec"}))
      ->default_str("free");
  sub->add_option("--start-box", opt->start_box, "Start box X0,X1,Y0,Y1 (implies --starts box)")
      ->type_name("X0,X1,Y0,Y1");
  sub->add_option("--headings", opt->headings,
                  "Start headings of unicycle robots: free: uniform on [-pi, pi); range: "
                  "uniform in --heading-range; spec: the spec's headings")
      ->check(CLI::IsMember({"free", "range", "spec"}))
      ->default_str("free");
  sub->add_option("--heading-range", opt->heading_range,
                  "Heading range LO,HI in radians, at most 2 pi wide (implies --headings range)")
      ->type_name("LO,HI");
  sub->add_option("--min-separation", opt->min_separation,
                  "Sampled start centres at least this far apart (and never touching)")
      ->default_str("0");
  sub->add_option("--start-tries", opt->start_tries,
                  "Draws per robot before the campaign is rejected")
      ->default_str("1000");
  sub->add_option("--vary", opt->vary,
                  "Sample a parameter per run: NAME=LO..HI (uniform) or NAME=N(MEAN,SIGMA) "
                  "(normal); NAME is a --set key (repeatable)")
      ->type_name("NAME=DIST");
  sub->add_option("--observation-noise", opt->observation_noise,
                  "σ of Gaussian noise on the coordinates the observers read (--set "
                  "observation_noise=)");
  sub->add_option("--disturbance", opt->disturbance,
                  "σ of a Gaussian velocity disturbance held over each T_s (--set disturbance=)");
  sub->add_option("--jitter", opt->jitter,
                  "sampling instants late by U[0, JITTER) seconds (--set sampling_jitter=)");
  add_stage_options(sub, opt->stage, true);
  sub->add_option("--isolation", opt->isolation,
                  "processes: each sample runs in a pool of worker processes, so a crash or "
                  "a runaway sample is recorded (crashed/timeout) and the campaign goes on; "
                  "threads: threads of this process (no isolation)")
      ->check(CLI::IsMember({"processes", "threads"}))
      ->default_str("processes");
  sub->add_option("--sample-timeout", opt->sample_timeout,
                  "Kill a sample that runs longer than SECONDS of wall-clock time and record "
                  "it as timeout (0: no limit; needs --isolation processes)")
      ->type_name("SECONDS")
      ->default_str("0");
  sub->add_flag("--mpi", opt->mpi,
                "Spread the samples over the ranks of `mpirun -np K ltlc sweep --mpi ...` "
                "(rank 0 writes the outputs; -j is per rank)");
  sub->add_option(
         "--falsify", opt->falsify,
         "Also search for the worst case of METRIC (min_clearance, "
         "min_wall_clearance, min_obstacle_clearance, time_to_converge) with NLopt, with --samples "
         "simulations, and compare it with the random samples' worst")
      ->type_name("METRIC");
  sub->add_flag("--keep-specs", opt->keep_specs,
                "Also write every sample's spec to DIR/samples/ (failures are always written)");
  sub->add_flag("--resume", opt->resume,
                "Keep the samples already in DIR/runs.jsonl and run the others");
  sub->add_flag("--json", opt->json, "Print summary.json on stdout (diagnostics as JSON)");
  sub->add_flag("-q,--quiet", opt->quiet, "No progress output");
  sub->footer(
      "Writes runs.jsonl, summary.json, report.html, the SVG plots and failures/sample_<i>.ltlc\n"
      "(`ltlc run` on one reproduces that sample).  Exit status: 0 every sample converged,\n"
      "1 some did not (or the task must be refined), 2 bad input.");
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace ltlc::cli
