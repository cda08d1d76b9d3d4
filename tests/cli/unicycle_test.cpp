// specs/loizou2004_unicycle.ltlc end to end, as a user runs it (docs/control.md, "Unicycle
// robots"): simulate converges, `ltlc check --spec` passes, the figures draw headings, and
// an independent reading of trace.csv confirms what the simulator claims: the bodies never
// touch and the centres only move along their headings (ẋ sin θ − ẏ cos θ ≈ 0).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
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
  double min_pair = std::numeric_limits<double>::infinity(), lateral = 0, speed = 0;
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
    }
  }
  EXPECT_GT(min_pair, 0.0) << "bodies touch";
  EXPECT_GT(speed, 0.1);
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

}  // namespace
