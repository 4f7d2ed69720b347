// Reading an input file into one contiguous buffer, as the syntax layer requires. Regular files
// are memory-mapped (no copy, and the page cache does the I/O); pipes and terminals are read.
#pragma once

#include <string>
#include <string_view>

namespace mgf::lint {

class SourceFile {
 public:
  SourceFile() = default;
  SourceFile(SourceFile&& other) noexcept;
  SourceFile& operator=(SourceFile&& other) noexcept;
  SourceFile(const SourceFile&) = delete;
  SourceFile& operator=(const SourceFile&) = delete;
  ~SourceFile();

  // Opens `path` ("-" reads standard input). On failure returns false and sets `error` to a
  // message naming the problem (no such file, a directory, too large, ...).
  bool open(const std::string& path, std::string& error);

  // Takes `text` as the content (tests, editor buffers).
  void assign(std::string text);

  std::string_view text() const { return text_; }

 private:
  void release();

  std::string_view text_;
  std::string owned_;
  void* map_ = nullptr;
  std::size_t map_size_ = 0;
};

}  // namespace mgf::lint
