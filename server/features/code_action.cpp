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
#include <map>
#include <set>
#include <tuple>

#include "grammar/edit_distance.hpp"
#include "grammar/rules.hpp"
#include "grammar/syntax/line_check.hpp"
#include "lint/fix.hpp"
#include "server/features/diagnostics.hpp"
#include "server/features/features.hpp"
#include "server/features/model_query.hpp"
#include "server/features/signatures.hpp"

namespace mgf::lsp {
namespace {

std::string fix_title(const Diagnostic& d) {
  switch (d.rule) {
    // Past its cap, a fixable rule's one finding fixes every finding it counts.
    case RuleId::CommentNeedsSpace:
      return d.fix.size() > 1
                 ? fmt::format("Insert a blank after `#` on these {} lines", d.fix.size())
                 : "Insert a blank after `#`";
    case RuleId::CrLineEnd:
      return "Use LF line ends";
    case RuleId::CrlfContinuation:
      return d.unlisted > 0
                 ? fmt::format("Remove the CR after the continuation backslashes of these {} lines",
                               d.unlisted + 1)
                 : "Remove the CR after the continuation backslash";
    case RuleId::TrailingWhitespace:  // past the cap, one finding fixes every line it counts
      return d.fix.size() > 1
                 ? fmt::format("Remove the trailing blanks of these {} lines", d.fix.size())
                 : "Remove the trailing blanks";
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
  // The snapshot the findings come from, which names the files of their related locations.
  void from(std::shared_ptr<const analysis::Snapshot> snapshot) { snapshot_ = std::move(snapshot); }

  // A fix of more edits than this (a summary past a rule's cap stands for every line it
  // counts: a million `#x` comments) is sent as one edit of the stretch they span, which is at
  // most the document's size, rather than as a list many times that size.
  static constexpr std::size_t kMaxEditsListed = 2000;

  Json edit_json(const std::vector<TextEdit>& given) const {
    std::vector<TextEdit> merged;
    if (given.size() > kMaxEditsListed) merged.push_back(merge(given));
    const std::vector<TextEdit>& edits = merged.empty() ? given : merged;
    Json list = Json::array();
    for (const TextEdit& edit : edits) {
      const TextEdit e = doc_.whole_line_ends(edit);
      list.push_back(
          {{"range", to_json(doc_.client_range(e.range, session_.encoding))}, {"newText", e.text}});
    }
    return {{"changes", {{doc_.uri(), std::move(list)}}}};
  }
  // The edits (disjoint, as a fix's are) as one edit from the first one's start to the last
  // one's end, applied as mgflint applies a fix.
  TextEdit merge(const std::vector<TextEdit>& edits) const {
    const std::string_view text = doc_.text();
    std::uint32_t from = UINT32_MAX, to = 0;
    for (const TextEdit& e : edits) {
      from = std::min(from, e.range.start.offset);
      to = std::max(to, e.range.end.offset);
    }
    Diagnostic fix;
    fix.fix = edits;
    std::string fixed;
    lint::apply_fixes(text, {&fix, 1}, fixed);
    return {{doc_.engine_position_of_offset(from), doc_.engine_position_of_offset(to)},
            fixed.substr(from, fixed.size() - (text.size() - to) - from)};
  }
  Json diagnostic_json(const Diagnostic& d) const {
    const auto convert = [&](const std::string&, const Range& r) {
      return doc_.client_range(r, session_.encoding);
    };
    const auto uri_of = [&](const std::string& path) {
      return snapshot_ ? uri_of_path(*snapshot_, path) : analysis::normalized_path_to_uri(path);
    };
    return to_json(
        to_lsp_diagnostics({d}, doc_.uri(), convert, uri_of, session_.client, "").front());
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
  std::shared_ptr<const analysis::Snapshot> snapshot_;
  Json out_ = Json::array();
};

Position position_at(const Document& doc, std::uint32_t offset) {
  const std::uint32_t line = doc.lines().line_of(offset);
  return {line, offset - doc.lines().line_start(line), offset};
}

// The line end a line inserted before `line` gets: the one that line has (the first line's when
// it has none), so that a file keeps one style.
std::string_view line_end_for(std::string_view text, const LineTable& lines, std::uint32_t line) {
  const std::uint32_t end = lines.content_end(text, line);
  if (end < text.size() && text[end] == '\r')
    return end + 1 < text.size() && text[end + 1] == '\n' ? "\r\n" : "\r";
  if (end < text.size()) return "\n";
  return line > 0 ? line_end_for(text, lines, 0) : "\n";
}

// Where `,rule` extends the rule list of a `# mgflint: <verb> <rules> [-- reason]` comment on
// physical line `line`: after its last rule word; nullopt when the line is no such comment.
std::optional<std::uint32_t> rule_list_end(std::string_view text, const LineTable& lines,
                                           std::uint32_t line, std::string_view verb) {
  const std::string_view t = lines.line_text(text, line);
  std::vector<std::pair<std::size_t, std::size_t>> words;  // [begin, end) in t
  for (std::size_t i = 0; i < t.size();) {
    if (t[i] == ' ' || t[i] == '\t') {
      ++i;
      continue;
    }
    const std::size_t b = i;
    while (i < t.size() && t[i] != ' ' && t[i] != '\t') ++i;
    words.emplace_back(b, i);
  }
  const auto word = [&](std::size_t k) {
    return t.substr(words[k].first, words[k].second - words[k].first);
  };
  if (words.size() < 4 || word(0) != "#" || word(1) != "mgflint:" || word(2) != verb ||
      word(3) == "--")
    return std::nullopt;
  std::size_t last = 3;
  while (last + 1 < words.size() && word(last + 1) != "--") ++last;
  return lines.line_start(line) + static_cast<std::uint32_t>(words[last].second);
}

// Whether "for this line" can be offered for `d`: disable-next-line applies to the next logical
// line that is neither blank nor a directive, so a finding on such a line cannot be reached.
// Nor can the findings about the file's line ends (one each, at the first line end concerned):
// the comment would end in such a line end itself, or bring in another kind.
bool next_line_reaches(const Document& doc, const Diagnostic& d) {
  if (d.rule == RuleId::CrLineEnd || d.rule == RuleId::LineEndStyle) return false;
  const std::optional<CursorLine> c = cursor_line(doc.text(), doc.lines(), d.range.start.offset);
  if (!c || c->words.empty()) return false;
  return !(c->words.size() >= 2 && c->words[0].text(doc.text()) == "#" &&
           c->words[1].text(doc.text()).starts_with("mgflint"));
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
  // The line above is a directive only where it starts its own logical line: after a `\` it
  // is more words of the line before (found by review).
  const auto starts_logical_line = [&](std::uint32_t l) {
    const std::optional<CursorLine> above = cursor_line(text, lines, lines.line_start(l));
    return above && above->begin == lines.line_start(l);
  };
  if (line > 0 && starts_logical_line(line - 1))
    if (const auto after = rule_list_end(text, lines, line - 1, "disable-next-line"))
      return {{{position_at(doc, *after), position_at(doc, *after)}, fmt::format(",{}", rule)}};
  const std::string_view line_text = lines.line_text(text, line);
  const std::string indent(line_text.substr(0, line_text.find_first_not_of(" \t")));
  return {{{position_at(doc, start), position_at(doc, start)},
           fmt::format("{}# mgflint: disable-next-line {}{}", indent, rule,
                       line_end_for(text, lines, line))}};
}

// `# mgflint: disable-file <rule>` as the first line, or the rule added to such a first line.
std::vector<TextEdit> suppress_file(const Document& doc, std::string_view rule) {
  const std::string_view text = doc.text();
  if (const auto after = rule_list_end(text, doc.lines(), 0, "disable-file"))
    return {{{position_at(doc, *after), position_at(doc, *after)}, fmt::format(",{}", rule)}};
  return {{{position_at(doc, 0), position_at(doc, 0)},
           fmt::format("# mgflint: disable-file {}{}", rule, line_end_for(text, doc.lines(), 0))}};
}

// The names an undefined one may have been meant as: visible at its line, within a third of its
// length in edits (at least one), or that it begins (a name cut short, of three bytes or more),
// closest first, then defined nearest before it; at most three.
std::vector<std::string> nearest_names(const DocumentModel& dm, model::NameKind kind,
                                       std::string_view word, std::uint32_t line_begin) {
  std::optional<model::Model> replayed;
  const std::vector<model::VisibleName> visible = visible_names_at(dm, kind, line_begin, replayed);
  const model::Model& m = replayed ? *replayed : dm.model();
  const std::size_t limit = std::max<std::size_t>(1, word.size() / 3);
  const std::uint32_t at = dm.snapshot->to_model_offset(line_begin);
  std::vector<std::tuple<std::size_t, std::uint32_t, std::string_view>> found;
  for (const model::VisibleName& n : visible) {
    const bool cut_short =
        word.size() >= 3 && n.name.size() > word.size() && n.name.starts_with(word);
    const std::size_t longer = std::max(n.name.size(), word.size());
    if (!cut_short && longer - std::min(n.name.size(), word.size()) > limit) continue;
    const std::size_t d = cut_short ? n.name.size() - word.size() : edit_distance(word, n.name);
    if (d == 0 || (!cut_short && d > limit)) continue;
    const model::Site& def = m.versions[n.version].defined;
    const std::uint32_t away =
        def.valid() && def.file == dm.file() && def.offset < at ? at - def.offset : UINT32_MAX;
    found.emplace_back(d, away, n.name);
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < found.size() && i < 3; ++i) out.emplace_back(std::get<2>(found[i]));
  return out;
}

// "Did you mean" fixes: the entity an unknown keyword is closest to, the visible names closest
// to an undefined one.
// Returns whether the finding was one that suggestions are searched for.
bool suggestions(Actions& out, const DocumentModel& dm, const Diagnostic& d) {
  const std::string_view text = dm.document->text();
  if (d.range.end.offset > text.size() || d.range.start.offset > d.range.end.offset) return false;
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
      if (!dm.has_model()) return false;
      const model::NameKind kind = d.rule == RuleId::UndefinedVertex  ? model::NameKind::Vertex
                                   : d.rule == RuleId::UndefinedColor ? model::NameKind::Color
                                                                      : model::NameKind::Material;
      const std::optional<CursorLine> c =
          cursor_line(text, dm.document->lines(), d.range.start.offset);
      options = nearest_names(dm, kind, word, c ? c->begin : d.range.start.offset);
      break;
    }
    default:
      return false;
  }
  for (const std::string& o : options)
    out.add(fmt::format("Change to `{}`", o), "quickfix", {{d.range, o}}, &d, options.size() == 1);
  return true;
}

// Every fix of `findings` that overlaps no fix taken before it (nor starts where one does), in
// source order: the rule lint::apply_fixes() follows. O(n log n) in the number of edits.
std::vector<TextEdit> all_fixes(const std::vector<Diagnostic>& findings) {
  std::vector<TextEdit> taken;
  // begin -> (end, index in `taken`) of the edits taken.
  std::map<std::uint32_t, std::pair<std::uint32_t, std::size_t>> spans;
  // An edit that another fix already makes (the same bytes replaced by the same text: a lone CR
  // made LF by both MGF501 and the line-end style) is no clash; it is made once.
  const auto made = [&](const TextEdit& e) {
    const auto it = spans.find(e.range.start.offset);
    return it != spans.end() && it->second.first == e.range.end.offset &&
           taken[it->second.second].text == e.text;
  };
  const auto clashes = [&](const TextEdit& e) {
    if (made(e)) return false;
    const std::uint32_t b = e.range.start.offset, en = e.range.end.offset;
    auto it = spans.lower_bound(b);
    if (it != spans.end() && (it->first == b || it->first < en)) return true;
    return it != spans.begin() && std::prev(it)->second.first > b;
  };
  for (const Diagnostic& d : findings) {
    if (d.fix.empty() || std::any_of(d.fix.begin(), d.fix.end(), clashes)) continue;
    for (const TextEdit& e : d.fix) {
      if (made(e)) continue;
      spans.emplace(e.range.start.offset, std::pair{e.range.end.offset, taken.size()});
      taken.push_back(e);
    }
  }
  std::sort(taken.begin(), taken.end(), [](const TextEdit& a, const TextEdit& b) {
    return a.range.start.offset < b.range.start.offset;
  });
  return taken;
}

// Without `only`, a code-action menu lists fix-all too, but not for a document with more edits
// to make than this: a lightbulb request on every cursor move would carry all of them.
constexpr std::size_t kMaxUnrequestedFixes = 1000;
// "Did you mean" suggestions are worked out for at most this many findings per request (each
// costs a pass over the visible names).
constexpr std::size_t kMaxSuggestedFindings = 8;

Json code_actions(Session& session, const Json& params) {
  const std::string uri = parse_text_document_uri(params);
  // Only "did you mean" for an undefined name reads the model: other requests (a lightbulb on
  // every cursor move) are answered from the findings, without waiting for a model that the
  // word-edit tier left behind the text.
  const auto documents = session.documents.find(uri);
  if (documents == session.documents.end())
    throw ResponseError(error_code::kInvalidParams, "document not open: " + uri);
  session.diagnostics->ensure_findings(uri);
  DocumentModel dm{&documents->second, session.diagnostics->snapshot(uri)};
  const Document& doc = *dm.document;
  const ClientRange asked = parse_range(require_member(params, "range"));
  const std::uint32_t from = doc.offset_of(asked.start, session.encoding);
  const std::uint32_t to = doc.offset_of(asked.end, session.encoding);
  const Json* context = member(params, "context");
  const Json* only = context ? member(*context, "only") : nullptr;
  Actions out(session, doc);
  if (!dm.snapshot || dm.snapshot->findings.empty()) return out.result();
  const auto meets = [&](const Diagnostic& d) {
    return d.range.start.offset <= to && from <= d.range.end.offset;
  };
  const auto needs_model = [](const Diagnostic& d) {
    return d.rule == RuleId::UndefinedVertex || d.rule == RuleId::UndefinedColor ||
           d.rule == RuleId::UndefinedMaterial;
  };
  if (dm.snapshot->model_behind && wanted(only, "quickfix") &&
      std::any_of(dm.snapshot->findings.front().diagnostics.begin(),
                  dm.snapshot->findings.front().diagnostics.end(),
                  [&](const Diagnostic& d) { return meets(d) && needs_model(d); })) {
    dm = document_model(session, uri);
    if (!dm.snapshot || dm.snapshot->findings.empty()) return out.result();
  }
  out.from(dm.snapshot);
  const std::vector<Diagnostic>& findings = dm.snapshot->findings.front().diagnostics;
  // Findings whose range meets the requested one (a cursor on a finding's word counts).
  std::vector<const Diagnostic*> under;
  for (const Diagnostic& d : findings)
    if (meets(d)) under.push_back(&d);
  if (wanted(only, "quickfix")) {
    std::size_t suggested = 0;
    for (const Diagnostic* d : under) {
      if (!d->fix.empty()) out.add(fix_title(*d), "quickfix", d->fix, d, true);
      if (suggested < kMaxSuggestedFindings && suggestions(out, dm, *d)) ++suggested;
    }
    std::set<RuleId> offered;
    for (const Diagnostic* d : under) {
      if (!offered.insert(d->rule).second) continue;
      const RuleInfo& r = rule_info(d->rule);
      if (next_line_reaches(doc, *d))
        out.add(fmt::format("Disable {} ({}) for this line", r.name, r.code), "quickfix",
                suppress_next_line(doc, *d, r.name), d);
      out.add(fmt::format("Disable {} ({}) for this file", r.name, r.code), "quickfix",
              suppress_file(doc, r.name), d);
    }
  }
  if (wanted(only, "source.fixAll.mgf")) {
    std::size_t fixes = 0;
    for (const Diagnostic& d : findings) fixes += d.fix.size();  // edits: a summary has many
    if (fixes > 0 && (only || fixes <= kMaxUnrequestedFixes))
      out.add("Fix all automatically fixable problems", "source.fixAll.mgf", all_fixes(findings),
              nullptr);
  }
  return out.result();
}

}  // namespace

void register_code_action(MethodTable& table, Session& session) {
  table.add_request(
      "textDocument/codeAction",
      [&session](Json& params, const RequestContext&) -> Json {
        // A client without codeActionLiteralSupport takes only Command objects, and the actions
        // here are edits, not commands.
        if (!session.client.code_action_literals) return Json::array();
        return code_actions(session, params);
      },
      [&session](Json& caps) {
        // CodeActionOptions (the kinds) only for clients that take code action literals.
        caps["codeActionProvider"] =
            session.client.code_action_literals
                ? Json{{"codeActionKinds", Json::array({"quickfix", "source.fixAll.mgf"})},
                       {"resolveProvider", false}}
                : Json(true);
      });
}

}  // namespace mgf::lsp
