#include "server/features/model_query.hpp"

#include <algorithm>
#include <set>
#include <utility>

#include "lint/disk_file_source.hpp"
#include "server/dispatch/method_table.hpp"
#include "server/features/diagnostics.hpp"
#include "server/protocol/position_encoding.hpp"

namespace mgf::lsp {

DocumentModel document_model(Session& session, const std::string& uri, bool for_edits) {
  const auto doc = session.documents.find(uri);
  if (doc == session.documents.end())
    throw ResponseError(error_code::kInvalidParams, "document not open: " + uri);
  session.diagnostics->ensure_current(uri, for_edits ? DiagnosticsScheduler::DiskCheck::Always
                                                     : DiagnosticsScheduler::DiskCheck::Throttled);
  return {&doc->second, session.diagnostics->snapshot(uri)};
}

std::optional<analysis::Target> target_at(const Session& session, const DocumentModel& dm,
                                          ClientPosition position) {
  if (!dm.has_model()) return std::nullopt;
  return dm.snapshot->target_at(dm.file(), dm.document->offset_of(position, session.encoding));
}

std::string uri_of(const analysis::Snapshot& snapshot, model::FileId file) {
  const model::FileInfo& info = snapshot.model->files[file];
  if (const auto it = snapshot.open_uris.find(info.key); it != snapshot.open_uris.end())
    return it->second;
  return analysis::normalized_path_to_uri(info.path);
}

std::string uri_of_path(const analysis::Snapshot& snapshot, const std::string& path) {
  if (snapshot.model)
    for (model::FileId f = 0; f < snapshot.model->files.size(); ++f)
      if (snapshot.model->files[f].path == path) return uri_of(snapshot, f);
  return analysis::normalized_path_to_uri(path);
}

std::string uri_of_ies(const analysis::Snapshot& snapshot, const std::string& resolved) {
  if (const auto it = snapshot.open_uris.find(lint::DiskFileSource::key_for(resolved));
      it != snapshot.open_uris.end())
    return it->second;
  return analysis::normalized_path_to_uri(resolved);
}

ClientPosition client_position_in(std::string_view text, const Position& p,
                                  PositionEncoding encoding) {
  const std::size_t start =
      std::min<std::size_t>(p.offset - std::min(p.offset, p.column), text.size());
  std::size_t end = text.find_first_of("\r\n", start);
  if (end == std::string_view::npos) end = text.size();
  return {p.line, to_client_column(text.substr(start, end - start), p.column, encoding)};
}

ClientRange client_range_of(const analysis::Snapshot& snapshot, model::FileId file,
                            const Range& range, PositionEncoding encoding) {
  const std::string_view text = snapshot.model->files[file].text;
  if (snapshot.reused() && file == snapshot.document_file) {
    // Measured in the text the snapshot describes: the model's lines as they are now.
    const Range now = snapshot.to_current(file, range);
    return {client_position_in(*snapshot.text, now.start, encoding),
            client_position_in(*snapshot.text, now.end, encoding)};
  }
  return {client_position_in(text, range.start, encoding),
          client_position_in(text, range.end, encoding)};
}

Json location_json(const Session& session, const analysis::Snapshot& snapshot,
                   const model::Site& site) {
  return {{"uri", uri_of(snapshot, site.file)},
          {"range", to_json(client_range_of(snapshot, site.file, site.range(), session.encoding))}};
}

Json file_start_location(const std::string& uri) {
  return {{"uri", uri}, {"range", to_json(ClientRange{})}};
}

std::string transform_words_now(const DocumentModel& dm, const model::Model& m,
                                const model::TransformRecord& x) {
  if (!dm.snapshot->reused() || x.at.file != dm.file()) return std::string(x.words);
  const std::string_view base = m.files[x.at.file].text;
  const auto now = [&](const char* p) {
    const auto offset = static_cast<std::uint32_t>(p - base.data());
    return dm.snapshot->to_current(x.at.file, Position{0, 0, offset}).offset;
  };
  const std::uint32_t from = now(x.words.data()), to = now(x.words.data() + x.words.size());
  return dm.snapshot->text->substr(from, to - from);
}

std::string context_note(const DocumentModel& dm) {
  if (!dm.has_model() || dm.snapshot->includer.empty()) return "";
  const model::Model& m = dm.model();
  std::string note = "*context*: analysed as included by `" + dm.snapshot->includer + "`";
  for (const model::IncludeRecord& inc : m.includes)
    if (inc.to == dm.file()) {
      if (inc.from != m.main_file)
        note += ", through `" + std::string(file_name(m.files[inc.from].path)) + "`";
      note += " (its line " + std::to_string(inc.at.line + 1) + ")";
      break;
    }
  return note + ": names it defines before that line are defined here";
}

std::string_view file_name(std::string_view path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string_view::npos ? path : path.substr(slash + 1);
}

std::vector<model::VisibleName> visible_names_at(const DocumentModel& dm, model::NameKind kind,
                                                 std::uint32_t line_begin,
                                                 std::optional<model::Model>& replayed) {
  if (!dm.has_model()) return {};
  const model::Model& m = dm.model();
  const analysis::Snapshot& s = *dm.snapshot;
  const std::uint32_t at = s.to_model_offset(line_begin);
  if (dm.file() == m.main_file) return model::visible_in_main(m, kind, at);
  model::Options o = s.model_options;
  o.record_references = false;
  replayed =
      model::analyze_until(s.main_path, s.main_text, *s.files, o, m.files[dm.file()].path, at);
  return model::visible_names(*replayed, kind);
}

int symbol_kind(model::NameKind k) {
  switch (k) {
    case model::NameKind::Color:
      return 14;  // Constant
    case model::NameKind::Material:
      return 23;  // Struct
    case model::NameKind::Vertex:
      return 13;  // Variable
  }
  return 13;
}

std::vector<ElsewhereReference> references_elsewhere(Session& session, const DocumentModel& dm,
                                                     const model::Reference& target,
                                                     bool with_definitions, bool& truncated) {
  truncated = false;
  std::vector<ElsewhereReference> out;
  if (!dm.has_model()) return out;
  const model::Model& m = dm.model();
  const std::string_view name = m.files[target.file].text.substr(target.offset, target.length);
  const std::uint32_t symbol = m.find_symbol(target.kind, name);
  if (symbol == model::kNone) return out;
  // Where this analysis defines the name (file key, offset), and the files that do.
  std::set<std::pair<std::string, std::uint32_t>> sites;
  std::set<std::string> defining;
  for (const model::Version& v : m.versions)
    if (v.symbol == symbol && !v.unknown && !v.preloaded && v.defined.valid()) {
      const std::string& key = m.files[v.defined.file].key;
      sites.emplace(key, v.defined.offset);
      defining.insert(key);
    }
  // The scenes that read those files: the includers nobody includes, up from each.
  std::set<std::string> read_here;
  for (const model::FileInfo& f : m.files) read_here.insert(f.key);
  analysis::IncluderIndex& index = session.diagnostics->workspace_index();
  std::set<std::string> seen(defining.begin(), defining.end()), scenes;
  std::vector<std::string> pending(defining.begin(), defining.end());
  while (!pending.empty()) {
    const std::string key = std::move(pending.back());
    pending.pop_back();
    const std::vector<std::string>& up = index.includers_of(key);
    if (up.empty() && !read_here.count(key)) scenes.insert(key);
    for (const std::string& u : up)
      if (seen.insert(u).second) pending.push_back(u);
  }
  std::size_t analysed = 0;
  for (const std::string& scene : scenes) {
    if (analysed == kMaxScenesElsewhere) {
      truncated = true;
      break;
    }
    ++analysed;
    std::shared_ptr<const analysis::Snapshot> snap = session.diagnostics->analyse_elsewhere(scene);
    if (!snap || !snap->model) continue;
    const model::Model& other = *snap->model;
    const std::uint32_t s = other.find_symbol(target.kind, name);
    if (s == model::kNone) continue;
    // A reference to the name in that model, to ask for the others.
    std::optional<model::Reference> probe;
    for (const model::Version& v : other.versions)
      if (v.symbol == s && v.defined.valid()) {
        model::Reference r;
        r.file = v.defined.file;
        r.offset = v.defined.offset;
        r.line = v.defined.line;
        r.column = v.defined.column & model::Reference::kMaxColumn;
        r.length = v.defined.length & model::Reference::kMaxLength;
        r.kind = target.kind;
        r.version = static_cast<std::uint32_t>(&v - other.versions.data());
        probe = r;
        break;
      }
    if (!probe) continue;
    for (const model::Reference& r : model::references_to(other, *probe, with_definitions)) {
      if (r.version == model::kNone || other.versions[r.version].unknown) continue;
      const model::Site& d = other.versions[r.version].defined;
      if (d.valid() && sites.count({other.files[d.file].key, d.offset})) out.push_back({snap, r});
    }
  }
  return out;
}

}  // namespace mgf::lsp
