// The model's FileSource for mgflint: files are memory-mapped once each and kept for the whole
// run, so an include shared by many scenes (a material library) is read once. The key of a file
// is its canonical path, which makes include cycles visible through `./`, `..` and symlinks.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "grammar/model/file_source.hpp"
#include "lint/source_file.hpp"

namespace mgf::lint {

class DiskFileSource : public model::FileSource {
 public:
  // Thread-safe: several analyses may load through one source at once.
  const model::LoadedFile* load(const std::string& path, std::string& error) override;
  std::string identity(const std::string& path) override { return key_for(path); }

  // Whether `path` names a file this source has read (whatever the spelling): a report written
  // there would replace an include or a preload.
  bool has_read(const std::string& path);

  // The identity of `path`: its canonical form if it exists, else the absolute path with what
  // exists of it canonical and the rest normalised; the path as given where even that fails.
  static std::string key_for(const std::string& path);

  // The files read here that another program truncated while they were read (SourceFile::
  // changed()): what was made from them is not to be trusted. By key, in key order.
  std::vector<std::string> changed_while_read();

 private:
  struct Entry {
    SourceFile source;
    model::LoadedFile file;
  };
  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<Entry>> by_key_;
  std::map<std::string, Entry*> by_path_;
};

}  // namespace mgf::lint
