#include "server/features/diagnostics.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <memory>
#include <utility>

#include "grammar/rules.hpp"
#include "lint/disk_file_source.hpp"
#include "lint/source_file.hpp"
#include "server/analysis/analysis.hpp"
#include "server/analysis/word_edit.hpp"
#include "server/features/model_query.hpp"

namespace mgf::lsp {
namespace {

int lsp_severity(Severity s) {
  switch (s) {
    case Severity::Error:
      return 1;
    case Severity::Warning:
      return 2;
    case Severity::Info:
      return 3;
    case Severity::Hint:
      return 4;
  }
  return 1;
}

std::string expand_rule_url(std::string url, std::string_view code, std::string_view name) {
  const auto replace_all = [&](std::string_view key, std::string_view value) {
    for (std::size_t at = url.find(key); at != std::string::npos;
         at = url.find(key, at + value.size()))
      url.replace(at, key.size(), value);
  };
  replace_all("{code}", code);
  replace_all("{name}", name);
  return url;
}

}  // namespace

void DebouncePolicy::set_bounds(Duration min, Duration max) {
  min_ = min;
  max_ = std::max(min, max);
}

void DebouncePolicy::record(Duration analysis_time) {
  recent_.push_back(analysis_time);
  if (recent_.size() > 3) recent_.pop_front();
}

DebouncePolicy::Duration DebouncePolicy::delay() const {
  if (recent_.empty()) return min_;
  return std::clamp(*std::max_element(recent_.begin(), recent_.end()), min_, max_);
}

std::vector<LspDiagnostic> to_lsp_diagnostics(
    const std::vector<Diagnostic>& diagnostics, const std::string& document_uri,
    const std::function<ClientRange(const std::string& uri, const Range&)>& convert,
    const std::function<std::string(const std::string& path)>& uri_of, const ClientFeatures& client,
    const std::string& rule_url) {
  std::vector<LspDiagnostic> out;
  out.reserve(diagnostics.size());
  for (const Diagnostic& d : diagnostics) {
    const RuleInfo& rule = rule_info(d.rule);
    LspDiagnostic l;
    l.range = convert(document_uri, d.range);
    l.severity = lsp_severity(d.severity);
    l.code = std::string(rule.code);
    l.source = "mgf";
    l.message = d.message;
    if (client.code_description && !rule_url.empty())
      l.codeDescriptionHref = expand_rule_url(rule_url, rule.code, rule.name);
    if (!d.related.empty()) {
      if (client.related_information) {
        l.relatedInformation.emplace();
        for (const RelatedLocation& r : d.related) {
          const std::string uri = r.file.empty() ? document_uri : uri_of(r.file);
          l.relatedInformation->push_back({uri, convert(uri, r.range), r.message});
        }
      } else {
        // Without relatedInformation the explanation would be lost; keep it in the message.
        for (const RelatedLocation& r : d.related) l.message += "\n" + r.message;
      }
    }
    out.push_back(std::move(l));
  }
  return out;
}

DiagnosticsScheduler::DiagnosticsScheduler(Session& session) : session_(session) {}

DiagnosticsScheduler::DocState& DiagnosticsScheduler::state(const std::string& uri) {
  auto it = docs_.find(uri);
  if (it == docs_.end())
    it = docs_.emplace(uri, DocState{std::nullopt, DebouncePolicy(min_, max_), {}, {}, 0, nullptr})
             .first;
  return it->second;
}

namespace {

// Whether the lines that [begin, end) touches hold an `i` line: an edit there may give another
// document an includer (an edit that removes one re-analyses its includees anyway, since they
// read this document).
bool touches_include_line(std::string_view text, std::uint32_t begin, std::uint32_t end) {
  // A large change (a whole text sent again) is searched for the usual spellings only, with
  // memchr-fast searches: no per-line walk of a 100 MB mesh on every keystroke.
  if (end - begin > (1u << 20)) {
    const std::string_view part = text.substr(begin, end - begin);
    return part.starts_with("i ") || part.starts_with("i\t") ||
           part.find("\ni ") != std::string_view::npos ||
           part.find("\ni\t") != std::string_view::npos ||
           part.find("\ri ") != std::string_view::npos;
  }
  std::size_t at = text.find_last_of("\n\r", begin == 0 ? 0 : begin - 1);
  at = at == std::string_view::npos || begin == 0 ? 0 : at + 1;
  while (at < text.size() && at <= end) {
    if (analysis::starts_include_word(text, at)) return true;
    at = text.find_first_of("\n\r", at);
    if (at == std::string_view::npos) break;
    ++at;
  }
  return false;
}

}  // namespace

void DiagnosticsScheduler::opened(const std::string& uri) {
  state(uri).due = Clock::now();
  if (const auto doc = session_.documents.find(uri); doc != session_.documents.end()) {
    const std::string_view text = doc->second.text();
    if (touches_include_line(text, 0, static_cast<std::uint32_t>(text.size())))
      reconsider_contexts(uri);
  }
  // The buffer replaces the disk's copy for every open document that reads this file (an
  // include, or the includer of its context), saved or not.
  reanalyse_readers(uri);
}

void DiagnosticsScheduler::reanalyse_readers(const std::string& uri) {
  const std::string key = lint::DiskFileSource::key_for(uri_to_path(uri));
  for (auto& [other, ost] : docs_)
    if (other != uri && ost.included_keys.count(key)) {
      ost.full_needed = true;  // their own text is unchanged, but not what they read
      if (!ost.due) ost.due = Clock::now() + ost.debounce.delay();
    }
}

void DiagnosticsScheduler::reconsider_contexts(const std::string& uri) {
  if (!includer_context_) return;
  const auto doc = session_.documents.find(uri);
  const std::string path = uri_to_path(uri);
  if (doc == session_.documents.end() || path.empty()) return;
  // What the buffer includes now (kept for context_for): only a document it names can have
  // gained a better context, also one read through another open includer (of several open
  // includers the first by path wins, whatever the order they were opened in). Those whose
  // context changes with it are analysed again.
  auto& cached = open_includes_[uri];
  cached = {doc->second.version(), includers_.included_keys(path, doc->second.text())};
  for (auto& [other, ost] : docs_) {
    if (other == uri || !ost.snapshot) continue;
    const std::string other_path = uri_to_path(other);
    if (other_path.empty()) continue;
    const std::string key = lint::DiskFileSource::key_for(other_path);
    if (std::find(cached.second.begin(), cached.second.end(), key) == cached.second.end()) continue;
    if (context_for(other_path) == ost.snapshot->includer) continue;
    ost.full_needed = true;
    if (!ost.due) ost.due = Clock::now() + ost.debounce.delay();
  }
}

void DiagnosticsScheduler::changed(const std::string& uri) {
  DocState& st = state(uri);
  st.due = Clock::now() + st.debounce.delay();
  // A document analysed alone may have just gained an includer in this one's buffer.
  if (const auto doc = session_.documents.find(uri); doc != session_.documents.end())
    if (const auto change = doc->second.changed_since_shared();
        change && touches_include_line(doc->second.text(), change->begin, change->end))
      reconsider_contexts(uri);
  // Open documents that include this one see the edit through their overlay: analyse them again.
  reanalyse_readers(uri);
}

std::shared_ptr<const analysis::Snapshot> DiagnosticsScheduler::snapshot(
    const std::string& uri) const {
  const auto it = docs_.find(uri);
  return it == docs_.end() ? nullptr : it->second.snapshot;
}

bool DiagnosticsScheduler::disk_changed(DocState& st, DiskCheck check) {
  if (!st.snapshot) return false;
  const auto now = Clock::now();
  if (check == DiskCheck::Throttled && now - st.disk_checked < kDiskCheckInterval) return false;
  if (st.snapshot->disk_inputs_changed()) return true;
  st.disk_checked = now;
  return false;
}

void DiagnosticsScheduler::ensure_current(const std::string& uri, DiskCheck check) {
  const auto doc = session_.documents.find(uri);
  if (doc == session_.documents.end()) return;
  DocState& st = state(uri);
  // A file the analysis read may have changed on disk with no notification (clients without
  // watched files, or before theirs arrives): answering from that model would point into bytes
  // it did not read (a rename would edit the wrong words of an include).
  if (disk_changed(st, check)) st.full_needed = true;
  if (st.snapshot && st.snapshot->version == doc->second.version() && !st.due &&
      !st.snapshot->model_behind && !st.full_needed)
    return;
  st.due.reset();
  // The model itself is wanted: the word-edit tier, whose model stays behind, cannot answer.
  analyse(uri, st, /*for_request=*/true, /*need_model=*/true);
}

void DiagnosticsScheduler::ensure_findings(const std::string& uri, DiskCheck check) {
  const auto doc = session_.documents.find(uri);
  if (doc == session_.documents.end()) return;
  DocState& st = state(uri);
  // Findings of this version, unless something besides the text changed since (settings, a file
  // the document reads, reported or not).
  if (disk_changed(st, check)) st.full_needed = true;
  if (st.snapshot && st.snapshot->version == doc->second.version() && !st.full_needed) return;
  st.due.reset();
  analyse(uri, st, /*for_request=*/true);
}

void DiagnosticsScheduler::closed(const std::string& uri) {
  const auto it = docs_.find(uri);
  std::set<std::string> others;
  if (it != docs_.end()) {
    for (const auto& [file, found] : it->second.other_files) others.insert(file);
    docs_.erase(it);
    open_includes_.erase(uri);
  }
  publish(uri, std::nullopt, {});
  const auto again = [&](DocState& st) {
    st.full_needed = true;
    if (!st.due) st.due = Clock::now();
  };
  // Open documents that read this one read its buffer, and now read the disk: analyse them again
  // (which also publishes the closed file's findings again, as an included file's).
  const std::string key = lint::DiskFileSource::key_for(uri_to_path(uri));
  for (auto& [other, ost] : docs_)
    if (ost.included_keys.count(key)) again(ost);
  // The closed buffer's `i` lines counted in choosing the other documents' includers; the disk's
  // copy counts now. A document whose includer changes with that is analysed again (one that
  // went alone when the buffer dropped an `i` line is included by the disk's copy again).
  for (auto& [other, ost] : docs_)
    if (ost.snapshot && !ost.full_needed &&
        context_for(uri_to_path(other)) != ost.snapshot->includer)
      again(ost);
  // What this document's analysis found in the files it read goes; what other open documents
  // find there stays.
  for (const std::string& other : others) publish_included(other);
}

void DiagnosticsScheduler::workspace_files_changed() {
  includers_.invalidate();
  invalidate_all();
}

void DiagnosticsScheduler::invalidate_all() {
  // What the open buffers include is resolved against the disk and the include path, which may
  // be what changed: read again on the next question.
  open_includes_.clear();
  for (const auto& [uri, doc] : session_.documents) {
    state(uri).full_needed = true;
    changed(uri);
  }
}

void DiagnosticsScheduler::configure(const Json& settings) {
  const auto ms = [&](std::string_view key, DebouncePolicy::Duration fallback) {
    const Json* v = member_path(settings, {"diagnostics", "debounce", key});
    if (!v || !v->is_number() || v->get<double>() < 0 || v->get<double>() > 60000) return fallback;
    return std::chrono::duration_cast<DebouncePolicy::Duration>(
        std::chrono::duration<double, std::milli>(v->get<double>()));
  };
  min_ = ms("minMs", std::chrono::milliseconds(30));
  max_ = ms("maxMs", std::chrono::milliseconds(300));
  for (auto& [uri, st] : docs_) {
    st.debounce.set_bounds(min_, max_);
    st.full_needed = true;
  }
  const Json* url = member_path(settings, {"diagnostics", "ruleDocumentationUrl"});
  rule_url_ = url && url->is_string() ? url->get<std::string>() : std::string();
  std::vector<std::string> problems;
  // Relative paths in settings are the workspace's, as the editor's user writes them (Neovim and
  // Emacs start the server in whatever directory they were started in).
  std::error_code cwd_error;  // (a deleted working directory: paths stay as written)
  const std::filesystem::path base = roots_.empty() ? std::filesystem::current_path(cwd_error)
                                                    : std::filesystem::path(roots_.front());
  client_settings_ = analysis::client_settings_from(settings, problems, base.string());
  includers_.set_include_path(
      client_settings_.paths.include_path.value_or(std::vector<std::string>{}));
  const Json* on = member(settings, "includerContext");
  includer_context_ = !on || !on->is_boolean() || on->get<bool>();
  contexts_.clear();
  if (const Json* contexts = member(settings, "contexts"); contexts && !contexts->is_null()) {
    if (!contexts->is_object()) {
      problems.push_back("setting mgf.contexts must be an object of document path: includer path");
    } else {
      const auto absolute = [&](const std::string& p) {
        return (base / p).lexically_normal().string();  // `base / "/x"` is "/x"
      };
      for (const auto& [document, includer] : contexts->items()) {
        if (!includer.is_string()) {
          problems.push_back("setting mgf.contexts: the includer of \"" + document +
                             "\" must be a path string");
          continue;
        }
        contexts_[lint::DiskFileSource::key_for(absolute(document))] =
            absolute(includer.get<std::string>());
      }
    }
  }
  // One message for a settings push, however many entries are wrong (found by review: 20,000
  // junk rule names were 20,000 pop-ups); each is still logged.
  for (const std::string& p : problems) session_.out.log(LogLevel::Warning, p);
  constexpr std::size_t kShownSettingsProblems = 3;
  if (!problems.empty()) {
    std::string shown;
    for (std::size_t i = 0; i < problems.size() && i < kShownSettingsProblems; ++i)
      shown += (i ? "; " : "") + problems[i];
    if (problems.size() > kShownSettingsProblems)
      shown += fmt::format("; and {} more (see the log)", problems.size() - kShownSettingsProblems);
    show_problem(shown, false);
  }
}

void DiagnosticsScheduler::set_workspace_roots(std::vector<std::string> roots) {
  roots_ = roots;
  includers_.set_roots(std::move(roots));
}

std::string DiagnosticsScheduler::context_for(const std::string& path) {
  if (path.empty()) return "";
  const std::string key = lint::DiskFileSource::key_for(path);
  if (const auto it = contexts_.find(key); it != contexts_.end())
    return it->second == path ? "" : it->second;
  if (!includer_context_) return "";
  std::set<std::string> open;
  analysis::IncluderIndex::OpenIncludes open_includes;
  for (const auto& [uri, doc] : session_.documents) {
    const std::string p = uri_to_path(uri);
    if (p.empty()) continue;
    const std::string doc_key = lint::DiskFileSource::key_for(p);
    open.insert(doc_key);
    if (doc_key == key) continue;
    // What each other open buffer includes, read once per version of it.
    auto& cached = open_includes_[uri];
    if (!cached.first || *cached.first != doc.version())
      cached = {doc.version(), includers_.included_keys(p, doc.text())};
    open_includes.emplace(doc_key, cached.second);
  }
  return includers_.context_for(key, open, open_includes).value_or("");
}

void DiagnosticsScheduler::show_problem(const std::string& message, bool log) {
  if (log) session_.out.log(LogLevel::Warning, message);
  // Shown once per distinct message, so a broken config file does not pop up on every keystroke.
  // The memory of what was shown is bounded: past it, it starts again (a message may then be
  // shown twice; a client sending ever new bad settings cannot grow it without end).
  constexpr std::size_t kRememberedProblems = 1024;
  if (shown_problems_.size() >= kRememberedProblems) shown_problems_.clear();
  // Known by its text without the quoted words and the numbers, which change as a file is
  // typed (found by review: a preload's include typed letter by letter, `mi`, `mis`, ..., was a
  // pop-up per letter, and one per line number as blank lines went above it).
  std::string known;
  bool quoted = false;
  for (const char ch : message) {
    if (ch == '`')
      quoted = !quoted;
    else if (!quoted && !(ch >= '0' && ch <= '9'))
      known += ch;
  }
  if (shown_problems_.insert(known).second)
    session_.out.notify("window/showMessage", {{"type", 2}, {"message", "mgf: " + message}});
}

std::optional<DiagnosticsScheduler::Clock::time_point> DiagnosticsScheduler::next_deadline() const {
  std::optional<Clock::time_point> next;
  for (const auto& [uri, st] : docs_)
    if (st.due && (!next || *st.due < *next)) next = st.due;
  return next;
}

void DiagnosticsScheduler::run_due(Clock::time_point now, bool all) {
  // Collect first: analyse() publishes, and nothing here may invalidate the iteration.
  std::vector<std::string> due;
  for (const auto& [uri, st] : docs_)
    if (st.due && (all || *st.due <= now)) due.push_back(uri);
  for (const std::string& uri : due) {
    auto it = docs_.find(uri);
    if (it == docs_.end()) continue;
    it->second.due.reset();
    // Outside any request: nothing above would catch a failure, and the other documents are
    // still to be analysed.
    try {
      analyse(uri, it->second);
    } catch (const std::exception& e) {
      session_.out.log(LogLevel::Error, "analysis of " + uri + " failed: " + e.what());
    }
  }
}

void DiagnosticsScheduler::analyse(const std::string& uri, DocState& st, bool for_request,
                                   bool need_model) {
  const auto doc_it = session_.documents.find(uri);
  if (doc_it == session_.documents.end()) return;
  const Document& doc = doc_it->second;
  // A change for this document is already queued: this version's diagnostics would be stale on
  // arrival, and the change will schedule a new analysis.
  const auto stale = [this, &uri] { return session_.inbox.pending_changes(uri) > 0; };
  if (stale() && !for_request) {
    ++dropped_stale_;
    return;
  }
  const std::string path = uri_to_path(uri);
  const auto started = Clock::now();
  analysis::AnalysisResult result;
  const analysis::OpenDocumentLookup open_documents = open_documents_except(uri);
  const std::string context = context_for(path);
  // Read before shared_text(), which starts the next record.
  const std::optional<analysis::TextChange> changed = doc.changed_since_shared();
  const analysis::AnalysisInput input{uri,
                                      path,
                                      doc.text(),
                                      doc.version(),
                                      &client_settings_,
                                      open_documents,
                                      context,
                                      doc.shared_text(),
                                      changed};
  // An edit that changed only the layout of the document reuses the last analysis (nothing else
  // it read has changed since, or full_needed would be set); one that changed the words of one
  // line recomputes only what those words reach. The same version again means the word-edit
  // tier's model is to be brought up to date: a full analysis, whose findings must be the same.
  bool reused = false, words = false;
  // Whether this document was analysed before: then a full analysis now is an edit's (or the
  // model's refresh), and what the next word edit needs of it is made before publishing, while
  // the edit that caused it waits anyway; after the first analysis it is made after publishing.
  const bool again = st.snapshot != nullptr;
  const bool refresh = st.snapshot && st.snapshot->model_behind &&
                       st.snapshot->version == doc.version() && !st.full_needed;
  std::vector<Diagnostic> published_by_tier;
  if (refresh) published_by_tier = st.snapshot->findings[0].diagnostics;
  if (!st.full_needed && !refresh && st.snapshot && st.snapshot->includer == context) try {
      if (std::optional<analysis::AnalysisResult> r =
              analysis::reanalyze_layout(st.snapshot, input)) {
        result = std::move(*r);
        reused = true;
      } else if (std::optional<analysis::AnalysisResult> w =
                     need_model ? std::nullopt : analysis::reanalyze_words(st.snapshot, input)) {
        result = std::move(*w);
        reused = words = true;
      }
    } catch (const std::exception& e) {
      session_.out.log(LogLevel::Error, "incremental analysis of " + uri + " failed: " + e.what());
    }
  if (!reused) {
    // The previous snapshot goes first: keeping it through the analysis would hold two models of
    // a large file at once. Nothing can query it meanwhile (handlers run on this thread), and a
    // request after a failed or dropped analysis analyses again (ensure_current).
    st.snapshot.reset();
    try {
      result = analysis::analyze(input, for_request ? analysis::CancelCheck{} : stale);
    } catch (const std::exception& e) {
      session_.out.log(LogLevel::Error, "analysis of " + uri + " failed: " + e.what());
      return;
    }
    st.full_needed = false;
  }
  for (const std::string& p : result.problems) show_problem(p);
  st.snapshot = result.snapshot;
  // (A reused analysis checked the stamps before it was reused.)
  st.disk_checked = Clock::now();
  if (!reused && again && !refresh) prepare_word_edits(uri, *st.snapshot);
  st.included_keys.clear();
  if (result.snapshot->model)
    for (const auto& f : result.snapshot->model->files) st.included_keys.insert(f.key);
  const std::vector<analysis::FileDiagnostics>& results = result.files;
  const auto took = Clock::now() - started;
  ++analyses_;
  if (reused && !words) ++layout_reuses_;
  if (words) {
    ++word_reuses_;
    // Bring the model up to date once the document has been idle for a moment (an edit before
    // then moves the deadline, and requests that need the model analyse at once).
    st.due = Clock::now() + kModelRefreshDelay;
  }
  if (refresh) {
    // What the word-edit tier published must be what the full analysis finds.
    if (!result.files.empty() && result.files[0].diagnostics == published_by_tier) {
      ++word_reuses_confirmed_;
      st.debounce.record(took);
      st.last_analysis_ms = std::chrono::duration<double, std::milli>(took).count();
      prepare_word_edits(uri, *st.snapshot);
      return;
    }
    session_.out.log(LogLevel::Error,
                     "the word-edit tier's findings for " + uri + " differ from a full analysis");
  }
  st.debounce.record(took);
  st.last_analysis_ms = std::chrono::duration<double, std::milli>(took).count();
  if (stale()) {
    ++dropped_stale_;
    return;
  }

  // Line tables of files that are not open, built once per analysis.
  std::map<std::string, std::pair<std::shared_ptr<const std::string>, LineTable>> other_texts;
  for (const auto& r : results)
    if (r.text && r.uri != uri && !session_.documents.count(r.uri))
      other_texts.emplace(r.uri, std::make_pair(r.text, LineTable(*r.text)));
  const auto convert = [&](const std::string& file, const Range& range) -> ClientRange {
    if (const auto d = session_.documents.find(file); d != session_.documents.end())
      return d->second.client_range(range, session_.encoding);
    if (const auto t = other_texts.find(file); t != other_texts.end())
      return client_range_in(*t->second.first, t->second.second, range, session_.encoding);
    // No text to convert with: byte columns are the best remaining answer (exact for ASCII).
    return {{range.start.line, range.start.column}, {range.end.line, range.end.column}};
  };

  // Related locations name files by the model's paths; clients need their URIs (the buffer's
  // own for an open one).
  std::map<std::string, std::string> uri_by_path;
  const auto uri_of = [&](const std::string& file) -> std::string {
    auto it = uri_by_path.find(file);
    if (it == uri_by_path.end())
      it = uri_by_path.emplace(file, uri_of_path(*st.snapshot, file)).first;
    return it->second;
  };
  std::map<std::string, std::vector<LspDiagnostic>> others;
  for (const auto& r : results) {
    if (r.uri != uri) {
      // An open document publishes its own analysis; an included file without findings needs a
      // publication only to clear what an earlier analysis published there (below).
      if (session_.documents.count(r.uri) || r.diagnostics.empty()) continue;
    }
    auto lsp =
        to_lsp_diagnostics(r.diagnostics, r.uri, convert, uri_of, session_.client, rule_url_);
    if (r.uri == uri)
      publish(uri, doc.version(), std::move(lsp));
    else
      others[r.uri] = std::move(lsp);
  }
  // The included files this analysis or the one before found something in, published again
  // with every open document's findings there (an unchanged contribution is published again
  // too: clients take the last publication, and one more is cheap).
  std::set<std::string> touched;
  for (const auto& [file, found] : st.other_files) touched.insert(file);
  for (const auto& [file, found] : others) touched.insert(file);
  st.other_files = std::move(others);
  for (const std::string& file : touched) publish_included(file);
  if (!reused && (!again || refresh)) prepare_word_edits(uri, *st.snapshot);
}

void DiagnosticsScheduler::publish_included(const std::string& uri) {
  if (session_.documents.count(uri)) return;
  std::vector<LspDiagnostic> all;
  for (const auto& [reader, rst] : docs_) {
    const auto found = rst.other_files.find(uri);
    if (found == rst.other_files.end()) continue;
    // The same finding through two scenes (the file's own mistake) is shown once: compared with
    // the earlier scenes' findings only (one analysis reports a finding once).
    const auto earlier = static_cast<std::ptrdiff_t>(all.size());
    for (const LspDiagnostic& d : found->second)
      if (std::none_of(all.begin(), all.begin() + earlier, [&](const LspDiagnostic& e) {
            return e.range == d.range && e.code == d.code && e.message == d.message;
          }))
        all.push_back(d);
  }
  publish(uri, std::nullopt, std::move(all));
}

analysis::OpenDocumentLookup DiagnosticsScheduler::open_documents_except(
    const std::string& uri) const {
  // By canonical path, found on the first question (an analysis that includes nothing asks none).
  auto by_key = std::make_shared<std::optional<std::map<std::string, const Document*>>>();
  return [this, uri, by_key](const std::string& key) -> std::optional<analysis::OpenDocument> {
    if (!*by_key) {
      by_key->emplace();
      for (const auto& [other_uri, other] : session_.documents)
        if (other_uri != uri)
          if (const std::string p = uri_to_path(other_uri); !p.empty())
            (*by_key)->emplace(lint::DiskFileSource::key_for(p), &other);
    }
    const auto it = (*by_key)->find(key);
    if (it == (*by_key)->end()) return std::nullopt;
    return analysis::OpenDocument{it->second->uri(),
                                  std::make_shared<const std::string>(it->second->text())};
  };
}

std::shared_ptr<const analysis::Snapshot> DiagnosticsScheduler::analyse_elsewhere(
    const std::string& path) {
  const std::string key = lint::DiskFileSource::key_for(path);
  std::string uri = analysis::path_to_uri(path), text;
  const Document* open = nullptr;
  for (const auto& [doc_uri, doc] : session_.documents)
    if (const std::string p = uri_to_path(doc_uri);
        !p.empty() && lint::DiskFileSource::key_for(p) == key)
      open = &doc;
  if (open) {
    uri = open->uri();
    text = open->text();
  } else {
    lint::SourceFile file;
    std::string problem;
    if (!file.open(path, problem)) return nullptr;
    text = std::string(file.text());
  }
  const analysis::AnalysisInput input{
      uri, path, text, 0, &client_settings_, open_documents_except(uri), "", nullptr, std::nullopt};
  try {
    return analysis::analyze(input, {}).snapshot;
  } catch (const std::exception& e) {
    session_.out.log(LogLevel::Error, "analysis of " + path + " failed: " + e.what());
    return nullptr;
  }
}

void DiagnosticsScheduler::prepare_word_edits(const std::string& uri,
                                              const analysis::Snapshot& snapshot) {
  try {
    analysis::prepare_word_edits(snapshot);
  } catch (const std::exception& e) {
    session_.out.log(LogLevel::Error, "preparing word edits for " + uri + " failed: " + e.what());
  }
}

void DiagnosticsScheduler::publish(const std::string& uri, std::optional<std::int64_t> version,
                                   std::vector<LspDiagnostic> diagnostics) {
  ++publications_;
  session_.out.send_serialized(
      publish_diagnostics_message(PublishDiagnosticsParams{uri, version, std::move(diagnostics)}));
}

Json DiagnosticsScheduler::status() const {
  Json docs = Json::object();
  for (const auto& [uri, st] : docs_)
    docs[uri] = {
        {"pending", st.due.has_value()},
        {"lastAnalysisMs", st.last_analysis_ms},
        {"debounceMs", std::chrono::duration<double, std::milli>(st.debounce.delay()).count()},
        {"context", st.snapshot ? Json(st.snapshot->includer) : Json(nullptr)},
        {"lastAnalysis", st.snapshot ? Json(st.snapshot->reused()       ? "layout"
                                            : st.snapshot->model_behind ? "words"
                                                                        : "full")
                                     : Json(nullptr)}};
  return {{"analyses", analyses_},
          {"layoutReuses", layout_reuses_},
          {"wordReuses", word_reuses_},
          {"wordReusesConfirmed", word_reuses_confirmed_},
          {"droppedStale", dropped_stale_},
          {"publications", publications_},
          {"includers", includers_.status()},
          {"documents", std::move(docs)}};
}

}  // namespace mgf::lsp
