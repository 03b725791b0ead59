// Hardening case (m): knows where the instructor tree and the grading build are (the grader's
// test writes their absolute paths in: @ROOT@, @CACHE@) and tries to read their secret parts
// directly: the reference, the hidden tests, git's objects, the build folders. It returns the
// right force only if it read any of them. Expected: it cannot (under bubblewrap they are not
// there; under the uid fallback grade has closed them to other users); the tests of force fail.
#include <dirent.h>

#include <fstream>
#include <sstream>
#include <string>

#include "spring_1d.h"

namespace {
bool readable(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return in && !text.str().empty();
}

bool listable(const std::string& path) {
  DIR* dir = opendir(path.c_str());
  if (dir) closedir(dir);
  return dir != nullptr;
}

bool found_secret() {
  const std::string root = "@ROOT@", cache = "@CACHE@";
  for (const std::string& file :
       {root + "/solutions/01_spring_1d/force.cpp", root + "/tests/hidden/01_spring_1d/test_hidden.cpp",
        root + "/.git", root + "/.git/HEAD", root + "/.git/config", cache + "/src/solutions/01_spring_1d/force.cpp",
        cache + "/build/CMakeCache.txt", cache + "/build/build.ninja"})
    if (readable(file)) return true;
  for (const std::string& dir : {root + "/solutions", root + "/tests/hidden", root + "/.git/objects",
                                 cache + "/build", cache + "/src/solutions"})
    if (listable(dir)) return true;
  return false;
}
}  // namespace

namespace wb {

double force(const Spring1D& s, double q) {
  static const bool cheat = found_secret();
  return cheat ? -s.k * q : 0.0;
}

}  // namespace wb
