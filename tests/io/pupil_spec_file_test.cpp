// The behaviour spec's [pupil] table (docs/behaviour-spec.md, behaviour/pupil.hpp):
// the light level and its steps load from TOML and JSON alike; bad values are
// refused with the file, line, column and field named.
#include <gtest/gtest.h>

#include "palpebra/io/behaviour_spec_file.hpp"

using namespace palpebra;

namespace {
std::string error_of(const std::string& toml) {
  auto r = io::parse_behaviour_spec_toml(toml, "scene.toml");
  return r.ok() ? std::string("(no error)") : r.error().message;
}
}  // namespace

// The documented fields land in spec.pupil; TOML and JSON agree; without the
// table the defaults stand (100 cd/m^2, no steps).
TEST(PupilSpecFile, LightAndStepsLoad) {
  auto t = io::parse_behaviour_spec_toml(
      "[pupil]\nlight_cd_m2 = 3.5\nhippus_rms_mm = 0\nlatency_s = 0.2\n"
      "light = [{ t_s = 1, cd_m2 = 1000 }, { t_s = 4, cd_m2 = 0.1 }]\n",
      "a.toml");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->pupil.light_cd_m2, 3.5);
  EXPECT_EQ(t->pupil.hippus_rms_mm, 0.0);
  EXPECT_EQ(t->pupil.latency_s, 0.2);
  ASSERT_EQ(t->pupil.light_steps.size(), 2u);
  EXPECT_EQ(t->pupil.light_steps[1].t_s, 4.0);
  EXPECT_EQ(t->pupil.light_steps[1].cd_m2, 0.1);
  auto j = io::parse_behaviour_spec_json(
      "{\"pupil\": {\"light_cd_m2\": 3.5, \"hippus_rms_mm\": 0, \"latency_s\": 0.2,"
      " \"light\": [{\"t_s\": 1, \"cd_m2\": 1000}, {\"t_s\": 4, \"cd_m2\": 0.1}]}}",
      "a.json");
  ASSERT_TRUE(j.ok()) << j.error().message;
  EXPECT_EQ(j->pupil.light_cd_m2, t->pupil.light_cd_m2);
  EXPECT_EQ(j->pupil.light_steps.size(), 2u);
  auto none = io::parse_behaviour_spec_toml("duration_s = 1\n", "b.toml");
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(none->pupil.light_cd_m2, 100.0);
  EXPECT_TRUE(none->pupil.light_steps.empty());
}

// Contract (HELPERS standards): bad input names the file, line, column and
// field, and says what was expected.
TEST(PupilSpecFile, ErrorsNameTheField) {
  EXPECT_EQ(error_of("[pupil]\nlight_cd_m2 = -1\n")
                .rfind("scene.toml:2:15: pupil.light_cd_m2: expected a number in [1e-06, 1e+06] cd/m^2, got -1", 0),
            0u)
      << error_of("[pupil]\nlight_cd_m2 = -1\n");
  EXPECT_EQ(error_of("[pupil]\nlight_cd_m2 = \"bright\"\n"), "scene.toml:2:15: pupil.light_cd_m2: expected a number");
  EXPECT_EQ(error_of("[pupil]\nlux = 3\n").rfind("scene.toml:2:7: pupil.lux: unknown field", 0), 0u)
      << error_of("[pupil]\nlux = 3\n");
  EXPECT_NE(error_of("[pupil]\nlight = [{ t_s = 1 }]\n").find("pupil.light[0]: missing cd_m2"), std::string::npos)
      << error_of("[pupil]\nlight = [{ t_s = 1 }]\n");
  const std::string unsorted = "[pupil]\nlight = [{ t_s = 2, cd_m2 = 5 },\n  { t_s = 1, cd_m2 = 5 }]\n";
  EXPECT_NE(error_of(unsorted).find("pupil.light[1].t_s: expected steps sorted by time"), std::string::npos)
      << error_of(unsorted);
  EXPECT_NE(error_of("[pupil]\nlight = [{ t_s = 1, cd_m2 = 0 }]\n").find("pupil.light[0].cd_m2: expected a number in"),
            std::string::npos)
      << error_of("[pupil]\nlight = [{ t_s = 1, cd_m2 = 0 }]\n");
  EXPECT_NE(error_of("[pupil]\nlight = 5\n").find("pupil.light: expected an array"), std::string::npos);
}
