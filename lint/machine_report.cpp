#include "lint/machine_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "grammar/utf8.hpp"
#include "lint/json_splice.hpp"

namespace mgf::lint {
namespace {

using nlohmann::ordered_json;

ordered_json position(const Position& p) {
  return {{"line", p.line + 1}, {"column", p.column + 1}, {"offset", p.offset}};
}

void put_range(ordered_json& j, const Range& r) {
  j["start"] = position(r.start);
  j["end"] = position(r.end);
}

// SARIF's default column unit is the UTF-16 code unit, counted as the language server counts
// it (utf8::utf16_units_before). Converts a byte column on the line that starts at
// `line_start`; without the text, the byte column is the best remaining answer.
std::uint32_t utf16_column(std::string_view text, std::uint32_t line_start, std::uint32_t bytes) {
  if (text.empty() || line_start > text.size()) return bytes + 1;
  return static_cast<std::uint32_t>(utf8::utf16_units_before(text.substr(line_start), bytes)) + 1;
}

std::string_view sarif_level(Severity s) {
  switch (s) {
    case Severity::Error:
      return "error";
    case Severity::Warning:
      return "warning";
    default:
      return "note";
  }
}

// A region in UTF-16 columns, given the text of the file it is in (or "" to keep byte columns).
ordered_json sarif_region(const Range& r, std::string_view text) {
  // Where the start and end lines begin: walk back from the offsets.
  auto line_start = [&](std::uint32_t offset, std::uint32_t column) { return offset - column; };
  ordered_json region = {
      {"startLine", r.start.line + 1},
      {"startColumn",
       utf16_column(text, line_start(r.start.offset, r.start.column), r.start.column)},
      {"endLine", r.end.line + 1},
      {"endColumn", utf16_column(text, line_start(r.end.offset, r.end.column), r.end.column)}};
  return region;
}

std::string percent_encode(std::string_view path) {
  std::string r;
  for (unsigned char c : path) {
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '.' || c == '_' || c == '~' || c == '/';
    if (plain)
      r += static_cast<char>(c);
    else
      r += fmt::format("%{:02X}", c);
  }
  return r;
}

std::string rule_help_markdown(const RuleInfo& r) {
  std::string md = fmt::format(
      "**{} {}**: {}.\n\n{}\n\nTriggers it:\n\n```\n{}\n```\n\nCorrected:\n\n```\n{}\n```\n",
      r.code, r.name, r.summary, r.explanation, r.bad, r.good);
  if (!r.reference.empty()) md += fmt::format("\nRadiance's parser: {}.\n", r.reference);
  return md;
}

ordered_json sarif_location(const std::string& path, const Range& r, std::string_view text,
                            const std::string& cwd) {
  bool relative = false;
  ordered_json artifact = {{"uri", artifact_uri(path, cwd, relative)}};
  if (relative) artifact["uriBaseId"] = "%SRCROOT%";
  return {{"physicalLocation",
           {{"artifactLocation", std::move(artifact)}, {"region", sarif_region(r, text)}}}};
}

}  // namespace

std::string artifact_uri(const std::string& path, const std::string& working_directory,
                         bool& relative) {
  namespace fs = std::filesystem;
  fs::path p(path);
  std::string normal = p.lexically_normal().generic_string();
  if (p.is_relative() && normal != ".." && !normal.starts_with("../")) {
    relative = true;
    return percent_encode(normal);
  }
  relative = false;
  const fs::path absolute = p.is_absolute() ? p : fs::path(working_directory) / p;
  return "file://" + percent_encode(absolute.lexically_normal().generic_string());
}

std::vector<RuleCount> rule_statistics(const std::vector<ReportedFile>& files) {
  std::map<RuleId, RuleCount> by_rule;
  for (const ReportedFile& f : files)
    for (const Diagnostic& d : f.diagnostics) {
      RuleCount& c = by_rule[d.rule];
      c.rule = d.rule;
      c.count += 1 + d.unlisted;  // a summary counts what it stands for
      // A summary's fix fixes every finding it counts (MGF114, MGF502, MGF603 past their caps).
      if (!d.fix.empty()) c.fixable += 1 + d.unlisted;
    }
  std::vector<RuleCount> counts;
  for (const auto& [id, c] : by_rule) counts.push_back(c);
  std::stable_sort(counts.begin(), counts.end(),
                   [](const RuleCount& a, const RuleCount& b) { return a.count > b.count; });
  return counts;
}

std::string statistics_table(const std::vector<RuleCount>& counts) {
  std::string out;
  std::size_t name_width = 0;  // the widest name of the catalog: every table lines up the same
  for (const RuleInfo& r : rule_catalog()) name_width = std::max(name_width, r.name.size());
  for (const RuleCount& c : counts) {
    const RuleInfo& r = rule_info(c.rule);
    std::string line =
        fmt::format("{:>7}  {}  {:<{}}  {:<7}{}", c.count, r.code, r.name, name_width,
                    severity_name(r.default_severity),
                    c.fixable ? fmt::format("  {} fixable", c.fixable) : std::string());
    while (line.back() == ' ') line.pop_back();
    out += line;
    out += '\n';
  }
  return out;
}

std::string render_json(const MachineReportInput& in) {
  LongArrays long_arrays;
  ordered_json diagnostics = ordered_json::array();
  std::size_t counts[4] = {0, 0, 0, 0};
  for (const ReportedFile& f : *in.files)
    for (const Diagnostic& d : f.diagnostics) {
      const RuleInfo& r = rule_info(d.rule);
      counts[static_cast<int>(d.severity)] += 1 + d.unlisted;
      ordered_json related = ordered_json::array();
      for (const RelatedLocation& l : d.related) {
        ordered_json j = {{"file", l.file.empty() ? f.path : l.file}};
        put_range(j, l.range);
        j["message"] = l.message;
        related.push_back(std::move(j));
      }
      ordered_json fix = nullptr;
      if (!d.fix.empty()) {
        const auto edit = [&d](std::size_t i) {
          ordered_json j = ordered_json::object();
          put_range(j, d.fix[i].range);
          j["text"] = d.fix[i].text;
          return j;
        };
        fix = {{"applicability", "safe"}, {"edits", long_arrays.array(d.fix.size(), edit)}};
      }
      ordered_json j = {{"file", f.path},
                        {"code", r.code},
                        {"name", r.name},
                        {"family", family_name(r.family)},
                        {"severity", severity_name(d.severity)},
                        {"message", d.message}};
      put_range(j, d.range);
      j["related"] = std::move(related);
      j["fix"] = std::move(fix);
      diagnostics.push_back(std::move(j));
    }
  ordered_json out = {{"version", kJsonReportVersion},
                      {"tool", {{"name", "mgflint"}, {"version", MGF_VERSION}}},
                      {"files_checked", *in.checked},
                      {"diagnostics", std::move(diagnostics)},
                      {"errors", *in.errors},
                      {"summary",
                       {{"errors", counts[0]},
                        {"warnings", counts[1]},
                        {"infos", counts[2]},
                        {"hints", counts[3]},
                        {"files_with_findings", distinct_paths(*in.files)}}}};
  if (in.unfiltered) {
    std::size_t all[4] = {0, 0, 0, 0};
    for (const ReportedFile& f : *in.unfiltered)
      for (const Diagnostic& d : f.diagnostics) all[static_cast<int>(d.severity)] += 1 + d.unlisted;
    out["summary"]["left_out_by_quiet"] = {{"warnings", all[1] - counts[1]},
                                           {"infos", all[2] - counts[2]},
                                           {"hints", all[3] - counts[3]}};
  }
  if (in.statistics) {
    ordered_json stats = ordered_json::array();
    for (const RuleCount& c : rule_statistics(*in.files))
      stats.push_back({{"code", rule_info(c.rule).code},
                       {"name", rule_info(c.rule).name},
                       {"count", c.count},
                       {"fixable", c.fixable}});
    out["statistics"] = std::move(stats);
  }
  return long_arrays.dump(out);
}

std::string render_sarif(const MachineReportInput& in) {
  LongArrays long_arrays;
  ordered_json rules = ordered_json::array();
  for (const RuleInfo& r : rule_catalog())
    rules.push_back({{"id", r.code},
                     {"name", r.name},
                     {"shortDescription", {{"text", fmt::format("{}.", r.summary)}}},
                     {"fullDescription", {{"text", r.explanation}}},
                     {"help",
                      {{"text", fmt::format("{}\n\nTriggers it:\n{}\n\nCorrected:\n{}",
                                            r.explanation, r.bad, r.good)},
                       {"markdown", rule_help_markdown(r)}}},
                     {"defaultConfiguration", {{"level", sarif_level(r.default_severity)}}},
                     {"properties", {{"tags", {family_name(r.family)}}}}});

  std::map<std::string, std::string_view> texts;
  for (const ReportedFile& f : *in.files) texts.emplace(f.path, f.text);
  auto text_of = [&](const std::string& path) -> std::string_view {
    const auto it = texts.find(path);
    return it == texts.end() ? std::string_view() : it->second;
  };

  ordered_json results = ordered_json::array();
  for (const ReportedFile& f : *in.files)
    for (const Diagnostic& d : f.diagnostics) {
      const RuleInfo& r = rule_info(d.rule);
      ordered_json result = {
          {"ruleId", r.code},
          {"ruleIndex", static_cast<std::size_t>(d.rule)},
          {"level", sarif_level(d.severity)},
          {"message", {{"text", d.message}}},
          {"locations",
           ordered_json::array({sarif_location(f.path, d.range, f.text, in.working_directory)})}};
      if (!d.related.empty()) {
        ordered_json related = ordered_json::array();
        int id = 1;
        for (const RelatedLocation& l : d.related) {
          const std::string& file = l.file.empty() ? f.path : l.file;
          ordered_json loc = sarif_location(file, l.range, text_of(file), in.working_directory);
          loc["id"] = id++;
          loc["message"] = {{"text", l.message}};
          related.push_back(std::move(loc));
        }
        result["relatedLocations"] = std::move(related);
      }
      if (!d.fix.empty()) {
        bool relative = false;
        ordered_json artifact = {{"uri", artifact_uri(f.path, in.working_directory, relative)}};
        if (relative) artifact["uriBaseId"] = "%SRCROOT%";
        const auto replacement = [&d](std::size_t i) {
          const TextEdit& e = d.fix[i];
          return ordered_json{{"deletedRegion",
                               {{"byteOffset", e.range.start.offset},
                                {"byteLength", e.range.end.offset - e.range.start.offset}}},
                              {"insertedContent", {{"text", e.text}}}};
        };
        ordered_json replacements = long_arrays.array(d.fix.size(), replacement);
        result["fixes"] = ordered_json::array(
            {{{"description", {{"text", fmt::format("Fix {} {}", r.code, r.name)}}},
              {"artifactChanges",
               ordered_json::array({{{"artifactLocation", std::move(artifact)},
                                     {"replacements", std::move(replacements)}}})}}});
      }
      results.push_back(std::move(result));
    }

  ordered_json notifications = ordered_json::array();
  for (const std::string& e : *in.errors)
    notifications.push_back({{"level", "error"}, {"message", {{"text", e}}}});
  std::string base = in.working_directory;
  if (base.empty() || base.back() != '/') base += '/';

  ordered_json run = {
      {"tool",
       {{"driver",
         {{"name", "mgflint"},
          {"version", MGF_VERSION},
          {"semanticVersion", MGF_VERSION},
          {"rules", std::move(rules)}}}}},
      {"invocations",
       ordered_json::array({{{"executionSuccessful", in.errors->empty()},
                             {"toolExecutionNotifications", std::move(notifications)}}})},
      {"originalUriBaseIds", {{"%SRCROOT%", {{"uri", "file://" + percent_encode(base)}}}}},
      {"columnKind", "utf16CodeUnits"},
      {"results", std::move(results)}};
  if (in.statistics) {
    ordered_json stats = ordered_json::object();
    for (const RuleCount& c : rule_statistics(*in.files))
      stats[std::string(rule_info(c.rule).code)] = c.count;
    run["properties"] = {{"statistics", std::move(stats)}};
  }
  ordered_json log = {{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
                      {"version", "2.1.0"},
                      {"runs", ordered_json::array({std::move(run)})}};
  return long_arrays.dump(log);
}

}  // namespace mgf::lint
