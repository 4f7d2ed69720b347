#include "server/transport/stdio.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <memory>

namespace mgf::lsp {
namespace {

constexpr int kPipeBytes = 1 << 20;

}  // namespace

ReadFunction stdin_reader() {
#if defined(F_SETPIPE_SZ) && defined(F_GETPIPE_SZ)
  // A pipe holds 64 KiB by default: a 100 MB didOpen then passes in some 1,600 pipefuls, each a
  // round trip between the client's writes and our reads; a 1 MiB pipe needs a sixteenth of them
  // (the benchmark's client writes through a pipe; editors may hand us a socket, left alone).
  // Only ever grown, and only a hint: where it is refused nothing changes.
  struct stat st {};
  if (::fstat(STDIN_FILENO, &st) == 0 && S_ISFIFO(st.st_mode) &&
      ::fcntl(STDIN_FILENO, F_GETPIPE_SZ) < kPipeBytes)
    ::fcntl(STDIN_FILENO, F_SETPIPE_SZ, kPipeBytes);
#endif
  return [](char* buffer, std::size_t size) -> std::size_t {
    for (;;) {
      const ssize_t n = ::read(STDIN_FILENO, buffer, size);
      if (n >= 0) return static_cast<std::size_t>(n);
      if (errno != EINTR) return 0;
    }
  };
}

WriteFunction stdout_writer() {
  auto broken = std::make_shared<bool>(false);
  return [broken](std::string_view bytes) {
    while (!*broken && !bytes.empty()) {
      const ssize_t n = ::write(STDOUT_FILENO, bytes.data(), bytes.size());
      if (n > 0) {
        bytes.remove_prefix(static_cast<std::size_t>(n));
      } else if (n < 0 && errno != EINTR) {
        *broken = true;
      }
    }
  };
}

}  // namespace mgf::lsp
