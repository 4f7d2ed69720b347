// Path patterns for configuration (`files`, `exclude`, per-path `overrides`) and the command
// line (`--glob`, `--exclude`). The syntax is the familiar gitignore-like subset that ruff,
// ESLint and pre-commit users already write, implemented here because std has none.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace mgf::lint {

// Matches `path` (relative, '/'-separated, no leading "./") against `pattern`:
//   *      any run of characters except '/'
//   **     any run of characters including '/' (as a whole segment, `**/` also matches nothing)
//   ?      one character except '/'
//   [abc]  one of the characters; [a-z] ranges, [!abc] negation
//   \x     the character x literally
// A pattern without '/' matches the last path component alone, at any depth (`*.mgf`), as in
// gitignore; a pattern with '/' is anchored at the base directory (`lib/*.mgf`, `**/tmp/*`, and
// `./lib` or `/lib`, whose leading "./" or '/' is dropped). A trailing '/' is ignored
// (directories are matched like files). Matching is case-sensitive.
bool glob_match(std::string_view pattern, std::string_view path);

// The same, adding the matcher's steps to `steps` (for tests and benchmarks): they grow with the
// lengths of the pattern and the path, not exponentially with the number of `**`.
bool glob_match(std::string_view pattern, std::string_view path, std::size_t& steps);

// Whether `pattern` is anchored at the base directory (has a '/' before a trailing one, as
// `lib/*.mgf`, `./lib` and `/lib` do) rather than matching a name at any depth.
bool glob_anchored(std::string_view pattern);

// `path` relative to `base` with '/' separators, or nullopt-like "" when `path` is not inside
// `base`. Both are made absolute and lexically normalised first; nothing touches the disk.
std::string relative_to(const std::string& base, const std::string& path);

}  // namespace mgf::lint
