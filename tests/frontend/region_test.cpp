// Regions (docs/spec-language.md, "Regions"): the signed distance and membership of
// Region (the interpreter) and of the runtime (runtime/ltlc_runtime.h, what the closed
// loop and the generated code evaluate), against independent computations on random
// simple polygons: a winding number for inside, dense sampling of the edges for the
// distance, a grid for the centroid.  And the spec side: parsing, checks, JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "frontend/spec.h"
#include "frontend/spec_json.h"
#include "frontend/spec_parse.h"
#include "runtime/ltlc_runtime.h"

namespace ltlc::spec {
namespace {

// The winding number of the polygon around p (Sunday's crossing-with-direction rule): a
// different algorithm from the even-odd ray count of Region and the runtime.
int winding_number(const std::vector<Point>& v, Point p) {
  int w = 0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Point a = v[i], b = v[(i + 1) % n];
    const double side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
    if (a.y <= p.y) {
      if (b.y > p.y && side > 0) ++w;
    } else if (b.y <= p.y && side < 0) {
      --w;
    }
  }
  return w;
}

// Distance to the boundary by sampling every edge at `per_edge` points.
double sampled_distance(const std::vector<Point>& v, Point p, int per_edge) {
  double best = INFINITY;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Point a = v[i], b = v[(i + 1) % n];
    for (int k = 0; k <= per_edge; ++k) {
      const double t = static_cast<double>(k) / per_edge;
      best =
          std::min(best, std::hypot(p.x - (a.x + t * (b.x - a.x)), p.y - (a.y + t * (b.y - a.y))));
    }
  }
  return best;
}

// A random simple polygon: star-shaped around the origin (sorted angles, random radii),
// so non-convex in general; reversed half of the time (either orientation is allowed).
std::vector<Point> random_polygon(std::mt19937_64& rng, std::size_t n) {
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi), radius(0.2, 1.0);
  std::vector<double> a(n);
  for (double& t : a) t = angle(rng);
  std::sort(a.begin(), a.end());
  std::vector<Point> v;
  for (double t : a) {
    const double r = radius(rng);
    v.push_back({0.3 + r * std::cos(t), -0.2 + r * std::sin(t)});
  }
  if (rng() % 2) std::reverse(v.begin(), v.end());
  return v;
}

runtime::ObserverRegion runtime_region(const Region& g, std::vector<runtime::ObserverVertex>& vs) {
  runtime::ObserverRegion r{g.center.x, g.center.y, g.radius, 0, 0};
  if (g.shape == RegionShape::Polygon) {
    vs.clear();
    for (const Point& p : g.vertices) vs.push_back({p.x, p.y});
    r.num_vertices = static_cast<std::uint32_t>(vs.size());
    r.radius = 0;
  }
  return r;
}

TEST(Region, PolygonSignedDistanceAgreesWithWindingNumberAndSampling) {
  std::mt19937_64 rng(7);
  // Points around the polygons' centre (0.3, -0.2), a quarter of them inside.
  std::uniform_real_distribution<double> px(-0.9, 1.5), py(-1.4, 1.0);
  std::size_t inside = 0, outside = 0;
  for (int poly = 0; poly < 100; ++poly) {
    Region g;
    g.shape = RegionShape::Polygon;
    g.vertices = random_polygon(rng, 3 + rng() % 12);
    std::vector<runtime::ObserverVertex> vs;
    const runtime::ObserverRegion r = runtime_region(g, vs);
    for (int k = 0; k < 40; ++k) {
      const Point p{px(rng), py(rng)};
      const double d = g.signed_distance(p);
      const bool in = winding_number(g.vertices, p) != 0;
      ASSERT_EQ(d <= 0, in) << "polygon " << poly << " point (" << p.x << ", " << p.y << ")";
      ASSERT_EQ(g.contains(p), in);
      (in ? inside : outside)++;
      // Sampling never finds a closer boundary point, and finds one within half a step.
      const int per_edge = 400;
      const double s = sampled_distance(g.vertices, p, per_edge);
      ASSERT_LE(std::fabs(d), s + 1e-12);
      ASSERT_GE(std::fabs(d), s - 2.0 / per_edge);  // edges are shorter than 2
      // The runtime computes the same number.
      ASSERT_NEAR(runtime::region_signed_distance<double>(r, vs.data(), p.x, p.y), d, 1e-12);
    }
  }
  EXPECT_GT(inside, 300u);  // both sides are exercised (443 with this seed)
  EXPECT_GT(outside, 300u);
}

TEST(Region, BoundaryPointsAreInside) {
  Region g;
  g.shape = RegionShape::Polygon;
  g.vertices = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  for (const Point p : {Point{0, 0}, Point{1, 0}, Point{2, 0.5}, Point{1, 1}, Point{0, 0.25}}) {
    EXPECT_EQ(g.signed_distance(p), 0.0) << p.x << ", " << p.y;
    EXPECT_TRUE(g.contains(p));
  }
  EXPECT_DOUBLE_EQ(g.signed_distance({1, 0.5}), -0.5);
  EXPECT_DOUBLE_EQ(g.signed_distance({3, 0.5}), 1.0);
  EXPECT_DOUBLE_EQ(g.signed_distance({3, 2}), std::sqrt(2.0));
  Region c;
  c.center = {1, 1};
  c.radius = 0.5;
  EXPECT_EQ(c.signed_distance({1.5, 1}), 0.0);
  EXPECT_TRUE(c.contains({1, 1.5}));
  EXPECT_DOUBLE_EQ(c.signed_distance({1, 1}), -0.5);
  EXPECT_DOUBLE_EQ(c.signed_distance({4, 5}), 4.5);
  std::vector<runtime::ObserverVertex> vs;
  const runtime::ObserverRegion r = runtime_region(c, vs);
  EXPECT_DOUBLE_EQ(runtime::region_signed_distance<double>(r, vs.data(), 4.0, 5.0), 4.5);
}

TEST(Region, CentroidAgreesWithAGrid) {
  std::mt19937_64 rng(11);
  for (int poly = 0; poly < 20; ++poly) {
    Region g;
    g.shape = RegionShape::Polygon;
    g.vertices = random_polygon(rng, 3 + rng() % 10);
    double sx = 0, sy = 0, count = 0;
    const int n = 600;
    const double h = 3.0 / n;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const Point p{-1.5 + (i + 0.5) * h, -1.5 + (j + 0.5) * h};
        if (winding_number(g.vertices, p) == 0) continue;
        sx += p.x, sy += p.y, count += 1;
      }
    }
    const Point c = g.centre();
    EXPECT_NEAR(c.x, sx / count, 5e-3) << poly;
    EXPECT_NEAR(c.y, sy / count, 5e-3) << poly;
    EXPECT_NEAR(std::fabs(g.area()), count * h * h, 2e-2) << poly;
  }
}

std::optional<Spec> parse(const std::string& text, Diagnostics& d) {
  return parse_spec(std::make_shared<const SourceFile>("t.ltlc", text), d);
}

const char* kHeader =
    "task t\n"
    "workspace rectangle (-2, -1) (2, 1)\n"
    "robot R1 radius 0.05 start (0, 0) goal (1, 0)\n"
    "robot R2 radius 0.05 start (0, 0.5) goal (-1, 0.5)\n"
    "global g\n";

TEST(RegionSpec, ObserversAndCentresResolve) {
  Diagnostics d;
  auto s = parse(std::string(kHeader) +
                     "region L polygon (-1.5, -0.8) (-0.5, -0.8) (-0.5, 0) (-1, 0) (-1, 0.8) "
                     "(-1.5, 0.8)\n"
                     "region D disk center (1, 0.1) radius 0.3\n"
                     "controller c\n  moves R1\n  x(R1) = centre_x(L) + 0.1\n"
                     "  y(R1) = -2 centre_y(D)\n"
                     "observation o: in(R1, L) | dist(R2, D) < 0.1 & dist(R1, R2) > 0.2\n"
                     "formula G g & (c W o)\n",
                 d);
  ASSERT_TRUE(s.has_value()) << render_text(d);
  const Region& L = s->regions[0];
  const Point c = L.centre();
  const ControllerLaw& law = s->controllers[0];
  ASSERT_EQ(law.rows_b.size(), 2u);
  EXPECT_DOUBLE_EQ(law.rows_b[0], -(c.x + 0.1));
  EXPECT_DOUBLE_EQ(law.rows_b[1], 0.2);  // y(R1) + 2·0.1 = 0
  EXPECT_EQ(to_string(law.equations[0]), "x(R1) = centre_x(L) + 0.1");
  EXPECT_EQ(to_string(law.equations[1]), "y(R1) = -2 centre_y(D)");
  EXPECT_EQ(to_string(s->observers[0].expr),
            "in(R1, L) | (dist(R2, D) < 0.1 & dist(R1, R2) > 0.2)");
  const ObserverExpr& e = s->observers[0].expr;
  ASSERT_EQ(e.kind, ObserverExpr::Kind::Or);
  const Variable& v = e.children[1].children[0].constraint.terms[0].variable;
  EXPECT_EQ(v.kind, Variable::Kind::RegionDistance);
  EXPECT_EQ(v.other.index, 1u);
  const Variable& w = e.children[1].children[1].constraint.terms[0].variable;
  EXPECT_EQ(w.kind, Variable::Kind::RobotDistance);
  // R1 at (-1.2, -0.5) is in L; R2 at (1, 0.35) is 0.05 inside D, at (1, 0.6) 0.2 outside.
  std::vector<double> x{-1.2, -0.5, 1.0, 0.35};
  EXPECT_TRUE(evaluate(e, x, {}));
  x = {0, 0, 1.0, 0.35};
  EXPECT_TRUE(evaluate(e, x, {}));
  x = {0, 0, 1.0, 0.6};
  EXPECT_FALSE(evaluate(e, x, {}));
  EXPECT_NEAR(evaluate(v, std::vector<double>{0, 0, 1.0, 0.6}, {}), 0.2, 1e-15);
  EXPECT_NEAR(evaluate(v, std::vector<double>{0, 0, 1.0, 0.35}, {}), -0.05, 1e-15);

  // The JSON form round-trips (regions, in(), dist to a region, centres).
  const std::string j = spec_to_json(*s);
  Diagnostics d2;
  auto back = spec_from_json(std::make_shared<const SourceFile>("t.json", j), d2);
  ASSERT_TRUE(back.has_value()) << render_text(d2);
  EXPECT_EQ(spec_to_json(*back), j);
  EXPECT_EQ(back->controllers[0].rows_b, law.rows_b);
  EXPECT_EQ(to_string(back->observers[0].expr), to_string(e));
  ASSERT_EQ(back->regions.size(), 2u);
  EXPECT_EQ(back->regions[0].vertices, L.vertices);
}

std::vector<std::string> codes(const std::string& body) {
  Diagnostics d;
  parse(std::string(kHeader) + body, d);
  std::vector<std::string> out;
  for (const Diagnostic& x : d.items()) out.push_back(x.code);
  return out;
}

TEST(RegionSpec, BadRegionsAreReported) {
  const std::string tail =
      "controller c\n  moves R1\n  x(R1) = 0.2\nobservation o: x(R1) >= 0.3\n"
      "formula G g & (c W o)\n";
  using V = std::vector<std::string>;
  EXPECT_EQ(codes("region a polygon (0, 0) (1, 0)\n" + tail), V{"region-too-few-vertices"});
  EXPECT_EQ(codes("region a polygon (0, 0) (1, 1) (0.5, 0.5)\n" + tail), V{"region-zero-area"});
  EXPECT_EQ(codes("region a polygon (0, 0) (1, 0) (0, 0.5) (1, 0.5)\n" + tail),
            V{"region-self-intersecting"});
  // A vertex touching a non-adjacent edge, and an edge folding back on the previous one.
  EXPECT_EQ(codes("region a polygon (0, 0) (1, 0) (1, 1) (0.5, 0) (0, 1)\n" + tail),
            V{"region-self-intersecting"});
  EXPECT_EQ(codes("region a polygon (0, 0) (1, 0) (0.5, 0) (0.5, 0.5)\n" + tail),
            V{"region-self-intersecting"});
  EXPECT_EQ(codes("region a disk center (1.9, 0) radius 0.2\n" + tail),
            V{"region-outside-workspace"});
  // Touching the boundary is allowed.
  EXPECT_EQ(codes("region a disk center (1.8, 0) radius 0.2\n"
                  "region b polygon (-2, -1) (-1, -1) (-2, 1)\n" +
                  tail),
            V{});
  EXPECT_EQ(codes("region a disk center (0, 0) radius -1\n" + tail), V{"invalid-radius"});
  EXPECT_EQ(codes("region R2 disk center (0, 0) radius 0.1\n" + tail), V{"duplicate-name"});
  EXPECT_EQ(codes("region a disk center (0, 0) radius 0.1\n"
                  "controller c\n  moves R1\n  x(R1) = 0.2\nobservation o: in(R3, a)\n"
                  "formula G g & (c W o)\n"),
            V{"undeclared-robot"});
  EXPECT_EQ(codes("region a disk center (0, 0) radius 0.1\n"
                  "controller c\n  moves R1\n  x(R1) = centre_x(b)\nobservation o: in(R1, R2)\n"
                  "formula G g & (c W o)\n"),
            (V{"unknown-region", "unknown-region"}));
}

}  // namespace
}  // namespace ltlc::spec
