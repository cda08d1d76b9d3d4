#pragma once
/// \file
/// Reading inputs: files (or standard input for "-") and specs in either form.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "frontend/diagnostic.h"
#include "frontend/spec.h"

namespace ltlc::pipeline {

/// Reads a file, or standard input for "-".  On failure returns nullptr and appends an
/// `io-error` diagnostic.
std::shared_ptr<const SourceFile> read_source(const std::string& path, Diagnostics& diags);

/// Reads and checks the spec at `path` ('-' for stdin): the JSON form if the name ends
/// in `.json` or the text starts with '{', else the spec language.  nullopt on error.
std::optional<spec::Spec> load_spec(const std::string& path, Diagnostics& diags);

/// The same for a spec given as text; `name` is used in diagnostics.
std::optional<spec::Spec> load_spec_text(const std::string& name, std::string text,
                                         Diagnostics& diags);

/// One formula to parse: a byte range of a source (a `-f` argument, or one
/// line of a `-F` file; `line` is 0 for arguments).
struct FormulaSource {
  std::shared_ptr<const SourceFile> file;
  std::size_t begin = 0, end = 0;
  std::uint32_t line = 0;
};

/// The formulas of `-f` arguments and of `-F` files (one per line; blank lines
/// and `#` comments skipped; "-" is standard input). Unreadable files add an
/// `io-error` diagnostic.
std::vector<FormulaSource> collect_formula_sources(const std::vector<std::string>& formulas,
                                                   const std::vector<std::string>& files,
                                                   Diagnostics& diags);

}  // namespace ltlc::pipeline
