// One lookup of config/ and scenario files for every process: the names, the environment, and
// what a name or a path resolves to.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "kestrel/common/paths.hpp"

namespace kestrel {
namespace {

// Sets an environment variable for one test and puts back what was there.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    const char* old = std::getenv(name);
    had_ = old != nullptr;
    if (had_) old_ = old;
    if (value) ::setenv(name, value, 1);
    else ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (had_) ::setenv(name_, old_.c_str(), 1);
    else ::unsetenv(name_);
  }

 private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

TEST(Paths, ANameIsAScenarioFileAndAPathIsItself) {
  EXPECT_EQ(scenario_path("corridor_person", "/etc/k/scenarios"), "/etc/k/scenarios/corridor_person.yaml");
  EXPECT_EQ(scenario_path("site.yaml", "/etc/k/scenarios"), "site.yaml");
  EXPECT_EQ(scenario_path("sites/hall", "/etc/k/scenarios"), "sites/hall");
}

TEST(Paths, ScenarioNamesAreLookedUpWhereTheSimulatorLooks) {
  {
    ScopedEnv e("KESTREL_SCENARIO_DIR", nullptr);
    EXPECT_EQ(scenario_dir("/etc/k"), "/etc/k/scenarios");
  }
  {
    ScopedEnv e("KESTREL_SCENARIO_DIR", "/srv/run7/scenarios");
    EXPECT_EQ(scenario_dir("/etc/k"), "/srv/run7/scenarios");
    EXPECT_EQ(scenario_path("crossing"), "/srv/run7/scenarios/crossing.yaml");
  }
  {
    ScopedEnv e("KESTREL_SCENARIO_DIR", "");  // empty: unset
    EXPECT_EQ(scenario_dir("/etc/k"), "/etc/k/scenarios");
  }
}

TEST(Paths, TheConfigDirIsTheEnvironmentsOrTheTreesOwn) {
  {
    ScopedEnv e("KESTREL_CONFIG_DIR", "/etc/kestrel");
    EXPECT_EQ(find_config_dir(), "/etc/kestrel");
  }
  ScopedEnv e("KESTREL_CONFIG_DIR", nullptr);
  // This test runs from <build>/bin: the build tree's binaries find the source tree's config/.
  EXPECT_EQ(std::filesystem::canonical(find_config_dir()), std::filesystem::canonical(std::string(KESTREL_SOURCE_DIR) + "/config"));
}

}  // namespace
}  // namespace kestrel
