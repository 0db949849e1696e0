#pragma once
// A cheap proof that two convex polygons are apart: an edge of one whose line has every vertex of
// the other outside it (the separating axis theorem; Box2D's b2FindMaxSeparation). A neighbour
// pair that is apart on one step is usually apart along the same edge on the next, so the pair
// loop keeps the edge found (one byte per pair) and tries it first: a few cross products instead
// of polygon_overlap. The test is only a sufficient condition checked with a margin far above
// round-off, so whenever it holds polygon_overlap would have returned false: results do not
// depend on what is cached (thread count, restarts, rebuilt lists), only the work does.
#include <cstdint>

#include "core/vec2.hpp"

namespace polydem {

// 0: none; 1 + e: edge e (from vertex e to e + 1) of a; 1 + kMaxVertices + e: edge e of b.
using SeparatingEdge = std::uint8_t;
constexpr SeparatingEdge kNoSeparatingEdge = 0;

// True when the line of edge `edge` has every vertex of the other polygon on its outer side by
// more than the margin (1e-9 of the edge's length plus 1e-12 of the coordinates' size, both some
// million times the round-off of polygon_overlap): the polygons are then disjoint and
// polygon_overlap(a, b) returns false. False for kNoSeparatingEdge or an edge index beyond the
// polygon's count.
bool separated_by(const Vec2* a, int na, const Vec2* b, int nb, SeparatingEdge edge);

// The edge of a or b whose line separates them the most (the largest least distance of the other
// polygon's vertices outside it), if that passes separated_by; else kNoSeparatingEdge.
SeparatingEdge find_separating_edge(const Vec2* a, int na, const Vec2* b, int nb);

}  // namespace polydem
