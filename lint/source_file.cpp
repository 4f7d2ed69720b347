#include "lint/source_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <utility>

#include "grammar/syntax/scanner.hpp"

namespace mgf::lint {
namespace {

// The mappings the SIGBUS handler may repair: a fixed table, so that the handler reads it
// without locks or allocation. `begin` is 0 for a free entry and 1 while one is being filled.
struct MappedRange {
  std::atomic<std::uintptr_t> begin{0};
  std::atomic<std::uintptr_t> end{0};
  std::atomic<bool> changed{false};
};
constexpr int kMappedRanges = 4096;  // more files than this at once are read, not mapped
MappedRange g_ranges[kMappedRanges];
std::uintptr_t g_page = 4096;
struct sigaction g_previous {};

void on_sigbus(int sig, siginfo_t* info, void* context) {
  const auto at = reinterpret_cast<std::uintptr_t>(info->si_addr);
  for (MappedRange& r : g_ranges) {
    const std::uintptr_t begin = r.begin.load(std::memory_order_acquire);
    if (begin <= 1 || at < begin || at >= r.end.load(std::memory_order_acquire)) continue;
    // Zeros for the page the file no longer has; the read is retried on return.
    void* page = reinterpret_cast<void*>(at & ~(g_page - 1));
    if (mmap(page, g_page, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0) !=
        MAP_FAILED) {
      r.changed.store(true, std::memory_order_release);
      return;
    }
    break;
  }
  // Not a file of ours: whatever was there before.
  if (g_previous.sa_flags & SA_SIGINFO) {
    if (g_previous.sa_sigaction) return g_previous.sa_sigaction(sig, info, context);
  } else if (g_previous.sa_handler != SIG_IGN && g_previous.sa_handler != SIG_DFL) {
    return g_previous.sa_handler(sig);
  }
  // The default action: restored, the faulting read runs again and ends the process.
  signal(SIGBUS, SIG_DFL);
}

void install_handler() {
  static std::once_flag once;
  std::call_once(once, [] {
    g_page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    struct sigaction sa {};
    sa.sa_sigaction = on_sigbus;
    sa.sa_flags = SA_SIGINFO;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGBUS, &sa, &g_previous);
  });
}

// An entry for [p, p + size), or -1 when the table is full.
int register_range(void* p, std::size_t size) {
  install_handler();
  for (int i = 0; i < kMappedRanges; ++i) {
    std::uintptr_t free = 0;
    if (!g_ranges[i].begin.compare_exchange_strong(free, 1, std::memory_order_acq_rel)) continue;
    const auto b = reinterpret_cast<std::uintptr_t>(p);
    g_ranges[i].changed.store(false, std::memory_order_relaxed);
    g_ranges[i].end.store(b + size, std::memory_order_release);
    g_ranges[i].begin.store(b, std::memory_order_release);
    return i;
  }
  return -1;
}

}  // namespace

SourceFile::SourceFile(SourceFile&& other) noexcept {
  *this = std::move(other);
}

SourceFile& SourceFile::operator=(SourceFile&& other) noexcept {
  if (this != &other) {
    release();
    owned_ = std::move(other.owned_);
    map_ = std::exchange(other.map_, nullptr);
    map_size_ = std::exchange(other.map_size_, 0);
    slot_ = std::exchange(other.slot_, -1);
    text_ = map_ ? std::string_view(static_cast<const char*>(map_), map_size_)
                 : std::string_view(owned_);
    other.text_ = {};
  }
  return *this;
}

SourceFile::~SourceFile() {
  release();
}

bool SourceFile::changed() const {
  return slot_ >= 0 && g_ranges[slot_].changed.load(std::memory_order_acquire);
}

void SourceFile::release() {
  if (slot_ >= 0) {
    g_ranges[slot_].begin.store(0, std::memory_order_release);
    slot_ = -1;
  }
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
    // The server's bound too (one engine, one limit): below kMaxBufferBytes, so that every
    // offset and the end of the text fit 32 bits with one to spare.
    if (size < syntax::kMaxBufferBytes) return false;
    error = fmt::format("file is too large ({} bytes; the limit is {} bytes, just under 4 GiB)",
                        size, syntax::kMaxBufferBytes - 1);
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
    const int slot = p != MAP_FAILED ? register_range(p, static_cast<std::size_t>(st.st_size)) : -1;
    if (p != MAP_FAILED && slot < 0) munmap(p, static_cast<std::size_t>(st.st_size));
    if (slot >= 0) {
      madvise(p, static_cast<std::size_t>(st.st_size), MADV_SEQUENTIAL);
      slot_ = slot;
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
