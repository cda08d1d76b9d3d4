#include "cli/load_spec.h"

#include <charconv>
#include <cmath>

#include "cli/common.h"
#include "frontend/spec_json.h"
#include "frontend/spec_parse.h"

namespace ltlc::cli {

std::optional<spec::Spec> load_spec(const std::string& path, Diagnostics& diags) {
  auto file = read_source(path, diags);
  if (!file) return std::nullopt;
  const std::string& t = file->text();
  std::size_t first = t.find_first_not_of(" \t\r\n");
  bool json = (path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0) ||
              (first != std::string::npos && t[first] == '{');
  return json ? spec::spec_from_json(file, diags) : spec::parse_spec(file, diags);
}

namespace {

std::optional<double> parse_number(const std::string& s) {
  double v = 0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

bool apply_overrides(spec::Spec& spec, const std::vector<std::string>& sets, Diagnostics& diags) {
  bool ok = true;
  auto bad = [&](const std::string& msg) {
    diags.error("bad-override", {}, msg);
    ok = false;
  };
  for (const std::string& item : sets) {
    std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      bad("--set expects key=value, got '" + item + "'");
      continue;
    }
    std::string key = item.substr(0, eq), text = item.substr(eq + 1);
    if (key == "navigation") {
      auto kind = spec::navigation_kind_from_string(text);
      if (!kind) {
        bad("navigation must be normalized, printed or pairwise, got '" + text + "'");
        continue;
      }
      spec.global.kind = *kind;
      continue;
    }
    auto v = parse_number(text);
    if (!v) {
      bad("value of '" + key + "' is not a finite number: '" + text + "'");
      continue;
    }
    double x = *v;
    auto positive = [&](double& slot, const char* what) {
      if (x <= 0) bad(std::string(what) + " must be positive, got " + text);
      else slot = x;
    };
    if (key == "k") {
      if (x < 1) bad("k must be at least 1, got " + text);
      else spec.global.k = x;
    } else if (key == "lambda") positive(spec.global.lambda, "lambda");
    else if (key == "h") positive(spec.global.h, "h");
    else if (key == "ds" || key == "saturation_distance") positive(spec.global.saturation_distance, "ds");
    else if (key == "k1" || key == "gain") positive(spec.global.gain, "k1");
    else if (key == "eps1") positive(spec.global.eps1, "eps1");
    else if (key == "eps2") positive(spec.global.eps2, "eps2");
    else if (key == "eps3") positive(spec.global.eps3, "eps3");
    else if (key == "T_s" || key == "sampling_period") positive(spec.sim.sampling_period, "T_s");
    else if (key == "horizon") positive(spec.sim.horizon, "horizon");
    else if (key == "rtol") positive(spec.sim.rtol, "rtol");
    else if (key == "atol") positive(spec.sim.atol, "atol");
    else if (key == "goal_tolerance") positive(spec.sim.goal_tolerance, "goal_tolerance");
    else if (key.rfind("gain.", 0) == 0 || key.rfind("offset_scale.", 0) == 0) {
      bool is_gain = key[0] == 'g';
      std::string name = key.substr(key.find('.') + 1);
      spec::ControllerLaw* law = nullptr;
      for (auto& c : spec.controllers)
        if (c.predicate == name) law = &c;
      if (law == nullptr) {
        bad("no controller '" + name + "' in the spec (in '" + key + "')");
      } else if (is_gain) {
        positive(law->gain, "gain");
      } else {
        law->offset_scale = x;
      }
    } else {
      bad("unknown parameter '" + key +
          "' (known: k, lambda, h, ds, k1, eps1, eps2, eps3, navigation, T_s, horizon, rtol, "
          "atol, goal_tolerance, gain.<controller>, offset_scale.<controller>)");
    }
  }
  return ok;
}

std::string overrides_string(const std::vector<std::string>& sets) {
  std::string s;
  for (const std::string& x : sets) s += (s.empty() ? "" : ",") + x;
  return s;
}

}  // namespace ltlc::cli
