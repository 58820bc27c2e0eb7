// SPDX-License-Identifier: Apache-2.0
#pragma once
// raycast:embree's side of Embree's ray structures: a ray's fields and a hit's, written and read
// in one place for a single ray (RTCRay, RTCRayHit) and for lane k of a packet (RTCRayNt<N>,
// RTCRayHitNt<N>) alike, and Embree's packet calls by width. A single ray's field is a value
// where a packet's is an array of N, so lane(field, k) is the field itself or its k-th entry;
// everything here is inline, for the trace loops to compile as if written out by hand.
#include <embree3/rtcore.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <limits>

#include "common/shading/hit.h"
#include "raycast/embree/embree_scene.h"

namespace rvr::raycast {

// Lane k of a packet's field, or a single ray's field (k unused).
template <class T>
inline T& lane(T& field, int) {
  return field;
}
template <class T, size_t N>
inline T& lane(T (&field)[N], int k) {
  return field[k];
}

// Every field of a ray but its direction: origin, range, and no time, mask or flags to speak of.
template <class Ray>
inline void set_ray_origin(Ray& r, int k, glm::vec3 origin, float t_near, float t_far) {
  lane(r.org_x, k) = origin.x;
  lane(r.org_y, k) = origin.y;
  lane(r.org_z, k) = origin.z;
  lane(r.tnear, k) = t_near;
  lane(r.time, k) = 0.0f;
  lane(r.tfar, k) = t_far;
  lane(r.mask, k) = 0xFFFFFFFFu;
  lane(r.id, k) = 0;
  lane(r.flags, k) = 0;
}

// The whole ray from origin, direction and range.
template <class Ray>
inline void set_ray(Ray& r, int k, glm::vec3 origin, glm::vec3 direction, float t_near,
                    float t_far) {
  set_ray_origin(r, k, origin, t_near, t_far);
  lane(r.dir_x, k) = direction.x;
  lane(r.dir_y, k) = direction.y;
  lane(r.dir_z, k) = direction.z;
}

// A camera ray's hit record before the trace: nothing hit yet.
template <class RayHit>
inline void clear_hit(RayHit& rh, int k) {
  lane(rh.hit.geomID, k) = RTC_INVALID_GEOMETRY_ID;
  lane(rh.hit.instID[0], k) = RTC_INVALID_GEOMETRY_ID;
}

template <class RayHit>
inline bool hit_something(const RayHit& rh, int k) {
  return lane(rh.hit.geomID, k) != RTC_INVALID_GEOMETRY_ID;
}

// The traced hit as a shading Hit. t is the view depth: camera rays have
// dot(direction, forward) == 1 (common/view/camera.h).
template <class RayHit>
inline Hit traced_hit(const EmbreeScene& accel, const RayHit& rh, int k) {
  return Hit{accel.triangle_id(lane(rh.hit.primID, k)), lane(rh.hit.u, k), lane(rh.hit.v, k),
             lane(rh.ray.tfar, k)};
}

// Embree marks an occluded ray by setting its tfar to -inf.
template <class Ray>
inline bool ray_occluded(const Ray& r, int k) {
  return lane(r.tfar, k) == -std::numeric_limits<float>::infinity();
}

// An intersect context, flagged coherent for rays that start at one eye and fan out over a few
// pixels.
inline RTCIntersectContext make_context(bool coherent) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  if (coherent) context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  return context;
}

// Embree's packet entry points by width N (4, 8 or 16).
template <int N>
inline void intersect_packet(const int* valid, RTCScene scene, RTCIntersectContext* context,
                             RTCRayHitNt<N>& packet) {
  static_assert(N == 4 || N == 8 || N == 16);
  if constexpr (N == 4)
    rtcIntersect4(valid, scene, context, reinterpret_cast<RTCRayHit4*>(&packet));
  if constexpr (N == 8)
    rtcIntersect8(valid, scene, context, reinterpret_cast<RTCRayHit8*>(&packet));
  if constexpr (N == 16)
    rtcIntersect16(valid, scene, context, reinterpret_cast<RTCRayHit16*>(&packet));
}
template <int N>
inline void occluded_packet(const int* valid, RTCScene scene, RTCIntersectContext* context,
                            RTCRayNt<N>& packet) {
  static_assert(N == 4 || N == 8 || N == 16);
  if constexpr (N == 4) rtcOccluded4(valid, scene, context, reinterpret_cast<RTCRay4*>(&packet));
  if constexpr (N == 8) rtcOccluded8(valid, scene, context, reinterpret_cast<RTCRay8*>(&packet));
  if constexpr (N == 16) rtcOccluded16(valid, scene, context, reinterpret_cast<RTCRay16*>(&packet));
}

}  // namespace rvr::raycast
