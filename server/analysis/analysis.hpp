// THE SEAM between the language server and the MGF engine: the one function through which the
// server analyses a document. Everything else in server/ is protocol, scheduling and presentation.
//
// analyze() runs the linter's engine (lint::lint_text), the same code and the same configuration
// rules as `mgflint`, so that both report identical findings for identical text and settings
// (ARCHITECTURE invariant 2; tests/server/cli_parity_test.cpp checks it on the whole corpus).
// Included files are read through an overlay: the open editor buffers first, the disk for the
// rest. Diagnostics inside included files come back as further FileDiagnostics entries. The
// analysis also returns a Snapshot: the model with every use recorded, plus the texts it points
// into, which the editor features (hover on names, definition, references, symbols, links) query
// without analysing again.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/diagnostic.hpp"
#include "grammar/model/model.hpp"
#include "lint/config.hpp"
#include "server/analysis/layout_edit.hpp"
#include "server/analysis/position_index.hpp"
#include "server/analysis/text_change.hpp"
#include "server/protocol/json.hpp"

namespace mgf::lsp::analysis {

struct WordIndex;
struct WordChain;

struct FileDiagnostics {
  std::string uri;  // the file the diagnostics are in (the document itself, or an included file)
  std::vector<Diagnostic> diagnostics;  // engine positions in that file, in source order
  // The bytes the positions refer to, for a file that is not the analysed document (null for the
  // document itself). The server needs them to convert byte columns to the client's encoding.
  std::shared_ptr<const std::string> text;
};

// The model of one analysis and everything its string views point into. Immutable once made
// (apart from the position index, derived on first use); shared by the features until the next
// analysis of the document replaces it.
struct Snapshot {
  std::int64_t version = 0;                 // the document version analysed
  std::shared_ptr<const std::string> text;  // the document's text at that version
  // The files the analysis read (open buffers, then the disk), which also keeps their texts
  // alive; a feature may read through it again (queries that rebuild part of the model), from
  // the request thread only.
  std::shared_ptr<model::FileSource> files;
  std::shared_ptr<const model::Model> model;   // null when the document was too large
  std::string path;                            // the document's path as the model names it
  std::string config_path;                     // the .mgflint.json used, or ""
  std::shared_ptr<const lint::Config> config;  // the configuration the analysis used
  model::Options model_options;                // what `model` was built with
  // The document's file in the model: its main file, or the file an includer's analysis read
  // it as (see `includer`).
  model::FileId document_file = 0;
  // When the document was analysed as included by another file: that file's path (else empty).
  std::string includer;
  // What the model's main file is: the document (path, `text`), or the includer and its text
  // (which `files` owns).
  std::string main_path;
  std::string_view main_text;
  // Client URIs of the model's files that were read from open buffers, by FileSource key (the
  // document's own entry included), so that locations name the buffer the editor has open.
  std::map<std::string, std::string> open_uris;

  // A snapshot made without analysing (layout_edit.hpp): `base` is the full analysis whose model
  // it shares (and keeps alive), and `layouts` map that model's positions in `document_file`,
  // one layout-only edit after another, to those of `text`. Null and empty for a full analysis.
  std::shared_ptr<const Snapshot> base;
  std::vector<std::shared_ptr<const LayoutMap>> layouts;
  // What the next layout reuse starts from: the published diagnostics in positions of `text`
  // (the document's first, as AnalysisResult::files), and the document's rule table, whether it
  // has suppression comments, and its configured line-end style.
  std::vector<FileDiagnostics> findings;
  lint::RuleTable document_rules = lint::RuleTable::defaults();
  bool document_suppressions = false;
  lint::LineEnds document_line_ends = lint::LineEnds::Any;
  // The files the analysis read from disk (includes, preloads, photometry, the configuration
  // file) as they were then: a reuse requires every one unchanged, so it stays right in clients
  // that do not report watched files.
  struct DiskStamp {
    std::string path;
    // modification time in nanoseconds since the Unix epoch; -1: unreadable; -2: it changed
    // while it was read (matches no file)
    std::int64_t modified = -1;
    std::uintmax_t size = 0;
    friend bool operator==(const DiskStamp&, const DiskStamp&) = default;
  };
  std::vector<DiskStamp> disk_inputs;
  static DiskStamp stamp(const std::string& path);
  // Whether a file of disk_inputs differs now from what the analysis read (one stat each). A
  // snapshot that fails this must not answer requests: its model's views of a file rewritten in
  // place may already show the new bytes at the old offsets.
  bool disk_inputs_changed() const;

  // A snapshot made by the word-edit tier (word_edit.hpp): its findings are those of `text`, but
  // `model` is still `word_base`'s, the full analysis of an earlier text that differs from `text`
  // in the words of the lines `word_chain` lists. Features must not read such a model (the server
  // analyses in full first).
  std::shared_ptr<const Snapshot> word_base;
  bool model_behind = false;
  std::shared_ptr<const WordChain> word_chain;
  // What the word-edit tier keeps of a full analysis, made on its first use (request thread).
  mutable std::shared_ptr<const WordIndex> word_index;

  bool reused() const { return !layouts.empty(); }
  // Model positions in `file` as positions of `text`, and back (the identity unless the model
  // was reused and `file` is the document's).
  Position to_current(model::FileId file, const Position& p) const;
  Range to_current(model::FileId file, const Range& r) const;
  std::uint32_t to_model_offset(std::uint32_t document_offset) const;
  // What a request at `document_offset` of the document's current text points at (see
  // PositionIndex::at). After layout edits a position in inserted blanks maps to the edge of a
  // word of the model's text; a target is returned only if its word holds the position in the
  // current text too. Requires `model`.
  std::optional<Target> target_at(model::FileId file, std::uint32_t document_offset) const;

  // Every position a request can point at, sorted; built on first use (handlers run on one
  // thread, so no lock), shared with `base`. Requires `model`.
  const PositionIndex& positions() const;

 private:
  mutable std::unique_ptr<PositionIndex> positions_;
};

// An open document other than the analysed one, looked up by canonical file-system path: its URI
// as the client spells it and its current text (or nullopt when no open document has that path).
// Called during analyze() only, for the files the analysis includes.
struct OpenDocument {
  std::string uri;
  std::shared_ptr<const std::string> text;
};
using OpenDocumentLookup = std::function<std::optional<OpenDocument>(const std::string& path)>;

struct AnalysisInput {
  std::string_view uri;   // the document's URI, as the client sent it
  std::string_view path;  // its file-system path, or empty when the URI is not a `file:` URI
  std::string_view text;  // the document's current text (valid for the duration of the call)
  std::int64_t version = 0;
  // The client's rule and path settings (mgf.lint.*, mgf.preload, mgf.includePath), layered
  // over the configuration file as mgflint's command line is. Null: none.
  const lint::CommandLineSettings* client_settings = nullptr;
  OpenDocumentLookup open_documents;  // may be empty: everything else is read from disk
  // Analyse the document as included by this file (a path; see includers.hpp): the model is the
  // includer's, and the diagnostics are those of the document's file in it. Empty, or when the
  // includer cannot be read or does not reach the document: the document alone.
  std::string_view context_path;
  // The same text as an immutable shared buffer, when the caller has one (`text` must view it):
  // the snapshot then keeps it instead of a copy.
  std::shared_ptr<const std::string> shared_text;
  // What changed in `text` since the text of the document's previous analysis, when the caller
  // tracked it (a layout reuse then compares nothing else).
  std::optional<TextChange> changed;
};

struct AnalysisResult {
  // The document itself first (possibly with no diagnostics), then every file it includes, in
  // reading order (also those without diagnostics, so that stale ones can be cleared). In an
  // includer's context only the document: the other files belong to the includer's analysis.
  std::vector<FileDiagnostics> files;
  std::shared_ptr<const Snapshot> snapshot;  // never null
  // Problems that belong to no position: an invalid configuration file (the analysis then uses
  // the defaults), a preload file that cannot be read. The server logs them and shows them once.
  std::vector<std::string> problems;
};

// Returns true when the result is no longer wanted (a newer version of the document has arrived);
// the analysis may then stop early and return anything.
using CancelCheck = std::function<bool()>;

// Analyses one document. Runs on the server's dispatch thread; must not throw for any input text
// (the server's firewall would catch it, but the document would get no diagnostics), must not
// write to stdout, and keeps no reference to `input` after returning (the snapshot owns copies).
AnalysisResult analyze(const AnalysisInput& input, const CancelCheck& cancelled);

// The input's text as a buffer a snapshot can keep: `shared_text` when it is the same text, else
// a copy.
std::shared_ptr<const std::string> keep_text(const AnalysisInput& input);

// A `file:` URI for an absolute path (percent-encoding what RFC 3986 does not allow in a path).
std::string path_to_uri(std::string_view path);
// The same for a path as the model names files, normalised first (`a/./b/../c` -> `a/c`).
std::string normalized_path_to_uri(const std::string& path);

// Reads the client's lint settings: `lint.select`, `lint.ignore` (string arrays of rule
// selectors, as mgflint's --select/--ignore), `lint.rules` (object: selector -> off, hint, info,
// warning, error), `preload` and `includePath` (string arrays; relative paths are taken from
// `base`, the first workspace folder, as every path setting is, or the current directory when it
// is empty). Unknown selectors and values of the wrong type are skipped, each with a message in
// `problems`.
lint::CommandLineSettings client_settings_from(const Json& settings,
                                               std::vector<std::string>& problems,
                                               const std::string& base);

}  // namespace mgf::lsp::analysis
