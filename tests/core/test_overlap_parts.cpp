// polygon_overlap's optional parts (OverlapParts): leaving out the chord midpoint or the normal
// extent changes nothing else to the bit, on random overlapping pairs of the study's shapes.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "core/overlap.hpp"
#include "core/shape.hpp"

namespace polydem {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(Vec2 a, Vec2 b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y); }

TEST(OverlapParts, LeftOutPartsChangeNoOtherFieldOnFiveThousandRandomPairs) {
  const std::vector<Vec2> a = {{0, 0}, {2.4, -0.3}, {3.2, 1.2}, {1.8, 2.6}, {-0.2, 1.6}};
  const std::vector<Vec2> b = {{0, 0}, {2.0, -0.4}, {3.4, 0.4}, {3.6, 1.6}, {1.6, 2.2}, {0.2, 1.4}};
  const Shape shapes[2] = {make_shape("A", a, 1e-3), make_shape("B", b, 0.8e-3)};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int overlapping = 0;
  for (int n = 0; n < 5000; ++n) {
    const Shape& sa = shapes[n % 2];
    const Shape& sb = shapes[(n / 2) % 2];
    const Vec2 at{0.03 + 0.01 * unit(rng), 0.05 * unit(rng)};
    const Vec2 shift =
        rotate({(sa.radius + sb.radius) * (0.4 + 0.5 * unit(rng)), 0.0}, 2 * kPi * unit(rng));
    const double ta = 2 * kPi * unit(rng), tb = 2 * kPi * unit(rng);
    std::vector<Vec2> pa, pb;
    for (const Vec2& v : sa.vertices) pa.push_back(at + rotate(v, ta));
    for (const Vec2& v : sb.vertices) pb.push_back(at + shift + rotate(v, tb));
    Overlap all, none;
    const bool hit = polygon_overlap(pa.data(), 5, pb.data(), 6, all);
    ASSERT_EQ(hit, polygon_overlap(pa.data(), 5, pb.data(), 6, none, 0u));
    if (!hit) continue;
    ++overlapping;
    EXPECT_TRUE(same_bits(all.area, none.area));
    EXPECT_TRUE(same_bits(all.centroid, none.centroid));
    EXPECT_TRUE(same_bits(all.normal, none.normal));
    EXPECT_TRUE(same_bits(all.chord, none.chord));
    EXPECT_TRUE(same_bits(none.chord_midpoint, none.centroid));
    EXPECT_EQ(none.normal_extent, 0.0);
    Overlap midpoint, extent;
    ASSERT_TRUE(polygon_overlap(pa.data(), 5, pb.data(), 6, midpoint, kChordMidpoint));
    ASSERT_TRUE(polygon_overlap(pa.data(), 5, pb.data(), 6, extent, kNormalExtent));
    EXPECT_TRUE(same_bits(all.chord_midpoint, midpoint.chord_midpoint));
    EXPECT_TRUE(same_bits(all.normal_extent, extent.normal_extent));
  }
  EXPECT_GT(overlapping, 2000);
}

}  // namespace
}  // namespace polydem
