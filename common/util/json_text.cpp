// SPDX-License-Identifier: Apache-2.0
#include "common/util/json_text.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "common/util/error.h"

namespace rvr {

namespace {

using nlohmann::json;

// The line (from 1) of byte `offset` in `text`: what an editor shows.
int line_of(const std::string& text, size_t offset) {
  const size_t at = std::min(offset, text.size());
  return 1 + int(std::count(text.begin(), text.begin() + long(at), '\n'));
}

// A pass over the text that keeps nothing but each open object's keys, to find a key given
// twice, and the first error's position. Duplicates are named by their path in the document
// (SAX events carry no position); syntax errors and overflowing numbers by their line.
class StrictSax final : public json::json_sax_t {
 public:
  explicit StrictSax(const std::string& path, const std::string& text) : path_(path), text_(text) {}

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(json::number_integer_t) override { return value(); }
  bool number_unsigned(json::number_unsigned_t) override { return value(); }
  bool number_float(json::number_float_t, const json::string_t&) override { return value(); }
  bool string(json::string_t&) override { return value(); }
  bool binary(json::binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    open_.push_back(Level{true, {}, "", 0});
    return true;
  }
  bool key(json::string_t& key) override {
    Level& object = open_.back();
    if (!object.keys.insert(key).second)
      throw_input_error(path_, 0, where() + ": key '" + key + "' is given twice");
    object.current_key = key;
    return true;
  }
  bool end_object() override { return end(); }
  bool start_array(std::size_t) override {
    open_.push_back(Level{false, {}, "", 0});
    return true;
  }
  bool end_array() override { return end(); }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& e) override {
    std::string what = e.what();
    const size_t colon = what.rfind(": ");
    if (e.id == 406)
      what = what.substr(what.find("] ") + 2);  // number overflow
    else if (colon != std::string::npos)
      what = what.substr(colon + 2);
    throw_input_error(path_, line_of(text_, position), "invalid JSON: " + what);
  }

 private:
  struct Level {
    bool is_object;
    std::set<std::string> keys;
    std::string current_key;
    size_t items;  // arrays: elements so far
  };
  bool value() {
    if (!open_.empty() && !open_.back().is_object) ++open_.back().items;
    return true;
  }
  bool end() {
    open_.pop_back();
    return value();  // a finished object or array is an element of its parent
  }
  // "meshes[0].material", the object a key is in
  std::string where() const {
    std::string out;
    for (size_t i = 0; i + 1 < open_.size(); ++i) {
      const Level& level = open_[i];
      if (level.is_object)
        out += (out.empty() ? "" : ".") + level.current_key;
      else
        out += "[" + std::to_string(level.items) + "]";
    }
    return out.empty() ? "the top-level object" : out;
  }

  const std::string& path_;
  const std::string& text_;
  std::vector<Level> open_;
};

}  // namespace

json parse_json_file(const std::string& path, const std::string& expected) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status))
    throw_input_error(path, 0, "no such file, expected " + expected);
  // (a directory opens as a stream, and fails only when read, in words of its own)
  if (std::filesystem::is_directory(status))
    throw_input_error(path, 0, "is a directory, expected " + expected);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, "cannot open file: " + std::string(std::strerror(errno)));
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw_input_error(path, 0, "cannot read file, expected " + expected);
  const std::string text = buffer.str();
  StrictSax strict(path, text);
  json::sax_parse(text, &strict);
  return json::parse(text);
}

}  // namespace rvr
