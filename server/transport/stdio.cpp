#include "server/transport/stdio.hpp"

#include <unistd.h>

#include <cerrno>
#include <memory>

namespace mgf::lsp {

ReadFunction stdin_reader() {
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
