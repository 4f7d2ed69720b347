// Publishing diagnostics: when to analyse (on open at once, after edits with an adaptive
// debounce), what to drop (work for a version that a queued change already supersedes), and how
// engine diagnostics become `textDocument/publishDiagnostics` (encoding, severity, code,
// codeDescription, relatedInformation, version, files other than the document).
//
// The debounce follows clangd: wait about as long as recent analyses of this document took, never
// less than `min` nor more than `max` (30 ms and 300 ms unless configured), so typing in a small
// file shows results almost at once while a huge file is not re-analysed on every keystroke.
#pragma once

#include <chrono>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "grammar/diagnostic.hpp"
#include "lint/config.hpp"
#include "server/analysis/analysis.hpp"
#include "server/analysis/includers.hpp"
#include "server/features/session.hpp"
#include "server/protocol/types.hpp"

namespace mgf::lsp {

// The adaptive delay, as a value type so it can be tested without clocks.
class DebouncePolicy {
 public:
  using Duration = std::chrono::steady_clock::duration;
  DebouncePolicy(Duration min, Duration max) : min_(min), max_(max) {}
  void set_bounds(Duration min, Duration max);
  void record(Duration analysis_time);
  // The maximum of the last three analysis times, clamped to [min, max]; min before any record.
  Duration delay() const;

 private:
  Duration min_, max_;
  std::deque<Duration> recent_;
};

// Converts engine diagnostics to LSP ones in `encoding`, using `convert` for positions (in the
// file of the URI it is given). Related locations name files as the model does (a path, or ""
// for the document itself); `uri_of` gives the client URI of such a path. `rule_url` is a
// template with `{code}` and `{name}` placeholders, or empty for no codeDescription.
std::vector<LspDiagnostic> to_lsp_diagnostics(
    const std::vector<Diagnostic>& diagnostics, const std::string& document_uri,
    const std::function<ClientRange(const std::string& uri, const Range&)>& convert,
    const std::function<std::string(const std::string& path)>& uri_of, const ClientFeatures& client,
    const std::string& rule_url);

class DiagnosticsScheduler {
 public:
  using Clock = std::chrono::steady_clock;

  explicit DiagnosticsScheduler(Session& session);

  // A document was opened (analyse at the next opportunity) or changed (analyse after the delay).
  void opened(const std::string& uri);
  void changed(const std::string& uri);
  // A document was closed: forget pending work and clear what was published for it.
  void closed(const std::string& uri);
  // Something outside the documents changed (configuration, watched files): re-analyse all open
  // documents after their delay.
  void invalidate_all();
  // Files on disk changed (watched-file events): the includer index is rebuilt on its next use,
  // and every open document is re-analysed.
  void workspace_files_changed();

  // Applies the effective settings: `diagnostics.debounce.{minMs,maxMs}`,
  // `diagnostics.ruleDocumentationUrl`, the lint settings passed to every analysis
  // (`lint.select`, `lint.extendSelect`, `lint.ignore`, `lint.rules`, `preload`, `includePath`),
  // and the choice of context: `includerContext` (default true: a document that a workspace file or
  // an open document includes is analysed through that file) and `contexts` (object: document path
  // -> the file to analyse it through; relative paths are taken from the first workspace folder).
  void configure(const Json& settings);

  // The workspace folders (paths) where includers are looked for; none: documents are analysed
  // alone unless `contexts` names a file for them.
  void set_workspace_roots(std::vector<std::string> roots);

  // The model of the last analysis of an open document, or null before its first analysis (or
  // after it was closed). Features query it; it may be a version behind the text while an
  // analysis is pending.
  std::shared_ptr<const analysis::Snapshot> snapshot(const std::string& uri) const;

  // Whether a request checks the files its snapshot read from disk (a client may not report
  // their changes): every time, for one that writes edits from the model (rename, fixes), or at
  // most every kDiskCheckInterval, for the many a moving cursor sends (a scene of 2,000
  // includes is 2,000 stats a check).
  enum class DiskCheck { Throttled, Always };
  static constexpr auto kDiskCheckInterval = std::chrono::milliseconds(250);

  // Analyses `uri` now if it has no snapshot for its current version (a request needs one), or
  // only one whose model is behind (word_edit.hpp), or one of files since changed on disk.
  void ensure_current(const std::string& uri, DiskCheck check = DiskCheck::Throttled);
  // The same for a request that reads only the findings: a snapshot of the current version is
  // enough, whatever its model.
  void ensure_findings(const std::string& uri, DiskCheck check = DiskCheck::Throttled);

  std::optional<Clock::time_point> next_deadline() const;
  // Runs the analyses due at `now`; with `all`, every pending one regardless of its deadline.
  void run_due(Clock::time_point now, bool all = false);

  // The workspace's files: who includes whom, and what each defines (workspace/symbol).
  analysis::IncluderIndex& workspace_index() { return includers_; }

  // A full analysis of the workspace file `path` on its own, for a query that reaches past the
  // documents' analyses (references and rename across the scenes that read a library): its open
  // buffer's text when it is open, else the disk's; nothing is published or kept. Null when the
  // file cannot be read.
  std::shared_ptr<const analysis::Snapshot> analyse_elsewhere(const std::string& path);

  // Counters for tests and the status request.
  std::size_t analyses() const { return analyses_; }
  std::size_t layout_reuses() const { return layout_reuses_; }  // analyses that reused a model
  std::size_t word_reuses() const { return word_reuses_; }      // ... answered by word_edit.hpp
  std::size_t word_reuses_confirmed() const { return word_reuses_confirmed_; }
  std::size_t dropped_stale() const { return dropped_stale_; }
  std::size_t publications() const { return publications_; }
  Json status() const;

 private:
  // The open documents other than `uri`, for an analysis to read instead of the disk.
  analysis::OpenDocumentLookup open_documents_except(const std::string& uri) const;
  struct DocState {
    std::optional<Clock::time_point> due;
    DebouncePolicy debounce;
    // What the last analysis found in files besides the document that are not open, by URI: a
    // file several open documents read shows what all of them find (publish_included()).
    std::map<std::string, std::vector<LspDiagnostic>> other_files;
    std::set<std::string> included_keys;  // FileSource keys of every file the last analysis read
    double last_analysis_ms = 0;
    std::shared_ptr<const analysis::Snapshot> snapshot;
    // When the files `snapshot` read from disk were last found unchanged (its analysis stamps
    // them, so it starts at the analysis).
    Clock::time_point disk_checked{};
    // Something besides the document's own text changed since its last full analysis (it was
    // opened, settings or watched files changed, a file it reads was edited): the next analysis
    // must be full. Otherwise a layout-only edit reuses the last one (layout_edit.hpp).
    bool full_needed = true;
  };
  // The documents analysed alone, or through an includer that is not open, that `uri`'s buffer
  // now includes are analysed again (fully): an `i` line gives them an includer as soon as it is
  // typed, and of several includers an open one wins.
  void reconsider_contexts(const std::string& uri);
  // Whether a file `st.snapshot` read from disk has changed since (checked as `check` says).
  bool disk_changed(DocState& st, DiskCheck check);
  // Schedules a full analysis of every other open document that read the file of `uri`.
  void reanalyse_readers(const std::string& uri);
  // The file to analyse the document at `path` through, or "" for the document alone.
  std::string context_for(const std::string& path);
  DocState& state(const std::string& uri);
  // Analyses `uri` (incrementally where a tier can). `for_request`: a request is waiting for the
  // result, so a change already queued behind it neither skips nor cancels the analysis.
  // `need_model`: the request queries the model, so the word-edit tier (whose model stays
  // behind the text) is not used.
  void analyse(const std::string& uri, DocState& st, bool for_request = false,
               bool need_model = false);
  // analysis::prepare_word_edits(), its failures logged.
  void prepare_word_edits(const std::string& uri, const analysis::Snapshot& snapshot);
  // Publishes what the open documents' analyses find in `uri`, a file that is not open: the
  // union over those documents, in the order of their URIs, each finding once. Independent of
  // which document was analysed last, so a file two open scenes read does not flip between their
  // findings, nor lose those one still reports when the other stops. Nothing when `uri` is open
  // (its own analysis publishes it).
  void publish_included(const std::string& uri);
  void publish(const std::string& uri, std::optional<std::int64_t> version,
               std::vector<LspDiagnostic> diagnostics);
  void show_problem(const std::string& message, bool log = true);

  Session& session_;
  std::map<std::string, DocState> docs_;
  DebouncePolicy::Duration min_ = std::chrono::milliseconds(30);
  DebouncePolicy::Duration max_ = std::chrono::milliseconds(300);
  std::string rule_url_;
  lint::CommandLineSettings client_settings_;
  std::set<std::string> shown_problems_;  // configuration problems already shown to the user
  std::vector<std::string> roots_;
  analysis::IncluderIndex includers_;
  bool includer_context_ = true;
  std::map<std::string, std::string> contexts_;  // document key -> includer path (configured)
  // uri -> the version of the open buffer last read, and the keys of the files it includes.
  std::map<std::string, std::pair<std::optional<std::int64_t>, std::vector<std::string>>>
      open_includes_;
  std::size_t analyses_ = 0, dropped_stale_ = 0, publications_ = 0, layout_reuses_ = 0;
  // Word edits answered by the word-edit tier, and those a later full analysis agreed with.
  std::size_t word_reuses_ = 0, word_reuses_confirmed_ = 0;
  static constexpr std::chrono::milliseconds kModelRefreshDelay{500};
};

}  // namespace mgf::lsp
