#include "pipeline/sweep_output.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "frontend/number_format.h"
#include "frontend/spec_json.h"
#include "frontend/spec_params.h"
#include "verify/report.h"

namespace ltlc::pipeline {

namespace {

using Json = nlohmann::ordered_json;

std::string num(double v) { return std::isfinite(v) ? format_number(v) : "null"; }
std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

std::vector<double> sorted_finite(const std::vector<SampleResult>& rs, double SampleResult::*field,
                                  bool converged_only) {
  std::vector<double> v;
  for (const SampleResult& r : rs) {
    if (converged_only && r.outcome != SampleOutcome::Converged) continue;
    if (!has_metrics(r.outcome)) continue;
    if (std::isfinite(r.*field)) v.push_back(r.*field);
  }
  std::sort(v.begin(), v.end());
  return v;
}

Json quantiles(const std::vector<double>& v) {
  Json j = Json::object();
  j["count"] = v.size();
  if (v.empty()) return j;
  j["min"] = v.front();
  for (auto [name, q] :
       {std::pair{"q05", 0.05}, {"q25", 0.25}, {"q50", 0.5}, {"q75", 0.75}, {"q95", 0.95}}) {
    j[name] = quantile(v, q);
  }
  j["max"] = v.back();
  return j;
}

const SampleResult* worst(const std::vector<SampleResult>& rs, double SampleResult::*field) {
  const SampleResult* w = nullptr;
  for (const SampleResult& r : rs) {
    if (!has_metrics(r.outcome)) continue;
    if (!std::isfinite(r.*field)) continue;
    if (!w || r.*field < w->*field) w = &r;
  }
  return w;
}

// ---- SVG ----

const char* colour(SampleOutcome o) {
  switch (o) {
    case SampleOutcome::Converged:
      return "#2a9d3f";
    case SampleOutcome::NotConverged:
      return "#e89b1a";
    default:
      return "#d62828";
  }
}

struct Frame {
  double x0, x1, y0, y1;  // data range
  double W = 480, H = 320, L = 56, R = 16, T = 28, B = 44;
  double px(double x) const { return L + (x - x0) / (x1 - x0) * (W - L - R); }
  double py(double y) const { return H - B - (y - y0) / (y1 - y0) * (H - T - B); }
};

std::string svg_open(const Frame& f, const std::string& title, const std::string& xl,
                     const std::string& yl) {
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(f.W) + "\" height=\"" +
                  num(f.H) + "\" viewBox=\"0 0 " + num(f.W) + " " + num(f.H) +
                  "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + num(f.W / 2) + "\" y=\"16\" text-anchor=\"middle\" font-size=\"13\">" +
       title + "</text>\n";
  s += "<rect x=\"" + num(f.L) + "\" y=\"" + num(f.T) + "\" width=\"" + num(f.W - f.L - f.R) +
       "\" height=\"" + num(f.H - f.T - f.B) + "\" fill=\"none\" stroke=\"#888\"/>\n";
  auto tick = [&](double v, bool xaxis) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    if (xaxis) {
      s += "<text x=\"" + num(std::round(f.px(v))) + "\" y=\"" + num(f.H - f.B + 14) +
           "\" text-anchor=\"middle\">" + buf + "</text>\n";
    } else {
      s += "<text x=\"" + num(f.L - 4) + "\" y=\"" + num(std::round(f.py(v)) + 4) +
           "\" text-anchor=\"end\">" + buf + "</text>\n";
    }
  };
  for (int k = 0; k <= 4; ++k) {
    tick(f.x0 + (f.x1 - f.x0) * k / 4, true);
    tick(f.y0 + (f.y1 - f.y0) * k / 4, false);
  }
  s += "<text x=\"" + num(f.W / 2) + "\" y=\"" + num(f.H - 8) + "\" text-anchor=\"middle\">" + xl +
       "</text>\n";
  s += "<text x=\"14\" y=\"" + num(f.H / 2) +
       "\" text-anchor=\"middle\" transform=\"rotate(-90 14 " + num(f.H / 2) + ")\">" + yl +
       "</text>\n";
  return s;
}

// Coordinates in the SVG are rounded to 0.01 px: the files stay small and exact.
std::string c2(double v) { return format_number(std::round(v * 100) / 100); }

std::string histogram(const std::vector<double>& v, const std::string& title,
                      const std::string& xlabel) {
  constexpr int kBins = 20;
  double lo = v.empty() ? 0 : v.front(), hi = v.empty() ? 1 : v.back();
  if (!(hi > lo)) {
    lo -= 0.5;
    hi += 0.5;
  }
  std::array<std::size_t, kBins> count{};
  for (double x : v) {
    auto b = static_cast<int>((x - lo) / (hi - lo) * kBins);
    count[static_cast<std::size_t>(std::clamp(b, 0, kBins - 1))]++;
  }
  const std::size_t top = std::max<std::size_t>(1, *std::max_element(count.begin(), count.end()));
  Frame f{lo, hi, 0, static_cast<double>(top)};
  std::string s = svg_open(f, title, xlabel, "samples");
  for (int b = 0; b < kBins; ++b) {
    const double a = lo + (hi - lo) * b / kBins, e = lo + (hi - lo) * (b + 1) / kBins;
    const double y = f.py(static_cast<double>(count[static_cast<std::size_t>(b)]));
    s += "<rect x=\"" + c2(f.px(a)) + "\" y=\"" + c2(y) + "\" width=\"" + c2(f.px(e) - f.px(a)) +
         "\" height=\"" + c2(f.py(0) - y) + "\" fill=\"#4c78a8\" stroke=\"white\"/>\n";
  }
  return s + "</svg>\n";
}

std::string legend(const Frame& f) {
  std::string s;
  double y = f.T + 12;
  for (auto [name, c] :
       {std::pair{"converged", "#2a9d3f"}, {"not converged", "#e89b1a"}, {"failed", "#d62828"}}) {
    s += "<circle cx=\"" + num(f.W - f.R - 90) + "\" cy=\"" + num(y - 4) + "\" r=\"4\" fill=\"" +
         c + "\"/><text x=\"" + num(f.W - f.R - 82) + "\" y=\"" + num(y) + "\">" + name +
         "</text>\n";
    y += 14;
  }
  return s;
}

constexpr std::size_t kMaxPlotted = 5000;

std::string starts_plot(const Sweep& sw, const std::vector<SampleResult>& rs) {
  const spec::Workspace& w = sw.spec->workspace;
  const double R = w.radius;
  Frame f{w.center.x - R, w.center.x + R, w.center.y - R, w.center.y + R};
  f.W = 420;
  f.H = 420;
  std::string s = svg_open(f, "start positions by outcome", "x", "y");
  s += "<circle cx=\"" + c2(f.px(w.center.x)) + "\" cy=\"" + c2(f.py(w.center.y)) + "\" r=\"" +
       c2(f.px(w.center.x + R) - f.px(w.center.x)) + "\" fill=\"none\" stroke=\"black\"/>\n";
  // Converged first, failures on top.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < rs.size() && i < kMaxPlotted; ++i) {
      const SampleResult& r = rs[i];
      if ((r.outcome == SampleOutcome::Converged) != (pass == 0)) continue;
      for (std::size_t q = 0; 2 * q + 1 < r.inputs.start.size(); ++q) {
        s += "<circle cx=\"" + c2(f.px(r.inputs.start[2 * q])) + "\" cy=\"" +
             c2(f.py(r.inputs.start[2 * q + 1])) + "\" r=\"2\" fill=\"" + colour(r.outcome) +
             "\" fill-opacity=\"0.6\"/>\n";
      }
    }
  }
  for (const spec::Robot& rb : sw.spec->robots) {
    s += "<circle cx=\"" + c2(f.px(rb.goal.x)) + "\" cy=\"" + c2(f.py(rb.goal.y)) + "\" r=\"" +
         c2(f.px(rb.goal.x + rb.radius) - f.px(rb.goal.x)) +
         "\" fill=\"none\" stroke=\"black\" stroke-dasharray=\"2 2\"/>\n";
  }
  return s + legend(f) + "</svg>\n";
}

std::string scatter(const std::vector<SampleResult>& rs, std::size_t p, const std::string& name) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const SampleResult& r : rs) {
    if (p >= r.inputs.parameters.size() || !has_metrics(r.outcome) ||
        !std::isfinite(r.min_clearance)) {
      continue;
    }
    x0 = std::min(x0, r.inputs.parameters[p].second);
    x1 = std::max(x1, r.inputs.parameters[p].second);
    y0 = std::min(y0, r.min_clearance);
    y1 = std::max(y1, r.min_clearance);
  }
  if (!(x1 > x0)) {
    x0 = std::isfinite(x0) ? x0 - 0.5 : 0;
    x1 = x0 + 1;
  }
  if (!(y1 > y0)) {
    y0 = std::isfinite(y0) ? y0 - 0.5 : 0;
    y1 = y0 + 1;
  }
  Frame f{x0, x1, y0, y1};
  std::string s = svg_open(f, "min clearance vs " + name, name, "min clearance");
  for (std::size_t i = 0; i < rs.size() && i < kMaxPlotted; ++i) {
    const SampleResult& r = rs[i];
    if (p >= r.inputs.parameters.size() || !has_metrics(r.outcome) ||
        !std::isfinite(r.min_clearance)) {
      continue;
    }
    s += "<circle cx=\"" + c2(f.px(r.inputs.parameters[p].second)) + "\" cy=\"" +
         c2(f.py(r.min_clearance)) + "\" r=\"2.5\" fill=\"" + colour(r.outcome) + "\"/>\n";
  }
  return s + legend(f) + "</svg>\n";
}

// ---- sample spec files ----

struct Edit {
  std::size_t pos = 0, len = 0;
  std::string text;
};

std::string point_text(const std::string& xy) {
  const std::size_t comma = xy.find(',');
  return "(" + xy.substr(0, comma) + ", " + xy.substr(comma + 1) + ")";
}

std::size_t line_end(const std::string& text, std::size_t from) {
  const std::size_t e = text.find('\n', from);
  return e == std::string::npos ? text.size() : e;
}

}  // namespace

std::string sample_json_line(const spec::Spec& spec, const SampleResult& r) {
  (void)spec;
  std::string s = "{\"sample\":" + std::to_string(r.inputs.index) + ",\"start\":[";
  for (std::size_t k = 0; k < r.inputs.start.size(); ++k) {
    s += (k ? "," : "") + num(r.inputs.start[k]);
  }
  s += "]";
  // Only where robots have headings, so that the lines of holonomic teams keep their form.
  if (!r.inputs.headings.empty()) {
    s += ",\"heading\":[";
    for (std::size_t k = 0; k < r.inputs.headings.size(); ++k) {
      s += (k ? "," : "") + num(r.inputs.headings[k]);
    }
    s += "]";
  }
  s += ",\"parameters\":{";
  for (std::size_t k = 0; k < r.inputs.parameters.size(); ++k) {
    s += (k ? "," : "") + quoted(r.inputs.parameters[k].first) + ":" +
         num(r.inputs.parameters[k].second);
  }
  s += "},\"seed\":" + (r.inputs.noise_seed ? std::to_string(*r.inputs.noise_seed) : "null");
  s += ",\"start_rejections\":" + std::to_string(r.inputs.start_rejections);
  s += ",\"outcome\":" + quoted(to_string(r.outcome));
  s += ",\"time_to_converge\":" + (r.time_to_converge >= 0 ? num(r.time_to_converge) : "null");
  s += ",\"end_time\":" + num(r.end_time);
  s += ",\"min_clearance\":" + num(r.min_clearance);
  s += ",\"min_wall_clearance\":" + num(r.min_wall_clearance);
  s += ",\"min_obstacle_clearance\":" + num(r.min_obstacle_clearance);
  s += ",\"controller_switches\":" + std::to_string(r.controller_switches);
  s += ",\"transitions\":" + std::to_string(r.transitions);
  s += ",\"rhs_evaluations\":" + std::to_string(r.rhs_evaluations);
  s += ",\"reason\":" + quoted(r.reason) + "}";
  return s;
}

std::optional<SampleResult> parse_sample_json_line(const std::string& line, std::string& error) {
  try {
    const nlohmann::json j = nlohmann::json::parse(line);
    SampleResult r;
    r.inputs.index = j.at("sample").get<std::uint64_t>();
    for (const auto& v : j.at("start")) r.inputs.start.push_back(v.get<double>());
    if (j.contains("heading")) {
      for (const auto& v : j.at("heading")) r.inputs.headings.push_back(v.get<double>());
    }
    // Parameters in the line's order (nlohmann's object sorts keys): re-read in order.
    const nlohmann::ordered_json oj = nlohmann::ordered_json::parse(line);
    for (const auto& [k, v] : oj.at("parameters").items()) {
      r.inputs.parameters.emplace_back(k, v.get<double>());
    }
    if (!j.at("seed").is_null()) r.inputs.noise_seed = j.at("seed").get<std::uint64_t>();
    r.inputs.start_rejections = j.at("start_rejections").get<std::uint32_t>();
    auto o = sample_outcome_from_string(j.at("outcome").get<std::string>());
    if (!o) throw std::runtime_error("unknown outcome");
    r.outcome = *o;
    auto number = [&](const char* key, double missing) {
      return j.at(key).is_null() ? missing : j.at(key).get<double>();
    };
    const double inf = std::numeric_limits<double>::infinity();
    r.time_to_converge = number("time_to_converge", -1);
    r.end_time = number("end_time", 0);
    r.min_clearance = number("min_clearance", inf);
    r.min_wall_clearance = number("min_wall_clearance", inf);
    r.min_obstacle_clearance = number("min_obstacle_clearance", inf);
    r.controller_switches = j.at("controller_switches").get<std::uint32_t>();
    r.transitions = j.at("transitions").get<std::uint32_t>();
    r.rhs_evaluations = j.at("rhs_evaluations").get<std::uint64_t>();
    r.reason = j.at("reason").get<std::string>();
    return r;
  } catch (const std::exception& e) {
    error = e.what();
    return std::nullopt;
  }
}

std::string runs_jsonl(const spec::Spec& spec, const std::vector<SampleResult>& results) {
  std::string s;
  for (const SampleResult& r : results) s += sample_json_line(spec, r) + "\n";
  return s;
}

std::string sweep_summary_json(const Sweep& sw, const std::vector<SampleResult>& rs) {
  Json j;
  j["format"] = "ltlc-sweep-summary";
  j["version"] = 1;
  j["task"] = sw.spec->name;
  j["samples"] = rs.size();
  j["seed"] = sw.options.seed;
  Json counts = Json::object();
  std::array<std::uint64_t, kSampleOutcomes> by{};
  for (const SampleResult& r : rs) by[static_cast<std::size_t>(r.outcome)]++;
  for (std::size_t k = 0; k < kSampleOutcomes; ++k) {
    counts[to_string(static_cast<SampleOutcome>(k))] = by[k];
  }
  j["outcomes"] = counts;
  const std::uint64_t ok = by[static_cast<std::size_t>(SampleOutcome::Converged)];
  Json success;
  success["converged"] = ok;
  success["rate"] = rs.empty() ? 0.0 : static_cast<double>(ok) / static_cast<double>(rs.size());
  if (!rs.empty()) {
    auto [lo, hi] = wilson_interval(ok, rs.size());
    success["wilson95"] = {lo, hi};
  }
  j["success"] = success;
  j["min_clearance"] = quantiles(sorted_finite(rs, &SampleResult::min_clearance, false));
  j["min_wall_clearance"] = quantiles(sorted_finite(rs, &SampleResult::min_wall_clearance, false));
  j["min_obstacle_clearance"] =
      sw.spec->obstacles.empty()
          ? Json(nullptr)
          : quantiles(sorted_finite(rs, &SampleResult::min_obstacle_clearance, false));
  j["time_to_converge"] = quantiles(sorted_finite(rs, &SampleResult::time_to_converge, true));
  j["start_rejections"] = sw.start_rejections;
  Json w = Json::object();
  if (const SampleResult* r = worst(rs, &SampleResult::min_clearance)) {
    w["min_clearance"] = {{"sample", r->inputs.index}, {"value", r->min_clearance}};
  }
  if (const SampleResult* r = worst(rs, &SampleResult::min_wall_clearance)) {
    w["min_wall_clearance"] = {{"sample", r->inputs.index}, {"value", r->min_wall_clearance}};
  }
  if (const SampleResult* r = worst(rs, &SampleResult::min_obstacle_clearance)) {
    w["min_obstacle_clearance"] = {{"sample", r->inputs.index},
                                   {"value", r->min_obstacle_clearance}};
  }
  j["worst"] = w;
  Json failures = Json::array();
  for (const SampleResult& r : rs) {
    if (is_failure(r)) failures.push_back(r.inputs.index);
  }
  j["failures"] = failures;
  return j.dump(2) + "\n";
}

std::string sweep_summary_text(const Sweep& sw, const std::vector<SampleResult>& rs) {
  std::array<std::uint64_t, kSampleOutcomes> by{};
  for (const SampleResult& r : rs) by[static_cast<std::size_t>(r.outcome)]++;
  const std::uint64_t ok = by[0];
  std::string s = "sweep of " + sw.spec->name + ": " + std::to_string(rs.size()) +
                  " samples, seed " + std::to_string(sw.options.seed) + "\n";
  char buf[200];
  if (!rs.empty()) {
    auto [lo, hi] = wilson_interval(ok, rs.size());
    std::snprintf(buf, sizeof buf,
                  "  converged   %llu / %zu = %.4g  (95%% Wilson interval %.4g .. %.4g)\n",
                  static_cast<unsigned long long>(ok), rs.size(),
                  static_cast<double>(ok) / static_cast<double>(rs.size()), lo, hi);
    s += buf;
  }
  s += "  outcomes   ";
  for (std::size_t k = 0; k < kSampleOutcomes; ++k) {
    if (by[k])
      s +=
          " " + std::string(to_string(static_cast<SampleOutcome>(k))) + " " + std::to_string(by[k]);
  }
  s += "\n";
  const auto mc = sorted_finite(rs, &SampleResult::min_clearance, false);
  if (!mc.empty()) {
    std::snprintf(buf, sizeof buf, "  min clearance  min %.4g  median %.4g  max %.4g\n", mc.front(),
                  quantile(mc, 0.5), mc.back());
    s += buf;
  }
  const auto mo = sorted_finite(rs, &SampleResult::min_obstacle_clearance, false);
  if (!mo.empty()) {
    std::snprintf(buf, sizeof buf, "  min obstacle clearance  min %.4g  median %.4g  max %.4g\n",
                  mo.front(), quantile(mo, 0.5), mo.back());
    s += buf;
  }
  const auto tc = sorted_finite(rs, &SampleResult::time_to_converge, true);
  if (!tc.empty()) {
    std::snprintf(buf, sizeof buf, "  time to converge  median %.4g s  q95 %.4g s  max %.4g s\n",
                  quantile(tc, 0.5), quantile(tc, 0.95), tc.back());
    s += buf;
  }
  if (sw.start_rejections) {
    s += "  start draws rejected  " + std::to_string(sw.start_rejections) + "\n";
  }
  return s;
}

std::map<std::string, std::string> sweep_plots(const Sweep& sw,
                                               const std::vector<SampleResult>& rs) {
  std::map<std::string, std::string> out;
  out["min_clearance.svg"] = histogram(sorted_finite(rs, &SampleResult::min_clearance, false),
                                       "minimum robot clearance", "min clearance");
  out["time_to_converge.svg"] = histogram(sorted_finite(rs, &SampleResult::time_to_converge, true),
                                          "time to converge (converged samples)", "seconds");
  out["starts.svg"] = starts_plot(sw, rs);
  for (std::size_t p = 0; p < sw.options.vary.size(); ++p) {
    std::string file;
    for (char c : sw.options.vary[p].name)
      file += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    out["vary_" + file + ".svg"] = scatter(rs, p, sw.options.vary[p].name);
  }
  return out;
}

std::string sweep_report_html(const Sweep& sw, const std::vector<SampleResult>& rs,
                              const std::map<std::string, std::string>& plots) {
  std::string s = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>ltlc sweep: " +
                  verify::xml_escape(sw.spec->name) +
                  "</title>\n<style>body{font-family:sans-serif;margin:2em}pre{background:#f4f4f4;"
                  "padding:1em}figure{display:inline-block;margin:0.5em}</style></head><body>\n";
  s += "<h1>ltlc sweep: " + verify::xml_escape(sw.spec->name) + "</h1>\n<pre>" +
       verify::xml_escape(sweep_summary_text(sw, rs)) + "</pre>\n";
  for (const auto& [name, svg] : plots) {
    s += "<figure>" + svg + "<figcaption>" + name + "</figcaption></figure>\n";
  }
  s += "<h2>Failures</h2>\n<table><tr><th>sample</th><th>outcome</th><th>reason</th><th>spec</th></"
       "tr>\n";
  std::size_t shown = 0;
  for (const SampleResult& r : rs) {
    if (!is_failure(r) || ++shown > 200) continue;
    const std::string f = "failures/sample_" + std::to_string(r.inputs.index) + ".ltlc";
    s += "<tr><td>" + std::to_string(r.inputs.index) + "</td><td>" + to_string(r.outcome) +
         "</td><td>" + verify::xml_escape(r.reason) + "</td><td><a href=\"" + f + "\">" + f +
         "</a></td></tr>\n";
  }
  s += "</table>\n</body></html>\n";
  return s;
}

std::string sample_spec_file(const Sweep& sw, const SampleInputs& in, std::string& file_name) {
  const spec::Spec& sp = *sw.spec;
  // The campaign's overrides, then the sample's; the last value of a key wins.
  std::vector<std::pair<std::string, std::string>> items;
  auto add = [&](const std::string& item) {
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    for (auto& [k, v] : items) {
      if (k == key) {
        v = value;
        return;
      }
    }
    items.emplace_back(key, value);
  };
  for (const std::string& s : sw.options.base_overrides) add(s);
  for (const std::string& s : in.overrides(sp)) add(s);

  const bool text_source =
      sp.source && !sp.source->text().empty() && sp.source->text().front() != '{' &&
      !(sp.source->name().size() >= 5 &&
        sp.source->name().compare(sp.source->name().size() - 5, 5, ".json") == 0);
  const std::string stem = "sample_" + std::to_string(in.index);
  if (!text_source) {
    std::string err;
    std::optional<spec::Spec> s = sample_spec(sw, in, err);
    file_name = stem + ".json";
    return s ? spec::spec_to_json(*s) : std::string();
  }
  const std::string& text = sp.source->text();
  std::vector<Edit> edits;
  std::vector<std::string> new_sim;
  auto in_file = [&](const SourceRange& r) { return r.valid() && r.file == sp.source; };
  auto set_value = [&](const spec::ParameterRanges& ranges, const SourceRange& decl,
                       std::string_view name, const std::string& value) {
    const SourceRange at = ranges.find(name, SourceRange{});
    if (in_file(at)) {
      edits.push_back({at.begin, at.end - at.begin, value});
    } else if (in_file(decl)) {
      edits.push_back({line_end(text, decl.end), 0, "\n  " + std::string(name) + " " + value});
    } else {
      return false;
    }
    return true;
  };
  for (const auto& [key, value] : items) {
    if (key.rfind("start.", 0) == 0) {
      for (const spec::Robot& r : sp.robots) {
        if (r.name == key.substr(6) && in_file(r.start_range)) {
          edits.push_back(
              {r.start_range.begin, r.start_range.end - r.start_range.begin, point_text(value)});
        }
      }
      continue;
    }
    if (key.rfind("heading.", 0) == 0) {
      for (const spec::Robot& r : sp.robots) {
        if (r.name != key.substr(8)) continue;
        if (in_file(r.unicycle.heading_range)) {
          edits.push_back({r.unicycle.heading_range.begin,
                           r.unicycle.heading_range.end - r.unicycle.heading_range.begin, value});
        } else if (in_file(r.dynamics_range)) {
          // `dynamics unicycle` without a heading (0): the attribute after the word.
          edits.push_back({r.dynamics_range.end, 0, " heading " + value});
        }
      }
      continue;
    }
    bool done = false;
    for (spec::ParamBlock b : {spec::ParamBlock::Global, spec::ParamBlock::Simulation}) {
      for (const spec::ParamInfo* p : spec::parameters_of(b)) {
        if (done || (p->set_name != key && p->name != key)) continue;
        done = true;
        if (b == spec::ParamBlock::Global) {
          set_value(sp.global.value_ranges, sp.global.range, p->name, value);
        } else if (!set_value(sp.sim.value_ranges, sp.sim.range, p->name, value)) {
          new_sim.push_back("  " + std::string(p->name) + " " + value);
        }
      }
    }
    if (done) continue;
    const std::size_t dot = key.find('.');
    if (dot == std::string::npos) continue;
    const std::string pname = key.substr(0, dot), cname = key.substr(dot + 1);
    const spec::ParamInfo* p = spec::find_parameter(spec::ParamBlock::Controller, pname);
    for (const spec::ControllerLaw& c : sp.controllers) {
      if (p && c.predicate == cname) set_value(c.value_ranges, c.range, p->name, value);
    }
  }
  std::stable_sort(edits.begin(), edits.end(),
                   [](const Edit& a, const Edit& b) { return a.pos > b.pos; });
  std::string out = text;
  // Insertions at one position keep their order: apply those in reverse.
  for (std::size_t k = 0; k < edits.size();) {
    std::size_t e = k;
    while (e < edits.size() && edits[e].pos == edits[k].pos && edits[e].len == 0) ++e;
    if (e == k) {
      out.replace(edits[k].pos, edits[k].len, edits[k].text);
      ++k;
      continue;
    }
    std::string ins;
    for (std::size_t q = k; q < e; ++q) ins += edits[q].text;
    out.insert(edits[k].pos, ins);
    k = e;
  }
  if (!new_sim.empty()) {
    if (!out.empty() && out.back() != '\n') out += "\n";
    out += "\nsimulation\n";
    for (const std::string& l : new_sim) out += l + "\n";
  }
  file_name = stem + ".ltlc";
  std::string head = "# Sample " + std::to_string(in.index) + " of `ltlc sweep --seed " +
                     std::to_string(sw.options.seed) + "` over " +
                     std::filesystem::path(sp.source->name()).filename().string() +
                     ", with its values written in.\n# Reproduce: ltlc run " + file_name +
                     " -o DIR\n";
  return head + out;
}

}  // namespace ltlc::pipeline
