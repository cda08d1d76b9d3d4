#pragma once
/// \file
/// Reading inputs: files (or standard input for "-") and specs in either form.

#include <memory>
#include <optional>
#include <string>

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

}  // namespace ltlc::pipeline
