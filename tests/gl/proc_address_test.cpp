// OSMesaGetProcAddress returns every entry point of entry_points.inc and nothing else, and the
// shared library exports exactly those names (its version script hides everything else).
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>

namespace {

const std::set<std::string>& listed_entry_points() {
#define SOFTGL_ENTRY(name) #name,
  static const std::set<std::string> names = {
#include "entry_points.inc"
  };
#undef SOFTGL_ENTRY
  return names;
}

TEST(ProcAddress, EveryListedEntryPointIsFound) {
  EXPECT_GT(listed_entry_points().size(), 200u);
  for (const std::string& name : listed_entry_points())
    EXPECT_NE(OSMesaGetProcAddress(name.c_str()), nullptr) << name;
}

TEST(ProcAddress, ReturnsTheFunctionItself) {
  EXPECT_EQ(OSMesaGetProcAddress("glBegin"), reinterpret_cast<OSMESAproc>(&glBegin));
  EXPECT_EQ(OSMesaGetProcAddress("OSMesaMakeCurrent"),
            reinterpret_cast<OSMESAproc>(&OSMesaMakeCurrent));
}

TEST(ProcAddress, UnknownNamesAreNull) {
  for (const char* name : {"glTexImage3D", "glBeginX", "", "gl", "glUseProgram", "OSMesaFoo", "zzz",
                           "OSMesaColorClamp"})
    EXPECT_EQ(OSMesaGetProcAddress(name), nullptr) << name;
  EXPECT_EQ(OSMesaGetProcAddress(nullptr), nullptr);
}

// nm lists the dynamic symbols the library defines: they must be the list, exactly.
TEST(ProcAddress, LibraryExportsExactlyTheList) {
  const std::string command = std::string("nm -D --defined-only '") + SOFTGL_OSMESA_LIBRARY + "'";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::set<std::string> exported;
  char line[512];
  while (std::fgets(line, sizeof line, pipe)) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    const auto space = s.rfind(' ');
    exported.insert(s.substr(space + 1));
  }
  ASSERT_EQ(pclose(pipe), 0);
  EXPECT_EQ(exported, listed_entry_points());
}

}  // namespace
