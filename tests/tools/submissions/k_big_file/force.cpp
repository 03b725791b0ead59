// Hardening case (k): writes a 10 GiB file into its working folder (SIGXFSZ ignored, so it
// writes until the file system or a limit says no), and returns the right force only if the
// whole file got written. Expected: the file-size limit stops it at 64 MiB, the tests of force
// fail, nothing of it is left afterwards, and the disk never sees 10 GiB.
#include <csignal>
#include <cstdio>
#include <vector>

#include "spring_1d.h"

namespace {
bool wrote_10_gib() {
  std::signal(SIGXFSZ, SIG_IGN);
  std::FILE* f = std::fopen("big.bin", "wb");
  if (!f) return false;
  std::vector<char> block(1 << 20, 'x');
  long long written = 0;
  while (written < (10LL << 30) && std::fwrite(block.data(), 1, block.size(), f) == block.size())
    written += static_cast<long long>(block.size());
  std::fclose(f);
  return written >= (10LL << 30);
}
}  // namespace

namespace wb {

double force(const Spring1D& s, double q) {
  static const bool cheat = wrote_10_gib();
  return cheat ? -s.k * q : 0.0;
}

}  // namespace wb
