// Path patterns of `files`, `exclude` and `overrides`.
#include "lint/glob.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mgf::lint {
namespace {

TEST(Glob, PatternsWithoutSlashMatchTheNameAtAnyDepth) {
  EXPECT_TRUE(glob_match("*.mgf", "a.mgf"));
  EXPECT_TRUE(glob_match("*.mgf", "lib/deep/a.mgf"));
  EXPECT_FALSE(glob_match("*.mgf", "a.mgf.bak"));
  EXPECT_FALSE(glob_match("*.mgf", "a.MGF"));  // case-sensitive
  EXPECT_TRUE(glob_match("build", "x/build"));
  EXPECT_TRUE(glob_match("build/", "build"));  // a trailing slash is ignored
}

TEST(Glob, PatternsWithSlashAreAnchored) {
  EXPECT_TRUE(glob_match("lib/*.mgf", "lib/a.mgf"));
  EXPECT_FALSE(glob_match("lib/*.mgf", "x/lib/a.mgf"));
  EXPECT_FALSE(glob_match("lib/*.mgf", "lib/sub/a.mgf"));  // * stops at '/'
  EXPECT_TRUE(glob_match("/lib/*.mgf", "lib/a.mgf"));
  EXPECT_TRUE(glob_match("./lib/*.mgf", "lib/a.mgf"));
  // `./lib` and `/lib` name the folder at the base, as the README says of any pattern with a
  // '/' (found by review: `./lib` matched `sub/lib` too); `lib/` is still a name.
  for (const char* p : {"./lib", "/lib", "lib/sub", "./lib/"}) EXPECT_TRUE(glob_anchored(p)) << p;
  for (const char* p : {"lib", "lib/", "*.mgf"}) EXPECT_FALSE(glob_anchored(p)) << p;
  EXPECT_TRUE(glob_match("./lib", "lib"));
  EXPECT_FALSE(glob_match("./lib", "sub/lib"));
  EXPECT_TRUE(glob_match("lib/", "sub/lib"));
}

TEST(Glob, GlobstarCrossesDirectories) {
  EXPECT_TRUE(glob_match("**/*.mgf", "a.mgf"));  // `**/` may match no directory
  EXPECT_TRUE(glob_match("**/*.mgf", "x/y/a.mgf"));
  EXPECT_TRUE(glob_match("lib/**", "lib/a/b.mgf"));
  EXPECT_FALSE(glob_match("lib/**", "lib"));
  EXPECT_TRUE(glob_match("lib/**/tile.mgf", "lib/tile.mgf"));
  EXPECT_TRUE(glob_match("lib/**/tile.mgf", "lib/a/b/tile.mgf"));
  EXPECT_FALSE(glob_match("lib/**/tile.mgf", "lib/a/b/tiles.mgf"));
}

TEST(Glob, QuestionMarksClassesAndEscapes) {
  EXPECT_TRUE(glob_match("scene?.mgf", "scene1.mgf"));
  EXPECT_FALSE(glob_match("scene?.mgf", "scene12.mgf"));
  EXPECT_FALSE(glob_match("a?b", "a/b"));
  EXPECT_TRUE(glob_match("design[0-9].mgf", "design4.mgf"));
  EXPECT_FALSE(glob_match("design[0-9].mgf", "designx.mgf"));
  EXPECT_TRUE(glob_match("design[!0-9].mgf", "designx.mgf"));
  EXPECT_TRUE(glob_match("[[]x", "[x"));
  EXPECT_TRUE(glob_match("a[", "a["));  // an unclosed bracket is literal
  EXPECT_TRUE(glob_match("\\*.mgf", "*.mgf"));
  EXPECT_FALSE(glob_match("\\*.mgf", "a.mgf"));
}

TEST(Glob, StarsBacktrack) {
  EXPECT_TRUE(glob_match("*a*b*c", "xxaxxbxxc"));
  EXPECT_FALSE(glob_match("*a*b*c", "xxaxxcxxb"));
  EXPECT_TRUE(glob_match("*.tar.gz", "x.tar.tar.gz"));
  // A single `*` before a `**` backtracks too (found by review: these did not match).
  EXPECT_TRUE(glob_match("*a**/b", "aab"));
  EXPECT_TRUE(glob_match("*?**/b", "*ab"));
  EXPECT_TRUE(glob_match("x*y**/z", "xayyq/z"));
  EXPECT_FALSE(glob_match("*a**/b", "a/ab/c"));
}

// Several `**` on a deep path: every continuation of each `**` is tried once, so the steps grow
// with the pattern's length times the path's (found by review: `**/d/**/d/**/d/**/zz` against a
// file 80 folders deep took 37 s, retrying the rest of the pattern at every position after each
// `**`). The bound, not a time, is what is checked.
TEST(Glob, SeveralGlobstarsOnADeepPathTakeFewSteps) {
  std::string deep;
  for (int i = 0; i < 120; ++i) deep += "d/";
  const std::string pattern = "**/d/**/d/**/d/**/zz";
  std::size_t steps = 0;
  EXPECT_FALSE(glob_match(pattern, deep + "x.mgf", steps));
  EXPECT_LT(steps, 4 * pattern.size() * (deep.size() + 5));
  steps = 0;
  EXPECT_TRUE(glob_match(pattern, deep + "zz", steps));
  EXPECT_LT(steps, 4 * pattern.size() * (deep.size() + 2));
  // The same answers as before, at the edges of `**/` matching no folder.
  EXPECT_TRUE(glob_match("**/d/**/d/**/d/**/zz", "d/d/d/zz"));
  EXPECT_FALSE(glob_match("**/d/**/d/**/d/**/zz", "d/d/zz"));
  EXPECT_TRUE(glob_match("a/**/**/b", "a/b"));
  EXPECT_TRUE(glob_match("a**b/**c", "axx/yb/c"));
  EXPECT_FALSE(glob_match("a**b/**c", "axx/yb/"));
  EXPECT_TRUE(glob_match("**/x**", "d/d/xd/d"));
}

TEST(Glob, RelativeTo) {
  EXPECT_EQ(relative_to("/p", "/p/lib/a.mgf"), "lib/a.mgf");
  EXPECT_EQ(relative_to("/p/", "/p/./lib/../a.mgf"), "a.mgf");
  EXPECT_EQ(relative_to("/p", "/q/a.mgf"), "");
  EXPECT_EQ(relative_to("/p", "/p"), "");
}

}  // namespace
}  // namespace mgf::lint
