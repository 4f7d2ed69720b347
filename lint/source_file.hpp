// Reading an input file into one contiguous buffer, as the syntax layer requires. Regular files
// are memory-mapped (no copy, and the page cache does the I/O); pipes and terminals are read.
//
// A mapped file that another program truncates while it is read (an editor saving in place, a
// generator rewriting it) would raise SIGBUS on the first read past its new end and end the
// process. A process-wide SIGBUS handler, installed with the first mapping, maps a page of zeros
// over the faulting page of a file mapped here, marks the file as changed and lets the read go
// on: the text then holds zeros where the lost bytes were, and changed() tells the owner, who
// reports it and must not trust (or write back) what was made from it. Faults elsewhere go to the
// handler that was there before, or end the process as before.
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

  // Whether the mapped file shrank while it was read (the text has zeros where it lost bytes).
  // Safe to call from any thread; false for text that is not mapped.
  bool changed() const;

 private:
  void release();

  std::string_view text_;
  std::string owned_;
  void* map_ = nullptr;
  std::size_t map_size_ = 0;
  int slot_ = -1;  // the mapping's entry for the SIGBUS handler
};

}  // namespace mgf::lint
