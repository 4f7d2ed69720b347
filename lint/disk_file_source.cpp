#include "lint/disk_file_source.hpp"

#include <filesystem>
#include <system_error>

namespace mgf::lint {

std::string DiskFileSource::key_for(const std::string& path) {
  std::error_code ec;
  const auto canonical = std::filesystem::canonical(path, ec);
  if (!ec) return canonical.string();
  // A file that is not there (yet: an editor's unsaved buffer is known by this key too): the
  // canonical form of what exists of its path and the rest normalised, so that `./new.mgf`,
  // `a/../new.mgf` and `new.mgf` name one file.
  const auto weak = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  return ec ? path : weak.string();
}

std::vector<std::string> DiskFileSource::changed_while_read() {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [key, entry] : by_key_)
    if (entry->source.changed()) out.push_back(key);
  return out;
}

bool DiskFileSource::has_read(const std::string& path) {
  const std::string key = key_for(path);
  std::lock_guard lock(mutex_);
  return by_key_.count(key) > 0;
}

const model::LoadedFile* DiskFileSource::load(const std::string& path, std::string& error) {
  std::lock_guard lock(mutex_);
  if (const auto it = by_path_.find(path); it != by_path_.end()) return &it->second->file;
  const std::string key = key_for(path);
  if (const auto it = by_key_.find(key); it != by_key_.end()) {
    by_path_[path] = it->second.get();
    return &it->second->file;
  }
  // Included and preloaded files must be regular files: opening a named pipe waits for a writer,
  // and a device would be read for ever. (Inputs named on the command line may be pipes.)
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
      !std::filesystem::is_directory(status)) {
    error = "is not a regular file (a device, pipe or socket)";
    return nullptr;
  }
  auto entry = std::make_unique<Entry>();
  if (!entry->source.open(path, error)) {
    // Keep the message short: the model adds the path.
    if (error.starts_with("cannot open: ")) error.erase(0, 13);
    return nullptr;
  }
  entry->file.key = key;
  entry->file.text = entry->source.text();
  Entry* raw = entry.get();
  by_key_[key] = std::move(entry);
  by_path_[path] = raw;
  return &raw->file;
}

}  // namespace mgf::lint
