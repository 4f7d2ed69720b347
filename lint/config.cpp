#include "lint/config.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iterator>
#include <nlohmann/json.hpp>
#include <system_error>

#include "lint/glob.hpp"
#include "lint/source_file.hpp"

namespace mgf::lint {
namespace {

namespace fs = std::filesystem;

// ---- a JSON tree that remembers where each key and value starts ---------------------------------
//
// nlohmann::json keeps no source positions, and "an invalid config is reported with the exact
// location of the problem" needs them for semantic errors too (an unknown rule inside a list).
// So the configuration is parsed with nlohmann's SAX interface over an iterator that records how
// far the lexer has read; each event then knows where its token ends, and the token's start is
// found by scanning back over the token in the text.

struct Member;

struct Node {
  enum class Kind : std::uint8_t { Null, Boolean, Number, String, Array, Object };
  Kind kind = Kind::Null;
  std::size_t offset = 0;  // first byte of the value's token
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<Node> items;  // Array
  // Object. Not std::pair<Node, Node>: pair needs a complete Node, which clang's libstdc++ checks.
  std::vector<Member> members;
};

struct Member {
  Node key;  // a String node
  Node value;
};

std::string_view kind_name(Node::Kind k) {
  switch (k) {
    case Node::Kind::Null:
      return "null";
    case Node::Kind::Boolean:
      return "a boolean";
    case Node::Kind::Number:
      return "a number";
    case Node::Kind::String:
      return "a string";
    case Node::Kind::Array:
      return "an array";
    case Node::Kind::Object:
      return "an object";
  }
  return "a value";
}

// An input iterator over the text that publishes its position to `*live` as the lexer advances.
class TrackingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  TrackingIterator() = default;
  TrackingIterator(const char* p, const char** live) : p_(p), live_(live) {}
  reference operator*() const { return *p_; }
  TrackingIterator& operator++() {
    ++p_;
    if (live_) *live_ = p_;
    return *this;
  }
  TrackingIterator operator++(int) {
    TrackingIterator old = *this;
    ++*this;
    return old;
  }
  friend bool operator==(const TrackingIterator& a, const TrackingIterator& b) {
    return a.p_ == b.p_;
  }

 private:
  const char* p_ = nullptr;
  const char** live_ = nullptr;
};

class TreeBuilder {
 public:
  using json = nlohmann::json;
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  TreeBuilder(std::string_view text, const char* const* live) : text_(text), live_(live) {}

  bool null() { return scalar(Node::Kind::Null, 4); }
  bool boolean(bool v) {
    Node& n = add(Node::Kind::Boolean, consumed() - (v ? 4 : 5));
    n.boolean = v;
    return true;
  }
  bool number_integer(number_integer_t v) { return number(static_cast<double>(v)); }
  bool number_unsigned(number_unsigned_t v) { return number(static_cast<double>(v)); }
  bool number_float(number_float_t v, const string_t&) { return number(v); }
  bool string(string_t& v) {
    Node& n = add(Node::Kind::String, string_start());
    n.string = std::move(v);
    return true;
  }
  bool binary(binary_t&) { return true; }
  bool start_object(std::size_t) {
    Node& n = add(Node::Kind::Object, consumed() - 1);
    stack_.push_back(&n);
    return true;
  }
  bool end_object() {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) {
    Node& n = add(Node::Kind::Array, consumed() - 1);
    stack_.push_back(&n);
    return true;
  }
  bool end_array() {
    stack_.pop_back();
    return true;
  }
  bool key(string_t& k) {
    Node key;
    key.kind = Node::Kind::String;
    key.offset = string_start();
    // JSON leaves a repeated key to the reader (the last would win here): a mistake to report,
    // since one of the two settings is silently lost.
    for (const Member& m : stack_.back()->members)
      if (m.key.string == k) {
        error_ = "duplicate key \"" + k + "\" (it is set earlier in the same object)";
        error_offset_ = key.offset;
        return false;
      }
    key.string = std::move(k);
    stack_.back()->members.push_back(Member{std::move(key), Node{}});
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line 3, column 7:
    // syntax error while parsing ..."; keep what follows the position, which we print ourselves.
    std::string what = e.what();
    if (const auto colon = what.find(": ", what.find("parse error")); colon != std::string::npos)
      what.erase(0, colon + 2);
    error_ = what;
    // The culprit is the last character read, or the end of the text when that is the problem.
    error_offset_ = consumed() == text_.size() && what.find("end of input") != std::string::npos
                        ? text_.size()
                    : consumed() == 0 ? 0
                                      : consumed() - 1;
    return false;
  }

  Node& root() { return root_; }
  const std::string& error() const { return error_; }
  std::size_t error_offset() const { return error_offset_; }

 private:
  std::size_t consumed() const { return static_cast<std::size_t>(*live_ - text_.data()); }

  // A string token ends just after its closing quote; its opening quote is the nearest quote
  // before that is not escaped (preceded by an even number of backslashes).
  std::size_t string_start() const {
    std::size_t i = consumed();
    if (i >= 2) i -= 2;
    for (; i > 0; --i) {
      if (text_[i] != '"') continue;
      std::size_t backslashes = 0;
      while (backslashes < i && text_[i - 1 - backslashes] == '\\') ++backslashes;
      if (backslashes % 2 == 0) return i;
    }
    return 0;
  }

  bool scalar(Node::Kind k, std::size_t length) {
    add(k, consumed() >= length ? consumed() - length : 0);
    return true;
  }

  bool number(double v) {
    // The lexer has read one character past the number (unless the text ended there).
    auto is_number_char = [](char c) {
      return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
    };
    std::size_t end = consumed();
    if (end > 0 && !is_number_char(text_[end - 1])) --end;
    std::size_t start = end;
    while (start > 0 && is_number_char(text_[start - 1])) --start;
    Node& n = add(Node::Kind::Number, start);
    n.number = v;
    return true;
  }

  Node& add(Node::Kind k, std::size_t offset) {
    Node* n;
    if (stack_.empty()) {
      n = &root_;
    } else if (stack_.back()->kind == Node::Kind::Array) {
      n = &stack_.back()->items.emplace_back();
    } else {
      n = &stack_.back()->members.back().value;
    }
    n->kind = k;
    n->offset = offset;
    return *n;
  }

  std::string_view text_;
  const char* const* live_;
  Node root_;
  std::vector<Node*> stack_;
  std::string error_;
  std::size_t error_offset_ = 0;
};

// ---- interpretation -----------------------------------------------------------------------------

struct Failure {
  std::size_t offset;
  std::string message;
};

class Reader {
 public:
  Reader(const std::string& directory) : directory_(directory) {}

  // Each reader returns false after recording the first problem.
  bool strings(const Node& n, std::string_view key, std::vector<std::string>& out) {
    if (n.kind != Node::Kind::Array)
      return fail(
          n, fmt::format("\"{}\" must be an array of strings, not {}", key, kind_name(n.kind)));
    for (const Node& item : n.items) {
      if (item.kind != Node::Kind::String)
        return fail(item, fmt::format("\"{}\" must contain only strings, not {}", key,
                                      kind_name(item.kind)));
      out.push_back(item.string);
    }
    return true;
  }

  bool selectors(const Node& n, std::string_view key, std::vector<RuleSelector>& out) {
    if (n.kind != Node::Kind::Array)
      return fail(n, fmt::format("\"{}\" must be an array of rule codes, names or families, not {}",
                                 key, kind_name(n.kind)));
    for (const Node& item : n.items) {
      if (item.kind != Node::Kind::String)
        return fail(item, fmt::format("\"{}\" must contain only strings, not {}", key,
                                      kind_name(item.kind)));
      auto s = parse_selector(item.string);
      if (!s) return fail(item, unknown_selector_message(item.string));
      out.push_back(std::move(*s));
    }
    return true;
  }

  bool paths(const Node& n, std::string_view key, std::vector<std::string>& out) {
    std::vector<std::string> raw;
    if (!strings(n, key, raw)) return false;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i].empty()) return fail(n.items[i], fmt::format("empty path in \"{}\"", key));
      const fs::path p(raw[i]);
      out.push_back(p.is_absolute() ? p.lexically_normal().string()
                                    : (fs::path(directory_) / p).lexically_normal().string());
    }
    return true;
  }

  bool patterns(const Node& n, std::string_view key, std::vector<std::string>& out) {
    if (!strings(n, key, out)) return false;
    for (std::size_t i = 0; i < out.size(); ++i)
      if (out[i].empty()) return fail(n.items[i], fmt::format("empty pattern in \"{}\"", key));
    return true;
  }

  bool rules(const Node& n, std::vector<std::pair<RuleSelector, SeveritySetting>>& out) {
    if (n.kind != Node::Kind::Object)
      return fail(n, fmt::format("\"rules\" must be an object mapping rules to severities "
                                 "(\"MGF205\": \"off\"), not {}",
                                 kind_name(n.kind)));
    for (const auto& [k, v] : n.members) {
      auto s = parse_selector(k.string);
      if (!s) return fail(k, unknown_selector_message(k.string));
      // Two spellings of the same rules ("MGF201" and "undefined-vertex", "MGF1" and "syntax")
      // are the same key: the later would silently win. A group (a family, or a block such as
      // "MGF41", even while it holds one rule) and a rule it holds are not: the later, narrower
      // setting is how one rule is singled out.
      const auto one_rule = [](const RuleSelector& r) { return find_rule(r.text).has_value(); };
      for (const auto& [earlier, unused] : out)
        if (earlier.rules == s->rules && one_rule(earlier) == one_rule(*s))
          return fail(k, fmt::format("\"{}\" names the same rule{} as \"{}\", which is set earlier "
                                     "in the same object",
                                     k.string, s->rules.count() == 1 ? "" : "s", earlier.text));
      SeveritySetting level;
      if (v.kind != Node::Kind::String || !parse_severity(v.string, level))
        return fail(v, fmt::format("the severity of \"{}\" must be \"off\", \"hint\", \"info\", "
                                   "\"warning\" or \"error\"{}",
                                   k.string,
                                   v.kind == Node::Kind::String
                                       ? fmt::format(", not \"{}\"", v.string)
                                       : fmt::format(", not {}", kind_name(v.kind))));
      out.emplace_back(std::move(*s), level);
    }
    return true;
  }

  bool line_ends(const Node& n, std::optional<LineEnds>& out) {
    if (n.kind == Node::Kind::String) {
      if (n.string == "lf") return out = LineEnds::Lf, true;
      if (n.string == "crlf") return out = LineEnds::CrLf, true;
      if (n.string == "any") return out = LineEnds::Any, true;
    }
    return fail(n, "\"line-ends\" must be \"lf\", \"crlf\" or \"any\"");
  }

  // The keys shared by the top level and overrides. Returns true if `key` was one of them
  // (`handled`), false on an error.
  bool common(const Node& k, const Node& v, RuleLayer& layer, PathSettings& paths_out,
              bool& handled) {
    handled = true;
    const std::string& key = k.string;
    if (key == "select") {
      layer.select.emplace();
      return selectors(v, key, *layer.select);
    }
    if (key == "extend-select") return selectors(v, key, layer.extend_select);
    if (key == "ignore") return selectors(v, key, layer.ignore);
    if (key == "rules") return rules(v, layer.rules);
    if (key == "preload") return paths(v, key, paths_out.preload.emplace());
    if (key == "include-path") return paths(v, key, paths_out.include_path.emplace());
    if (key == "line-ends") return line_ends(v, paths_out.line_ends);
    handled = false;
    return true;
  }

  bool unknown_key(const Node& k, std::initializer_list<std::string_view> known) {
    std::string list;
    for (std::string_view s : known) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", s);
    return fail(k, fmt::format("unknown key \"{}\" (expected one of {})", k.string, list));
  }

  bool fail(const Node& n, std::string message) {
    if (!failure_) failure_ = Failure{n.offset, std::move(message)};
    return false;
  }

  const std::optional<Failure>& failure() const { return failure_; }

 private:
  std::string directory_;
  std::optional<Failure> failure_;
};

const std::initializer_list<std::string_view> kTopKeys = {
    "$schema",      "select",    "extend-select", "ignore",  "rules",    "preload",
    "include-path", "line-ends", "files",         "exclude", "overrides"};
const std::initializer_list<std::string_view> kOverrideKeys = {
    "files", "select", "extend-select", "ignore", "rules", "preload", "include-path", "line-ends"};

void position_of(std::string_view text, std::size_t offset, std::uint32_t& line,
                 std::uint32_t& column) {
  line = 1;
  column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
}

bool interpret(const Node& root, Reader& r, Config& c) {
  if (root.kind != Node::Kind::Object)
    return r.fail(
        root, fmt::format("the configuration must be a JSON object, not {}", kind_name(root.kind)));
  for (const auto& [k, v] : root.members) {
    bool handled = false;
    if (!r.common(k, v, c.rules, c.paths, handled)) return false;
    if (handled) continue;
    if (k.string == "$schema") {
      // (Editors read it to validate the file; it is not ours to follow, but it is a string.)
      if (v.kind != Node::Kind::String)
        return r.fail(v, fmt::format("\"$schema\" must be a string, not {}", kind_name(v.kind)));
    } else if (k.string == "files") {
      if (!r.patterns(v, "files", c.files.emplace())) return false;
    } else if (k.string == "exclude") {
      if (!r.patterns(v, "exclude", c.exclude)) return false;
    } else if (k.string == "overrides") {
      if (v.kind != Node::Kind::Array)
        return r.fail(
            v, fmt::format("\"overrides\" must be an array of objects, not {}", kind_name(v.kind)));
      for (const Node& o : v.items) {
        if (o.kind != Node::Kind::Object)
          return r.fail(o,
                        fmt::format("each override must be an object, not {}", kind_name(o.kind)));
        Override ov;
        bool has_files = false;
        for (const auto& [ok, ovv] : o.members) {
          bool h = false;
          if (!r.common(ok, ovv, ov.rules, ov.paths, h)) return false;
          if (h) continue;
          if (ok.string == "files") {
            if (!r.patterns(ovv, "files", ov.files)) return false;
            has_files = true;
          } else {
            return r.unknown_key(ok, kOverrideKeys);
          }
        }
        if (!has_files || ov.files.empty())
          return r.fail(o, "an override needs a non-empty \"files\" list of path patterns");
        c.overrides.push_back(std::move(ov));
      }
    } else {
      return r.unknown_key(k, kTopKeys);
    }
  }
  return true;
}

void apply_paths(const PathSettings& p, FileSettings& s) {
  if (p.preload) s.preload = *p.preload;
  if (p.include_path) s.include_path = *p.include_path;
  if (p.line_ends) s.line_ends = *p.line_ends;
}

}  // namespace

std::string ConfigError::to_string() const {
  if (line == 0) return fmt::format("{}: {}", file, message);
  return fmt::format("{}:{}:{}: {}", file, line, column, message);
}

bool parse_severity(std::string_view word, SeveritySetting& out) {
  if (word == "off") return out = std::nullopt, true;
  if (word == "hint") return out = Severity::Hint, true;
  if (word == "info") return out = Severity::Info, true;
  if (word == "warning") return out = Severity::Warning, true;
  if (word == "error") return out = Severity::Error, true;
  return false;
}

ConfigResult parse_config(std::string_view text, const std::string& path) {
  ConfigResult result;
  std::error_code ec;
  const std::string directory =
      fs::absolute(fs::path(path), ec).lexically_normal().parent_path().string();
  const char* live = text.data();
  TreeBuilder builder(text, &live);
  const bool ok = nlohmann::json::sax_parse(TrackingIterator(text.data(), &live),
                                            TrackingIterator(text.data() + text.size(), &live),
                                            &builder, nlohmann::json::input_format_t::json,
                                            /*strict=*/true, /*ignore_comments=*/true);
  result.error.file = path;
  if (!ok) {
    position_of(text, builder.error_offset(), result.error.line, result.error.column);
    result.error.message = builder.error().empty() ? "invalid JSON" : builder.error();
    return result;
  }
  Config c = default_config(directory);
  c.path = path;
  Reader reader(directory);
  if (!interpret(builder.root(), reader, c)) {
    position_of(text, reader.failure()->offset, result.error.line, result.error.column);
    result.error.message = reader.failure()->message;
    return result;
  }
  result.config = std::move(c);
  return result;
}

ConfigResult load_config(const std::string& path) {
  SourceFile file;
  std::string problem;
  if (!file.open(path, problem)) {
    ConfigResult r;
    r.error.file = path;
    r.error.message = problem;
    return r;
  }
  return parse_config(file.text(), path);
}

std::optional<std::string> find_config(const std::string& directory) {
  std::error_code ec;
  fs::path dir =
      fs::absolute(directory.empty() ? fs::path(".") : fs::path(directory), ec).lexically_normal();
  while (true) {
    const fs::path candidate = dir / kConfigFileName;
    // Anything of that name is meant as the configuration: a folder, a device or a dangling
    // symbolic link is an error (load_config says so), not a reason to look further up. (In a
    // folder that cannot be searched, the walk that found the file says so.)
    if (fs::exists(fs::symlink_status(candidate, ec))) return candidate.string();
    if (!dir.has_relative_path()) return std::nullopt;  // the root
    const fs::path parent = dir.parent_path();
    if (parent == dir) return std::nullopt;
    dir = parent;
  }
}

Config default_config(const std::string& directory) {
  Config c;
  std::error_code ec;
  c.directory = fs::absolute(directory.empty() ? fs::path(".") : fs::path(directory), ec)
                    .lexically_normal()
                    .string();
  while (c.directory.size() > 1 && c.directory.back() == '/') c.directory.pop_back();
  return c;
}

RuleTable RuleTable::defaults() {
  RuleTable t;
  t.enabled = all_rules();
  for (const RuleInfo& r : rule_catalog()) t.severity[rule_index(r.id)] = r.default_severity;
  return t;
}

void RuleTable::apply(const RuleLayer& layer) {
  if (layer.select) {
    enabled.reset();
    for (const RuleSelector& s : *layer.select) enabled |= s.rules;
  }
  for (const RuleSelector& s : layer.extend_select) enabled |= s.rules;
  for (const RuleSelector& s : layer.ignore) enabled &= ~s.rules;
  for (const auto& [s, level] : layer.rules) {
    if (!level) {
      enabled &= ~s.rules;
      continue;
    }
    enabled |= s.rules;
    for (std::size_t i = 0; i < kMaxRules; ++i)
      if (s.rules.test(i)) severity[i] = *level;
  }
}

FileSettings settings_for(const Config& config, const std::string& path,
                          const CommandLineSettings& command_line) {
  FileSettings s;
  s.rules.apply(config.rules);
  apply_paths(config.paths, s);
  if (!config.overrides.empty()) {
    const std::string relative = relative_to(config.directory, path);
    for (const Override& o : config.overrides) {
      bool match = false;
      for (const std::string& p : o.files)
        match = match || (!relative.empty() && glob_match(p, relative));
      if (!match) continue;
      s.rules.apply(o.rules);
      apply_paths(o.paths, s);
    }
  }
  s.rules.apply(command_line.rules);
  apply_paths(command_line.paths, s);
  return s;
}

}  // namespace mgf::lint
