// SPDX-License-Identifier: Apache-2.0
#include "common/util/options.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>
#include <tuple>

#include "common/util/error.h"

namespace rvr {

namespace {

std::string join(const std::vector<std::string>& words, std::string_view separator) {
  std::string out;
  for (const std::string& w : words) {
    if (!out.empty()) out += separator;
    out += w;
  }
  return out;
}

// The one format of a value's error (common/util/options.h).
[[noreturn]] void bad_value(std::string_view context, std::string_view noun, const OptionSpec& spec,
                            std::string_view value, std::string_view problem) {
  throw_input_error(context, 0,
                    std::string(noun) + " " + spec.key + "='" + std::string(value) + "' " +
                        std::string(problem) + "; " + spec.key + " takes " + spec.allowed_text() +
                        " (default " + spec.default_text() + ")");
}

// from_chars takes no leading space or '+', and the number must be the whole text: no unit or
// trailing junk slips through.
template <class T>
std::errc read_number(std::string_view text, T& value) {
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(text.data(), last, value);
  return ec == std::errc() && end != last ? std::errc::invalid_argument : ec;
}

OptionSpec spec_of(std::string key, OptionType type, std::string help) {
  OptionSpec s;
  s.key = std::move(key);
  s.type = type;
  s.help = std::move(help);
  return s;
}

}  // namespace

// ---- Specs ------------------------------------------------------------------------------

std::string OptionSpec::range_text() const {
  switch (type) {
    case OptionType::Integer:
      return "[" + std::to_string(integer_min) + ", " + std::to_string(integer_max) + "]";
    case OptionType::Real:
      return std::string(real_min_excluded ? "(" : "[") + number_text(real_min) + ", " +
             number_text(real_max) + "]";
    case OptionType::Choice: return join(choices, ", ");
  }
  return {};
}

std::string OptionSpec::allowed_text() const {
  switch (type) {
    case OptionType::Integer: return "a whole number in " + range_text();
    case OptionType::Real: return "a number in " + range_text();
    case OptionType::Choice: return "one of " + range_text();
  }
  return {};
}

std::string OptionSpec::default_text() const {
  switch (type) {
    case OptionType::Integer: return std::to_string(integer_default);
    case OptionType::Real: return number_text(real_default);
    case OptionType::Choice: return choice_default;
  }
  return {};
}

OptionSpec integer_option(std::string key, uint64_t fallback, uint64_t min, uint64_t max,
                          std::string help) {
  OptionSpec s = spec_of(std::move(key), OptionType::Integer, std::move(help));
  std::tie(s.integer_default, s.integer_min, s.integer_max) = std::tuple(fallback, min, max);
  return s;
}

OptionSpec real_option(std::string key, float fallback, float min, float max, std::string help) {
  OptionSpec s = spec_of(std::move(key), OptionType::Real, std::move(help));
  std::tie(s.real_default, s.real_min, s.real_max) = std::tuple(fallback, min, max);
  return s;
}

OptionSpec real_option_above(std::string key, float fallback, float min, float max,
                             std::string help) {
  OptionSpec s = real_option(std::move(key), fallback, min, max, std::move(help));
  s.real_min_excluded = true;
  return s;
}

OptionSpec choice_option(std::string key, std::string fallback, std::vector<std::string> choices,
                         std::string help) {
  OptionSpec s = spec_of(std::move(key), OptionType::Choice, std::move(help));
  s.choices = std::move(choices);
  s.choice_default = std::move(fallback);
  return s;
}

// ---- Table ------------------------------------------------------------------------------

OptionTable::OptionTable(std::string noun, std::vector<OptionSpec> specs)
    : noun_(std::move(noun)), specs_(std::move(specs)) {
  for ([[maybe_unused]] const OptionSpec& s : specs_) {
    assert(s.type != OptionType::Integer ||
           (s.integer_min <= s.integer_default && s.integer_default <= s.integer_max));
    assert(s.type != OptionType::Real ||
           ((s.real_min_excluded ? s.real_min < s.real_default : s.real_min <= s.real_default) &&
            s.real_default <= s.real_max));
    assert(s.type != OptionType::Choice ||
           std::find(s.choices.begin(), s.choices.end(), s.choice_default) != s.choices.end());
  }
}

const OptionSpec* OptionTable::find(std::string_view key) const {
  for (const OptionSpec& s : specs_)
    if (s.key == key) return &s;
  return nullptr;
}

OptionValues OptionTable::parse(const OptionText& given, std::string_view context) const {
  for (const auto& [key, value] : given)
    if (!find(key))
      throw_input_error(context, 0,
                        "unknown " + noun_ + " '" + key + "' (=" + value + "); valid " + noun_ +
                            "s: " + summary());
  OptionValues out;
  for (const OptionSpec& spec : specs_) {
    OptionValues::Value v;
    v.key = spec.key;
    v.type = spec.type;
    v.integer = spec.integer_default;
    v.real = spec.real_default;
    v.choice = spec.choice_default;
    const auto it = given.find(spec.key);
    if (it != given.end()) {
      const std::string& text = it->second;
      v.given = true;
      switch (spec.type) {
        case OptionType::Integer: {
          const std::errc ec = read_number(text, v.integer);
          if (ec == std::errc::invalid_argument)
            bad_value(context, noun_, spec, text, "is not a whole number");
          if (ec != std::errc() || v.integer < spec.integer_min || v.integer > spec.integer_max)
            bad_value(context, noun_, spec, text, "is out of range");
          break;
        }
        case OptionType::Real: {
          const std::errc ec = read_number(text, v.real);
          if (ec == std::errc::invalid_argument || (ec == std::errc() && !std::isfinite(v.real)))
            bad_value(context, noun_, spec, text, "is not a number");
          const bool above_min =
              spec.real_min_excluded ? v.real > spec.real_min : v.real >= spec.real_min;
          if (ec != std::errc() || !above_min || v.real > spec.real_max)
            bad_value(context, noun_, spec, text, "is out of range");
          break;
        }
        case OptionType::Choice:
          if (std::find(spec.choices.begin(), spec.choices.end(), text) == spec.choices.end())
            bad_value(context, noun_, spec, text, "is not one of the choices");
          v.choice = text;
          break;
      }
    }
    out.values_.push_back(std::move(v));
  }
  return out;
}

std::string OptionTable::summary() const {
  std::vector<std::string> parts;
  for (const OptionSpec& s : specs_)
    parts.push_back(s.key + " (" + s.allowed_text() + ", default " + s.default_text() + ")");
  return parts.empty() ? "none" : join(parts, ", ");
}

std::string OptionTable::help(std::string_view indent) const {
  std::string out;
  for (const OptionSpec& s : specs_) {
    const std::string placeholder = s.type == OptionType::Choice    ? join(s.choices, "|")
                                    : s.type == OptionType::Integer ? "N"
                                                                    : "X";
    // A choice's placeholder already lists what is allowed.
    const std::string allowed = s.type == OptionType::Choice ? "" : s.allowed_text() + ", ";
    out += std::string(indent) + s.key + "=" + placeholder + "  " + s.help + "; " + allowed +
           "default " + s.default_text() + "\n";
  }
  return out;
}

// ---- Values -----------------------------------------------------------------------------

const OptionValues::Value& OptionValues::value(std::string_view key, OptionType type) const {
  for (const Value& v : values_)
    if (v.key == key) {
      assert(v.type == type && "read as the type the table declares");
      if (v.type == type) return v;
      break;
    }
  assert(false && "a key the option table declares");
  std::abort();
}

uint64_t OptionValues::integer(std::string_view key) const {
  return value(key, OptionType::Integer).integer;
}
float OptionValues::real(std::string_view key) const { return value(key, OptionType::Real).real; }
const std::string& OptionValues::choice(std::string_view key) const {
  return value(key, OptionType::Choice).choice;
}

bool OptionValues::declares(std::string_view key) const {
  return std::any_of(values_.begin(), values_.end(), [&](const Value& v) { return v.key == key; });
}

bool OptionValues::given(std::string_view key) const {
  return std::any_of(values_.begin(), values_.end(),
                     [&](const Value& v) { return v.key == key && v.given; });
}

// ---- Text -------------------------------------------------------------------------------

void add_option(OptionText& options, std::string_view text, std::string_view context,
                std::string_view noun) {
  const size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw_input_error(context, 0, "expected key=value, got '" + std::string(text) + "'");
  const std::string key(text.substr(0, eq));
  const std::string value(text.substr(eq + 1));
  const auto [it, inserted] = options.emplace(key, value);
  if (!inserted)
    throw_input_error(context, 0,
                      std::string(noun) + " " + key + " is given twice (" + key + "=" + it->second +
                          ", then " + key + "=" + value + "); give each " + std::string(noun) +
                          " once");
}

OptionText split_options(std::string_view text, char separator, std::string_view context,
                         std::string_view noun) {
  OptionText options;
  while (!text.empty()) {
    const size_t end = text.find(separator);
    add_option(options, text.substr(0, end), context, noun);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return options;
}

}  // namespace rvr
