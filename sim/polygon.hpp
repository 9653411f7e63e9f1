#pragma once
// Planar geometry on the ground plane [m], world frame: points, simple polygons (footprints,
// vegetation patches) and the tests the world, the robot and the ground truth share.

#include <vector>

namespace ob::sim {

//! A point in the world (map) frame [m].
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

//! Point-in-polygon (even–odd), polygon in the same frame as p.
bool pointInPolygon(const std::vector<Vec2>& polygon, Vec2 p);
//! Area of a simple polygon [m²] (absolute value of the shoelace sum).
double polygonArea(const std::vector<Vec2>& polygon);
//! Proper crossing of segments ab and cd (touching end points do not count).
bool segmentsCross(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
//! Convex hull (counter-clockwise, no collinear points) of 2-D points (Andrew's monotone chain).
std::vector<Vec2> convexHull(std::vector<Vec2> points);
//! Separating-axis overlap test of two convex polygons.
bool convexOverlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b);
//! Distance [m] from p to the segment ab.
double segmentPointDistance(Vec2 a, Vec2 b, Vec2 p);
//! Distance between two convex polygons, 0 when they overlap.
double convexDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b);
//! Whether two simple polygons (convex or not) overlap: one contains a vertex of the other or
//! two edges cross (polygons that only touch along an edge may go either way).
bool polygonsIntersect(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

}  // namespace ob::sim
