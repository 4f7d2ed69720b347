// Which workspace files include which: so that a file opened alone (a vertex or material library,
// a part of a scene) is analysed in the context of the scene that includes it, as clangd analyses
// a header through a file that includes it. Without that context every name the library uses but
// the scene defines would be a false "undefined" error.
//
// The same scan records what each file defines (`c`/`m`/`v` name `=`, and `o name`), which
// workspace/symbol searches.
//
// The index is built on first use by scanning the workspace folders for `.mgf` files and reading
// only their `i` lines and definitions (through the syntax layer's scanner, so continuations and
// comments count as they do for the model), and rebuilt after any change to `.mgf` files
// (invalidate()). Bounded: hidden directories and node_modules are skipped, and so are files above
// kMaxFileBytes; at most kMaxFiles files are read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "server/protocol/json.hpp"

namespace mgf::syntax {
struct LogicalLine;
}

namespace mgf::lsp::analysis {

// Whether the physical line that starts at `line_start` has `i` and a blank as its first word
// (after blanks): a quick test, on bytes alone, for a line that may include a file.
bool starts_include_word(std::string_view text, std::size_t line_start);

class IncluderIndex {
 public:
  static constexpr std::size_t kMaxFiles = 20000;
  static constexpr std::size_t kMaxFileBytes = 64u << 20;

  // Roots are directories (workspace folders); none means no index (every answer is nullopt).
  void set_roots(std::vector<std::string> roots);
  // Directories searched, in order, for a relative `i` path not found beside the including file
  // (the client's `includePath`, as the model resolves includes). A change rescans.
  void set_include_path(std::vector<std::string> directories);
  // Forget what was read; the next question rescans.
  void invalidate() { built_ = false; }

  // What open documents include, by the document's key: their buffers, saved or not, replace
  // what the scan read of their files (an `i` line just typed counts at once).
  using OpenIncludes = std::map<std::string, std::vector<std::string>>;

  // The file to analyse `key` (a FileSource key: a canonical path) through: follows includers
  // upwards, preferring at each step an open document that includes it (`open_includes`), then
  // an includer in `open` (keys of open documents), then the first by path, and stops at a file
  // nobody includes (or at a cycle, or after 16 steps). nullopt when nothing includes `key`.
  std::optional<std::string> context_for(const std::string& key, const std::set<std::string>& open,
                                         const OpenIncludes& open_includes = {});

  // The keys of the files that `text` (the text of the file at `path`) includes, resolved as the
  // model resolves includes.
  std::vector<std::string> included_keys(const std::string& path, std::string_view text) const;

  // The direct includers of `key`, sorted.
  const std::vector<std::string>& includers_of(const std::string& key);

  // A definition a workspace file makes: `c`, `m` or `v` name `=`, or `o name`. The column
  // and length are given in UTF-8 bytes and in UTF-16 units (the client's choice).
  struct Definition {
    std::string name;
    char keyword;  // 'c', 'm', 'v' or 'o'
    std::uint32_t line, column8, column16, length8, length16;
  };
  // A converter-style mesh defines hundreds of thousands of vertices; a search over them helps
  // nobody, so a file's vertices are recorded up to this many (its colours, materials and
  // objects all).
  static constexpr std::size_t kMaxVerticesPerFile = 2000;
  // Every scanned file's definitions, by file-system path as found under the roots.
  const std::map<std::string, std::vector<Definition>>& definitions();
  // The definitions of one text, as the scan records them (an open document's current text).
  static std::vector<Definition> definitions_in(std::string_view text);

  Json status() const;

 private:
  void build();
  void scan_file(const std::string& path);
  // The key of the file an `i` line includes, or nullopt for another line.
  std::optional<std::string> included_key(const std::string& path, const syntax::LogicalLine& line,
                                          std::string_view text) const;

  std::vector<std::string> roots_;
  std::vector<std::string> include_path_;
  bool built_ = false;
  std::map<std::string, std::vector<std::string>> includers_;   // included key -> includer keys
  std::map<std::string, std::vector<Definition>> definitions_;  // path -> what it defines
  std::set<std::string> scanned_;                               // keys of the files read
  std::vector<std::string> newly_included_;  // keys first named by an `i` line, to read
  std::size_t files_read_ = 0;
  std::size_t builds_ = 0;
  bool truncated_ = false;  // more than kMaxFiles files
};

}  // namespace mgf::lsp::analysis
