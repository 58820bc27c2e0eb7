// SPDX-License-Identifier: Apache-2.0
#include "common/scene/obj_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

#include "common/scene/scene.h"
#include "common/util/error.h"

namespace rvr {

namespace {

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

std::string_view trimmed(std::string_view s) {
  const size_t first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// "+1" -> "1": from_chars takes no '+', exporters write one.
std::string_view without_plus(std::string_view word) {
  return word.size() > 1 && word[0] == '+' && word[1] != '-' && word[1] != '+' ? word.substr(1)
                                                                               : word;
}

struct Checker {
  const std::string& path;
  const char* kind;  // "OBJ" or "MTL", for the message about bytes that are not text
  int line = 0;
  long long positions = 0, normals = 0, uvs = 0;

  [[noreturn]] void fail(const std::string& message) const {
    throw_input_error(path, line, message);
  }

  double number(std::string_view word) const {
    const std::string_view digits = without_plus(word);
    double v = 0.0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(v))
      fail("'" + std::string(word) + "' is not a finite number");
    return v;
  }

  // The 0-based index `word` names among the `count` defined so far.
  int64_t index(std::string_view word, long long count, const char* what) const {
    const std::string_view digits = without_plus(word);
    long long i = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), i);
    if (ec != std::errc() || end != digits.data() + digits.size() || i == 0)
      fail("'" + std::string(word) + "' is not a valid " + what + " index");
    const long long resolved = i > 0 ? i : count + 1 + i;  // negative: relative to the end
    if (resolved < 1 || resolved > count)
      fail(std::string(what) + " index " + std::string(word) + " is out of range (" +
           std::to_string(count) + " defined so far)");
    return resolved - 1;
  }

  ObjCorner vertex_reference(std::string_view ref) const {
    // v, v/vt, v//vn or v/vt/vn
    ObjCorner corner;
    if (std::count(ref.begin(), ref.end(), '/') > 2)
      fail("face corner '" + std::string(ref) +
           "' has more than three parts: a corner is v, v/vt, v//vn or v/vt/vn");
    const size_t a = ref.find('/');
    corner.position = index(ref.substr(0, a), positions, "vertex");
    if (a == std::string_view::npos) return corner;
    const size_t b = ref.find('/', a + 1);
    const std::string_view vt = ref.substr(a + 1, b == std::string_view::npos ? b : b - a - 1);
    if (!vt.empty()) corner.uv = index(vt, uvs, "texture coordinate");
    if (b != std::string_view::npos) corner.normal = index(ref.substr(b + 1), normals, "normal");
    return corner;
  }

  void text_only(std::string_view text) const {
    const auto bad = std::find_if(text.begin(), text.end(), not_text);
    if (bad == text.end()) return;
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned char>(*bad));
    fail(std::string("byte ") + hex + " is not text: this is not an " + kind + " file");
  }

  // Text has no control characters but tab, CR, vertical tab and form feed: anything else
  // (a zero byte above all) means the file is not text. ('\n' ends lines before this.)
  static bool not_text(char c) {
    const unsigned char u = static_cast<unsigned char>(c);
    return u < 0x20 && u != '\t' && u != '\r' && u != '\v' && u != '\f' && u != '\n';
  }
};

// Calls line(text) for each '\n'-ended line of `in` (the last needs no '\n'), reading a block
// at a time and checking each block's bytes as it comes: the line that holds a byte that is
// not text is handed over as soon as that byte is read, for `line` to refuse (it checks with
// Checker::text_only), so that a binary file fails at its first bad byte and is never read
// whole, however long its first line. Returns whether the file has any byte.
template <class Line>
bool for_each_text_line(std::istream& in, Line&& line) {
  constexpr size_t kBlock = size_t(1) << 16;
  std::string block(kBlock, '\0'), pending;
  bool any_byte = false;
  while (in.read(block.data(), std::streamsize(kBlock)) || in.gcount() > 0) {
    const std::string_view data(block.data(), size_t(in.gcount()));
    any_byte = true;
    size_t start = 0;
    for (size_t end = data.find('\n'); end != std::string_view::npos;
         start = end + 1, end = data.find('\n', start)) {
      pending.append(data.substr(start, end - start));
      line(pending);
      pending.clear();
    }
    const std::string_view rest = data.substr(start);
    pending.append(rest);
    if (std::find_if(rest.begin(), rest.end(), Checker::not_text) != rest.end()) {
      line(pending);  // refuses it
      pending.clear();
    }
  }
  if (!pending.empty()) line(pending);
  return any_byte;
}

// One line of an OBJ or MTL file: counted, checked to be text, and split into words without
// its comment (`code` keeps the rest of the line whole, for names that hold spaces).
struct StatementWords {
  std::string_view code;
  std::vector<std::string_view> words;
};
StatementWords statement_words(Checker& check, std::string_view line) {
  ++check.line;
  check.text_only(line);
  const std::string_view code = line.substr(0, line.find('#'));
  return {code, split_words(code)};
}

void append_utf8(std::string& out, uint32_t c) {
  if (c < 0x80) {
    out += char(c);
  } else if (c < 0x800) {
    out += char(0xC0 | (c >> 6));
    out += char(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += char(0xE0 | (c >> 12));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  } else {
    out += char(0xF0 | (c >> 18));
    out += char(0x80 | ((c >> 12) & 0x3F));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  }
}

// UTF-16 (from `begin`, a byte-order mark already skipped) as UTF-8.
std::string utf8_from_utf16(const std::string& bytes, size_t begin, bool big_endian,
                            const std::string& path) {
  if ((bytes.size() - begin) % 2)
    throw_input_error(path, 0, "UTF-16 text with an odd number of bytes");
  auto unit = [&](size_t at) -> uint32_t {
    const uint32_t a = static_cast<unsigned char>(bytes[at]);
    const uint32_t b = static_cast<unsigned char>(bytes[at + 1]);
    return big_endian ? (a << 8) | b : (b << 8) | a;
  };
  std::string out;
  out.reserve((bytes.size() - begin) / 2);
  for (size_t at = begin; at < bytes.size(); at += 2) {
    uint32_t c = unit(at);
    if (c >= 0xD800 && c < 0xDC00 && at + 3 < bytes.size()) {  // a surrogate pair
      const uint32_t low = unit(at + 2);
      if (low >= 0xDC00 && low < 0xE000) {
        c = 0x10000 + ((c - 0xD800) << 10) + (low - 0xDC00);
        at += 2;
      }
    }
    if (c >= 0xD800 && c < 0xE000)
      throw_input_error(
          path, 0, "invalid UTF-16 (an unpaired surrogate at byte " + std::to_string(at) + ")");
    append_utf8(out, c);
  }
  return out;
}

// The lines of one '\n'-ended piece of text: split again at each CR, so that a file with
// CR-only line ends (classic Mac OS) reads line by line; a CR before the end (CRLF) ends the
// line without making another.
template <class Line>
void for_each_line(const std::string& text, Line&& line) {
  size_t start = 0;
  while (true) {
    const size_t cr = text.find('\r', start);
    if (cr == std::string::npos) {
      line(std::string_view(text).substr(start));
      return;
    }
    line(std::string_view(text).substr(start, cr - start));
    start = cr + 1;
    if (start == text.size()) return;
  }
}

}  // namespace

std::unique_ptr<std::istream> open_model_text(const std::string& path) {
  auto file = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*file) throw_input_error(path, 0, "cannot open file");
  char head[3] = {1, 1, 1};
  file->read(head, 3);
  const std::streamsize got = file->gcount();
  file->clear();
  const auto byte = [&](int i) { return static_cast<unsigned char>(head[i]); };
  const bool utf16_le =
      got >= 2 && ((byte(0) == 0xFF && byte(1) == 0xFE) || (byte(0) != 0 && byte(1) == 0));
  const bool utf16_be =
      got >= 2 && ((byte(0) == 0xFE && byte(1) == 0xFF) || (byte(0) == 0 && byte(1) != 0));
  if (utf16_le || utf16_be) {
    file->seekg(0);
    const std::string bytes((std::istreambuf_iterator<char>(*file)), {});
    const bool bom = byte(0) == 0xFF || byte(0) == 0xFE;
    return std::make_unique<std::istringstream>(
        utf8_from_utf16(bytes, bom ? 2 : 0, utf16_be, path));
  }
  const bool utf8_bom = got == 3 && byte(0) == 0xEF && byte(1) == 0xBB && byte(2) == 0xBF;
  file->seekg(utf8_bom ? 3 : 0);
  return file;
}

ObjTextFacts read_obj_text(const std::string& path, ObjVisitor& visitor) {
  const std::unique_ptr<std::istream> in = open_model_text(path);
  Checker check{path, "OBJ"};
  ObjTextFacts facts;
  std::vector<ObjCorner> corners;
  uint64_t coloured_vertices = 0;
  int first_coloured_line = 0;
  std::string material;  // the last usemtl's name
  auto vec3 = [&](const std::vector<std::string_view>& words) {
    return glm::vec3(float(check.number(words[1])), float(check.number(words[2])),
                     float(check.number(words[3])));
  };
  auto statement = [&](std::string_view line) {
    const auto [code, words] = statement_words(check, line);
    if (words.empty()) return;
    const std::string_view key = words[0];
    if (key == "v") {
      if (words.size() != 4 && words.size() != 5 && words.size() != 7)
        check.fail("a vertex is 'v x y z', 'v x y z w' or 'v x y z r g b'; this one has " +
                   std::to_string(words.size() - 1) + " numbers");
      if (words.size() == 7 && coloured_vertices++ == 0) first_coloured_line = check.line;
      glm::dvec3 p;
      for (int k = 1; k <= 3; ++k)
        if (std::abs(p[k - 1] = check.number(words[k])) > kMaxCoordinate)
          check.fail("coordinate " + std::string(words[k]) + " exceeds the supported range +-" +
                     number_text(kMaxCoordinate));
      for (size_t k = 4; k < words.size(); ++k) check.number(words[k]);  // w, or vertex colours
      ++check.positions;
      visitor.position(glm::vec3(p));
    } else if (key == "vn") {
      if (words.size() != 4) check.fail("a normal needs x y z");
      ++check.normals;
      visitor.normal(vec3(words));
    } else if (key == "vt") {
      if (words.size() < 2 || words.size() > 4) check.fail("a texture coordinate needs u [v [w]]");
      for (size_t k = 1; k < words.size(); ++k) check.number(words[k]);
      ++check.uvs;
      visitor.uv(glm::vec2(float(check.number(words[1])),
                           words.size() > 2 ? float(check.number(words[2])) : 0.0f));
    } else if (key == "f") {
      if (words.size() < 4) check.fail("a face needs at least three vertices");
      if (words.size() - 1 > size_t(kMaxFaceVertices))
        check.fail("a face of " + std::to_string(words.size() - 1) + " vertices: at most " +
                   std::to_string(kMaxFaceVertices) + " are supported");
      corners.clear();
      for (size_t k = 1; k < words.size(); ++k) corners.push_back(check.vertex_reference(words[k]));
      ++facts.faces;
      facts.triangles += words.size() - 3;
      if (std::any_of(corners.begin(), corners.end(),
                      [](const ObjCorner& c) { return c.uv < 0; })) {
        ObjTextFacts::FacesWithoutUv& uvless = facts.faces_without_uv[material];
        if (uvless.count++ == 0) uvless.first_line = check.line;
      }
      visitor.face(corners);
    } else if (key == "mtllib" || key == "usemtl") {
      // the whole rest of the line: a name may hold spaces
      const std::string rest(trimmed(code.substr(code.find(key) + key.size())));
      if (rest.empty()) check.fail(std::string(key) + " needs a name");
      if (key == "usemtl") {
        facts.materials_used.push_back({rest, check.line});
        material = rest;
        visitor.use_material(rest);
      } else {
        facts.material_libraries.push_back({rest, check.line});
      }
    } else if (key == "l" || key == "p") {
      ++facts.lines_and_points;
    }
  };
  const bool any_byte =
      for_each_text_line(*in, [&](const std::string& text) { for_each_line(text, statement); });
  if (in->bad()) throw_input_error(path, 0, "read error");
  if (!any_byte) throw_input_error(path, 0, "is empty: no faces to render");
  if (coloured_vertices > 0)
    facts.warnings.push_back(
        {std::to_string(coloured_vertices) +
             " vertices carry colours (v x y z r g b), which rvr does not draw: their "
             "material's colour is used",
         first_coloured_line});
  facts.positions = uint64_t(check.positions);
  return facts;
}

ObjTextFacts validate_obj_text(const std::string& path) {
  ObjVisitor none;
  return read_obj_text(path, none);
}

std::vector<ObjTextFacts::Statement> validate_mtl_text(const std::string& path) {
  const std::unique_ptr<std::istream> in = open_model_text(path);
  Checker check{path, "MTL"};
  std::vector<ObjTextFacts::Statement> warnings;
  std::map<std::string, int, std::less<>> defined_at;  // material name -> its newmtl line
  auto statement = [&](std::string_view line) {
    const auto [code, words] = statement_words(check, line);
    if (words.empty()) return;
    const std::string_view key = words[0];
    if (key == "newmtl") {
      const std::string name(trimmed(code.substr(code.find(key) + key.size())));
      const auto [it, first] = defined_at.emplace(name, check.line);
      if (!first)
        warnings.push_back({"material '" + name + "' is defined again (first at line " +
                                std::to_string(it->second) + "); the first definition is used",
                            check.line});
      return;
    }
    const bool colour = key == "Ka" || key == "Kd" || key == "Ks" || key == "Ke" || key == "Tf";
    const bool scalar = key == "Ns" || key == "Ni" || key == "d" || key == "Tr" || key == "illum";
    if (!colour && !scalar) return;
    if (words.size() < 2 || words.size() > (colour ? 4u : 2u))
      check.fail(std::string(key) + (colour ? " needs r [g b]" : " needs one number"));
    for (size_t k = 1; k < words.size(); ++k)
      if (check.number(words[k]) < 0.0)
        check.fail(std::string(key) + " " + std::string(words[k]) + " is negative");
    // A colour is "r g b", or "r" for grey; of two numbers, tinyobjloader reads blue as 0.
    if (colour && words.size() == 3)
      warnings.push_back({std::string(key) + " " + std::string(words[1]) + " " +
                              std::string(words[2]) + " has two numbers; read as " +
                              std::string(words[1]) + " " + std::string(words[2]) +
                              " 0 (a colour is r g b, or r for grey)",
                          check.line});
  };
  for_each_text_line(*in, [&](const std::string& text) { for_each_line(text, statement); });
  if (in->bad()) throw_input_error(path, 0, "read error");
  return warnings;
}

}  // namespace rvr
