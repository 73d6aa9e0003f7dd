// Unused parts take no time (issue 5): each part of the step runs only when the scene uses
// it. The tiny ship scene is run with one part switched off at a time; summary.json's
// "step_parts" must show calls = 0 for that part and calls > 0 for every other force part.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_helpers.h"

namespace icedem::test {
namespace fs = std::filesystem;

namespace {
const char* const kParts[] = {"water", "hull_contact", "bonds", "contacts", "boundary"};

nlohmann::json parts_of(const fs::path& d, const std::string& name, const std::string& set) {
  const fs::path out = d / name;
  const std::string scene = source("tests/scenes/tiny-ship.toml");
  const int rc = icedem("run " + scene + " --threads 1 --quiet --set run.duration=0.1 " + set +
                            " --out " + out.string(),
                        (d / (name + ".log")).string());
  EXPECT_EQ(rc, 0) << slurp(d / (name + ".log"));
  if (rc != 0) return nlohmann::json::object();
  return nlohmann::json::parse(slurp(out / "summary.json"))["step_parts"];
}
}  // namespace

TEST(PartsUnused, EveryPartRunsInTheFullScene) {
  const auto d = temp_dir("parts-all");
  const auto parts = parts_of(d, "all", "");
  for (const char* p : kParts) {
    ASSERT_TRUE(parts.contains(p)) << p;
    EXPECT_GT(parts[p]["calls"].get<long long>(), 0) << p;
  }
  fs::remove_all(d);
}

TEST(PartsUnused, ASwitchedOffPartIsNeverCalled) {
  const auto d = temp_dir("parts-off");
  const std::pair<const char*, const char*> off[] = {{"water.enabled=false", "water"},
                                                     {"ship.enabled=false", "hull_contact"},
                                                     {"bond.enabled=false", "bonds"},
                                                     {"contact.enabled=false", "contacts"},
                                                     {"boundary.enabled=false", "boundary"}};
  for (const auto& [key, part] : off) {
    const auto parts = parts_of(d, part, std::string("--set ") + key);
    ASSERT_TRUE(parts.contains(part)) << key;
    EXPECT_EQ(parts[part]["calls"].get<long long>(), 0) << key;
    EXPECT_EQ(parts[part]["seconds"].get<double>(), 0.0) << key;
    for (const char* p : kParts)
      if (std::string(p) != part) {
        EXPECT_GT(parts[p]["calls"].get<long long>(), 0) << key << ": " << p;
      }
  }
  fs::remove_all(d);
}

}  // namespace icedem::test
