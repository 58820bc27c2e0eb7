// SPDX-License-Identifier: Apache-2.0
#pragma once
// KEY=VALUE options, typed and declared once. A renderer (its `--option` knobs) and a generator
// (the parameters of `gen:NAME?key=value`) each declare theirs in one OptionTable: key, type,
// range, default and help. The same table parses what a user typed and writes the help text
// and the "valid options" of an error message, and a test checks docs/scene-format.md against
// the generators' tables, so that none of them can drift from what is accepted.
//
// Every mistake is an InputError in one format that names where the text came from (a
// renderer, a generator URI, --option), the key, the value and what is allowed:
//   raster:tiled: option spans='65' is out of range; spans takes a whole number in [0, 64]
//                 (default 32)
//   gen:sphere?triangles=9: unknown parameter 'triangles' (=9); valid parameters: tris (...)
//   gen:sphere?tris=1&tris=2: parameter tris is given twice (tris=1, then tris=2); ...
// A repeated key is caught where the text is split into keys (add_option, split_options):
// once in an OptionText map, the second value would silently replace the first.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace rvr {

// Key -> value, as typed. RenderSettings::options is one.
using OptionText = std::map<std::string, std::string, std::less<>>;

enum class OptionType {
  Integer,  // a whole number in [min, max]; counts, sizes and seeds, so never negative
  Real,     // a finite number in [min, max], or in (min, max] where the minimum is excluded
  Choice,   // one word of a list: on|off, low|medium|high
};

struct OptionSpec {
  std::string key;
  OptionType type = OptionType::Integer;
  std::string help;  // what the value means, one phrase
  uint64_t integer_min = 0, integer_max = 0, integer_default = 0;
  float real_min = 0.0f, real_max = 0.0f, real_default = 0.0f;
  bool real_min_excluded = false;
  std::vector<std::string> choices;
  std::string choice_default;

  std::string range_text() const;    // "[8, 100000000]", "(0, 64]", "on, off"
  std::string allowed_text() const;  // "a whole number in [8, 100000000]", "one of on, off"
  std::string default_text() const;  // "20000", "0.2", "on"
};

// One line each in a table: key, default, range, help.
OptionSpec integer_option(std::string key, uint64_t fallback, uint64_t min, uint64_t max,
                          std::string help);
OptionSpec real_option(std::string key, float fallback, float min, float max, std::string help);
// In (min, max]: for a value that must stay above its minimum, such as a density.
OptionSpec real_option_above(std::string key, float fallback, float min, float max,
                             std::string help);
OptionSpec choice_option(std::string key, std::string fallback, std::vector<std::string> choices,
                         std::string help);

class OptionValues;

class OptionTable {
 public:
  OptionTable() = default;  // takes no options
  // `noun` names the options in messages: "option" for a renderer's, "parameter" for a
  // generator's. Each spec's default must satisfy its own range (asserted).
  OptionTable(std::string noun, std::vector<OptionSpec> specs);

  const std::vector<OptionSpec>& specs() const { return specs_; }
  const std::string& noun() const { return noun_; }
  const OptionSpec* find(std::string_view key) const;

  // Every key of `given` checked against the table and every value parsed; absent keys take
  // their defaults. Throws InputError in the format above, starting with `context`.
  OptionValues parse(const OptionText& given, std::string_view context) const;

  // "tris (a whole number in [8, 100000000], default 20000), seed (...)", or "none".
  std::string summary() const;
  // One line per option, each starting with `indent`: "count=N  help; a whole number in
  // [1, 64], default 4", "mode=fast|slow  help; default fast".
  std::string help(std::string_view indent) const;

 private:
  std::string noun_ = "option";
  std::vector<OptionSpec> specs_;
};

// What OptionTable::parse found, by key. Asking for a key the table does not declare, or as
// another type, is a bug in the caller (asserted), not bad input.
class OptionValues {
 public:
  uint64_t integer(std::string_view key) const;
  float real(std::string_view key) const;
  const std::string& choice(std::string_view key) const;
  bool declares(std::string_view key) const;
  bool given(std::string_view key) const;  // typed by the user, not a default

 private:
  friend class OptionTable;
  struct Value {
    std::string key;
    OptionType type = OptionType::Integer;
    bool given = false;
    uint64_t integer = 0;
    float real = 0.0f;
    std::string choice;
  };
  const Value& value(std::string_view key, OptionType type) const;
  std::vector<Value> values_;  // one per spec, in table order
};

// "key=value" added to `options`. Throws InputError starting with `context` when the text has
// no '=' or no key, or when the key is already there (naming both values).
void add_option(OptionText& options, std::string_view text, std::string_view context,
                std::string_view noun = "option");
// "k=v&k=v" (a generator URI's query), each pair through add_option. Empty text: no options.
OptionText split_options(std::string_view text, char separator, std::string_view context,
                         std::string_view noun = "option");

}  // namespace rvr
