#pragma once
/// \file
/// The catalog of diagnostic codes (frontend/diagnostic_codes_table.h): for
/// every code, its severity, the section of docs/ that documents it, how the
/// tests exercise it, and a one-line summary.  Diagnostics are made from
/// these entries (`diags.error(diag::unexpected_token, range, message)`), so
/// a code that is not in the catalog cannot be reported; the
/// DiagnosticCatalog tests check the catalog against docs/ and tests/golden.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "frontend/diagnostic.h"

namespace ltlc {

/// How the test suite shows a code being produced.
enum class DiagnosticCoverage : std::uint8_t {
  Golden,       ///< a golden test (tests/golden) prints it
  UnitTest,     ///< only the library API can produce it; a unit test does
  Unreachable,  ///< no test input produces it (a safety net, a limit that running time
                ///< reaches first, a failure of a package ltlc uses)
};

struct diag;

/// One entry of the catalog.  Only the catalog (struct diag) can make one,
/// and entries cannot be copied, so every DiagnosticCode is a catalog entry.
class DiagnosticCode {
 public:
  DiagnosticCode(const DiagnosticCode&) = delete;
  DiagnosticCode& operator=(const DiagnosticCode&) = delete;

  /// The stable kebab-case code ("unexpected-token").
  constexpr std::string_view name() const { return name_; }
  /// The severity it is reported with.
  constexpr Severity severity() const { return severity_; }
  /// Where it is documented: "docs/cli.md#spec-syntax".
  constexpr std::string_view doc() const { return doc_; }
  constexpr DiagnosticCoverage coverage() const { return coverage_; }
  /// One line.
  constexpr std::string_view summary() const { return summary_; }

 private:
  friend struct diag;
  constexpr DiagnosticCode(std::string_view name, Severity severity, std::string_view doc,
                           DiagnosticCoverage coverage, std::string_view summary)
      : name_(name), severity_(severity), doc_(doc), coverage_(coverage), summary_(summary) {}

  std::string_view name_;
  Severity severity_;
  std::string_view doc_;
  DiagnosticCoverage coverage_;
  std::string_view summary_;
};

/// The catalog: `diag::unexpected_token` and so on, one per line of
/// frontend/diagnostic_codes_table.h.
struct diag {
#define LTLC_DIAGNOSTIC(id, name, severity, doc, coverage, summary)                               \
  static constexpr DiagnosticCode id{name, Severity::severity, doc, DiagnosticCoverage::coverage, \
                                     summary};
#include "frontend/diagnostic_codes_table.h"
#undef LTLC_DIAGNOSTIC
};

/// A Diagnostic with `code`'s name and severity (for code that builds
/// diagnostics as values instead of adding them to a Diagnostics list).
Diagnostic make_diagnostic(const DiagnosticCode& code, SourceRange range, std::string message);

/// Every code, in catalog order.
std::span<const DiagnosticCode* const> diagnostic_catalog();
/// The entry named `name`, or null.
const DiagnosticCode* find_diagnostic_code(std::string_view name);

}  // namespace ltlc
