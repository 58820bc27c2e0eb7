// SPDX-License-Identifier: Apache-2.0
#pragma once
// Watertight ray/triangle intersection.
//   Sven Woop, Carsten Benthin, Ingo Wald, "Watertight Ray/Triangle Intersection",
//   Journal of Computer Graphics Techniques 2(1), 2013.
//
// The ray is sheared and scaled so that it points along +z from the origin; the triangle is
// moved into that space and the test becomes a 2D one: the signs of the three edge functions
// U, V, W at the origin. Two triangles that share an edge compute that edge's function from
// the same two transformed vertices, so a ray can never slip between them (no cracks). A ray
// exactly on the edge (a function is 0) hits both; the caller's tie-break picks one.
//
// Both raycast:brute and raycast:grid call this function, so they agree bit for bit.
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>

namespace rvr::raycast {

// The per-ray part of the test: computed once per ray, reused for every triangle.
struct WatertightRay {
  glm::vec3 origin;
  int kx = 0, ky = 1, kz = 2;  // axis permutation: kz is the direction's largest axis
  float shear_x = 0.0f, shear_y = 0.0f, scale_z = 1.0f;  // Sx, Sy, Sz of the paper
  // The permutation and shear as three rows: dot(row_x, a) == a[kx] - Sx * a[kz] exactly
  // (the other terms are a product by 1 and a product by 0, both exact), so the test needs
  // no run-time axis indexing.
  glm::vec3 row_x{1, 0, 0}, row_y{0, 1, 0}, row_z{0, 0, 1};
};

inline WatertightRay prepare_watertight_ray(glm::vec3 origin, glm::vec3 direction) {
  WatertightRay r;
  r.origin = origin;
  // Step 1: the dimension where the direction is largest becomes z.
  const glm::vec3 a = glm::abs(direction);
  r.kz = (a.x > a.y) ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
  r.kx = (r.kz + 1) % 3;
  r.ky = (r.kx + 1) % 3;
  // Step 2: swap x and y when z flips sign, which keeps the triangles' winding.
  if (direction[r.kz] < 0.0f) {
    const int k = r.kx;
    r.kx = r.ky;
    r.ky = k;
  }
  // Step 3: the shear that takes the direction to (0, 0, 1).
  r.shear_x = direction[r.kx] / direction[r.kz];
  r.shear_y = direction[r.ky] / direction[r.kz];
  r.scale_z = 1.0f / direction[r.kz];
  r.row_x = glm::vec3(0.0f);
  r.row_y = glm::vec3(0.0f);
  r.row_z = glm::vec3(0.0f);
  r.row_x[r.kx] = 1.0f;
  r.row_x[r.kz] = -r.shear_x;
  r.row_y[r.ky] = 1.0f;
  r.row_y[r.kz] = -r.shear_y;
  r.row_z[r.kz] = r.scale_z;
  return r;
}

// Where a ray meets a triangle: the ray parameter and the weights of vertices 1 and 2.
struct TriangleHit {
  float t = 0.0f;
  float b1 = 0.0f;
  float b2 = 0.0f;
};

// True when the ray meets triangle (p0, p1, p2) at a t in [t_near, t_far]. Both sides of the
// triangle count; culling is the caller's business (common/render/culling.h).
inline bool intersect_watertight(const WatertightRay& ray, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2,
                                 float t_near, float t_far, TriangleHit& out) {
  // Step 1: vertices relative to the ray origin.
  const glm::vec3 a = p0 - ray.origin;
  const glm::vec3 b = p1 - ray.origin;
  const glm::vec3 c = p2 - ray.origin;

  // Step 2: shear them so that the ray runs along +z through (0, 0): ax = a[kx] - Sx a[kz],
  // ay = a[ky] - Sy a[kz], written as dot products with the ray's rows (bit for bit the same).
  const float ax = glm::dot(ray.row_x, a), ay = glm::dot(ray.row_y, a);
  const float bx = glm::dot(ray.row_x, b), by = glm::dot(ray.row_y, b);
  const float cx = glm::dot(ray.row_x, c), cy = glm::dot(ray.row_y, c);

  // Step 3: the edge functions at (0, 0). u belongs to edge (1, 2), i.e. it is the weight of
  // vertex 0; v (edge 2-0) weighs vertex 1, w (edge 0-1) weighs vertex 2.
  float u = cx * by - cy * bx;
  float v = ax * cy - ay * cx;
  float w = bx * ay - by * ax;

  // Step 4: an edge function of exactly 0 is decided in double precision, as the paper does,
  // so that a ray through a shared edge gets the same answer from both triangles.
  // (| rather than ||: one branch instead of three, since the outcome is hard to predict.)
  if ((u == 0.0f) | (v == 0.0f) | (w == 0.0f)) {
    u = float(double(cx) * double(by) - double(cy) * double(bx));
    v = float(double(ax) * double(cy) - double(ay) * double(cx));
    w = float(double(bx) * double(ay) - double(by) * double(ax));
  }

  // Step 5: mixed signs => the ray passes outside the triangle (either winding is inside).
  const bool some_negative = (u < 0.0f) | (v < 0.0f) | (w < 0.0f);
  const bool some_positive = (u > 0.0f) | (v > 0.0f) | (w > 0.0f);
  if (some_negative & some_positive) return false;

  // Step 6: determinant 0 => the ray lies in the triangle's plane, or the triangle is
  // degenerate: no hit.
  const float det = u + v + w;
  if (det == 0.0f) return false;

  // Step 7: the scaled hit distance, then the ray parameter and barycentrics.
  const float az = glm::dot(ray.row_z, a);  // Sz * a[kz]
  const float bz = glm::dot(ray.row_z, b);
  const float cz = glm::dot(ray.row_z, c);
  const float t_scaled = u * az + v * bz + w * cz;
  const float inv_det = 1.0f / det;
  const float t = t_scaled * inv_det;
  // The comparison also rejects a NaN t (from an overflowing triangle).
  if (!(t >= t_near && t <= t_far)) return false;

  out.t = t;
  out.b1 = v * inv_det;
  out.b2 = w * inv_det;
  return true;
}

// The order in which hits win: nearer first; at equal distance the lower triangle id, so that
// every traversal order (all triangles in id order, grid cells, ...) keeps the same one.
inline bool closer(float t, uint32_t id, float best_t, uint32_t best_id) {
  return t < best_t || (t == best_t && id < best_id);
}

}  // namespace rvr::raycast
