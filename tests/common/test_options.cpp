// SPDX-License-Identifier: Apache-2.0
// The one KEY=VALUE parser (common/util/options.h): typed values, ranges, the one message format,
// unknown and repeated keys, wherever the text comes from.
#include <gtest/gtest.h>

#include "common/scene/generators.h"
#include "common/util/options.h"
#include "tests/common/expect_error.h"

namespace rvr {
namespace {

using testing::expect_input_error;

const OptionTable& sample_table() {
  static const OptionTable table("option",
                                 {integer_option("count", 4, 1, 64, "how many"),
                                  real_option("scale", 0.5f, 0.0f, 2.0f, "how large"),
                                  real_option_above("density", 2.0f, 0.0f, 64.0f, "how dense"),
                                  choice_option("mode", "fast", {"fast", "slow"}, "how")});
  return table;
}

OptionValues parse(const OptionText& given) { return sample_table().parse(given, "test:renderer"); }

TEST(Options, TypedValuesAndDefaults) {
  const OptionValues defaults = parse({});
  EXPECT_EQ(defaults.integer("count"), 4u);
  EXPECT_EQ(defaults.real("scale"), 0.5f);
  EXPECT_EQ(defaults.real("density"), 2.0f);
  EXPECT_EQ(defaults.choice("mode"), "fast");
  EXPECT_FALSE(defaults.given("count"));

  const OptionValues v =
      parse({{"count", "64"}, {"scale", "1e-3"}, {"density", "0.25"}, {"mode", "slow"}});
  EXPECT_EQ(v.integer("count"), 64u);
  EXPECT_EQ(v.real("scale"), 1e-3f);  // rounded as the compiler rounds the literal
  EXPECT_EQ(v.real("density"), 0.25f);
  EXPECT_EQ(v.choice("mode"), "slow");
  EXPECT_TRUE(v.given("count"));
  EXPECT_TRUE(v.declares("mode"));
  EXPECT_FALSE(v.declares("spans"));
  // The ends of a closed range are in it.
  EXPECT_EQ(parse({{"count", "1"}, {"scale", "0"}}).integer("count"), 1u);
  EXPECT_EQ(parse({{"scale", "2"}}).real("scale"), 2.0f);
}

TEST(Options, OutOfRangeIsRefusedWithTheRange) {
  for (const char* bad : {"0", "65", "18446744073709551616", "99999999999999999999999"})
    expect_input_error(
        [&] {
          parse({{"count", bad}});
        },
        {"count='" + std::string(bad) + "'", "is out of range", "a whole number in [1, 64]"});
  for (const char* bad : {"-0.5", "2.001", "1e999"})
    expect_input_error(
        [&] {
          parse({{"scale", bad}});
        },
        {"scale='" + std::string(bad) + "'", "is out of range", "a number in [0, 2]"});
  // The minimum of (0, 64] is not in it.
  expect_input_error([] { parse({{"density", "0"}}); }, {"density='0'", "out of range", "(0, 64]"});
  expect_input_error(
      [] {
        parse({{"mode", "medium"}});
      },
      {"mode='medium'", "is not one of the choices", "one of fast, slow"});
}

TEST(Options, NotANumberIsRefused) {
  for (const char* bad : {"abc", "", "-3", "1.5", "0x10", "four"})
    expect_input_error(
        [&] {
          parse({{"count", bad}});
        },
        {"count='" + std::string(bad) + "'", "is not a whole number"});
  for (const char* bad : {"abc", "", "nan", "inf", "-inf", "one"})
    expect_input_error(
        [&] {
          parse({{"scale", bad}});
        },
        {"scale='" + std::string(bad) + "'", "is not a number"});
}

TEST(Options, TrailingJunkIsRefused) {
  // The whole text is the number, or it is no number: no unit, space or sign slips through.
  for (const char* bad : {"8px", "3 ", " 3", "+3", "3,5", "1e"})
    expect_input_error([&] { parse({{"count", bad}}); }, {"count='" + std::string(bad) + "'"});
  for (const char* bad : {"0.5x", "1.5.2", "0.5 ", " 0.5", "+0.5"})
    expect_input_error(
        [&] {
          parse({{"scale", bad}});
        },
        {"scale='" + std::string(bad) + "'", "not a number"});
  expect_input_error([] { parse({{"mode", "fast "}}); }, {"mode='fast '"});
}

TEST(Options, UnknownKeyListsTheValidOnes) {
  expect_input_error(
      [] {
        parse({{"tile_size", "32"}});
      },
      {"test:renderer: unknown option 'tile_size' (=32)", "valid options:",
       "count (a whole number in [1, 64], default 4)", "mode (one of fast, slow, default fast)"});
  expect_input_error(
      [] {
        OptionTable().parse({{"bogus", "1"}}, "test:none");
      },
      {"unknown option 'bogus'", "valid options: none"});
}

TEST(Options, TheMessageNamesWhereTheKeyTheValueAndWhatIsAllowed) {
  try {
    parse({{"count", "65"}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "test:renderer: option count='65' is out of range; count takes a whole "
                 "number in [1, 64] (default 4)");
  }
  try {
    make_generator("gen:soup?size=0");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "gen:soup?size=0: parameter size='0' is out of range; size takes a number "
                 "in [1e-06, 10] (default 0.2)");
  }
}

TEST(Options, ADuplicateKeyInAGeneratorUriIsRefused) {
  expect_input_error(
      [] { make_generator("gen:sphere?tris=10&tris=20"); },
      {"gen:sphere?tris=10&tris=20", "parameter tris is given twice", "tris=10", "tris=20"});
  // Also when both say the same, and whatever the generator.
  expect_input_error([] { make_generator("gen:plane?seed=3&jitter=0.1&seed=3"); },
                     {"seed", "twice"});
  expect_input_error([] { make_generator("gen:cube?a=1&a=2"); }, {"twice"});
}

TEST(Options, ADuplicateOptionIsRefused) {
  // What --option spans=4 --option spans=8 does: each text added to one map.
  OptionText options;
  add_option(options, "spans=4", "--option");
  expect_input_error([&] { add_option(options, "spans=8", "--option"); },
                     {"--option: option spans is given twice (spans=4, then spans=8)"});
  EXPECT_EQ(options.at("spans"), "4");
  add_option(options, "depth_test=off", "--option");
  EXPECT_EQ(options.size(), 2u);
}

TEST(Options, TextWithoutAKeyIsRefused) {
  OptionText options;
  for (const char* bad : {"spans", "=4", ""})
    expect_input_error([&] { add_option(options, bad, "--option"); },
                       {"--option", "expected key=value"});
  EXPECT_TRUE(split_options("", '&', "gen:x", "parameter").empty());
  EXPECT_EQ(split_options("a=1&b=", '&', "gen:x", "parameter"),
            (OptionText{{"a", "1"}, {"b", ""}}));
  expect_input_error([] { split_options("a=1&&b=2", '&', "gen:x", "parameter"); },
                     {"gen:x", "key=value"});
}

TEST(Options, HelpComesFromTheTable) {
  const std::string help = sample_table().help("  ");
  EXPECT_NE(help.find("  count=N  how many; a whole number in [1, 64], default 4\n"),
            std::string::npos)
      << help;
  EXPECT_NE(help.find("  mode=fast|slow  how; default fast\n"), std::string::npos) << help;
  EXPECT_NE(help.find("density=X"), std::string::npos) << help;
  EXPECT_EQ(OptionTable().help("  "), "");
}

TEST(Options, EveryGeneratorDefaultParsesBackToItself) {
  // A default written in the help and the docs is a value the parser accepts, meaning the same.
  for (const GeneratorKind& kind : generator_kinds()) {
    const OptionValues defaults = kind.parameters.parse({}, kind.name);
    for (const OptionSpec& spec : kind.parameters.specs()) {
      const OptionValues typed =
          kind.parameters.parse({{spec.key, spec.default_text()}}, kind.name);
      switch (spec.type) {
        case OptionType::Integer:
          EXPECT_EQ(typed.integer(spec.key), defaults.integer(spec.key));
          break;
        case OptionType::Real: EXPECT_EQ(typed.real(spec.key), defaults.real(spec.key)); break;
        case OptionType::Choice:
          EXPECT_EQ(typed.choice(spec.key), defaults.choice(spec.key));
          break;
      }
    }
  }
}

}  // namespace
}  // namespace rvr
