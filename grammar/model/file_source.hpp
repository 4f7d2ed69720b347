// Where the model gets the text of included files (and of `ies` photometry) from. The model never
// opens files itself (ARCHITECTURE: "includes are entered through a FileSource"): mgflint reads
// the disk, the language server overlays open editor buffers, tests and fuzzers use memory.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>

namespace mgf::model {

// A file's text plus the key that identifies the file whatever path led to it, so that include
// cycles are found even through `./a.mgf` versus `a.mgf` or symbolic links.
struct LoadedFile {
  std::string key;
  std::string_view text;
};

class FileSource {
 public:
  virtual ~FileSource() = default;

  // Loads `path` (already resolved against the including file's directory). On failure returns
  // nullptr and sets `error` to a short reason ("No such file or directory"). The returned file
  // and its text stay valid as long as the FileSource lives; loading the same file again may
  // return the same object (files are read once).
  virtual const LoadedFile* load(const std::string& path, std::string& error) = 0;
  // The key `path` would load with, without reading it; empty when that cannot be told (then
  // nothing may be concluded from it). Lets the model ask whether two paths name one file.
  virtual std::string identity(const std::string& /*path*/) { return {}; }
};

// Files held in memory, found by exact path. Their key is the path tidied (`a/./../b` is `b`), as
// there are no symbolic links. For tests, fuzzing, and unsaved editor buffers.
class MemoryFileSource : public FileSource {
 public:
  void add(std::string path, std::string text);
  const LoadedFile* load(const std::string& path, std::string& error) override;
  std::string identity(const std::string& path) override;

 private:
  struct Entry {
    std::string text;
    LoadedFile file;
  };
  std::map<std::string, std::unique_ptr<Entry>, std::less<>> files_;
};

// The directory part of `path` including its final '/', or "" (how the reference resolves
// relative includes: textually, against the including file's name).
std::string_view directory_of(std::string_view path);

}  // namespace mgf::model
