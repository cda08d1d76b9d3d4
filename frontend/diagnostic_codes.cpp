#include "frontend/diagnostic_codes.h"

namespace ltlc {

namespace {

constexpr const DiagnosticCode* kCatalog[] = {
#define LTLC_DIAGNOSTIC(id, name, severity, doc, coverage, summary) &diag::id,
#include "frontend/diagnostic_codes_table.h"
#undef LTLC_DIAGNOSTIC
};

}  // namespace

Diagnostic make_diagnostic(const DiagnosticCode& code, SourceRange range, std::string message) {
  Diagnostic d;
  d.code = std::string(code.name());
  d.severity = code.severity();
  d.range = std::move(range);
  d.message = std::move(message);
  return d;
}

std::span<const DiagnosticCode* const> diagnostic_catalog() { return kCatalog; }

const DiagnosticCode* find_diagnostic_code(std::string_view name) {
  for (const DiagnosticCode* c : kCatalog) {
    if (c->name() == name) return c;
  }
  return nullptr;
}

}  // namespace ltlc
