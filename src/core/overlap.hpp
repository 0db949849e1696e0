#pragma once
// Narrow-phase contact geometry of the overlap-area penalty model (Matuttis & Chen 2014 ch. 7;
// Tillemans & Herrmann 1995). Pure functions of the two outlines in world coordinates: no
// state, no allocation, never NaN.
#include "core/vec2.hpp"

namespace polydem {

struct Overlap {
  double area = 0.0;   // overlap area (m^2)
  Vec2 centroid;       // centroid of the overlap polygon: the force point
  Vec2 normal;         // unit contact normal, pointing from polygon a towards polygon b
  double chord = 0.0;  // distance between the two boundary crossing points S1, S2 (m)
  // (S1 + S2) / 2: the line of the energy law's force (manual/physics.md, Contact law). The
  // centroid when there are no crossing points.
  Vec2 chord_midpoint;
  // The overlap's extent along the normal (m): the penetration depth of its deepest point, delta
  // for a face contact and for a vertex pushed delta into an edge alike.
  double normal_extent = 0.0;
};

// Overlap of two convex counter-clockwise polygons a (na vertices) and b (nb vertices).
// Returns false (and leaves `out` untouched) when they do not overlap with positive area.
// The normal is perpendicular to the chord S1S2 and oriented from a to b. When one polygon lies
// wholly inside the other (no crossing points) the normal is taken along the line between the
// two polygons' vertex means, and the chord is the overlap's extent perpendicular to it.
// Swapping a and b gives the same area, centroid, chord, chord midpoint and normal extent, and
// the opposite normal.
// `parts` may leave out what the caller does not read: without kChordMidpoint the chord midpoint
// is the centroid, without kNormalExtent the normal extent is 0; every other field is the same to
// the bit.
enum OverlapParts : unsigned { kChordMidpoint = 1, kNormalExtent = 2, kAllOverlapParts = 3 };
bool polygon_overlap(const Vec2* a, int na, const Vec2* b, int nb, Overlap& out,
                     unsigned parts = kAllOverlapParts);

// Overlap of a convex counter-clockwise polygon with the solid half-plane behind a wall line:
// the solid is { x : dot(x - point, inward) < 0 }, where `inward` is the unit normal of the
// wall pointing into the sample. The normal of the result points from the polygon into the
// wall (= -inward); the chord is the length of the wall line inside the polygon. A polygon wholly
// behind the wall (the line misses it) gets, as in polygon_overlap's containment case, its extent
// along the wall as the chord, so that area / chord stays finite.
bool halfplane_overlap(const Vec2* a, int na, Vec2 point, Vec2 inward, Overlap& out);

}  // namespace polydem
