#include "lint/inputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <system_error>

#include "lint/disk_file_source.hpp"
#include "lint/glob.hpp"

namespace mgf::lint {
namespace {

namespace fs = std::filesystem;

// An input's path as reports name it: without `.` steps or `dir/..`, as included files are named,
// so that an input another input includes reads the same in both places (`mgflint .` walks
// `./a.mgf`, which `i a.mgf` names `a.mgf`). The analysis keeps the path as given: Radiance's
// parser joins include paths to it as written, and MGF506 measures what that gives.
// Where a `dir/..` step leaves a symbolic link `dir`, the tidied path is another file: then the
// input is named by its canonical path, as the model names such an include.
std::string tidy(const std::string& path) {
  const std::string t = fs::path(path).lexically_normal().string();
  if (t.empty()) return path;
  std::error_code ec;
  if (t != path && path.find("..") != std::string::npos && !fs::equivalent(t, path, ec) && !ec)
    return DiskFileSource::key_for(path);
  return t;
}

std::string absolute_directory(const std::string& d) {
  std::error_code ec;
  fs::path p = fs::absolute(d.empty() ? fs::path(".") : fs::path(d), ec).lexically_normal();
  std::string s = p.string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

// Whether `path`, found as `walk_relative` below where the walk started, matches one of
// `patterns`, or (`with_folders`) a folder above it does (`build` excludes `build/c.mgf`, as when
// the walk prunes the folder). The configuration's patterns are relative to its folder
// (`config_directory`), the command line's to the working directory. A path outside that folder
// is matched by its path from where the walk started: by every pattern of the command line
// (written for what was named there), but only by the configuration's names: an anchored
// pattern in the file names a place inside its folder (found by review: `lib/*.mgf` excluded
// another project's `lib`, depending on how the folder was named).
// `walk_root` is the folder named on the command line that the walk started from ("" for a path
// named there): neither it nor a folder above it is tested, since it was named to be checked
// (`mgflint build` walks `build` when the configuration excludes it, as ruff does; found by
// review: it said "no files to check"). Only --force-exclude tests it, as a named path.
bool matches(const std::vector<std::string>& patterns, bool from_command_line,
             const std::string& config_directory, const std::string& path,
             const std::string& walk_relative, bool with_folders, const std::string& walk_root) {
  if (patterns.empty()) return false;
  const std::string base = from_command_line ? "." : config_directory;
  std::string rel = relative_to(base, path);
  const bool outside = rel.empty();
  if (outside) rel = walk_relative;
  if (rel.empty()) return false;
  const auto any = [&](std::string_view r) {
    return std::any_of(patterns.begin(), patterns.end(), [&](const std::string& p) {
      return (!outside || from_command_line || !glob_anchored(p)) && glob_match(p, r);
    });
  };
  if (with_folders) {
    // (walk_relative starts below the walk's root; a path inside `base` may start above it.)
    const std::size_t named =
        outside || walk_root.empty() ? 0 : relative_to(base, walk_root).size();
    for (std::size_t slash = rel.find('/'); slash != std::string::npos;
         slash = rel.find('/', slash + 1))
      if (slash > named && any(std::string_view(rel).substr(0, slash))) return true;
  }
  return any(rel);
}

// Taken by the `files` patterns (the configuration's, or --glob's).
bool taken(const Config& c, const InputOptions& o, const std::string& path,
           const std::string& walk_relative) {
  static const std::vector<std::string> kDefault = {"*.mgf"};
  const std::vector<std::string>& patterns = o.files ? *o.files : c.files ? *c.files : kDefault;
  return matches(patterns, o.files.has_value(), c.directory, path, walk_relative, false, "");
}

// Excluded by the `exclude` patterns (the configuration's, or --exclude's).
bool excluded(const Config& c, const InputOptions& o, const std::string& path,
              const std::string& walk_relative, const std::string& walk_root) {
  return matches(o.exclude ? *o.exclude : c.exclude, o.exclude.has_value(), c.directory, path,
                 walk_relative, true, walk_root);
}

// Whether the walk skips an entry by its name alone: hidden entries and version-control folders.
bool always_skipped(std::string_view name) {
  return (name.size() > 1 && name[0] == '.') || is_vcs_directory(name);
}

// For --force-exclude: whether `path`, named on the command line (a file, a folder, or the file
// --stdin-filename names), is one that a walk would skip; `config` is the configuration of the
// folder that holds it. The walk is the one that reaches `path` from the working directory,
// where pre-commit and CI run (for a path outside it: from the folder of `config`). As that walk
// descends, each folder's own configuration decides on what the folder holds (found by review: a
// sub-project's .mgflint.json hid its parent's `exclude` from a file named inside it, which the
// walk skipped). So are hidden entries and version-control folders on the way, but only below
// where that walk starts, as the walk sees them (found by review: `.fixtures/broken.mgf` was
// linted; a project in ~/.cache is not skipped for it). Unlike that walk, the patterns of the
// file's own configuration also judge the folders above the working directory, as ruff's
// --force-exclude does: a file in an excluded folder stays excluded when the command runs from
// inside that folder (an editor's), whereas `mgflint .` there walks what it was pointed at.
template <typename ConfigFor>
bool excluded_when_named(const std::string& path, const Config& config, const InputOptions& o,
                         ConfigFor&& config_for) {
  const std::string target = absolute_directory(path);
  const std::string here = absolute_directory(".");
  if (target == here || !relative_to(target, here).empty()) return false;
  std::string given = path;
  while (given.size() > 1 && given.back() == '/') given.pop_back();
  if (excluded(config, o, target, given, "")) return true;
  std::string root = here;
  std::string rel = relative_to(root, target);
  if (rel.empty()) {
    root = config.directory;
    rel = relative_to(root, target);
  }
  for (std::size_t start = 0; start < rel.size();) {
    const std::size_t end = std::min(rel.find('/', start), rel.size());
    if (always_skipped(std::string_view(rel).substr(start, end - start))) return true;
    start = end + 1;
  }
  // The folders on the way, each as the configuration of the folder above it decides.
  for (std::size_t slash = rel.find('/'); slash != std::string::npos;
       slash = rel.find('/', slash + 1)) {
    const fs::path folder = fs::path(root) / rel.substr(0, slash);
    const Config* c = config_for(folder.parent_path().string());
    if (!c) return false;  // an invalid configuration, which ends the run
    if (excluded(*c, o, folder.string(), rel.substr(0, slash), "")) return true;
  }
  return false;
}

}  // namespace

bool is_vcs_directory(std::string_view name) {
  static constexpr std::array kNames = {".git", ".hg", ".svn", ".bzr", "_darcs", "CVS"};
  return std::find(kNames.begin(), kNames.end(), name) != kNames.end();
}

ConfigResolver::ConfigResolver(Mode mode, std::string fixed_path)
    : mode_(mode), fixed_path_(std::move(fixed_path)) {}

std::vector<std::string> ConfigResolver::files_read() const {
  std::vector<std::string> out;
  for (const auto& [path, config] : by_file_)
    if (config) out.push_back(path);
  if (mode_ == Mode::Fixed && !fixed_path_.empty()) out.push_back(fixed_path_);
  return out;
}

const Config* ConfigResolver::for_directory(const std::string& directory, ConfigError& error) {
  if (mode_ == Mode::None) {
    if (!defaults_) defaults_ = std::make_unique<Config>(default_config("."));
    return defaults_.get();
  }
  if (mode_ == Mode::Fixed) {
    if (!defaults_) {
      ConfigResult r = load_config(fixed_path_);
      if (!r.config) {
        error = r.error;
        return nullptr;
      }
      defaults_ = std::make_unique<Config>(std::move(*r.config));
    }
    return defaults_.get();
  }
  const std::string dir = absolute_directory(directory);
  if (const auto it = by_directory_.find(dir); it != by_directory_.end()) return it->second;
  const std::optional<std::string> file = find_config(dir);
  const Config* config;
  if (!file) {
    if (!defaults_) defaults_ = std::make_unique<Config>(default_config("."));
    config = defaults_.get();
  } else if (const auto it = by_file_.find(*file); it != by_file_.end()) {
    config = it->second.get();
  } else {
    ConfigResult r = load_config(*file);
    if (!r.config) {
      error = r.error;
      return nullptr;
    }
    config = (by_file_[*file] = std::make_unique<Config>(std::move(*r.config))).get();
  }
  by_directory_[dir] = config;
  return config;
}

ExpandedInputs expand_inputs(const std::vector<std::string>& paths, const InputOptions& options,
                             ConfigResolver& configs) {
  ExpandedInputs out;
  auto config_for = [&](const std::string& dir) -> const Config* {
    ConfigError e;
    const Config* c = configs.for_directory(dir, e);
    if (!c && !out.config_error) out.config_error = e;
    return c;
  };
  for (const std::string& in : paths) {
    if (out.config_error) break;
    if (in == "-") {
      const std::string shown = options.stdin_filename.empty() ? "<stdin>" : options.stdin_filename;
      const std::string dir = options.stdin_filename.empty()
                                  ? std::string(".")
                                  : fs::path(options.stdin_filename).parent_path().string();
      const Config* c = config_for(dir);
      if (!c) break;
      if (options.force_exclude && !options.stdin_filename.empty() &&
          excluded_when_named(options.stdin_filename, *c, options, config_for)) {
        out.stdin_excluded = true;
        continue;
      }
      if (out.config_error) break;
      out.files.push_back({"-", shown, c, std::nullopt, !options.stdin_filename.empty()});
      continue;
    }
    std::error_code ec;
    if (!fs::is_directory(in, ec)) {
      // A file (or something missing, which lint_inputs reports when it cannot open it).
      const Config* c = config_for(fs::path(in).parent_path().string());
      if (!c) break;
      if (options.force_exclude && excluded_when_named(in, *c, options, config_for)) continue;
      if (out.config_error) break;
      out.files.push_back({in, tidy(in), c, std::nullopt});
      continue;
    }
    if (options.force_exclude) {
      const Config* c = config_for(fs::path(absolute_directory(in)).parent_path().string());
      if (!c) break;
      if (excluded_when_named(in, *c, options, config_for)) continue;
      if (out.config_error) break;
    }
    // Walk the directory. Each folder's own nearest configuration decides its patterns, so a
    // sub-project with its own .mgflint.json is walked by its rules.
    std::vector<std::pair<std::string, const Config*>> found;
    std::vector<std::pair<std::string, std::string>> broken;  // path, message: sorted by path
    std::vector<std::pair<fs::path, std::string>> pending = {{fs::path(in), ""}};
    while (!pending.empty() && !out.config_error) {
      auto [dir, rel_dir] = pending.back();
      pending.pop_back();
      const Config* c = config_for(dir.string());
      if (!c) break;
      // A folder that cannot be listed is an error, as an unreadable input file is: its files
      // would otherwise go unchecked without a word.
      fs::directory_iterator it(dir, ec);
      if (ec) {
        out.errors.push_back(
            fmt::format("{}: cannot list directory: {}", dir.string(), ec.message()));
        continue;
      }
      for (; it != fs::directory_iterator(); it.increment(ec)) {
        if (ec) {
          out.errors.push_back(
              fmt::format("{}: cannot list directory: {}", dir.string(), ec.message()));
          break;
        }
        const std::string name = it->path().filename().string();
        if (always_skipped(name)) continue;
        const std::string rel = rel_dir.empty() ? name : rel_dir + "/" + name;
        const std::string path = it->path().string();
        std::error_code e2;
        if (it->is_directory(e2) && !it->is_symlink(e2)) {
          if (!excluded(*c, options, path, rel, in)) pending.emplace_back(it->path(), rel);
          continue;
        }
        // A symbolic link to nothing that the patterns would take is reported, not skipped: a
        // scene moved or renamed under its link would otherwise drop out of the check unseen.
        // (A link in a loop counts too; a link to a folder or a device is skipped, as they are.)
        std::error_code target_error;
        const bool dangling =
            !it->is_regular_file(e2) && it->is_symlink(e2) && !fs::exists(it->path(), target_error);
        if (!dangling && !it->is_regular_file(e2)) continue;
        if (excluded(*c, options, path, rel, in)) continue;
        if (!taken(*c, options, path, rel)) continue;
        if (dangling) {
          std::error_code e3;
          const fs::path target = fs::read_symlink(it->path(), e3);
          broken.emplace_back(
              path, fmt::format("{}: broken symbolic link{}{}", tidy(path),
                                e3 ? std::string() : fmt::format(" to '{}'", target.string()),
                                target_error ? ": " + target_error.message() : std::string()));
          continue;
        }
        found.emplace_back(path, nullptr);
      }
    }
    if (out.config_error) break;
    std::sort(broken.begin(), broken.end());
    for (auto& [path, message] : broken) out.errors.push_back(std::move(message));
    std::sort(found.begin(), found.end());
    for (auto& [path, unused] : found) {
      const Config* c = config_for(fs::path(path).parent_path().string());
      if (!c) break;
      out.files.push_back({path, tidy(path), c, std::nullopt});
    }
  }
  return out;
}

}  // namespace mgf::lint
