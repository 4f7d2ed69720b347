// libFuzzer target for the context model. The input is split at lines `%%file NAME` into files
// of an in-memory FileSource (the first part is main.mgf), so includes, cycles, preloads and
// `ies` are all reachable. The model must never crash, hang or grow without bound, every
// diagnostic must lie inside its file, replaying include summaries must give exactly the
// findings that reading every include again gives, and the main file's unrecorded geometry uses
// must be found from the text as the fold records them; the faces checked on a second thread
// must give what checking them inline gives; and the per-rule cap must list findings of the
// uncapped analysis and count (some of) the rest.
#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "grammar/model/model.hpp"
#include "grammar/model/queries.hpp"

namespace {

// Aborts (a finding for the fuzzer) naming the property that failed.
void require(bool ok, unsigned line = __builtin_LINE()) {
  if (ok) return;
  std::fprintf(stderr, "model_fuzz: property at line %u failed\n", line);
  std::abort();
}

std::vector<std::string> findings(const mgf::model::Model& m) {
  std::vector<std::string> out;
  for (mgf::model::FileId f = 0; f < m.files.size(); ++f)
    for (const mgf::Diagnostic& d : m.diagnostics[f])
      out.push_back(m.files[f].path + ":" + std::to_string(d.range.start.offset) + ":" +
                    std::string(mgf::rule_info(d.rule).code) + ":" + d.message);
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mgf;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  model::MemoryFileSource files;
  std::string main_text;
  std::string name = "main.mgf", text;
  auto flush = [&] {
    if (name == "main.mgf") main_text = text;
    files.add(name, text);
    text.clear();
  };
  std::size_t pos = 0;
  while (pos <= input.size()) {
    const std::size_t nl = input.find('\n', pos);
    const std::string_view line =
        input.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos + 1);
    if (line.starts_with("%%file ") && line.size() > 8) {
      flush();
      name = std::string(line.substr(7, line.size() - 7 - (line.back() == '\n')));
    } else {
      text.append(line);
    }
    if (nl == std::string_view::npos) break;
    pos = nl + 1;
  }
  flush();

  model::Options with_replay;
  with_replay.preload = {"pre.mgf"};
  with_replay.max_findings_per_rule = 0;
  model::Options without = with_replay;
  without.memoize_includes = false;
  const model::Model a = model::analyze("main.mgf", main_text, files, with_replay);
  const model::Model b = model::analyze("main.mgf", main_text, files, without);
  require(findings(a) == findings(b));
  require(a.stats.surface_instances == b.stats.surface_instances);
  // The faces' numeric checks on their own thread find exactly what the fold finds inline, caps
  // and summaries included (a small cap, so that inputs reach it).
  // With a filter that hides findings past the cap (as suppressions do) too.
  struct OddLines final : model::FindingFilter {
    bool may_hide(std::string_view, std::string_view) override { return true; }
    bool hides(std::string_view, std::string_view, RuleId, Range r) override {
      return r.start.line % 2 == 1;
    }
  } odd_lines;
  for (const auto& [cap, filter] : {std::pair<std::uint32_t, model::FindingFilter*>{1000u, nullptr},
                                    {2u, nullptr},
                                    {2u, &odd_lines}}) {
    model::Options inline_run = with_replay, threaded = with_replay;
    inline_run.max_findings_per_rule = threaded.max_findings_per_rule = cap;
    inline_run.filter = threaded.filter = filter;
    inline_run.face_thread_bytes = 0;
    threaded.face_thread_bytes = 1;
    require(findings(model::analyze("main.mgf", main_text, files, threaded)) ==
            findings(model::analyze("main.mgf", main_text, files, inline_run)));
  }
  // Every rule past a cap of one: of each file and rule, one finding as listed without the cap,
  // then one summary at another that counts all the rest. Uses of undefined names and unused
  // names are found in reading order: for them the listed one is the first. Include errors count
  // what the summaries stand for.
  model::Options one = with_replay;
  one.max_findings_per_rule = 1;
  const model::Model u = model::analyze("main.mgf", main_text, files, one);
  require(u.files.size() == a.files.size());
  const auto names_rule = [](RuleId r) {
    return r == RuleId::UndefinedVertex || r == RuleId::UndefinedColor ||
           r == RuleId::UndefinedMaterial || r == RuleId::UnusedDefinition;
  };
  for (model::FileId f = 0; f < a.files.size(); ++f) {
    std::vector<RuleId> rules;
    for (const Diagnostic& d : a.diagnostics[f]) rules.push_back(d.rule);
    for (const Diagnostic& d : u.diagnostics[f])
      require(std::count(rules.begin(), rules.end(), d.rule));
    std::sort(rules.begin(), rules.end());
    rules.erase(std::unique(rules.begin(), rules.end()), rules.end());
    for (RuleId rule : rules) {
      std::vector<const Diagnostic*> all, capped;
      for (const Diagnostic& d : a.diagnostics[f])
        if (d.rule == rule) all.push_back(&d);
      for (const Diagnostic& d : u.diagnostics[f])
        if (d.rule == rule) capped.push_back(&d);
      if (all.size() <= 1) {
        require(capped.size() == all.size() && capped[0]->message == all[0]->message &&
                capped[0]->range == all[0]->range);
        continue;
      }
      require(capped.size() == 2);
      const std::string summary_start = fmt::format(" more {} finding", rule_info(rule).code);
      std::size_t summaries = 0;
      for (const Diagnostic* c : capped) {
        const std::string_view m = c->message;
        const std::size_t digits = m.find_first_not_of("0123456789,");
        if (digits != 0 && m.substr(digits).starts_with(summary_start)) {
          ++summaries;
          require(c->unlisted + 2 == all.size());
          require(m.starts_with(model::cap_summary_message(rule, c->unlisted + 1, 1)));
          require(std::any_of(all.begin(), all.end(),
                              [&](const Diagnostic* x) { return x->range == c->range; }));
        } else {
          require(std::any_of(all.begin(), all.end(), [&](const Diagnostic* x) {
            return x->range == c->range && x->message == c->message;
          }));
          if (names_rule(rule)) require(c == capped[0] && c->range == all[0]->range);
        }
      }
      require(summaries == capped.size() - 1);
    }
  }
  for (model::FileId f = 0; f < a.files.size(); ++f)
    for (const Diagnostic& d : a.diagnostics[f]) {
      require(d.range.start.offset <= d.range.end.offset);
      require(d.range.end.offset <= a.files[f].text.size() + 1);
      require(!d.message.empty());
    }
  // Queries at a few positions, including a stopped analysis.
  for (std::size_t i = 0; i < a.references.size() && i <= 16; ++i) {
    (void)model::definition_of(a, a.references[i]);
    (void)model::declaration_of(a, a.references[i]);
  }
  // The main file's geometry uses, found from the text, are what the fold records when asked.
  model::Options recorded = with_replay;
  recorded.record_main_geometry = true;
  const model::Model r = model::analyze("main.mgf", main_text, files, recorded);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < r.references.size() && checked < 32; ++i) {
    const model::Reference& x = r.references[i];
    if (x.file != r.main_file || x.role != model::Role::Geometry) continue;
    ++checked;
    const std::optional<model::Reference> y = model::main_vertex_use_at(a, x.offset);
    require(y && y->offset == x.offset && y->length == x.length && y->line == x.line &&
            y->column == x.column && y->version == x.version);
    require(model::main_vertex_uses(a, main_text.substr(x.offset, x.length)).size() >= 1);
  }
  const model::Model stopped =
      model::analyze_until("main.mgf", main_text, files, with_replay, "main.mgf",
                           static_cast<std::uint32_t>(main_text.size() / 2));
  (void)model::visible_names(stopped, model::NameKind::Vertex);
  return 0;
}
