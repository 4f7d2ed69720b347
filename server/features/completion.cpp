// textDocument/completion: what may be typed at the cursor.
//  * the first word of a line: every entity keyword, with its signature and documentation (and,
//    for clients that take snippets, the arguments as placeholders when the line is empty);
//  * a colour, material or vertex name where the entity table expects one (c/m/v names and
//    templates, the vertices of every surface, cmix operands): the names visible at that line,
//    each binding the version a use there would, with its value; vertices defined nearest above
//    the cursor first, since a face usually uses the vertices just written;
//  * `=` after `c name`, transform options in `xf`, `i` and `ies` (`-m` where it may stand),
//    files and folders for `i` (MGF files) and `ies` (photometry) relative to the document;
//  * in a `# mgflint:` comment, the directives and then the rule names and codes.
// Names come from the document's model without replaying it (model::visible_in_main); only a
// document analysed through an includer replays the includer up to the line. A scene with more
// visible names than kMaxItems answers those that start with the typed prefix, nearest first,
// and marks the list incomplete so that the client asks again as the prefix grows.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <system_error>

#include "grammar/color/srgb.hpp"
#include "grammar/model/queries.hpp"
#include "grammar/rules.hpp"
#include "server/features/features.hpp"
#include "server/features/hover.hpp"
#include "server/features/model_query.hpp"
#include "server/features/signatures.hpp"

namespace mgf::lsp {
namespace {

namespace fs = std::filesystem;
using syntax::EntitySpec;
using syntax::ShapeKind;

constexpr std::size_t kMaxItems = 500;
// Replaying the scene up to the cursor for the values of names changed after a use: not when
// the files it read are larger than this in all (a completion answers while the user types;
// about 5 ms here).
constexpr std::size_t kMaxValueReplayBytes = 1u << 20;

// CompletionItemKind values of the specification.
enum Kind : int {
  kVariable = 6,
  kValue = 12,
  kKeyword = 14,
  kColor = 16,
  kFile = 17,
  kFolder = 19,
  kOperator = 24,
};

std::string num(double v) {
  return fmt::format("{:.6g}", v);
}

// `$`, `}` and `\` are special in snippet text.
std::string snippet_escape(std::string_view s) {
  std::string out;
  for (char ch : s) {
    if (ch == '$' || ch == '}' || ch == '\\') out += '\\';
    out += ch;
  }
  return out;
}

class Items {
 public:
  Items(const Session& session, const Document& doc, std::uint32_t begin, std::uint32_t end)
      : session_(session), doc_(doc), begin_(begin), end_(end) {}

  // An item replacing the typed word (from `begin` to the cursor) by `text`.
  Json& add(std::string label, int kind, std::string text, bool snippet = false) {
    Json item = {{"label", label},
                 {"kind", client_completion_kind(session_.client.completion_kinds, kind)}};
    item["textEdit"] = {{"range", to_json(range())}, {"newText", std::move(text)}};
    if (snippet) item["insertTextFormat"] = 2;
    items_.push_back(std::move(item));
    return items_.back();
  }
  void document(Json& item, const std::string& markdown) const {
    item["documentation"] =
        session_.client.completion_markdown
            ? Json{{"kind", "markdown"}, {"value", markdown}}
            : Json{{"kind", "plaintext"}, {"value", markdown_to_plaintext(markdown)}};
  }
  void incomplete() { incomplete_ = true; }
  Json result() { return {{"isIncomplete", incomplete_}, {"items", std::move(items_)}}; }

 private:
  ClientRange range() const {
    const LineTable& lines = doc_.lines();
    const auto at = [&](std::uint32_t o) {
      const std::uint32_t l = lines.line_of(o);
      return Position{l, o - lines.line_start(l), o};
    };
    return doc_.client_range(Range{at(begin_), at(end_)}, session_.encoding);
  }

  const Session& session_;
  const Document& doc_;
  std::uint32_t begin_, end_;
  Json items_ = Json::array();
  bool incomplete_ = false;
};

void keywords(Items& out, const Session& session, const CursorLine& c) {
  // Placeholders only on an empty line: on a line with arguments they would be duplicated.
  const bool snippets = session.client.completion_snippets && c.words.size() <= 1;
  for (const EntitySpec& spec : syntax::entity_table()) {
    if (spec.entity == syntax::Entity::Comment) continue;
    std::string text(spec.keyword);
    bool snippet = false;
    if (snippets && (spec.shape == ShapeKind::Fixed || spec.shape == ShapeKind::Variadic)) {
      std::vector<SigWord> sig;
      positional_slot(
          spec, kMaxItems,
          spec.prefix.size() + spec.min_repeat * spec.repeat.size() + spec.suffix.size(), sig);
      for (std::size_t i = 0; i < sig.size(); ++i)
        text += fmt::format(" ${{{}:{}}}", i + 1, snippet_escape(sig[i].text));
      snippet = !sig.empty();
    }
    Json& item = out.add(std::string(spec.keyword), kKeyword, std::move(text), snippet);
    item["detail"] = spec.signature;
    out.document(item, keyword_markdown(spec));
  }
}

void transform_options(Items& out, const Session& session, bool multiplier) {
  for (const syntax::TransformOptionSpec& o : syntax::transform_options()) {
    if (o.option == syntax::TransformOption::Multiplier && !multiplier) continue;
    std::string text(o.word);
    bool snippet = false;
    if (session.client.completion_snippets && o.operands > 0) {
      const std::vector<std::string_view> names = operand_names(o.signature);
      for (std::size_t k = 0; k < names.size(); ++k)
        text += fmt::format(" ${{{}:{}}}", k + 1, snippet_escape(names[k]));
      snippet = !names.empty();
    }
    Json& item = out.add(std::string(o.word), kKeyword, std::move(text), snippet);
    item["detail"] = o.signature;
    out.document(item, std::string(o.summary));
  }
}

// The text of the logical line a value was set by, for a short description ("p 0 0 1").
std::string line_words(const model::Model& m, const model::TextRef& ref) {
  if (!ref.valid()) return "";
  const std::string_view text = m.files[ref.file].text;
  std::string_view line = text.substr(ref.offset);
  line = line.substr(0, std::min(line.find_first_of("\r\n"), std::size_t{80}));
  std::string out;
  for (char ch : line) {
    if (ch == ' ' || ch == '\t') {
      if (!out.empty() && out.back() != ' ') out += ' ';
    } else {
      out += ch;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

std::string color_words(const model::ColorDef& c) {
  using Form = model::ColorDef::Form;
  switch (c.form) {
    case Form::Default:
      return "default grey";
    case Form::Chromaticity:
      return fmt::format("cxy {} {}", num(c.x), num(c.y));
    case Form::Spectrum:
      return fmt::format("cspec {}-{} nm", num(c.lambda_min), num(c.lambda_max));
    case Form::Temperature:
      return fmt::format("cct {}", num(c.temperature));
    case Form::Mixture:
      return fmt::format("cmix of {}", c.parts.size());
  }
  return "";
}

void names(Items& out, const DocumentModel& dm, const CursorLine& c, model::NameKind kind,
           std::string_view prefix) {
  if (!dm.has_model()) return;
  const analysis::Snapshot& s = *dm.snapshot;
  const std::uint32_t line_begin = s.to_model_offset(c.begin);
  std::optional<model::Model> stopped;  // a replayed model the names point into
  const std::vector<model::VisibleName> visible = visible_names_at(dm, kind, c.begin, stopped);
  const model::Model& vm = stopped ? *stopped : dm.model();
  // The name typed in full first; then this file's names, the nearest definition above the
  // cursor first (a face's vertices, the colour a material is about to use); then the others
  // (includes, preloads, libraries), by name.
  std::vector<std::pair<std::uint64_t, const model::VisibleName*>> ranked;
  ranked.reserve(visible.size());
  for (const model::VisibleName& n : visible) {
    const model::Site& d = vm.versions[n.version].defined;
    std::uint64_t rank = d.valid() && d.file == dm.file() && d.offset < line_begin
                             ? std::uint64_t{1} + (line_begin - d.offset)
                             : (std::uint64_t{1} << 33) + ranked.size();
    if (!prefix.empty() && n.name == prefix) rank = 0;
    ranked.emplace_back(rank, &n);
  }
  if (ranked.size() > kMaxItems) {
    out.incomplete();
    std::erase_if(ranked, [&](const auto& r) { return !r.second->name.starts_with(prefix); });
    if (ranked.size() > kMaxItems) {
      std::nth_element(ranked.begin(), ranked.begin() + kMaxItems, ranked.end());
      ranked.resize(kMaxItems);
    }
  }
  std::sort(ranked.begin(), ranked.end());
  // The values shown are those at the cursor. In the main file the names come from the full
  // model, whose values are final; a version that changes after some use (field lines after a
  // selection or a use) may have other values here, so the file is replayed up to the cursor
  // once, as hover does, unless it is too large for a keystroke's latency.
  std::optional<model::Model> at_cursor;
  std::size_t scene_bytes = 0;
  for (const model::FileInfo& file : dm.model().files) scene_bytes += file.text.size();
  if (!stopped && scene_bytes <= kMaxValueReplayBytes &&
      std::any_of(ranked.begin(), ranked.end(), [&](const auto& r) {
        return vm.versions[r.second->version].changed_after_use;
      })) {
    model::Options o = s.model_options;
    o.record_references = false;
    at_cursor = model::analyze_until(s.main_path, s.main_text, *s.files, o,
                                     dm.model().files[dm.file()].path, line_begin);
  }
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    const model::VisibleName& n = *ranked[i].second;
    const model::Version& v = vm.versions[n.version];
    const model::Model* values = &vm;
    std::uint32_t value_index = v.value;
    if (at_cursor && v.changed_after_use)
      if (const std::uint32_t b = model::binding_of(*at_cursor, kind, n.name);
          b != model::kNone && !at_cursor->versions[b].unknown) {
        values = &*at_cursor;
        value_index = at_cursor->versions[b].value;
      }
    std::string detail;
    const std::string_view what = model::kind_noun(kind);
    int item_kind = kVariable;
    std::string swatch;
    switch (kind) {
      case model::NameKind::Vertex: {
        const model::VertexValue& value = values->vertices[value_index];
        detail = line_words(*values, value.point);
        if (const std::string normal = line_words(*values, value.normal); !normal.empty())
          detail += (detail.empty() ? "" : " · ") + normal;
        break;
      }
      case model::NameKind::Color: {
        item_kind = kColor;
        const model::ColorDef& col = *values->colors[value_index];
        detail = color_words(col);
        if (col.numeric && col.numeric->result().valid()) {
          const color::Srgb rgb = color::to_srgb(col.numeric->result().xyz);
          swatch = fmt::format("#{:02x}{:02x}{:02x}", rgb.rgb8[0], rgb.rgb8[1], rgb.rgb8[2]);
        }
        break;
      }
      case model::NameKind::Material: {
        item_kind = kValue;
        const model::MaterialValue& mat = values->materials[value_index];
        detail = fmt::format("rd {} td {} rs {} ts {}", num(mat.rd), num(mat.td), num(mat.rs),
                             num(mat.ts));
        if (mat.ed > 0) detail += fmt::format(" ed {}", num(mat.ed));  // what matters for a light
        break;
      }
    }
    std::string where = "preloaded";
    if (v.defined.valid())
      where =
          v.defined.file == dm.file()
              ? fmt::format("line {}",
                            s.to_current(v.defined.file, v.defined.range().start).line + 1)
              : fmt::format("{}:{}", file_name(vm.files[v.defined.file].path), v.defined.line + 1);
    Json& item = out.add(std::string(n.name), item_kind, std::string(n.name));
    item["detail"] = fmt::format("{} {}", what, detail.empty() ? where : detail + " · " + where);
    item["sortText"] = fmt::format("{:08}", i);
    // VS Code shows a swatch for a colour item whose documentation is a colour value.
    if (!swatch.empty()) item["documentation"] = swatch;
  }
}

void paths(Items& out, const Document& doc, std::string_view typed, bool photometry) {
  const std::string path = uri_to_path(doc.uri());
  if (path.empty()) return;
  const std::size_t slash = typed.rfind('/');
  const std::string dir_part(slash == std::string_view::npos ? "" : typed.substr(0, slash + 1));
  const std::string_view segment =
      slash == std::string_view::npos ? typed : typed.substr(slash + 1);
  fs::path dir = fs::path(path).parent_path();
  if (!dir_part.empty()) dir = dir_part.front() == '/' ? fs::path(dir_part) : dir / dir_part;
  std::error_code ec;
  std::vector<std::pair<std::string, bool>> found;  // name, is a folder
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.find_first_of(" \t") != std::string::npos) continue;  // not one MGF word
    if (name.starts_with('.') && !segment.starts_with('.')) continue;
    if (found.size() >= kMaxItems) {
      out.incomplete();
      break;
    }
    std::error_code type_ec;
    if (it->is_directory(type_ec)) {
      found.emplace_back(name, true);
      continue;
    }
    if (std::error_code same_ec; fs::equivalent(it->path(), path, same_ec)) continue;  // itself
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (ext == (photometry ? ".ies" : ".mgf")) found.emplace_back(name, false);
  }
  std::sort(found.begin(), found.end());
  for (const auto& [name, folder] : found) {
    const std::string label = folder ? name + "/" : name;
    Json& item = out.add(label, folder ? kFolder : kFile, dir_part + label);
    item["filterText"] = dir_part + label;
  }
}

// `# mgflint: <directive> <rule>,<rule>`: the prefix, the directives, then rules.
void suppression(Items& out, std::string_view text, const CursorLine& c) {
  const auto& w = c.words;
  if (w.empty() || w[0].text(text) != "#" || c.index == 0) return;
  if (c.index == 1) {
    Json& item = out.add("mgflint:", kKeyword, "mgflint: ");
    item["detail"] = "suppression comment";
    return;
  }
  if (w.size() < 2 || w[1].text(text) != "mgflint:") return;
  if (c.index == 2) {
    for (const char* verb : {"disable-next-line", "disable", "enable", "disable-file"}) {
      Json& item = out.add(verb, kKeyword, verb);
      item["detail"] = "mgflint directive";
    }
    return;
  }
  // After `--` comes the reason, free text (found by review: rules were offered there).
  for (std::size_t i = 3; i < c.index && i < w.size(); ++i)
    if (w[i].text(text) == "--") return;
  for (const RuleInfo& r : rule_catalog()) {
    Json& item = out.add(std::string(r.name), kValue, std::string(r.name));
    item["detail"] = fmt::format("{} · {}", r.code, r.summary);
    item["filterText"] = fmt::format("{} {}", r.name, r.code);
  }
}

Json complete(Session& session, const Json& params) {
  const TextDocumentPositionParams p = parse_text_document_position(params);
  const auto doc_it = session.documents.find(p.uri);
  if (doc_it == session.documents.end()) throw InvalidParamsError("document is not open: " + p.uri);
  const Document& doc = doc_it->second;
  const std::uint32_t offset = doc.offset_of(p.position, session.encoding);
  const std::optional<CursorLine> c = cursor_line(doc.text(), doc.lines(), offset);
  if (!c) return nullptr;
  const std::string_view text = doc.text();
  std::uint32_t begin = c->word_begin;
  std::string_view prefix = c->prefix(text);
  if (c->is_comment(text)) {
    // A list of rules: complete the part after the last comma.
    if (const std::size_t comma = prefix.rfind(','); comma != std::string_view::npos) {
      begin += static_cast<std::uint32_t>(comma + 1);
      prefix.remove_prefix(comma + 1);
    }
    Items out(session, doc, begin, offset);
    suppression(out, text, *c);
    return out.result();
  }
  Items out(session, doc, begin, offset);
  const Expectation e = expectation_at(text, *c);
  switch (e.what) {
    case Expect::Nothing:
      break;
    case Expect::Keyword:
      keywords(out, session, *c);
      break;
    case Expect::Name:
      names(out, document_model(session, p.uri), *c, e.name_kind, prefix);
      break;
    case Expect::Equals: {
      Json& item = out.add("=", kOperator, "=");
      item["detail"] = "make a new version of the name";
      break;
    }
    case Expect::Path:
      paths(out, doc, prefix, e.entity == syntax::Entity::Ies);
      break;
    case Expect::TransformOption:
      transform_options(out, session, e.multiplier_allowed);
      break;
  }
  return out.result();
}

}  // namespace

void register_completion(MethodTable& table, Session& session) {
  table.add_request(
      "textDocument/completion",
      [&session](Json& params, const RequestContext&) -> Json { return complete(session, params); },
      [](Json& caps) {
        caps["completionProvider"] = {{"resolveProvider", false},
                                      {"triggerCharacters", Json::array({"/", ","})}};
      });
}

}  // namespace mgf::lsp
