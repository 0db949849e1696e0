// Shape construction: exact area properties of simple figures, the study's nine shapes, and
// every rejected outline.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "core/shape.hpp"
#include "util/error.hpp"

namespace polydem {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Shoelace area of the outline as given (counter-clockwise positive), in long double so that
// it is independent of the library's arithmetic.
double shoelace_area(const std::vector<Vec2>& v) {
  long double twice = 0.0L;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2 p = v[i], q = v[(i + 1) % v.size()];
    twice += static_cast<long double>(p.x) * q.y - static_cast<long double>(q.x) * p.y;
  }
  return static_cast<double>(twice / 2.0L);
}

// Polar moment about the centroid by the parallel-axis theorem, in long double:
// J_c = J_origin - A |C|^2 (an independent route to the library's re-centred formula).
double polar_moment_parallel_axis(const std::vector<Vec2>& v) {
  long double area2 = 0, mx = 0, my = 0, j = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const long double x0 = v[i].x, y0 = v[i].y;
    const long double x1 = v[(i + 1) % v.size()].x, y1 = v[(i + 1) % v.size()].y;
    const long double c = x0 * y1 - x1 * y0;
    area2 += c;
    mx += (x0 + x1) * c;
    my += (y0 + y1) * c;
    j += c * (x0 * x0 + x0 * x1 + x1 * x1 + y0 * y0 + y0 * y1 + y1 * y1);
  }
  const long double area = area2 / 2, cx = mx / (3 * area2), cy = my / (3 * area2);
  return static_cast<double>(j / 12 - area * (cx * cx + cy * cy));
}

Vec2 vertex_centroid_moment(const Shape& shape) {
  Vec2 moment;
  for (size_t i = 0; i < shape.vertices.size(); ++i) {
    const Vec2 p = shape.vertices[i], q = shape.vertices[(i + 1) % shape.vertices.size()];
    moment += (p + q) * cross(p, q);
  }
  return moment / (6.0 * shape.area);
}

void expect_shape_error(const std::function<void()>& make, const std::string& name,
                        const std::string& fragment) {
  try {
    make();
    ADD_FAILURE() << "no error; expected one containing '" << fragment << "'";
  } catch (const Error& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("shape " + name + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

TEST(Shape, UnitSquareHasUnitAreaCentredVerticesAndPolarMomentOneSixth) {
  const Shape s = make_shape("sq", {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_EQ(s.name, "sq");
  EXPECT_DOUBLE_EQ(s.area, 1.0);
  EXPECT_DOUBLE_EQ(s.polar_moment, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(s.radius, std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(s.min_width, 1.0);
  ASSERT_EQ(s.vertices.size(), 4u);
  EXPECT_EQ(s.vertices[0], Vec2(-0.5, -0.5));
  EXPECT_EQ(s.vertices[2], Vec2(0.5, 0.5));
}

TEST(Shape, RectanglePolarMomentIsABTimesASquaredPlusBSquaredOverTwelve) {
  const double a = 3.0, b = 0.5, x0 = 10.0, y0 = -7.0;
  const Shape s = make_shape("rect", {{x0, y0}, {x0 + a, y0}, {x0 + a, y0 + b}, {x0, y0 + b}});
  EXPECT_NEAR(s.area, a * b, 1e-14);
  EXPECT_NEAR(s.polar_moment, a * b * (a * a + b * b) / 12.0, 1e-14);
  EXPECT_NEAR(s.radius, std::hypot(a / 2, b / 2), 1e-14);
  EXPECT_NEAR(s.min_width, b, 1e-14);
  EXPECT_NEAR(s.vertices[0].x, -a / 2, 1e-14);
  EXPECT_NEAR(s.vertices[0].y, -b / 2, 1e-14);
}

TEST(Shape, RightTriangleCentroidAtThirdsAndPolarMomentABTimesSumOfSquaresOver36) {
  const double a = 3.0, b = 4.0;
  const Shape s = make_shape("tri", {{0, 0}, {a, 0}, {0, b}});
  EXPECT_DOUBLE_EQ(s.area, a * b / 2);
  // About the centroid: Ix = a b^3 / 36, Iy = b a^3 / 36.
  EXPECT_NEAR(s.polar_moment, a * b * (a * a + b * b) / 36.0, 1e-13);
  // The centroid (a/3, b/3) is the new origin.
  EXPECT_NEAR(s.vertices[0].x, -a / 3, 1e-15);
  EXPECT_NEAR(s.vertices[0].y, -b / 3, 1e-15);
  // Smallest width: the altitude onto the hypotenuse, a b / sqrt(a^2 + b^2) = 2.4.
  EXPECT_NEAR(s.min_width, 2.4, 1e-14);
  // Farthest vertex from the centroid: (0, b), at (-a/3, 2b/3).
  EXPECT_NEAR(s.radius, std::hypot(a / 3, 2 * b / 3), 1e-14);
}

TEST(Shape, RegularHexagonAreaPolarMomentAndWidthAreExact) {
  const double r = 2.0;
  const Shape s = make_regular_shape("hex", 6, r);
  EXPECT_NEAR(s.area, 1.5 * std::sqrt(3.0) * r * r, 1e-14 * r * r);
  EXPECT_NEAR(s.polar_moment, 5.0 * std::sqrt(3.0) / 8.0 * std::pow(r, 4), 1e-13);
  EXPECT_NEAR(s.min_width, std::sqrt(3.0) * r, 1e-14);
  EXPECT_DOUBLE_EQ(s.radius, r);
  EXPECT_EQ(s.vertices[0], Vec2(r, 0.0));

  // The same hexagon given by hand, shifted: same properties.
  std::vector<Vec2> shifted;
  for (const Vec2& p : s.vertices) shifted.push_back(p + Vec2{5.0, 3.0});
  const Shape t = make_shape("hex2", shifted);
  EXPECT_NEAR(t.area, s.area, 1e-13);
  EXPECT_NEAR(t.polar_moment, s.polar_moment, 1e-12);
}

TEST(Shape, RegularPolygonPolarMomentMatchesClosedFormForEveryVertexCount) {
  // n triangles of apex angle 2 pi / n: J = n R^4 sin(2 pi/n) (2 + cos(2 pi/n)) / 12.
  for (int n = kMinVertices; n <= kMaxVertices; ++n) {
    const double r = 0.7, theta = 2 * kPi / n;
    const Shape s = make_regular_shape("ngon", n, r);
    EXPECT_NEAR(s.area, 0.5 * n * r * r * std::sin(theta), 1e-14) << n;
    EXPECT_NEAR(s.polar_moment, n * std::pow(r, 4) * std::sin(theta) * (2 + std::cos(theta)) / 12,
                1e-14)
        << n;
    // Width: 2 R cos(pi/n) for even n (edge to opposite edge), R (1 + cos(pi/n)) for odd n.
    const double width = n % 2 == 0 ? 2 * r * std::cos(kPi / n) : r * (1 + std::cos(kPi / n));
    EXPECT_NEAR(s.min_width, width, 1e-14) << n;
    EXPECT_EQ(s.vertices.size(), static_cast<size_t>(n));
  }
}

struct StudyShape {
  const char* name;
  std::vector<Vec2> millimetres;
  double scale;
};

const std::vector<Vec2> kTypeA = {{0, 0}, {2.4, -0.3}, {3.2, 1.2}, {1.8, 2.6}, {-0.2, 1.6}};
const std::vector<Vec2> kTypeB = {{0, 0},     {2.0, -0.4}, {3.4, 0.4},
                                  {3.6, 1.6}, {1.6, 2.2},  {0.2, 1.4}};
const std::vector<Vec2> kTypeC = {{0, 0}, {2.6, 0.2}, {2.2, 2.4}, {-0.2, 1.8}};

std::vector<StudyShape> study_shapes() {
  return {{"A10", kTypeA, 1.0e-3}, {"A08", kTypeA, 0.8e-3}, {"A06", kTypeA, 0.6e-3},
          {"B10", kTypeB, 1.0e-3}, {"B08", kTypeB, 0.8e-3}, {"B06", kTypeB, 0.6e-3},
          {"C10", kTypeC, 1.0e-3}, {"C08", kTypeC, 0.8e-3}, {"C06", kTypeC, 0.6e-3}};
}

void expect_matches_independent_formulas(const Shape& s, const std::vector<Vec2>& given,
                                         double scale) {
  std::vector<Vec2> scaled;
  for (const Vec2& p : given) scaled.push_back(p * scale);
  const double area = shoelace_area(scaled);
  ASSERT_GT(area, 0.0) << s.name << " is listed counter-clockwise";
  EXPECT_NEAR(s.area, area, 1e-12 * area) << s.name;
  const double polar = polar_moment_parallel_axis(scaled);
  EXPECT_NEAR(s.polar_moment, polar, 1e-11 * polar) << s.name;
  const Vec2 residual = vertex_centroid_moment(s);
  EXPECT_LT(norm(residual), 1e-14 * s.radius) << s.name << ": centroid is the origin";
  EXPECT_GT(s.min_width, 0.0);
  EXPECT_LE(s.min_width, 2 * s.radius);
}

TEST(Shape, StudyShapesLoadWithAreasOfTheShoelaceFormula) {
  for (const StudyShape& study : study_shapes()) {
    std::vector<std::string> warnings;
    const Shape s = make_shape(study.name, study.millimetres, study.scale, &warnings);
    EXPECT_TRUE(warnings.empty()) << study.name;
    expect_matches_independent_formulas(s, study.millimetres, study.scale);
  }
  // Spot value by hand: 2 A = 0 + 3.84 + 6.16 + 3.40 + 0 = 13.4 mm^2, so A10 is 6.7 mm^2.
  const Shape a10 = make_shape("A10", kTypeA, 1e-3);
  EXPECT_NEAR(a10.area, 6.7e-6, 1e-18);
}

// The deck of the study, when the shared folder is beside the repository.
TEST(Shape, StudyShapesDeckLoadsEveryShape) {
  std::ifstream deck(std::string(POLYDEM_SOURCE_DIR) + "/../shared/decks/shapes.in");
  if (!deck) GTEST_SKIP() << "shared/decks/shapes.in not beside the repository";
  std::string line;
  int loaded = 0;
  while (std::getline(deck, line)) {
    std::istringstream words(line);
    std::string command, name, keyword;
    if (!(words >> command) || command != "shape") continue;
    words >> name >> keyword;
    ASSERT_EQ(keyword, "vertices") << line;
    std::vector<double> numbers;
    std::string word;
    double scale = 1.0;
    while (words >> word) {
      if (word == "scale") {
        words >> scale;
        break;
      }
      numbers.push_back(std::stod(word));
    }
    ASSERT_EQ(numbers.size() % 2, 0u) << line;
    std::vector<Vec2> vertices;
    for (size_t i = 0; i < numbers.size(); i += 2) vertices.push_back({numbers[i], numbers[i + 1]});
    const Shape s = make_shape(name, vertices, scale);
    expect_matches_independent_formulas(s, vertices, scale);
    ++loaded;
  }
  EXPECT_EQ(loaded, 9);
}

TEST(Shape, ScaleMultipliesLengthsAreaBySquareAndPolarMomentByFourthPower) {
  const Shape unit = make_shape("B", kTypeB, 1.0);
  const Shape scaled = make_shape("B", kTypeB, 0.6e-3);
  const double s = 0.6e-3;
  EXPECT_NEAR(scaled.area, unit.area * s * s, 1e-14 * unit.area * s * s);
  EXPECT_NEAR(scaled.polar_moment, unit.polar_moment * std::pow(s, 4),
              1e-13 * unit.polar_moment * std::pow(s, 4));
  EXPECT_NEAR(scaled.radius, unit.radius * s, 1e-15 * unit.radius * s);
  EXPECT_NEAR(scaled.min_width, unit.min_width * s, 1e-15 * unit.min_width * s);
}

TEST(Shape, ClockwiseInputIsReorderedCounterClockwiseWithAWarning) {
  std::vector<Vec2> clockwise(kTypeC.rbegin(), kTypeC.rend());
  std::vector<std::string> warnings;
  const Shape s = make_shape("C10", clockwise, 1e-3, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "shape C10: vertices were clockwise; reordered counter-clockwise");
  const Shape ccw = make_shape("C10", kTypeC, 1e-3);
  EXPECT_NEAR(s.area, ccw.area, 1e-12 * ccw.area);
  EXPECT_NEAR(s.polar_moment, ccw.polar_moment, 1e-12 * ccw.polar_moment);
  EXPECT_GT(shoelace_area(s.vertices), 0.0);
  // The first vertex given stays first.
  EXPECT_NEAR(s.vertices[0].x, ccw.vertices[3].x, 1e-18);
  EXPECT_NEAR(s.vertices[0].y, ccw.vertices[3].y, 1e-18);
  // Without a warnings list the reorder is silent.
  EXPECT_NO_THROW(make_shape("C10", clockwise, 1e-3));
}

TEST(Shape, TooFewOrTooManyVerticesAreErrors) {
  expect_shape_error([] { make_shape("two", {{0, 0}, {1, 0}}); }, "two", "2 vertices");
  expect_shape_error([] { make_shape("none", {}); }, "none", "0 vertices");
  std::vector<Vec2> many;
  for (int k = 0; k < 17; ++k)
    many.push_back({std::cos(2 * kPi * k / 17), std::sin(2 * kPi * k / 17)});
  expect_shape_error([&] { make_shape("many", many); }, "many", "17 vertices");
  many.pop_back();
  EXPECT_NO_THROW(make_shape("sixteen", many));
}

TEST(Shape, RepeatedVerticesExactOrWithinRelativeTolerance) {
  expect_shape_error(
      [] {
        make_shape("dup", {{0, 0}, {1, 0}, {1, 0}, {0, 1}});
      },
      "dup", "vertices 2 and 3 are the same point");
  // Closing the outline by repeating the first vertex is a repeat too.
  expect_shape_error(
      [] {
        make_shape("closed", {{0, 0}, {1, 0}, {0, 1}, {0, 0}});
      },
      "closed", "vertices 1 and 4");
  // 1e-13 of the size apart: the same vertex.
  expect_shape_error(
      [] {
        make_shape("near", {{0, 0}, {1, 0}, {1, 1e-13}, {1, 1}, {0, 1}});
      },
      "near", "vertices 2 and 3");
  expect_shape_error(
      [] {
        make_shape("same", {{1, 1}, {1, 1}, {1, 1}});
      },
      "same", "the same point");
}

TEST(Shape, CollinearVerticesAreErrors) {
  expect_shape_error(
      [] {
        make_shape("line", {{0, 0}, {1, 1}, {3, 3}});
      },
      "line", "all vertices are collinear");
  expect_shape_error(
      [] {
        make_shape("line4", {{0, 0}, {2, 0}, {1, 0}, {3, 0}});
      },
      "line4", "all vertices are collinear");
  expect_shape_error(
      [] {
        make_shape("mid", {{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}});
      },
      "mid", "vertices 1, 2, 3 are collinear (remove vertex 2)");
}

TEST(Shape, NonConvexOutlineNamesTheReflexVertex) {
  // An arrow head: vertex 3 (1, 0.5) points inwards.
  expect_shape_error(
      [] {
        make_shape("dart", {{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}});
      },
      "dart", "not convex at vertex 3");
  // The same outline clockwise: still vertex 3 of the list as given.
  expect_shape_error(
      [] {
        make_shape("dart", {{0, 2}, {2, 2}, {1, 0.5}, {2, 0}, {0, 0}});
      },
      "dart", "not convex at vertex 3");
  // A bow tie crosses itself.
  expect_shape_error(
      [] {
        make_shape("bowtie", {{0, 0}, {1, 1}, {1, 0}, {0, 1}});
      },
      "bowtie", "crosses itself");
  // A pentagram turns the same way at every vertex but winds twice.
  std::vector<Vec2> star;
  for (int k = 0; k < 5; ++k)
    star.push_back({std::cos(4 * kPi * k / 5), std::sin(4 * kPi * k / 5)});
  expect_shape_error([&] { make_shape("star", star); }, "star", "crosses itself");
}

TEST(Shape, NonFiniteNumbersAndNonPositiveScaleAreErrors) {
  expect_shape_error(
      [] {
        make_shape("nan", {{0, 0}, {NAN, 0}, {0, 1}});
      },
      "nan", "vertex 2 is not a finite number");
  expect_shape_error(
      [] {
        make_shape("inf", {{0, 0}, {1, 0}, {0, INFINITY}});
      },
      "inf", "vertex 3 is not a finite number");
  expect_shape_error(
      [] {
        make_shape("big", {{0, 0}, {1e300, 0}, {0, 1e300}}, 1e10);
      },
      "big", "overflows");
  for (double scale : {0.0, -1e-3, double(NAN), double(INFINITY)}) {
    expect_shape_error(
        [&] {
          make_shape("s", {{0, 0}, {1, 0}, {0, 1}}, scale);
        },
        "s", "scale must be positive");
  }
}

TEST(Shape, RegularShapeNeedsThreeToSixteenVerticesAndPositiveRadius) {
  expect_shape_error([] { make_regular_shape("r", 2, 1.0); }, "r", "3 to 16 vertices (got 2)");
  expect_shape_error([] { make_regular_shape("r", 17, 1.0); }, "r", "(got 17)");
  expect_shape_error([] { make_regular_shape("r", 5, 0.0); }, "r", "radius must be positive");
  expect_shape_error([] { make_regular_shape("r", 5, -2.0); }, "r", "radius must be positive");
  expect_shape_error([] { make_regular_shape("r", 5, NAN); }, "r", "radius must be positive");
}

}  // namespace
}  // namespace polydem
