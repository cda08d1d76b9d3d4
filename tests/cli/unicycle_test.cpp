// specs/loizou2004_unicycle.ltlc end to end, as a user runs it (docs/control.md, "Unicycle
// robots"): simulate converges, `ltlc check --spec` passes, the figures draw headings, and
// an independent reading of trace.csv confirms what the simulator claims: the bodies never
// touch and the centres only move along their headings (ẋ sin θ − ẏ cos θ ≈ 0).  Start
// headings: `--set heading.R=θ` and its errors, and `ltlc sweep`'s sampled headings, each
// sample checked against `ltlc run` of its written spec and `ltlc simulate --set` of its
// values.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/command.h"
#include "tests/support/files.h"

namespace {

namespace fs = std::filesystem;

using Result = ltlc::test::CommandResult;

Result ltlc(const std::string& args) {
  return ltlc::test::run_command(LTLC_BINARY, args, "ltlc-unicycle-test");
}

fs::path fresh_dir(const std::string& name) {
  return ltlc::test::fresh_dir("ltlc-unicycle-test", name);
}

struct Csv {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<std::string>> rows;
  double num(std::size_t row, const std::string& c) const {
    return std::stod(rows[row][column.at(c)]);
  }
};

Csv read_csv(const fs::path& p) {
  std::istringstream in(ltlc::test::read_file(p));
  Csv csv;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) f.push_back(cell);
    if (header) {
      for (std::size_t i = 0; i < f.size(); ++i) csv.column[f[i]] = i;
      header = false;
    } else {
      csv.rows.push_back(std::move(f));
    }
  }
  return csv;
}

const std::string kSpec = std::string(LTLC_SOURCE_DIR) + "/specs/loizou2004_unicycle.ltlc";

TEST(UnicycleSpec, PaperExampleWithUnicyclesSimulatesConvergesAndPassesCheck) {
  const fs::path d = fresh_dir("paper");
  Result sim = ltlc("simulate " + kSpec + " -o " + d.string());
  ASSERT_EQ(sim.status, 0) << sim.out;
  EXPECT_NE(sim.out.find("converged"), std::string::npos) << sim.out;
  Result chk = ltlc("check --spec " + kSpec + " -- " + (d / "trace.csv").string());
  EXPECT_EQ(chk.status, 0) << chk.out;
  for (const char* p :
       {"no_collision", "workspace", "convergence", "delta_conformance", "observer_conformance"})
    EXPECT_NE(chk.out.find(p), std::string::npos) << p << "\n" << chk.out;

  // Independent of the simulator: the radii and offset are those of the spec (0.05, 0.02).
  const Csv csv = read_csv(d / "trace.csv");
  ASSERT_GT(csv.rows.size(), 100u);
  const std::vector<std::string> robots = {"R1", "R2", "R3", "R4"};
  for (const std::string& r : robots) ASSERT_TRUE(csv.column.count("theta_" + r)) << r;
  const double radius = 0.05, offset = 0.02;
  double min_pair = std::numeric_limits<double>::infinity(), lateral = 0, speed = 0, turn = 0;
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const double xi = csv.num(k, "x_" + robots[i]), yi = csv.num(k, "y_" + robots[i]);
      for (std::size_t j = i + 1; j < robots.size(); ++j) {
        min_pair = std::min(min_pair, std::hypot(xi - csv.num(k, "x_" + robots[j]),
                                                 yi - csv.num(k, "y_" + robots[j])) -
                                          2 * radius);
      }
      if (k == 0) continue;
      const double h = csv.num(k, "t") - csv.num(k - 1, "t");
      const double vx = (xi - csv.num(k - 1, "x_" + robots[i])) / h;
      const double vy = (yi - csv.num(k - 1, "y_" + robots[i])) / h;
      const double th =
          0.5 * (csv.num(k, "theta_" + robots[i]) + csv.num(k - 1, "theta_" + robots[i]));
      lateral = std::max(lateral, std::abs(vx * std::sin(th) - vy * std::cos(th)));
      speed = std::max(speed, std::hypot(vx, vy));
      turn = std::max(
          turn,
          std::abs(csv.num(k, "theta_" + robots[i]) - csv.num(k - 1, "theta_" + robots[i])) / h);
    }
  }
  EXPECT_GT(min_pair, 0.0) << "bodies touch";
  EXPECT_GT(speed, 0.1);
  // The spec's limits, max_speed 0.5 and max_turn_rate 6.28: a mean over one sampling
  // interval cannot exceed the bound (up to the integrator's tolerance, rtol 1e-6, and the
  // printed digits), and the run reaches them (unlimited it asks for 5.2 and 31).
  EXPECT_LE(speed, 0.5 * (1 + 1e-5));
  EXPECT_GT(speed, 0.5 * (1 - 1e-3));
  EXPECT_LE(turn, 6.28 * (1 + 1e-5));
  EXPECT_GT(turn, 6.28 * (1 - 1e-3));
  // Midpoint-heading finite differences of a 0.01 s sampling: the lateral part is a
  // discretisation error, far below the speed (a holonomic robot would slide freely).
  EXPECT_LT(lateral, 0.05 * speed) << "lateral " << lateral << ", speed " << speed;
  ::testing::Test::RecordProperty("max_lateral_e6", static_cast<int>(lateral * 1e6));
  // The goals are the off-axis points': reached within the goal tolerance 0.01.
  const std::size_t last = csv.rows.size() - 1;
  const double goals[4][2] = {{0.9, 0.1}, {1.1, 0.1}, {0.9, -0.1}, {1.1, -0.1}};
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const double th = csv.num(last, "theta_" + robots[i]);
    const double px = csv.num(last, "x_" + robots[i]) + offset * std::cos(th);
    const double py = csv.num(last, "y_" + robots[i]) + offset * std::sin(th);
    EXPECT_LE(std::hypot(px - goals[i][0], py - goals[i][1]), 0.01 + 1e-8) << robots[i];
  }

  // Headings are drawn in both pictures.
  const std::string svg = ltlc::test::read_file(d / "figure.svg");
  EXPECT_NE(svg.find("class=\"heading\" data-robot=\"R1\""), std::string::npos);
  const std::string html = ltlc::test::read_file(d / "animation.html");
  EXPECT_NE(html.find("const headings="), std::string::npos);
}

TEST(UnicycleSpec, HolonomicTracesHaveNoHeadingColumns) {
  const fs::path d = fresh_dir("holonomic");
  Result sim =
      ltlc("simulate " + std::string(LTLC_SOURCE_DIR) + "/specs/swap2.ltlc -o " + d.string());
  ASSERT_EQ(sim.status, 0) << sim.out;
  const std::string trace = ltlc::test::read_file(d / "trace.csv");
  EXPECT_EQ(trace.substr(0, trace.find('\n')).find("theta_"), std::string::npos);
  EXPECT_EQ(ltlc::test::read_file(d / "figure.svg").find("class=\"heading\""), std::string::npos);
  EXPECT_EQ(ltlc::test::read_file(d / "animation.html").find("headings"), std::string::npos);
}

TEST(UnicycleSpec, ABadUnicycleIsALocatedErrorAndWritesNothing) {
  const fs::path dir = fresh_dir("bad");
  fs::create_directories(dir);
  const fs::path spec = dir / "bad.ltlc";
  std::ofstream(spec) << "task t\nworkspace center (0, 0) radius 1.5\n"
                         "robot R1 radius 0.05 start (-1, 0) goal (1, 0) dynamics unicycle "
                         "max_speed -1\nglobal g\nformula G g\n";
  Result r = ltlc("simulate " + spec.string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("bad.ltlc:3:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[invalid-limit]"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A number as text that reads back to the same double.
std::string exact(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

nlohmann::json read_json(const fs::path& p) {
  return nlohmann::json::parse(ltlc::test::read_file(p));
}

std::vector<nlohmann::json> read_lines(const fs::path& p) {
  std::vector<nlohmann::json> out;
  std::istringstream in(ltlc::test::read_file(p));
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

// summary.json of `ltlc simulate`/`run` against a runs.jsonl line: the same run.
void expect_same_run(const nlohmann::json& summary, const nlohmann::json& line) {
  const auto ttc = [](const nlohmann::json& j) {
    return j.at("time_to_converge").is_null() ? -1.0 : j.at("time_to_converge").get<double>();
  };
  EXPECT_EQ(ttc(summary), ttc(line));
  EXPECT_EQ(summary.at("min_clearance").get<double>(), line.at("min_clearance").get<double>());
  EXPECT_EQ(summary.at("min_wall_clearance").get<double>(),
            line.at("min_wall_clearance").get<double>());
  EXPECT_EQ(summary.at("final_time").get<double>(), line.at("end_time").get<double>());
  EXPECT_EQ(summary.at("rhs_evaluations").get<std::uint64_t>(),
            line.at("rhs_evaluations").get<std::uint64_t>());
  EXPECT_EQ(summary.at("transitions").size(), line.at("transitions").get<std::size_t>());
}

TEST(UnicycleHeading, SetHeadingStartsTheRunThere) {
  const fs::path d = fresh_dir("set");
  Result sim = ltlc("simulate -q " + kSpec + " -o " + d.string() +
                    " --set horizon=0.5 --set heading.R2=0.5 --set heading.R3=-2.25");
  ASSERT_LE(sim.status, 1) << sim.out;
  const Csv csv = read_csv(d / "trace.csv");
  EXPECT_EQ(csv.num(0, "theta_R1"), 0.0);
  EXPECT_EQ(csv.num(0, "theta_R2"), 0.5);
  EXPECT_EQ(csv.num(0, "theta_R3"), -2.25);
  // The off-axis point of R3 starts behind its centre (ℓ = 0.02 at −2.25 rad), so the
  // law, which drives that point, sees another start than the spec's.
  const fs::path d0 = fresh_dir("set0");
  ASSERT_LE(ltlc("simulate -q " + kSpec + " -o " + d0.string() + " --set horizon=0.5").status, 1);
  EXPECT_NE(read_json(d / "summary.json").at("phi_initial"),
            read_json(d0 / "summary.json").at("phi_initial"));
}

TEST(UnicycleHeading, BadHeadingOverridesAreErrorsAndWriteNothing) {
  const std::string swap2 = std::string(LTLC_SOURCE_DIR) + "/specs/swap2.ltlc";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {kSpec + " --set heading.R9=0", "no robot 'R9' in the spec (in 'heading.R9')"},
      {swap2 + " --set heading.R1=0", "robot 'R1' has no heading: it is holonomic"},
      {kSpec + " --set heading.R1=north", "is not a number (an angle in radians): 'north'"},
      {kSpec + " --set heading.R1=", "is not a number"},
      {kSpec + " --set heading.R1=1e999", "is out of range"},
      {kSpec + " --set heading.R1=inf", "is out of range"},
      {kSpec + " --set heading.R1=nan", "is out of range"},
      // Facing the wall from (−1.42, 0): the point's disk, radius 0.07 around (−1.44, 0),
      // reaches 1.51 > 1.5 (facing the goal, 1.47, is fine).
      {kSpec + " --set start.R1=-1.42,0 --set heading.R1=3.14159",
       "the off-axis point of robot 'R1'"},
      // R2's point turned towards R1: centres 0.2 apart, points 0.2 − 0.02 − 0.02 = 0.16
      // is fine; moved 0.15 apart it is 0.11 < 0.14.
      {kSpec + " --set start.R2=-0.95,0.1 --set heading.R2=3.14159 --set heading.R1=0",
       "overlaps the disk of robot 'R1'"},
  };
  for (const auto& [args, message] : cases) {
    SCOPED_TRACE(args);
    const fs::path d = fresh_dir("bad-set");
    Result r = ltlc("simulate -q " + args + " -o " + d.string());
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("[bad-override]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(d));
  }
}

TEST(UnicycleHeading, BadSweepHeadingOptionsAreErrors) {
  const std::string swap2 = std::string(LTLC_SOURCE_DIR) + "/specs/swap2.ltlc";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {kSpec + " --heading-range 1,0", "--heading-range [1, 0) has min > max"},
      {kSpec + " --heading-range=-4,4", "is wider than 2 pi"},
      {kSpec + " --heading-range 0,1,2", "--heading-range expects LO,HI"},
      {kSpec + " --heading-range a,1", "--heading-range expects LO,HI"},
      {kSpec + " --headings range", "--headings range needs --heading-range LO,HI"},
      {swap2 + " --heading-range 0,1", "no robot of the spec has a heading"},
  };
  for (const auto& [args, message] : cases) {
    SCOPED_TRACE(args);
    const fs::path d = fresh_dir("bad-sweep");
    Result r = ltlc("sweep -q " + args + " --samples 2 -o " + d.string());
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("[sweep-bad-option]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(d / "runs.jsonl"));
  }
}

// The sweep's samples against separate commands: `ltlc run` of each written sample spec
// and `ltlc simulate --set start.R=x,y --set heading.R=θ` of its runs.jsonl values give
// the sweep's numbers exactly; the files do not depend on -j.
TEST(UnicycleHeading, SweepSamplesHeadingsThatRunAndSimulateReproduce) {
  const fs::path d = fresh_dir("sweep");
  const std::string common = "sweep -q " + kSpec + " --samples 3 --seed 5 --set horizon=2 " +
                             "--min-separation 0.2 --keep-specs -o ";
  Result sw = ltlc(common + (d / "j2").string() + " -j 2");
  ASSERT_LE(sw.status, 1) << sw.out;
  Result sw1 = ltlc(common + (d / "j1").string() + " -j 1");
  ASSERT_LE(sw1.status, 1) << sw1.out;
  EXPECT_EQ(ltlc::test::read_file(d / "j2" / "runs.jsonl"),
            ltlc::test::read_file(d / "j1" / "runs.jsonl"));
  const std::vector<nlohmann::json> lines = read_lines(d / "j2" / "runs.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  const std::vector<std::string> robots = {"R1", "R2", "R3", "R4"};
  std::vector<double> first_headings;
  for (const nlohmann::json& line : lines) {
    const std::uint64_t i = line.at("sample").get<std::uint64_t>();
    SCOPED_TRACE("sample " + std::to_string(i));
    const std::vector<double> start = line.at("start").get<std::vector<double>>();
    const std::vector<double> heading = line.at("heading").get<std::vector<double>>();
    ASSERT_EQ(heading.size(), 4u);
    for (double th : heading) {
      EXPECT_GE(th, -3.141592653589793);
      EXPECT_LT(th, 3.141592653589793);
    }
    if (first_headings.empty()) {
      first_headings = heading;
    } else {
      EXPECT_NE(first_headings, heading);
    }
    const std::string name = "sample_" + std::to_string(i) + ".ltlc";
    const fs::path spec = d / "j2" / "samples" / name;
    ASSERT_TRUE(fs::exists(spec));
    if (line.at("outcome") != "converged") {
      EXPECT_EQ(ltlc::test::read_file(d / "j2" / "failures" / name), ltlc::test::read_file(spec));
    }
    const fs::path rd = d / ("run" + std::to_string(i));
    Result run = ltlc("run -q " + spec.string() + " -o " + rd.string());
    EXPECT_LE(run.status, 1) << run.out;
    expect_same_run(read_json(rd / "summary.json"), line);
    // The run starts at the sampled heading.
    const Csv csv = read_csv(rd / "trace.csv");
    // (trace.csv prints 9 significant digits.)
    for (std::size_t q = 0; q < 4; ++q)
      EXPECT_NEAR(csv.num(0, "theta_" + robots[q]), heading[q], 1e-8 * (1 + std::abs(heading[q])));

    std::string sets = " --set horizon=2";
    for (std::size_t q = 0; q < 4; ++q) {
      sets += " --set start." + robots[q] + "=" + exact(start[2 * q]) + "," +
              exact(start[2 * q + 1]) + " --set heading." + robots[q] + "=" + exact(heading[q]);
    }
    const fs::path sd = d / ("sim" + std::to_string(i));
    Result sim = ltlc("simulate -q " + kSpec + " -o " + sd.string() + sets);
    EXPECT_LE(sim.status, 1) << sim.out;
    expect_same_run(read_json(sd / "summary.json"), line);
  }
}

}  // namespace
