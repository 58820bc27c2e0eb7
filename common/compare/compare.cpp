// SPDX-License-Identifier: Apache-2.0
#include "common/compare/compare.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "common/image/image_file.h"
#include "common/util/error.h"
#include "common/util/json_number.h"
#include "common/view/samples.h"

namespace rvr {

double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

namespace {

// A triangle's projection as edge_distance_pixels measures it: the raster polygon of its part
// in front of the near plane (n = 0 when none is).
struct RasterPolygon {
  glm::dvec2 corner[4];
  int n = 0;
};

RasterPolygon raster_polygon(const Camera& camera, const Triangle& triangle) {
  // View space in double precision: x right, y up, depth along forward.
  const glm::dvec3 eye(camera.eye()), right(camera.right()), up(camera.up()),
      forward(camera.forward());
  glm::dvec3 view[3];
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 d = glm::dvec3(triangle.p[k]) - eye;
    view[k] = {glm::dot(d, right), glm::dot(d, up), glm::dot(d, forward)};
  }
  // Cut the triangle at the near plane (Sutherland-Hodgman against one plane); the cut edge
  // is an edge of what the camera sees, too.
  const double near = camera.params().near;
  glm::dvec3 polygon[4];
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 a = view[k], b = view[(k + 1) % 3];
    const bool a_in = a.z >= near, b_in = b.z >= near;
    if (a_in) polygon[n++] = a;
    if (a_in != b_in) polygon[n++] = a + (b - a) * ((near - a.z) / (b.z - a.z));
  }
  RasterPolygon out;
  if (n < 3) return out;
  const CameraParams& p = camera.params();
  const double tan_half = std::tan(double(p.fov_y_degrees) * M_PI / 360.0);
  const double aspect = double(p.width) / double(p.height);
  for (int k = 0; k < n; ++k) {
    const double ndc_x = polygon[k].x / (polygon[k].z * tan_half * aspect);
    const double ndc_y = polygon[k].y / (polygon[k].z * tan_half);
    out.corner[k] = {(ndc_x + 1.0) * 0.5 * p.width, (1.0 - ndc_y) * 0.5 * p.height};
  }
  out.n = n;
  return out;
}

double distance_to_edges(const RasterPolygon& polygon, glm::dvec2 sample) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < polygon.n; ++k)
    best = std::min(
        best, distance_to_segment(sample, polygon.corner[k], polygon.corner[(k + 1) % polygon.n]));
  return best;
}

// The raster polygon of the triangle seen last, kept while the samples stay on it (they come
// in runs along a row), so that a frame's samples project each triangle about once a run.
class PolygonCache {
 public:
  PolygonCache(const Camera& camera, const TriangleMesh& mesh) : camera_(camera), mesh_(mesh) {}
  // The distance from `sample` to an edge of triangle `id`; infinite for no triangle.
  double edge_distance(uint32_t id, glm::dvec2 sample) {
    if (id == kNoTriangle || id >= mesh_.triangle_count())
      return std::numeric_limits<double>::infinity();
    if (id != id_) {
      id_ = id;
      polygon_ = raster_polygon(camera_, mesh_.triangle(id));
    }
    return distance_to_edges(polygon_, sample);
  }

 private:
  const Camera& camera_;
  const TriangleMesh& mesh_;
  uint32_t id_ = kNoTriangle;
  RasterPolygon polygon_;
};

}  // namespace

double edge_distance_pixels(const Camera& camera, const Triangle& triangle, glm::dvec2 sample) {
  return distance_to_edges(raster_polygon(camera, triangle), sample);
}

namespace {

// Where the ray through raster point `sample` meets the triangle's plane, in double: the
// depth and the barycentrics (u, v) of that point; nullopt when the ray runs parallel.
struct PlaneHit {
  double depth, u, v;
};
std::optional<PlaneHit> ray_plane(const Camera& camera, const Triangle& t, glm::dvec2 sample) {
  // The ray in double: the same construction as Camera::ray_through, without its rounding.
  const CameraParams& p = camera.params();
  const double tan_half = std::tan(double(p.fov_y_degrees) * M_PI / 360.0);
  const double aspect = double(p.width) / double(p.height);
  const double x = (2.0 * sample.x / p.width - 1.0) * tan_half * aspect;
  const double y = (1.0 - 2.0 * sample.y / p.height) * tan_half;
  const glm::dvec3 d =
      glm::dvec3(camera.forward()) + x * glm::dvec3(camera.right()) + y * glm::dvec3(camera.up());
  const glm::dvec3 p0(t.p[0]), e1 = glm::dvec3(t.p[1]) - p0, e2 = glm::dvec3(t.p[2]) - p0;
  const glm::dvec3 pv = glm::cross(d, e2);
  const double det = glm::dot(e1, pv);
  if (det == 0.0) return std::nullopt;
  const glm::dvec3 s = glm::dvec3(camera.eye()) - p0;
  const glm::dvec3 q = glm::cross(s, e1);
  // dot(d, forward) = 1, so the ray parameter is the depth
  return PlaneHit{glm::dot(e2, q) / det, glm::dot(s, pv) / det, glm::dot(d, q) / det};
}

}  // namespace

std::optional<double> depth_along_sample(const Camera& camera, const Triangle& t,
                                         glm::dvec2 sample) {
  const std::optional<PlaneHit> hit = ray_plane(camera, t, sample);
  constexpr double kSlack = 1e-9;
  if (!hit || hit->u < -kSlack || hit->v < -kSlack || hit->u + hit->v > 1.0 + kSlack)
    return std::nullopt;
  return hit->depth;
}

std::optional<double> plane_depth_along_sample(const Camera& camera, const Triangle& t,
                                               glm::dvec2 sample) {
  const std::optional<PlaneHit> hit = ray_plane(camera, t, sample);
  if (!hit) return std::nullopt;
  return hit->depth;
}

bool surfaces_cross_near(const Camera& camera, const Triangle& a, const Triangle& b,
                         glm::dvec2 sample, double distance_pixels) {
  // Which plane is nearer along the ray through p: +1, -1, or 0 (a tie, or a ray that misses
  // a plane or meets one behind the eye).
  auto order = [&](glm::dvec2 p) {
    const auto ha = ray_plane(camera, a, p), hb = ray_plane(camera, b, p);
    if (!ha || !hb || !(ha->depth > 0.0) || !(hb->depth > 0.0)) return 0;
    return ha->depth < hb->depth ? 1 : ha->depth > hb->depth ? -1 : 0;
  };
  // Each plane's inverse depth is affine in raster space, so the two planes change order
  // along a straight line. A line within `distance` of the sample separates it from one of
  // these four points (each sqrt(2) * distance away along an axis).
  const int here = order(sample);
  if (here == 0) return true;
  const double step = distance_pixels * std::sqrt(2.0);
  for (const glm::dvec2 offset : {glm::dvec2(step, 0.0), glm::dvec2(-step, 0.0),
                                  glm::dvec2(0.0, step), glm::dvec2(0.0, -step)})
    if (order(sample + offset) != here) return true;
  return false;
}

FrameComparison compare_frames(const Frame& a, const Frame& b, const Scene& scene,
                               const Camera& camera, double tie_distance_pixels) {
  if (a.width != b.width || a.height != b.height || a.spp != b.spp)
    throw_input_error("cannot compare frames of different sizes: " + std::to_string(a.width) + "x" +
                      std::to_string(a.height) + "@" + std::to_string(a.spp) + " and " +
                      std::to_string(b.width) + "x" + std::to_string(b.height) + "@" +
                      std::to_string(b.spp));
  FrameComparison c;
  c.samples = a.sample_count();
  c.pixel_agreement.assign(size_t(a.width) * a.height, PixelAgreement::Agree);
  const auto pattern = sample_pattern_sixteenths(a.spp);
  PolygonCache polygon_a(camera, scene.mesh), polygon_b(camera, scene.mesh);
  auto same_depth = [](std::optional<double> da, std::optional<double> db) {
    return da && db && std::abs(*da - *db) <= 1e-5 * std::max(*da, *db);
  };
  // Why sample s of pixel (x, y) sees triangle ia in one frame and ib in the other: an edge
  // tie, a depth tie (`coplanar` set where the two planes coincide, `crossing` where they
  // cross near the sample), or unexplained.
  auto classify = [&](glm::dvec2 sample, uint32_t ia, uint32_t ib, bool& coplanar, bool& crossing) {
    coplanar = crossing = false;
    if (polygon_a.edge_distance(ia, sample) <= tie_distance_pixels ||
        polygon_b.edge_distance(ib, sample) <= tie_distance_pixels)
      return PixelAgreement::EdgeTie;
    auto valid = [&](uint32_t id) { return id != kNoTriangle && id < scene.mesh.triangle_count(); };
    auto depth = [&](uint32_t id) -> std::optional<double> {
      if (!valid(id)) return std::nullopt;
      return depth_along_sample(camera, scene.mesh.triangle(id), sample);
    };
    auto on_clip_plane = [&](std::optional<double> d) {
      const double near = camera.params().near, far = camera.params().far;
      return d && (std::abs(*d - near) <= 1e-5 * near || std::abs(*d - far) <= 1e-5 * far);
    };
    const auto da = depth(ia), db = depth(ib);
    if (same_depth(da, db)) {
      // one plane: the planes still meet at one depth a pixel away along each axis
      auto plane = [&](uint32_t id, glm::dvec2 at) {
        return plane_depth_along_sample(camera, scene.mesh.triangle(id), at);
      };
      coplanar = true;
      for (const glm::dvec2 step : {glm::dvec2(1.0, 0.0), glm::dvec2(0.0, 1.0)})
        coplanar = coplanar && same_depth(plane(ia, sample + step), plane(ib, sample + step));
      return PixelAgreement::DepthTie;
    }
    if (on_clip_plane(da) || on_clip_plane(db)) return PixelAgreement::DepthTie;
    // Two surfaces that cross within the tie distance: their line of intersection is an edge
    // of the image, which a rasterizer's snapped depths move as they move triangle edges.
    crossing = da && db &&
               surfaces_cross_near(camera, scene.mesh.triangle(ia), scene.mesh.triangle(ib), sample,
                                   tie_distance_pixels);
    return crossing ? PixelAgreement::DepthTie : PixelAgreement::Unexplained;
  };
  // Where both see one triangle, its depth in both, relative to the larger (a depth that is
  // not finite on either side is as far off as can be).
  auto compare_depth = [&](int x, int y, int s, float da, float db) {
    ++c.depth_compared;
    const double larger = std::max(std::abs(double(da)), std::abs(double(db)));
    double d = larger > 0.0 ? std::abs(double(da) - double(db)) / larger : 0.0;
    if (!std::isfinite(da) || !std::isfinite(db)) d = std::numeric_limits<double>::infinity();
    if (!(d > c.max_depth_difference)) return;
    c.max_depth_difference = d;
    c.worst_depth = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") sample " +
                    std::to_string(s) + ": depth " + number_text(da) + " vs " + number_text(db);
  };
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int s = 0; s < a.spp; ++s) {
        const size_t i = a.index(x, y, s);
        const uint32_t ia = a.triangle[i], ib = b.triangle[i];
        if (ia == kNoTriangle && ib == kNoTriangle) continue;
        ++c.covered;
        const glm::dvec2 sample(sample_position(x, y, pattern[s]));
        c.near_edge += polygon_a.edge_distance(ia, sample) <= tie_distance_pixels ||
                       (ib != ia && polygon_b.edge_distance(ib, sample) <= tie_distance_pixels);
        if (ia == ib) {
          compare_depth(x, y, s, a.depth[i], b.depth[i]);
          continue;
        }
        ++c.id_mismatches;
        bool coplanar = false, crossing = false;
        const PixelAgreement kind = classify(sample, ia, ib, coplanar, crossing);
        PixelAgreement& pixel = c.pixel_agreement[size_t(y) * a.width + x];
        pixel = std::max(pixel, kind);
        if (kind == PixelAgreement::EdgeTie) continue;
        ++c.id_mismatches_off_edge;
        if (kind == PixelAgreement::DepthTie) {
          ++c.depth_ties;
          c.coplanar_ties += coplanar;
          c.crossing_ties += crossing;
          continue;
        }
        if (c.unexplained++ == 0)
          c.first_unexplained = "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                ") sample " + std::to_string(s) + ": triangle " +
                                std::to_string(ia) + " vs " + std::to_string(ib);
      }

  const std::vector<glm::vec3> pa = a.resolve(), pb = b.resolve();
  c.pixel_difference.assign(pa.size(), 0);
  double squared = 0.0, squared8 = 0.0;
  for (size_t p = 0; p < pa.size(); ++p) {
    int largest = 0;
    for (int ch = 0; ch < 3; ++ch) {
      const double d = double(pa[p][ch]) - double(pb[p][ch]);
      squared += d * d;
      const int d8 = std::abs(int(linear_to_srgb8(pa[p][ch])) - int(linear_to_srgb8(pb[p][ch])));
      squared8 += double(d8) * d8;
      largest = std::max(largest, d8);
    }
    c.pixel_difference[p] = uint8_t(largest);
    c.max_channel_difference = std::max(c.max_channel_difference, largest);
    c.pixels_differing += largest != 0;
  }
  const double values = double(pa.size()) * 3.0;
  c.rmse = std::sqrt(squared / values);
  c.psnr_db = squared8 == 0.0 ? std::numeric_limits<double>::infinity()
                              : 10.0 * std::log10(255.0 * 255.0 / (squared8 / values));
  return c;
}

glm::vec3 mismatch_colour(PixelAgreement kind) {
  switch (kind) {
    case PixelAgreement::Agree: return glm::vec3(0.0f);
    case PixelAgreement::EdgeTie: return {0.05f, 0.25f, 1.0f};
    case PixelAgreement::DepthTie: return {1.0f, 0.75f, 0.0f};
    case PixelAgreement::Unexplained: return {1.0f, 0.0f, 0.0f};
  }
  return glm::vec3(0.0f);
}

std::string_view mismatch_colour_name(PixelAgreement kind) {
  switch (kind) {
    case PixelAgreement::Agree: return "grey";
    case PixelAgreement::EdgeTie: return "blue";
    case PixelAgreement::DepthTie: return "yellow";
    case PixelAgreement::Unexplained: return "red";
  }
  return "";
}

Image mismatch_image(const Frame& reference, const FrameComparison& c) {
  // Dim enough that no grey reads as one of the three colours, bright enough to show the shape.
  constexpr float kDim = 0.1f;
  Image image{reference.width, reference.height, reference.resolve()};
  assert(image.pixels.size() == c.pixel_agreement.size());
  for (size_t p = 0; p < image.pixels.size(); ++p) {
    const glm::vec3 rgb = image.pixels[p];
    // Clamped as the PNG clamps it: a highlight above 1 would otherwise stay bright.
    const float luminance = std::min(1.0f, 0.2126f * rgb.x + 0.7152f * rgb.y + 0.0722f * rgb.z);
    image.pixels[p] = c.pixel_agreement[p] == PixelAgreement::Agree
                          ? glm::vec3(kDim * luminance)
                          : mismatch_colour(c.pixel_agreement[p]);
  }
  return image;
}

nlohmann::json FrameComparison::to_json() const {
  nlohmann::json j = {
      {"samples", samples},
      {"covered_samples", covered},
      {"near_edge_samples", near_edge},
      {"id_mismatches", id_mismatches},
      {"id_mismatches_off_edge", id_mismatches_off_edge},
      {"depth_ties", depth_ties},
      {"coplanar_ties", coplanar_ties},
      {"crossing_ties", crossing_ties},
      {"unexplained_mismatches", unexplained},
      {"depth_compared_samples", depth_compared},
      {"id_mismatch_fraction_of_covered", covered ? double(id_mismatches) / double(covered) : 0.0},
      {"pixels_differing", pixels_differing},
      {"max_channel_difference_8bit", max_channel_difference},
      {"rmse_linear", rmse}};
  // Infinite: the depth difference where a hit has no finite depth on one side, and the PSNR of
  // identical images.
  put_number(j, "max_depth_difference_relative", max_depth_difference);
  put_number(j, "psnr_db", psnr_db);
  return j;
}

}  // namespace rvr
