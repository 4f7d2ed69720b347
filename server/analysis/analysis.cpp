#include "server/analysis/analysis.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>

#include "grammar/rules.hpp"
#include "grammar/syntax/scanner.hpp"
#include "lint/disk_file_source.hpp"
#include "lint/engine.hpp"
#include "server/protocol/json.hpp"

namespace mgf::lsp::analysis {
namespace {

namespace fs = std::filesystem;

// The model's files for one analysis: open editor buffers (by canonical path) before the disk.
// One per analysis, kept alive by the snapshot, so a file changed on disk is read afresh by the
// next analysis and the model's views stay valid for as long as features use them.
class OverlaySource : public model::FileSource {
 public:
  explicit OverlaySource(OpenDocumentLookup open) : open_(std::move(open)) {}

  // Serves `text` for `key` before any lookup: the analysed document, when an includer's
  // analysis reads it.
  void add(std::string key, std::string uri, std::shared_ptr<const std::string> text) {
    auto entry = std::make_unique<Entry>();
    entry->uri = std::move(uri);
    entry->text = std::move(text);
    entry->file = {key, *entry->text};
    overlays_.insert_or_assign(std::move(key), std::move(entry));
  }

  const model::LoadedFile* load(const std::string& path, std::string& error) override {
    if (open_) {
      std::string key = lint::DiskFileSource::key_for(path);
      if (const auto it = overlays_.find(key); it != overlays_.end()) return &it->second->file;
      if (std::optional<OpenDocument> open = open_(key); open && open->text) {
        auto entry = std::make_unique<Entry>();
        entry->uri = std::move(open->uri);
        entry->text = std::move(open->text);
        entry->file = {key, *entry->text};
        return &overlays_.emplace(std::move(key), std::move(entry)).first->second->file;
      }
    }
    return disk_.load(path, error);
  }

  std::string identity(const std::string& path) override {
    return lint::DiskFileSource::key_for(path);
  }

  // The client's URI of an open document this analysis read, by FileSource key, or nullptr.
  const std::string* uri_of(const std::string& key) const {
    const auto it = overlays_.find(key);
    return it == overlays_.end() ? nullptr : &it->second->uri;
  }

  // Files of the disk that another program truncated while this analysis read them.
  std::vector<std::string> changed_while_read() { return disk_.changed_while_read(); }

  // Ends the use of the open-document lookup, which is valid only during analyze(): later reads
  // (features rebuilding part of the model) see the buffers this analysis read, then the disk.
  void seal() { open_ = nullptr; }

  // Every open document this analysis read: FileSource key -> URI.
  std::map<std::string, std::string> uris() const {
    std::map<std::string, std::string> out;
    for (const auto& [key, entry] : overlays_) out.emplace(key, entry->uri);
    return out;
  }

 private:
  struct Entry {
    std::string uri;
    std::shared_ptr<const std::string> text;
    model::LoadedFile file;
  };
  OpenDocumentLookup open_;
  std::map<std::string, std::unique_ptr<Entry>> overlays_;
  lint::DiskFileSource disk_;
};

// The configuration mgflint would use for `path`: the nearest .mgflint.json above it, or the
// defaults (also when that file is invalid, which is then a problem to show).
lint::Config config_for(const std::string& path, std::vector<std::string>& problems) {
  std::error_code ec;
  const std::string directory =
      path.empty() ? fs::current_path(ec).string() : fs::path(path).parent_path().string();
  if (const std::optional<std::string> found = lint::find_config(directory)) {
    lint::ConfigResult loaded = lint::load_config(*found);
    if (loaded.config) return std::move(*loaded.config);
    problems.push_back("invalid configuration, using the defaults: " + loaded.error.to_string());
  }
  return lint::default_config(directory);
}

std::vector<std::string> string_array(const Json& settings,
                                      std::initializer_list<std::string_view> key,
                                      std::vector<std::string>& problems) {
  std::vector<std::string> out;
  const Json* v = member_path(settings, key);
  if (!v || v->is_null()) return out;
  std::string name;
  for (std::string_view k : key) {
    if (!name.empty()) name += '.';
    name.append(k);
  }
  if (!v->is_array()) {
    problems.push_back(fmt::format("setting mgf.{} must be an array of strings", name));
    return out;
  }
  for (const Json& e : *v) {
    if (e.is_string())
      out.push_back(e.get<std::string>());
    else
      problems.push_back(fmt::format("setting mgf.{}: skipping {}, not a string", name, e.dump()));
  }
  return out;
}

std::vector<lint::RuleSelector> selectors(const std::vector<std::string>& words,
                                          std::vector<std::string>& problems) {
  std::vector<lint::RuleSelector> out;
  for (const std::string& w : words) {
    if (std::optional<lint::RuleSelector> s = lint::parse_selector(w))
      out.push_back(*s);
    else
      problems.push_back(lint::unknown_selector_message(w));
  }
  return out;
}

}  // namespace

const PositionIndex& Snapshot::positions() const {
  if (base) return base->positions();
  if (!positions_) positions_ = std::make_unique<PositionIndex>(*model);
  return *positions_;
}

Position Snapshot::to_current(model::FileId file, const Position& p) const {
  if (file != document_file) return p;
  Position q = p;
  for (const auto& map : layouts) q = map->to_current(q);
  return q;
}

Range Snapshot::to_current(model::FileId file, const Range& r) const {
  return {to_current(file, r.start), to_current(file, r.end)};
}

Snapshot::DiskStamp Snapshot::stamp(const std::string& path) {
  // One stat for both (requests check every file an analysis read: thousands for some scenes).
  DiskStamp out{path, -1, 0};
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return out;
  out.modified = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1'000'000'000 + st.st_mtim.tv_nsec;
  out.size = static_cast<std::uintmax_t>(st.st_size);
  return out;
}

bool Snapshot::disk_inputs_changed() const {
  for (const DiskStamp& was : disk_inputs)
    if (stamp(was.path) != was) return true;
  return false;
}

std::uint32_t Snapshot::to_model_offset(std::uint32_t document_offset) const {
  std::uint32_t offset = document_offset;
  for (auto map = layouts.rbegin(); map != layouts.rend(); ++map)
    offset = (*map)->to_base_offset(offset);
  return offset;
}

std::optional<Target> Snapshot::target_at(model::FileId file, std::uint32_t document_offset) const {
  std::optional<Target> t = positions().at(file, to_model_offset(document_offset));
  if (!t || file != document_file || layouts.empty()) return t;
  const auto current = [&](std::uint32_t offset) {
    return to_current(file, Position{0, 0, offset}).offset;
  };
  if (document_offset < current(t->offset) || document_offset > current(t->offset + t->length))
    return std::nullopt;
  return t;
}

std::shared_ptr<const std::string> keep_text(const AnalysisInput& input) {
  if (input.shared_text && input.shared_text->data() == input.text.data() &&
      input.shared_text->size() == input.text.size())
    return input.shared_text;
  return std::make_shared<const std::string>(input.text);
}

std::string path_to_uri(std::string_view path) {
  // A relative path (an include of a document that has none, such as an `untitled:` buffer,
  // resolves against the working directory) is made absolute: `file://a.mgf` would name a host
  // (found by review).
  std::string absolute;
  if (!path.empty() && path[0] != '/') {
    std::error_code ec;
    absolute = fs::absolute(fs::path(path), ec).lexically_normal().string();
    if (!ec) path = absolute;
  }
  std::string uri = "file://";
  for (const char c : path) {
    const auto u = static_cast<unsigned char>(c);
    const bool plain = (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || (u >= '0' && u <= '9') ||
                       std::string_view("/-._~!$&'()*+,;=@").find(c) != std::string_view::npos;
    if (plain)
      uri += c;
    else
      uri += fmt::format("%{:02X}", u);
  }
  return uri;
}

std::string normalized_path_to_uri(const std::string& path) {
  return path_to_uri(fs::path(path).lexically_normal().string());
}

lint::CommandLineSettings client_settings_from(const Json& settings,
                                               std::vector<std::string>& problems,
                                               const std::string& base) {
  lint::CommandLineSettings out;
  if (!settings.is_object()) return out;
  if (const Json* select = member_path(settings, {"lint", "select"});
      select && !select->is_null()) {
    // An empty list selects nothing, as written; one that is empty only because its entries were
    // skipped (a typo, a string for an array) keeps the default rather than silencing every rule.
    const std::size_t problems_before = problems.size();
    std::vector<lint::RuleSelector> chosen =
        selectors(string_array(settings, {"lint", "select"}, problems), problems);
    if (!chosen.empty() || problems.size() == problems_before) out.rules.select = std::move(chosen);
  }
  out.rules.extend_select =
      selectors(string_array(settings, {"lint", "extendSelect"}, problems), problems);
  out.rules.ignore = selectors(string_array(settings, {"lint", "ignore"}, problems), problems);
  if (const Json* rules = member_path(settings, {"lint", "rules"}); rules && !rules->is_null()) {
    if (!rules->is_object()) {
      problems.push_back("setting mgf.lint.rules must be an object of rule: severity");
    } else {
      std::vector<std::string> keys;  // as written, for messages
      for (const auto& [rule, level] : rules->items()) {
        const std::optional<lint::RuleSelector> s = lint::parse_selector(rule);
        lint::SeveritySetting severity;
        if (!s)
          problems.push_back(lint::unknown_selector_message(rule));
        else if (!level.is_string() || !lint::parse_severity(level.get<std::string>(), severity))
          problems.push_back(fmt::format(
              "setting mgf.lint.rules: the severity of \"{}\" must be \"off\", \"hint\", "
              "\"info\", \"warning\" or \"error\", not {}",
              rule, level.dump()));
        else {
          out.rules.rules.emplace_back(*s, severity);
          keys.push_back(rule);
        }
      }
      // Two spellings of the same rules ("MGF201" and "undefined-vertex") cannot be ordered, as
      // the configuration file orders them, since the keys arrive sorted: when they disagree,
      // neither applies and the user is told. (A group and a rule it holds are not the same
      // key: the narrower singles the rule out, below.)
      const auto one_rule = [](const lint::RuleSelector& r) {
        return mgf::find_rule(r.text).has_value();
      };
      auto& rules_set = out.rules.rules;
      std::vector<bool> dropped(rules_set.size(), false), grouped(rules_set.size(), false);
      for (std::size_t i = 0; i < rules_set.size(); ++i) {
        if (grouped[i]) continue;
        // Every spelling of the same rules as entry i; a conflict drops them all.
        std::vector<std::size_t> same{i};
        bool conflict = false;
        for (std::size_t j = i + 1; j < rules_set.size(); ++j)
          if (rules_set[j].first.rules == rules_set[i].first.rules &&
              one_rule(rules_set[j].first) == one_rule(rules_set[i].first)) {
            same.push_back(j);
            grouped[j] = true;
            conflict |= rules_set[j].second != rules_set[i].second;
          }
        if (!conflict) continue;
        std::string names;
        for (std::size_t k = 0; k < same.size(); ++k) {
          names += fmt::format("{}\"{}\"",
                               k == 0                 ? ""
                               : k + 1 == same.size() ? " and "
                                                      : ", ",
                               keys[same[k]]);
          dropped[same[k]] = true;
        }
        problems.push_back(fmt::format(
            "setting mgf.lint.rules: {} name the same rule{} with different severities; none "
            "is applied",
            names, rules_set[i].first.rules.count() == 1 ? "" : "s"));
      }
      std::size_t kept = 0;
      for (std::size_t i = 0; i < rules_set.size(); ++i)
        if (!dropped[i]) rules_set[kept++] = std::move(rules_set[i]);
      rules_set.resize(kept);
      // JSON objects arrive here with their keys sorted, not as written: the wider selectors
      // are applied first, so that a rule named beside its family singles it out, as the later
      // and narrower setting does in .mgflint.json.
      std::stable_sort(out.rules.rules.begin(), out.rules.rules.end(),
                       [](const auto& a, const auto& b) {
                         return a.first.rules.count() > b.first.rules.count();
                       });
    }
  }
  std::error_code ec;
  const auto absolute = [&](std::vector<std::string> paths) {
    for (std::string& p : paths)
      p = (base.empty() ? fs::absolute(p, ec) : fs::path(base) / p).lexically_normal().string();
    return paths;
  };
  if (const Json* v = member(settings, "preload"); v && !v->is_null())
    out.paths.preload = absolute(string_array(settings, {"preload"}, problems));
  if (const Json* v = member(settings, "includePath"); v && !v->is_null())
    out.paths.include_path = absolute(string_array(settings, {"includePath"}, problems));
  return out;
}

namespace {

// What both kinds of analysis share: lint `main_path` (whose text is `main_text`) exactly as
// mgflint does, with the nearest configuration file and the client's settings, reading
// everything else through `source`. Fills the snapshot's config path, main file, model and the
// options it was built with.
lint::LintResult lint_main(const AnalysisInput& input, const std::string& main_path,
                           std::string_view main_text, const std::string& main_key,
                           OverlaySource& source, Snapshot& snapshot,
                           std::vector<std::string>& problems) {
  auto config = std::make_shared<const lint::Config>(config_for(main_path, problems));
  snapshot.config = config;
  snapshot.config_path = config->path;
  snapshot.main_path = main_path;
  snapshot.main_text = main_text;
  lint::LintOptions options;
  options.config = config.get();
  options.command_line = input.client_settings;
  options.main_key = main_key;
  options.keep_model = true;
  options.warm_pages = true;
  lint::LintResult lint = lint::lint_text(main_path, main_text, source, options);
  for (std::string& p : lint.problems) problems.push_back(std::move(p));
  snapshot.model = std::move(lint.model);
  snapshot.model_options = std::move(lint.model_options);
  return lint;
}

// What a later layout reuse of the snapshot needs to know of the document's own findings.
void note_document_settings(const lint::FileFindings& f, Snapshot& snapshot) {
  snapshot.document_rules = f.rules;
  snapshot.document_suppressions = !f.suppressions.empty();
  snapshot.document_line_ends = f.line_ends;
}

// Ends an analysis: the source stops consulting open documents and moves into the snapshot,
// and what the analysis read from disk is stamped.
void keep_source(std::shared_ptr<OverlaySource> source, Snapshot& snapshot) {
  source->seal();
  for (auto& [key, uri] : source->uris()) snapshot.open_uris.emplace(key, std::move(uri));
  // A file cut short while it was read was read with zeros for what it lost: a stamp that no
  // file matches, so that no later edit reuses this analysis (the next one reads it again).
  for (std::string& key : source->changed_while_read())
    snapshot.disk_inputs.push_back({std::move(key), -2, 0});
  snapshot.files = std::move(source);
  if (!snapshot.config_path.empty())
    snapshot.disk_inputs.push_back(Snapshot::stamp(snapshot.config_path));
  if (!snapshot.model) return;
  for (const model::FileInfo& f : snapshot.model->files)
    if (!snapshot.open_uris.count(f.key)) snapshot.disk_inputs.push_back(Snapshot::stamp(f.key));
  for (const model::IesRecord& ies : snapshot.model->ies_files) {
    snapshot.disk_inputs.push_back(Snapshot::stamp(ies.resolved));
    if (!ies.tilt.empty()) snapshot.disk_inputs.push_back(Snapshot::stamp(ies.tilt));
  }
  // An include that was missing counts too: it may appear.
  for (const model::IncludeRecord& inc : snapshot.model->includes)
    if (inc.to == model::kNone && !inc.resolved.empty())
      snapshot.disk_inputs.push_back(Snapshot::stamp(inc.resolved));
}

// The document analysed as included by `input.context_path`, or nullopt when that cannot be done
// (the includer cannot be read, or its analysis never reaches the document).
std::optional<AnalysisResult> analyze_in_context(const AnalysisInput& input) {
  AnalysisResult result;
  auto snapshot = std::make_shared<Snapshot>();
  snapshot->version = input.version;
  snapshot->path = std::string(input.path);
  snapshot->text = keep_text(input);
  const std::string document_key = lint::DiskFileSource::key_for(snapshot->path);
  auto source = std::make_shared<OverlaySource>(input.open_documents);
  source->add(document_key, std::string(input.uri), snapshot->text);
  const std::string includer(input.context_path);
  std::string error;
  // The includer's text lives in the source, which the snapshot keeps.
  const model::LoadedFile* main = source->load(includer, error);
  if (!main || main->text.size() >= syntax::kMaxBufferBytes) return std::nullopt;
  lint::LintResult lint =
      lint_main(input, includer, main->text, lint::DiskFileSource::key_for(includer), *source,
                *snapshot, result.problems);
  if (!snapshot->model) return std::nullopt;
  std::optional<model::FileId> file;
  for (model::FileId f = 0; f < snapshot->model->files.size(); ++f)
    if (snapshot->model->files[f].key == document_key && !snapshot->model->files[f].preloaded)
      file = f;
  if (!file) return std::nullopt;
  result.files.emplace_back();
  result.files[0].uri = std::string(input.uri);
  for (lint::FileFindings& f : lint.files)
    if (!f.is_input && f.key == document_key) {
      lint::finish_suppressions(f);
      note_document_settings(f, *snapshot);
      result.files[0].diagnostics = std::move(f.diagnostics);
    }
  snapshot->document_file = *file;
  snapshot->includer = includer;
  snapshot->findings = result.files;
  keep_source(std::move(source), *snapshot);
  result.snapshot = std::move(snapshot);
  return result;
}

}  // namespace

AnalysisResult analyze(const AnalysisInput& input, const CancelCheck& cancelled) {
  if (!input.context_path.empty() && !input.path.empty() &&
      input.text.size() < syntax::kMaxBufferBytes && !(cancelled && cancelled()))
    if (std::optional<AnalysisResult> in_context = analyze_in_context(input))
      return std::move(*in_context);
  AnalysisResult result;
  auto snapshot = std::make_shared<Snapshot>();
  snapshot->version = input.version;
  snapshot->path = std::string(input.path);
  result.files.emplace_back();
  result.files[0].uri = std::string(input.uri);
  // The syntax layer's buffers are bounded by 32-bit offsets; documents are bounded well below.
  if ((cancelled && cancelled()) || input.text.size() >= syntax::kMaxBufferBytes) {
    snapshot->text = std::make_shared<const std::string>();
    result.snapshot = std::move(snapshot);
    return result;
  }
  snapshot->text = keep_text(input);
  auto source = std::make_shared<OverlaySource>(input.open_documents);
  const std::string main_key = snapshot->path.empty()
                                   ? std::string(input.uri)
                                   : lint::DiskFileSource::key_for(snapshot->path);
  lint::LintResult lint = lint_main(input, snapshot->path, *snapshot->text, main_key, *source,
                                    *snapshot, result.problems);

  for (lint::FileFindings& f : lint.files) {
    lint::finish_suppressions(f);
    if (f.is_input) {
      note_document_settings(f, *snapshot);
      result.files[0].diagnostics = std::move(f.diagnostics);
      continue;
    }
    FileDiagnostics other;
    // An open buffer is published under the URI its editor uses, whatever path led to it; the
    // server converts its positions with the buffer's own line table.
    if (const std::string* uri = source->uri_of(f.key))
      other.uri = *uri;
    else
      other.uri = normalized_path_to_uri(f.path);
    if (!f.diagnostics.empty() && !source->uri_of(f.key))
      other.text = std::make_shared<const std::string>(f.text);
    other.diagnostics = std::move(f.diagnostics);
    result.files.push_back(std::move(other));
  }
  snapshot->open_uris.emplace(main_key, std::string(input.uri));
  if (snapshot->model) snapshot->document_file = snapshot->model->main_file;
  snapshot->findings = result.files;
  keep_source(std::move(source), *snapshot);
  result.snapshot = std::move(snapshot);
  return result;
}

}  // namespace mgf::lsp::analysis
