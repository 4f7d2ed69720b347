#include "server/analysis/includers.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "grammar/model/file_source.hpp"
#include "grammar/syntax/scanner.hpp"
#include "lint/disk_file_source.hpp"
#include "lint/source_file.hpp"
#include "server/protocol/position_encoding.hpp"

namespace mgf::lsp::analysis {
namespace {

namespace fs = std::filesystem;

bool skipped_directory(const fs::path& p) {
  const std::string name = p.filename().string();
  return (name.size() > 1 && name[0] == '.') || name == "node_modules";
}

// Records the definition `line` makes, if any (see IncluderIndex::Definition).
void record_definition(const syntax::LogicalLine& line, std::string_view text,
                       std::vector<IncluderIndex::Definition>& out, std::size_t& vertices) {
  const auto& t = line.tokens;
  if (t.size() < 2 || t[0].length != 1) return;
  const char k = text[t[0].offset];
  const bool context =
      (k == 'c' || k == 'm' || k == 'v') && t.size() >= 3 && t[2].text(text) == "=";
  if (!context && !(k == 'o' && t.size() == 2)) return;
  if (k == 'v' && ++vertices > IncluderIndex::kMaxVerticesPerFile) return;
  const syntax::Token& name = t[1];
  const std::string_view before = text.substr(name.offset - name.column, name.column);
  const std::string_view word = name.text(text);
  out.push_back({std::string(word), k, name.line, name.column,
                 to_client_column(before, name.column, PositionEncoding::Utf16), name.length,
                 to_client_column(word, name.length, PositionEncoding::Utf16)});
}

}  // namespace

bool starts_include_word(std::string_view text, std::size_t line_start) {
  std::size_t at = line_start;
  while (at < text.size() && (text[at] == ' ' || text[at] == '\t')) ++at;
  return at + 1 < text.size() && text[at] == 'i' && (text[at + 1] == ' ' || text[at + 1] == '\t');
}

void IncluderIndex::set_roots(std::vector<std::string> roots) {
  roots_ = std::move(roots);
  built_ = false;
}

void IncluderIndex::set_include_path(std::vector<std::string> directories) {
  if (directories == include_path_) return;
  include_path_ = std::move(directories);
  built_ = false;
}

void IncluderIndex::scan_file(const std::string& path) {
  if (definitions_.count(path)) return;  // nested workspace folders reach it twice
  const std::string includer = lint::DiskFileSource::key_for(path);
  if (!scanned_.insert(includer).second) return;  // reached by a walk and by an `i` line
  lint::SourceFile file;                          // mapped, not copied
  std::string error;
  if (!file.open(path, error)) return;
  const std::string_view text = file.text();
  if (text.size() >= syntax::kMaxBufferBytes) return;
  ++files_read_;
  std::vector<Definition>& defined = definitions_[path];
  std::size_t vertices = 0;
  syntax::Scanner scanner(text);
  syntax::LogicalLine line;
  while (scanner.next(line)) {
    record_definition(line, text, defined, vertices);
    if (std::optional<std::string> target = included_key(path, line, text)) {
      auto& list = includers_[*target];
      if (list.empty()) newly_included_.push_back(*target);  // for build() to read in turn
      if (std::find(list.begin(), list.end(), includer) == list.end()) list.push_back(includer);
    }
  }
}

std::optional<std::string> IncluderIndex::included_key(const std::string& path,
                                                       const syntax::LogicalLine& line,
                                                       std::string_view text) const {
  if (line.tokens.size() < 2 || line.tokens[0].text(text) != "i") return std::nullopt;
  const std::string written(line.tokens[1].text(text));
  // Resolved as the model resolves it: absolute, or relative to the including file, or else
  // in the first include-path directory that has it.
  std::string resolved = !written.empty() && written[0] == '/'
                             ? written
                             : std::string(model::directory_of(path)) + written;
  if (written[0] != '/' && !include_path_.empty()) {
    std::error_code ec;
    if (!fs::exists(resolved, ec))
      for (const std::string& dir : include_path_)
        if (const std::string there = (fs::path(dir) / written).string(); fs::exists(there, ec)) {
          resolved = there;
          break;
        }
  }
  return lint::DiskFileSource::key_for(resolved);
}

std::vector<std::string> IncluderIndex::included_keys(const std::string& path,
                                                      std::string_view text) const {
  std::vector<std::string> out;
  if (text.size() >= syntax::kMaxBufferBytes) return out;
  // Asked of an open buffer on each of its versions, which may be a 100 MB mesh: physical lines
  // are found with memchr, and only one whose first word is `i` (and that no backslash joins
  // to the line before) is scanned as a logical line.
  syntax::Scanner scanner(text);
  syntax::LogicalLine line;
  std::uint32_t number = 0;
  for (std::size_t start = 0; start < text.size();) {
    const bool continued =
        start >= 2 && text[start - 1] == '\n'
            ? (text[start - 2] == '\\' ||
               (start >= 3 && text[start - 2] == '\r' && text[start - 3] == '\\'))
            : start >= 2 && text[start - 1] == '\r' && text[start - 2] == '\\';
    if (!continued && starts_include_word(text, start)) {
      scanner.seek(static_cast<std::uint32_t>(start), number);
      if (scanner.next(line))
        if (std::optional<std::string> target = included_key(path, line, text))
          if (std::find(out.begin(), out.end(), *target) == out.end()) out.push_back(*target);
    }
    const auto* nl =
        static_cast<const char*>(std::memchr(text.data() + start, '\n', text.size() - start));
    // A lone CR ends a line too: look for one only in the stretch before the next LF.
    const std::size_t lf = nl ? static_cast<std::size_t>(nl - text.data()) : text.size();
    const auto* cr = static_cast<const char*>(std::memchr(text.data() + start, '\r', lf - start));
    const std::size_t end = cr && static_cast<std::size_t>(cr - text.data()) + 1 < lf
                                ? static_cast<std::size_t>(cr - text.data())
                                : lf;
    start = end + 1;
    ++number;
  }
  return out;
}

void IncluderIndex::build() {
  built_ = true;
  ++builds_;
  includers_.clear();
  definitions_.clear();
  scanned_.clear();
  newly_included_.clear();
  files_read_ = 0;
  truncated_ = false;
  for (const std::string& root : roots_) {
    std::error_code ec;
    fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec);
    for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (it->is_directory(ec)) {
        if (skipped_directory(it->path())) it.disable_recursion_pending();
        continue;
      }
      if (it->path().extension() != ".mgf" || !it->is_regular_file(ec)) continue;
      if (it->file_size(ec) > kMaxFileBytes || ec) continue;
      if (files_read_ >= kMaxFiles) {
        truncated_ = true;
        break;
      }
      scan_file(it->path().string());
    }
  }
  // Included files are often not `.mgf` (`.inc` is the suggested suffix, and any name works):
  // the walk skips them, so each file an `i` line names is read in turn, wherever it is (as the
  // analysis of its includer reads it), for its own `i` lines (a chain scene.mgf -> walls.inc ->
  // brick.inc is followed to the top) and definitions. A work list of the files named for the
  // first time keeps this linear in the length of a chain.
  while (!newly_included_.empty() && !truncated_) {
    const std::string target = std::move(newly_included_.back());
    newly_included_.pop_back();
    if (scanned_.count(target)) continue;
    std::error_code ec;
    if (!fs::is_regular_file(target, ec) || fs::file_size(target, ec) > kMaxFileBytes || ec) {
      scanned_.insert(target);  // asked once
      continue;
    }
    if (files_read_ >= kMaxFiles) {
      truncated_ = true;
      break;
    }
    scan_file(target);
  }
  newly_included_.clear();
  for (auto& [key, list] : includers_) std::sort(list.begin(), list.end());
}

std::vector<IncluderIndex::Definition> IncluderIndex::definitions_in(std::string_view text) {
  std::vector<Definition> out;
  if (text.size() >= syntax::kMaxBufferBytes) return out;
  std::size_t vertices = 0;
  syntax::Scanner scanner(text);
  syntax::LogicalLine line;
  while (scanner.next(line)) record_definition(line, text, out, vertices);
  return out;
}

const std::map<std::string, std::vector<IncluderIndex::Definition>>& IncluderIndex::definitions() {
  if (!built_) build();
  return definitions_;
}

const std::vector<std::string>& IncluderIndex::includers_of(const std::string& key) {
  static const std::vector<std::string> kNone;
  if (!built_) build();
  const auto it = includers_.find(key);
  return it == includers_.end() ? kNone : it->second;
}

std::optional<std::string> IncluderIndex::context_for(const std::string& key,
                                                      const std::set<std::string>& open,
                                                      const OpenIncludes& open_includes) {
  if (roots_.empty() && open_includes.empty()) return std::nullopt;
  std::set<std::string> seen{key};
  std::string current = key;
  for (int step = 0; step < 16; ++step) {
    // The disk's includers, but an open buffer's includes replace its file's; open buffers
    // (saved or not) that include `current` come first.
    std::vector<std::string> up;
    for (const auto& [includer, targets] : open_includes)
      if (std::find(targets.begin(), targets.end(), current) != targets.end())
        up.push_back(includer);
    if (!roots_.empty())
      for (const std::string& k : includers_of(current))
        if (!open_includes.count(k)) up.push_back(k);
    // An includer already on the chain would be a cycle: skip it.
    std::vector<std::string> candidates;
    for (const std::string& k : up)
      if (!seen.count(k)) candidates.push_back(k);
    if (candidates.empty()) break;
    const auto chosen = std::find_if(candidates.begin(), candidates.end(),
                                     [&](const std::string& k) { return open.count(k) > 0; });
    current = chosen != candidates.end() ? *chosen : candidates.front();
    seen.insert(current);
  }
  if (current == key) return std::nullopt;
  return current;
}

Json IncluderIndex::status() const {
  return {{"roots", roots_},
          {"built", built_},
          {"builds", builds_},
          {"filesRead", files_read_},
          {"includedFiles", includers_.size()},
          {"filesWithDefinitions", definitions_.size()},
          {"truncated", truncated_}};
}

}  // namespace mgf::lsp::analysis
