// textDocument/codeAction: the linter's fixes as quick fixes, suppression comments, and one
// "fix all" source action.
//  * A finding with an automatic fix (rule_info(rule).fixable) under the requested range offers
//    that fix, preferred, with the finding attached: the same edits `mgflint --fix` applies.
//  * "Did you mean": an unknown keyword offers the entity it is closest to, and an undefined
//    colour, material or vertex the names visible at its line that are a few edits away.
//  * Every finding under the range offers `# mgflint: disable-next-line <rule>` above its
//    logical line (extending such a comment already there), and `# mgflint: disable-file
//    <rule>` at the top of the file.
//  * source.fixAll.mgf applies every fix of the document that does not overlap another (the
//    rule `mgflint --fix` uses), so an editor can run it on save.
// Answered from the findings the document's current snapshot published (positions of its text);
// nothing is analysed again beyond bringing the snapshot up to date.
#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <tuple>

#include "grammar/edit_distance.hpp"
#include "grammar/rules.hpp"
#include "grammar/syntax/line_check.hpp"
#include "server/features/diagnostics.hpp"
#include "server/features/features.hpp"
#include "server/features/model_query.hpp"
#include "server/features/signatures.hpp"

namespace mgf::lsp {
namespace {

std::string fix_title(const Diagnostic& d) {
  switch (d.rule) {
    case RuleId::CommentNeedsSpace:
      return "Insert a blank after `#`";
    case RuleId::CrLineEnd:
      return "Use LF line ends";
    case RuleId::CrlfContinuation:
      return "Remove the CR after the continuation backslash";
    case RuleId::TrailingWhitespace:
      return "Remove the trailing blanks";
    case RuleId::LineEndStyle:
      return "Use the configured line ends";
    default: {
      const RuleInfo& r = rule_info(d.rule);
      return fmt::format("Apply the fix for {} ({})", r.code, r.name);
    }
  }
}

// Whether an action of `kind` was asked for (`only` absent: everything).
bool wanted(const Json* only, std::string_view kind) {
  if (!only || !only->is_array()) return true;
  for (const Json& k : *only)
    if (k.is_string()) {
      const std::string& want = k.get_ref<const std::string&>();
      if (kind == want ||
          (kind.starts_with(want) && kind.size() > want.size() && kind[want.size()] == '.'))
        return true;
    }
  return false;
}

class Actions {
 public:
  Actions(const Session& session, const Document& doc) : session_(session), doc_(doc) {}

  Json edit_json(const std::vector<TextEdit>& edits) const {
    Json list = Json::array();
    for (const TextEdit& e : edits)
      list.push_back(
          {{"range", to_json(doc_.client_range(e.range, session_.encoding))}, {"newText", e.text}});
    return {{"changes", {{doc_.uri(), std::move(list)}}}};
  }
  Json diagnostic_json(const Diagnostic& d) const {
    const auto convert = [&](const std::string&, const Range& r) {
      return doc_.client_range(r, session_.encoding);
    };
    return to_json(to_lsp_diagnostics({d}, doc_.uri(), convert, session_.client, "").front());
  }
  void add(std::string title, std::string_view kind, const std::vector<TextEdit>& edits,
           const Diagnostic* d, bool preferred = false) {
    Json a = {{"title", std::move(title)}, {"kind", kind}, {"edit", edit_json(edits)}};
    if (d) a["diagnostics"] = Json::array({diagnostic_json(*d)});
    if (preferred) a["isPreferred"] = true;
    out_.push_back(std::move(a));
  }
  Json result() { return std::move(out_); }

 private:
  const Session& session_;
  const Document& doc_;
  Json out_ = Json::array();
};

Position position_at(const Document& doc, std::uint32_t offset) {
  const std::uint32_t line = doc.lines().line_of(offset);
  return {line, offset - doc.lines().line_start(line), offset};
}

// `# mgflint: disable-next-line <rule>` above the logical line of `d`, with its indentation; a
// directive already on the line above gets the rule added to its list instead.
std::vector<TextEdit> suppress_next_line(const Document& doc, const Diagnostic& d,
                                         std::string_view rule) {
  const std::string_view text = doc.text();
  const LineTable& lines = doc.lines();
  const std::optional<CursorLine> c = cursor_line(text, lines, d.range.start.offset);
  const std::uint32_t begin = c ? c->begin : d.range.start.offset;
  const std::uint32_t line = lines.line_of(begin);
  const std::uint32_t start = lines.line_start(line);
  if (line > 0) {
    const std::string_view above = lines.line_text(text, line - 1);
    const std::size_t at = above.find("# mgflint: disable-next-line ");
    if (at != std::string_view::npos &&
        above.substr(0, at).find_first_not_of(" \t") == std::string_view::npos) {
      const std::size_t end = above.find_last_not_of(" \t");
      const std::uint32_t after = lines.line_start(line - 1) + static_cast<std::uint32_t>(end + 1);
      return {{{position_at(doc, after), position_at(doc, after)}, fmt::format(",{}", rule)}};
    }
  }
  const std::string_view line_text = lines.line_text(text, line);
  const std::string indent(line_text.substr(0, line_text.find_first_not_of(" \t")));
  const std::string_view ending =
      text.size() > start + line_text.size() && text[start + line_text.size()] == '\r' ? "\r\n"
                                                                                       : "\n";
  return {{{position_at(doc, start), position_at(doc, start)},
           fmt::format("{}# mgflint: disable-next-line {}{}", indent, rule, ending)}};
}

// `# mgflint: disable-file <rule>` as the first line, or the rule added to such a first line.
std::vector<TextEdit> suppress_file(const Document& doc, std::string_view rule) {
  const std::string_view text = doc.text();
  const std::string_view first = doc.lines().line_text(text, 0);
  if (first.starts_with("# mgflint: disable-file ")) {
    const auto after = static_cast<std::uint32_t>(first.find_last_not_of(" \t") + 1);
    return {{{position_at(doc, after), position_at(doc, after)}, fmt::format(",{}", rule)}};
  }
  const std::size_t nl = text.find('\n');
  const std::string_view ending =
      nl != std::string_view::npos && nl > 0 && text[nl - 1] == '\r' ? "\r\n" : "\n";
  return {{{position_at(doc, 0), position_at(doc, 0)},
           fmt::format("# mgflint: disable-file {}{}", rule, ending)}};
}

// The names an undefined one may have been meant as: visible at its line, within a third of its
// length in edits (at least one), closest first, then defined nearest before it; at most three.
std::vector<std::string> nearest_names(const DocumentModel& dm, model::NameKind kind,
                                       std::string_view word, std::uint32_t line_begin) {
  std::optional<model::Model> replayed;
  const std::vector<model::VisibleName> visible = visible_names_at(dm, kind, line_begin, replayed);
  const model::Model& m = replayed ? *replayed : dm.model();
  const std::size_t limit = std::max<std::size_t>(1, word.size() / 3);
  const std::uint32_t at = dm.snapshot->to_model_offset(line_begin);
  std::vector<std::tuple<std::size_t, std::uint32_t, std::string_view>> found;
  for (const model::VisibleName& n : visible) {
    const std::size_t longer = std::max(n.name.size(), word.size());
    if (longer - std::min(n.name.size(), word.size()) > limit) continue;
    const std::size_t d = edit_distance(word, n.name);
    if (d == 0 || d > limit) continue;
    const model::Site& def = m.versions[n.version].defined;
    const std::uint32_t away =
        def.valid() && def.file == m.main_file && def.offset < at ? at - def.offset : UINT32_MAX;
    found.emplace_back(d, away, n.name);
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < found.size() && i < 3; ++i) out.emplace_back(std::get<2>(found[i]));
  return out;
}

// "Did you mean" fixes: the entity an unknown keyword is closest to, the visible names closest
// to an undefined one.
void suggestions(Actions& out, const DocumentModel& dm, const Diagnostic& d) {
  const std::string_view text = dm.document->text();
  if (d.range.end.offset > text.size() || d.range.start.offset > d.range.end.offset) return;
  const std::string_view word =
      text.substr(d.range.start.offset, d.range.end.offset - d.range.start.offset);
  std::vector<std::string> options;
  switch (d.rule) {
    case RuleId::UnknownEntity:
      if (const auto e = syntax::suggest_entity(word))
        options.emplace_back(syntax::entity_spec(*e).keyword);
      break;
    case RuleId::UndefinedVertex:
    case RuleId::UndefinedColor:
    case RuleId::UndefinedMaterial: {
      if (!dm.has_model()) return;
      const model::NameKind kind = d.rule == RuleId::UndefinedVertex  ? model::NameKind::Vertex
                                   : d.rule == RuleId::UndefinedColor ? model::NameKind::Color
                                                                      : model::NameKind::Material;
      const std::optional<CursorLine> c =
          cursor_line(text, dm.document->lines(), d.range.start.offset);
      options = nearest_names(dm, kind, word, c ? c->begin : d.range.start.offset);
      break;
    }
    default:
      return;
  }
  for (const std::string& o : options)
    out.add(fmt::format("Change to `{}`", o), "quickfix", {{d.range, o}}, &d, options.size() == 1);
}

// Every fix of `findings` that overlaps no fix taken before it, in source order.
std::vector<TextEdit> all_fixes(const std::vector<Diagnostic>& findings) {
  std::vector<TextEdit> taken;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> spans;
  for (const Diagnostic& d : findings) {
    if (d.fix.empty()) continue;
    const bool clash = std::any_of(d.fix.begin(), d.fix.end(), [&](const TextEdit& e) {
      return std::any_of(spans.begin(), spans.end(), [&](const auto& s) {
        const std::uint32_t b = e.range.start.offset, en = e.range.end.offset;
        return (b < s.second && s.first < en) || b == s.first;
      });
    });
    if (clash) continue;
    for (const TextEdit& e : d.fix) {
      spans.emplace_back(e.range.start.offset, e.range.end.offset);
      taken.push_back(e);
    }
  }
  std::sort(taken.begin(), taken.end(), [](const TextEdit& a, const TextEdit& b) {
    return a.range.start.offset < b.range.start.offset;
  });
  return taken;
}

Json code_actions(Session& session, const Json& params) {
  const std::string uri = parse_text_document_uri(params);
  const DocumentModel dm = document_model(session, uri);
  const Document& doc = *dm.document;
  const ClientRange asked = parse_range(require_member(params, "range"));
  const std::uint32_t from = doc.offset_of(asked.start, session.encoding);
  const std::uint32_t to = doc.offset_of(asked.end, session.encoding);
  const Json* context = member(params, "context");
  const Json* only = context ? member(*context, "only") : nullptr;
  Actions out(session, doc);
  if (!dm.snapshot || dm.snapshot->findings.empty()) return out.result();
  const std::vector<Diagnostic>& findings = dm.snapshot->findings.front().diagnostics;
  // Findings whose range meets the requested one (a cursor on a finding's word counts).
  std::vector<const Diagnostic*> under;
  for (const Diagnostic& d : findings)
    if (d.range.start.offset <= to && from <= d.range.end.offset) under.push_back(&d);
  if (wanted(only, "quickfix")) {
    for (const Diagnostic* d : under) {
      if (!d->fix.empty()) out.add(fix_title(*d), "quickfix", d->fix, d, true);
      suggestions(out, dm, *d);
    }
    std::set<RuleId> offered;
    for (const Diagnostic* d : under) {
      if (!offered.insert(d->rule).second) continue;
      const RuleInfo& r = rule_info(d->rule);
      out.add(fmt::format("Disable {} ({}) for this line", r.name, r.code), "quickfix",
              suppress_next_line(doc, *d, r.name), d);
      out.add(fmt::format("Disable {} ({}) for this file", r.name, r.code), "quickfix",
              suppress_file(doc, r.name), d);
    }
  }
  if (wanted(only, "source.fixAll.mgf"))
    if (const std::vector<TextEdit> fixes = all_fixes(findings); !fixes.empty())
      out.add("Fix all automatically fixable problems", "source.fixAll.mgf", fixes, nullptr);
  return out.result();
}

}  // namespace

void register_code_action(MethodTable& table, Session& session) {
  table.add_request(
      "textDocument/codeAction",
      [&session](Json& params, const RequestContext&) -> Json {
        return code_actions(session, params);
      },
      [](Json& caps) {
        caps["codeActionProvider"] = {
            {"codeActionKinds", Json::array({"quickfix", "source.fixAll.mgf"})},
            {"resolveProvider", false}};
      });
}

}  // namespace mgf::lsp
