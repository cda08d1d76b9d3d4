#include "cli/load_spec.h"

#include "cli/common.h"
#include "frontend/spec_json.h"
#include "frontend/spec_params.h"
#include "pipeline/source.h"

namespace ltlc::cli {

std::optional<spec::Spec> load_spec(const std::string& path, Diagnostics& diags) {
  return pipeline::load_spec(path, diags);
}

bool apply_overrides(spec::Spec& spec, const std::vector<std::string>& sets, Diagnostics& diags) {
  return spec::apply_overrides(spec, sets, diags);
}

std::string overrides_string(const std::vector<std::string>& sets) {
  std::string s;
  for (const std::string& x : sets) s += (s.empty() ? "" : ",") + x;
  return s;
}

}  // namespace ltlc::cli
