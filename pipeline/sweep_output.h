#pragma once
/// \file
/// The artifacts of a sweep as values (docs/sweep.md, "Outputs"): runs.jsonl (one line
/// per sample, read back by --resume), summary.json, report.html with its SVG plots,
/// and the spec file of a sample, which `ltlc run` reproduces.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "frontend/spec.h"
#include "pipeline/sweep.h"

namespace ltlc::pipeline {

/// One line of runs.jsonl (without the newline).
std::string sample_json_line(const spec::Spec& spec, const SampleResult& r);
/// Reads a line back; nullopt and `error` if it is not one.  sample_json_line of the
/// result is the line again.
std::optional<SampleResult> parse_sample_json_line(const std::string& line, std::string& error);

/// Every line, in order.
std::string runs_jsonl(const spec::Spec& spec, const std::vector<SampleResult>& results);

/// summary.json and its text form: outcome counts, the success rate with its Wilson
/// 95 % interval, quantiles of the minimum clearances and of the time to converge, the
/// worst samples.
std::string sweep_summary_json(const Sweep& sweep, const std::vector<SampleResult>& results);
std::string sweep_summary_text(const Sweep& sweep, const std::vector<SampleResult>& results);

/// The SVG plots (file name → content) and report.html, which embeds them.
std::map<std::string, std::string> sweep_plots(const Sweep& sweep,
                                               const std::vector<SampleResult>& results);
std::string sweep_report_html(const Sweep& sweep, const std::vector<SampleResult>& results,
                              const std::map<std::string, std::string>& plots);

/// The spec of one sample as a file: the source text of the sweep's spec with every
/// override of the campaign and of the sample written in (values replaced where the
/// source gives them, lines added where it does not) and a comment that says where it
/// comes from; the JSON form for a spec read from JSON.  Reading it back gives the
/// sample's spec (sample_spec).  `file_name` receives "sample_<i>.ltlc" or ".json".
std::string sample_spec_file(const Sweep& sweep, const SampleInputs& in, std::string& file_name);

/// Whether a sample is a failure (anything but converged).
inline bool is_failure(const SampleResult& r) { return r.outcome != SampleOutcome::Converged; }

}  // namespace ltlc::pipeline
