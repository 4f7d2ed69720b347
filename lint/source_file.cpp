#include "lint/source_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "grammar/syntax/scanner.hpp"

namespace mgf::lint {

SourceFile::SourceFile(SourceFile&& other) noexcept {
  *this = std::move(other);
}

SourceFile& SourceFile::operator=(SourceFile&& other) noexcept {
  if (this != &other) {
    release();
    owned_ = std::move(other.owned_);
    map_ = std::exchange(other.map_, nullptr);
    map_size_ = std::exchange(other.map_size_, 0);
    text_ = map_ ? std::string_view(static_cast<const char*>(map_), map_size_)
                 : std::string_view(owned_);
    other.text_ = {};
  }
  return *this;
}

SourceFile::~SourceFile() {
  release();
}

void SourceFile::release() {
  if (map_) munmap(map_, map_size_);
  map_ = nullptr;
  map_size_ = 0;
  owned_.clear();
  text_ = {};
}

void SourceFile::assign(std::string text) {
  release();
  owned_ = std::move(text);
  text_ = owned_;
}

bool SourceFile::open(const std::string& path, std::string& error) {
  release();
  const bool is_stdin = path == "-";
  const int fd = is_stdin ? STDIN_FILENO : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = fmt::format("cannot open: {}", std::strerror(errno));
    return false;
  }
  struct stat st {};
  if (fstat(fd, &st) != 0) {
    error = fmt::format("cannot read: {}", std::strerror(errno));
    if (!is_stdin) ::close(fd);
    return false;
  }
  if (S_ISDIR(st.st_mode)) {
    error = "is a directory";
    if (!is_stdin) ::close(fd);
    return false;
  }
  // A device named as a file (/dev/zero, a disk) would be read until the 4 GiB limit, or for
  // ever; standard input may be a terminal, and pipes are read to their end.
  if (!is_stdin && (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode))) {
    error = "is a device, not a file";
    ::close(fd);
    return false;
  }
  auto too_large = [&](std::uint64_t size) {
    if (size <= syntax::kMaxBufferBytes) return false;
    error = fmt::format("file is too large ({} bytes; the limit is 4 GiB)", size);
    return true;
  };
  if (S_ISREG(st.st_mode) && st.st_size > 0) {
    if (too_large(static_cast<std::uint64_t>(st.st_size))) {
      if (!is_stdin) ::close(fd);
      return false;
    }
    // MAP_POPULATE maps the whole file at once: one call instead of a page fault every 4 KiB,
    // since the scanner reads every byte anyway.
    void* p = mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ,
                   MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p != MAP_FAILED) {
      madvise(p, static_cast<std::size_t>(st.st_size), MADV_SEQUENTIAL);
      map_ = p;
      map_size_ = static_cast<std::size_t>(st.st_size);
      text_ = std::string_view(static_cast<const char*>(p), map_size_);
      if (!is_stdin) ::close(fd);
      return true;
    }
  }
  // Pipes, terminals, special files, or mmap refused: read it all.
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = fmt::format("cannot read: {}", std::strerror(errno));
      if (!is_stdin) ::close(fd);
      owned_.clear();
      return false;
    }
    if (n == 0) break;
    if (too_large(owned_.size() + static_cast<std::size_t>(n))) {
      if (!is_stdin) ::close(fd);
      owned_.clear();
      return false;
    }
    owned_.append(buf, static_cast<std::size_t>(n));
  }
  if (!is_stdin) ::close(fd);
  text_ = owned_;
  return true;
}

}  // namespace mgf::lint
