// SPDX-License-Identifier: Apache-2.0
#pragma once
// An OBJ file's text as the loader reads it: decoded (UTF-8, with or without a byte-order
// mark, or UTF-16 of either byte order, which is turned into UTF-8), and checked line by line
// and read statement by statement with every number and index checked: a lenient reader
// (tinyobjloader reads "v 1 abc 2" as a zero, and "f 1 2 3 # c" as a fourth corner 0) gives
// a silently wrong mesh, where this names the file and line. MTL files are read by
// tinyobjloader after validate_mtl_text has checked their numbers.
#include <cstdint>
#include <glm/glm.hpp>
#include <istream>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace rvr {

// The most vertices one face may have. Faces are triangulated by ear clipping
// (polygon_triangulation.h), whose cost grows with the square of a concave face's size.
inline constexpr int kMaxFaceVertices = 4096;

// One corner of a face: indices from 0 into the positions, uvs and normals read so far
// (relative indices resolved), -1 where the corner has none.
struct ObjCorner {
  int64_t position = -1, uv = -1, normal = -1;
};

// What a pass over an OBJ file sees, statement by statement, in file order.
class ObjVisitor {
 public:
  virtual ~ObjVisitor() = default;
  virtual void position(glm::vec3) {}
  virtual void normal(glm::vec3) {}
  virtual void uv(glm::vec2) {}
  virtual void face(std::span<const ObjCorner>) {}
  virtual void use_material(const std::string& /*name*/) {}
};

// What the pass learnt, for the loader.
struct ObjTextFacts {
  struct Statement {
    std::string
        argument;  // the rest of the line, trimmed, without a comment: names may hold spaces
    int line = 0;
  };
  std::vector<Statement> material_libraries;  // every mtllib, in order
  std::vector<Statement> materials_used;      // every usemtl, in order
  uint64_t positions = 0;
  uint64_t faces = 0;
  uint64_t triangles = 0;         // a face of n vertices makes n - 2
  uint64_t lines_and_points = 0;  // l and p statements, which are not drawn
  // Per material name (as usemtl gives it; "" before any usemtl), the faces that lack a
  // texture coordinate (vt) at a corner: how many, and the line of the first.
  struct FacesWithoutUv {
    uint64_t count = 0;
    int first_line = 0;
  };
  std::map<std::string, FacesWithoutUv> faces_without_uv;
  // What the file holds that rvr does not draw, as a message and the line it starts at.
  std::vector<Statement> warnings;
};

// Reads an OBJ file's v, vn, vt, f, usemtl and mtllib statements (others are skipped),
// calling `visitor` for each. Throws InputError for a missing or empty file, bytes that are
// not text, a malformed or non-finite number, a face with fewer than three vertices or more
// than kMaxFaceVertices, or an index out of range, naming the file and line. Also refuses
// coordinates beyond kMaxCoordinate (see scene.h). Numbers may carry a '+' sign ("+1"); a
// comment may follow any statement; the last line needs no newline.
ObjTextFacts read_obj_text(const std::string& path, ObjVisitor& visitor);
ObjTextFacts validate_obj_text(const std::string& path);  // the same with no visitor

// Checks an MTL file's numbers (Ka, Kd, Ks, Ke, Tf, Ns, Ni, d, Tr, illum) before
// tinyobjloader reads it: each must be finite and not negative, else an InputError naming
// the file and line (a Kd of nan would draw black). Returns what loads with a warning: a
// colour of two numbers ("Kd 1 0", read with blue 0), a material defined twice (the first
// definition is used).
std::vector<ObjTextFacts::Statement> validate_mtl_text(const std::string& path);

// An OBJ or MTL file's text as UTF-8 without a byte-order mark: the file itself when it is
// UTF-8, else its decoded text in memory. UTF-16 is recognised by its byte-order mark, or
// without one by a zero byte beside the first character. Throws InputError naming the file
// when it cannot be opened or is not valid UTF-16.
std::unique_ptr<std::istream> open_model_text(const std::string& path);

}  // namespace rvr
