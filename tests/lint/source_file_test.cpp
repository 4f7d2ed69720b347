// SourceFile against files that change under it: a mapped file truncated by another program
// while it is read must neither end the process (SIGBUS) nor pass for what it was.
#include "lint/source_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "lint/disk_file_source.hpp"

namespace mgf::lint {
namespace {

namespace fs = std::filesystem;

struct TempFile {
  explicit TempFile(const std::string& name, const std::string& text)
      : path(fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
    std::ofstream(path, std::ios::binary) << text;
  }
  ~TempFile() { fs::remove(path); }
  fs::path path;
};

// Enough pages that the cut leaves whole pages past the new end.
std::string mesh(std::size_t bytes) {
  std::string s;
  for (int i = 0; s.size() < bytes; ++i)
    s += "v v" + std::to_string(i) + " =\n\tp " + std::to_string(i) + " 0 0\n";
  return s;
}

TEST(SourceFile, ATruncatedMappingReadsZerosAndSaysSo) {
  const std::string text = mesh(1 << 16);
  TempFile f("mgf_truncated", text);
  SourceFile source;
  std::string error;
  ASSERT_TRUE(source.open(f.path.string(), error)) << error;
  ASSERT_EQ(source.text(), text);
  EXPECT_FALSE(source.changed());
  fs::resize_file(f.path, 100);
  // Every byte past the first page is gone from the file: each read of it faults, and reads 0.
  std::size_t zeros = 0;
  for (const char c : source.text()) zeros += c == '\0';
  EXPECT_TRUE(source.changed());
  EXPECT_GE(zeros, text.size() - 8192);
  EXPECT_EQ(source.text().substr(0, 100), text.substr(0, 100));
}

TEST(SourceFile, AFileLeftAloneIsNotChanged) {
  TempFile f("mgf_unchanged", mesh(1 << 14));
  SourceFile source;
  std::string error;
  ASSERT_TRUE(source.open(f.path.string(), error)) << error;
  std::size_t newlines = 0;
  for (const char c : source.text()) newlines += c == '\n';
  EXPECT_GT(newlines, 0u);
  EXPECT_FALSE(source.changed());
  SourceFile moved = std::move(source);
  EXPECT_FALSE(moved.changed());
}

// The same through the file source that reads includes, which lists what changed.
TEST(SourceFile, TheFileSourceListsWhatChangedWhileRead) {
  TempFile f("mgf_included", mesh(1 << 16));
  DiskFileSource disk;
  std::string error;
  const model::LoadedFile* loaded = disk.load(f.path.string(), error);
  ASSERT_NE(loaded, nullptr) << error;
  EXPECT_TRUE(disk.changed_while_read().empty());
  fs::resize_file(f.path, 0);
  std::size_t zeros = 0;
  for (const char c : loaded->text) zeros += c == '\0';
  EXPECT_EQ(zeros, loaded->text.size());
  EXPECT_EQ(disk.changed_while_read(), std::vector<std::string>{DiskFileSource::key_for(f.path)});
}

}  // namespace
}  // namespace mgf::lint
