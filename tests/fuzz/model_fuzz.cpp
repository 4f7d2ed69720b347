// libFuzzer target for the context model. The input is split at lines `%%file NAME` into files
// of an in-memory FileSource (the first part is main.mgf), so includes, cycles, preloads and
// `ies` are all reachable. The model must never crash, hang or grow without bound, every
// diagnostic must lie inside its file, replaying include summaries must give exactly the
// findings that reading every include again gives, and the main file's unrecorded geometry uses
// must be found from the text as the fold records them; the faces checked on a second thread
// must give what checking them inline gives; and a cap on undefined and unused names must list
// the first ones and count the rest.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/model/model.hpp"
#include "grammar/model/queries.hpp"

namespace {

void require(bool ok) {
  if (!ok) std::abort();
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
  with_replay.max_name_findings = 0;
  model::Options without = with_replay;
  without.memoize_includes = false;
  const model::Model a = model::analyze("main.mgf", main_text, files, with_replay);
  const model::Model b = model::analyze("main.mgf", main_text, files, without);
  require(findings(a) == findings(b));
  require(a.stats.surface_instances == b.stats.surface_instances);
  // The faces' numeric checks on their own thread find exactly what the fold finds inline, caps
  // and summaries included (a small cap, so that inputs reach it).
  for (std::uint32_t cap : {1000u, 2u}) {
    model::Options inline_run = with_replay, threaded = with_replay;
    inline_run.max_geometry_findings = threaded.max_geometry_findings = cap;
    inline_run.face_thread_bytes = 0;
    threaded.face_thread_bytes = 1;
    require(findings(model::analyze("main.mgf", main_text, files, threaded)) ==
            findings(model::analyze("main.mgf", main_text, files, inline_run)));
  }
  // Undefined and unused names past a cap of one: of each file and rule, the first as listed
  // without a cap, then one summary at the next that counts the rest; every other finding as it
  // was (include errors count what the summaries stand for).
  model::Options one_name = with_replay;
  one_name.max_name_findings = 1;
  const model::Model u = model::analyze("main.mgf", main_text, files, one_name);
  require(u.files.size() == a.files.size());
  const auto capped_rule = [](RuleId r) {
    return r == RuleId::UndefinedVertex || r == RuleId::UndefinedColor ||
           r == RuleId::UndefinedMaterial || r == RuleId::UnusedDefinition;
  };
  for (model::FileId f = 0; f < a.files.size(); ++f) {
    std::vector<std::string> others_all, others_capped;
    for (const Diagnostic& d : a.diagnostics[f])
      if (!capped_rule(d.rule)) others_all.push_back(d.message);
    for (const Diagnostic& d : u.diagnostics[f])
      if (!capped_rule(d.rule)) others_capped.push_back(d.message);
    require(others_all == others_capped);
    for (RuleId rule : {RuleId::UndefinedVertex, RuleId::UndefinedColor, RuleId::UndefinedMaterial,
                        RuleId::UnusedDefinition}) {
      std::vector<const Diagnostic*> all, capped;
      for (const Diagnostic& d : a.diagnostics[f])
        if (d.rule == rule) all.push_back(&d);
      for (const Diagnostic& d : u.diagnostics[f])
        if (d.rule == rule) capped.push_back(&d);
      require(capped.size() == std::min<std::size_t>(all.size(), 2));
      for (std::size_t i = 0; i < capped.size(); ++i)
        require(capped[i]->range.start.offset == all[i]->range.start.offset);
      if (!capped.empty()) require(capped[0]->message == all[0]->message);
      if (capped.size() == 2)
        require(capped[1]->message.starts_with(
            model::cap_summary_message(rule, all.size() - 1, 1)));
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
