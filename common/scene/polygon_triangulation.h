// SPDX-License-Identifier: Apache-2.0
#pragma once
// Polygons (OBJ faces of more than three vertices) split into triangles by ear clipping
// (Eberly, "Triangulation by Ear Clipping", Geometric Tools 2002), so that a concave polygon
// is covered exactly: a fan from the first vertex draws triangles outside it.
//
// The polygon is projected onto the plane of its Newell normal (Sutherland, Sproull and
// Schumacker 1974), the area-weighted normal that exists for any polygon, planar or not, and
// triangulated there; the triangles keep the 3D positions and the polygon's winding. A
// convex polygon gets exactly the fan from its first vertex, as before. A polygon with no
// ear left (self-intersecting, or all its points on one line) has its remaining vertices
// fanned: always n - 2 triangles, so triangle ids stay countable before triangulating.
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace rvr {

// Appends `corners.size() - 2` triangles to `out`, each three indices into `corners`.
// Needs at least three corners.
void triangulate_polygon(std::span<const glm::vec3> corners,
                         std::vector<std::array<uint32_t, 3>>& out);

}  // namespace rvr
