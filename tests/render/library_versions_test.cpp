#include "render/library_versions.h"

#include <gtest/gtest.h>

#include <map>
#include <regex>

TEST(LibraryVersions, EveryRenderingLibraryReportsAVersion) {
  std::map<std::string, std::string> versions;
  for (const auto& [name, version] : liondance::render::library_versions())
    versions[name] = version;
  const std::regex dotted(R"(\d+\.\d+(\.\d+)*)");
  for (const char* name : {"Embree", "OpenEXR", "OpenImageIO", "OpenColorIO", "oneTBB"}) {
    ASSERT_TRUE(versions.count(name)) << name;
    EXPECT_TRUE(std::regex_match(versions[name], dotted)) << name << " " << versions[name];
  }
  EXPECT_EQ(versions["Embree"].substr(0, 2), "3.");
}
