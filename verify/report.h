#pragma once
/// \file
/// Reports of `ltlc check`: readable text, JSON, and JUnit XML for CI
/// servers (docs/check.md, "Reports").  All three are deterministic: no
/// time stamps, no durations (JUnit `time` attributes are always "0").

#include <string>
#include <vector>

#include "verify/result.h"

namespace ltlc::verify {

struct ReportOptions {
  std::string ltlc_version;  ///< e.g. "0.1.0", printed in JSON and JUnit properties
  bool strict = false;       ///< inconclusive counts as a failure (JUnit <failure>)
  bool color = false;        ///< ANSI colours in the text report
};

/// The witness of a result as indented text lines (also the body of a JUnit failure).
std::string witness_text(const PropertyResult& r);

/// One block per trace, one line per property, with witnesses and pending
/// obligations, then a summary line.
std::string text_report(const std::vector<TraceResult>& results, const ReportOptions& opt);

/// {"ltlc_version", "traces": [{trace, format, semantics, steps, complete,
/// diagnostics, properties: [{property, verdict, summary, ...}]}], "summary"}.
std::string json_report(const std::vector<TraceResult>& results, const ReportOptions& opt);

/// <testsuites> with one <testsuite> per trace and one <testcase
/// classname=TRACE name=PROPERTY> per property: violated → <failure> (and
/// the witness again in <system-out>), inconclusive → <skipped> (<failure>
/// when strict), error → <error>.
std::string junit_report(const std::vector<TraceResult>& results, const ReportOptions& opt);

/// XML character escaping (also replaces characters not allowed in XML 1.0).
std::string xml_escape(const std::string& s);

}  // namespace ltlc::verify
