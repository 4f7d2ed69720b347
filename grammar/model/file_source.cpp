#include "grammar/model/file_source.hpp"

#include <filesystem>

namespace mgf::model {

void MemoryFileSource::add(std::string path, std::string text) {
  auto e = std::make_unique<Entry>();
  e->text = std::move(text);
  // Memory has no symbolic links: the tidied path names the file (`a/../b` is `b`).
  const std::string tidy = std::filesystem::path(path).lexically_normal().generic_string();
  e->file.key = tidy.empty() ? path : tidy;
  e->file.text = e->text;
  files_[std::move(path)] = std::move(e);
}

const LoadedFile* MemoryFileSource::load(const std::string& path, std::string& error) {
  const auto it = files_.find(path);
  if (it == files_.end()) {
    error = "No such file or directory";
    return nullptr;
  }
  return &it->second->file;
}

std::string MemoryFileSource::identity(const std::string& path) {
  const auto it = files_.find(path);
  return it == files_.end() ? std::string() : it->second->file.key;
}

std::string_view directory_of(std::string_view path) {
  const auto slash = path.rfind('/');
  return slash == std::string_view::npos ? std::string_view() : path.substr(0, slash + 1);
}

}  // namespace mgf::model
