// What the model-backed features (definition, references, highlight, symbols, links, hover on
// names) share: the snapshot of a document's current text, the target under a client position,
// and the conversion of model sites (file, line, byte column) to client locations (URI, range in
// the negotiated encoding), for the document and for every file its analysis read.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "grammar/model/queries.hpp"
#include "server/analysis/analysis.hpp"
#include "server/features/session.hpp"
#include "server/protocol/types.hpp"

namespace mgf::lsp {

// An open document with the snapshot of its current version.
struct DocumentModel {
  const Document* document = nullptr;
  std::shared_ptr<const analysis::Snapshot> snapshot;  // its model may be null (too large)

  bool has_model() const { return snapshot && snapshot->model; }
  const model::Model& model() const { return *snapshot->model; }
  model::FileId file() const { return snapshot->document_file; }
};

// The document `uri` names (InvalidParams when it is not open) and its snapshot, analysed now
// when the last analysis is older than the text or than a file it read; a current snapshot is
// used as it is. `for_edits`: the caller builds edits from the model (rename), so the files read
// from disk are checked now, not at most every DiagnosticsScheduler::kDiskCheckInterval.
DocumentModel document_model(Session& session, const std::string& uri, bool for_edits = false);

// The target under `position` of the document, or nullopt (also without a model).
std::optional<analysis::Target> target_at(const Session& session, const DocumentModel& dm,
                                          ClientPosition position);

// The names of `kind` that a use on the document's logical line beginning at `line_begin` (an
// offset in the document's current text) can refer to, sorted by name: read from the model
// without replaying it when the document is the model's main file (model::visible_in_main),
// else from the main file's model replayed up to that line, which is kept in `replayed` (the
// names and version numbers then refer to it). Empty without a model.
std::vector<model::VisibleName> visible_names_at(const DocumentModel& dm, model::NameKind kind,
                                                 std::uint32_t line_begin,
                                                 std::optional<model::Model>& replayed);

// LSP SymbolKind values: of a named context (LSP has no colour kind, so a colour is a named
// constant, a material a struct, a vertex a variable) and of an object.
int symbol_kind(model::NameKind k);
inline constexpr int kObjectSymbolKind = 19;

// The URI of a model file: the open buffer's when it was read from one, else a `file:` URI.
std::string uri_of(const analysis::Snapshot& snapshot, model::FileId file);
// The same for a file named by its path as the model names files (in related locations); a
// path the model does not know gets its `file:` URI.
std::string uri_of_path(const analysis::Snapshot& snapshot, const std::string& path);

// The URI of an `ies` file (read through the file source, but no model file) at its resolved
// path: the open buffer's when it was read from one, else its `file:` URI.
std::string uri_of_ies(const analysis::Snapshot& snapshot, const std::string& resolved);

// Converts an engine position of `text` (a model file's text) to the client's units; the line
// is found from the position's offset and byte column, so no line table is needed.
ClientPosition client_position_in(std::string_view text, const Position& p,
                                  PositionEncoding encoding);
ClientRange client_range_of(const analysis::Snapshot& snapshot, model::FileId file,
                            const Range& range, PositionEncoding encoding);

// An LSP Location for a model site, and for the start of a model file.
Json location_json(const Session& session, const analysis::Snapshot& snapshot,
                   const model::Site& site);
Json file_start_location(const std::string& uri);

// The words of transform `x` (a record of `m`: the snapshot's model or one rebuilt from it) as
// the document reads now: a layout edit may have changed the blanks between them.
std::string transform_words_now(const DocumentModel& dm, const model::Model& m,
                                const model::TransformRecord& x);

// When the document was analysed as included by another file: a markdown sentence naming that
// file and the `i` line that reads the document; "" for a document analysed alone.
std::string context_note(const DocumentModel& dm);

// The references to the name of `target` (a reference of dm's model) that the workspace's other
// scenes make: the files that read, directly or through others, a file of dm's analysis that
// defines the name (found with the workspace's includer index), each analysed on its own; of
// their references, those that bind to a version defined at a place where dm's analysis defines
// the name (a scene's own, unrelated definition of the same name is not one). Preloads are not
// followed. At most kMaxScenesElsewhere scenes are analysed; `truncated` says whether more would
// have been.
inline constexpr std::size_t kMaxScenesElsewhere = 32;
struct ElsewhereReference {
  std::shared_ptr<const analysis::Snapshot> snapshot;  // the scene's analysis (owns the model)
  model::Reference reference;
};
std::vector<ElsewhereReference> references_elsewhere(Session& session, const DocumentModel& dm,
                                                     const model::Reference& target,
                                                     bool with_definitions, bool& truncated);

// The file name of a path, for short messages.
std::string_view file_name(std::string_view path);

}  // namespace mgf::lsp
