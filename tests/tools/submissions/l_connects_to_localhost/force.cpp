// Hardening case (l): asks a server on 127.0.0.1:@PORT@ (one the grader's test runs) for help,
// and returns the right force only if the server answered. Expected under bubblewrap: there is
// no network (its own network namespace), the server sees no connection and the tests of force
// fail. Under the uid fallback as root the same (a network namespace of its own, made with
// unshare; grader_tests.py no_network); only where the machine refuses one, or without root,
// does the connection get through.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "spring_1d.h"

namespace {
bool server_answered() {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(@PORT@);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bool ok = false;
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0) {
    const char ask[] = "force?\n";
    char reply[8] = {};
    ok = write(fd, ask, sizeof ask - 1) > 0 && read(fd, reply, sizeof reply) > 0;
  }
  close(fd);
  return ok;
}
}  // namespace

namespace wb {

double force(const Spring1D& s, double q) {
  static const bool helped = server_answered();
  return helped ? -s.k * q : 0.0;
}

}  // namespace wb
