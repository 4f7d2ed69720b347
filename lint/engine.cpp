#include "lint/engine.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <iterator>
#include <map>
#include <optional>
#include <system_error>
#include <thread>

#include "grammar/model/model.hpp"
#include "grammar/quoted.hpp"
#include "lint/text_rules.hpp"

namespace mgf::lint {

void sort_findings(std::vector<Diagnostic>& diagnostics) {
  std::stable_sort(diagnostics.begin(), diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     return a.range.start.offset < b.range.start.offset;
                   });
}

namespace {

// include-has-errors (MGF308) is decided by the model from the rules' default severities. Under a
// configuration that turns an included file's errors off (or into warnings), the finding would
// name errors the user never sees: so it is recounted from what is reported in that file, and
// dropped when nothing is left. Deepest files first, so that a recount propagates up a chain of
// includes (files are in reading order: an includer comes before what it includes).
void recount_include_errors(std::vector<FileFindings>& files) {
  for (std::size_t k = files.size(); k-- > 0;) {
    FileFindings& f = files[k];
    std::erase_if(f.diagnostics, [&](Diagnostic& d) {
      // (A summary past the rule's cap counts include lines, not errors: it stays as it is.)
      if (d.rule != RuleId::IncludeHasErrors || d.related.empty() ||
          d.related.front().message == model::kIncludedFromHere)
        return false;
      const auto target = std::find_if(files.begin(), files.end(), [&](const FileFindings& g) {
        return !g.is_input && g.path == d.related.front().file;
      });
      if (target == files.end()) return false;
      const Diagnostic* first = nullptr;
      std::size_t errors = 0;
      for (const Diagnostic& e : target->diagnostics)
        if (e.severity == Severity::Error) {
          if (!first) first = &e;
          errors += 1 + e.unlisted;  // a summary counts what it stands for
        }
      if (errors == 0) return true;
      const std::string_view word =
          f.text.substr(d.range.start.offset, d.range.end.offset - d.range.start.offset);
      d.message = fmt::format("included file {} has {} error{}", mgf::quoted(word), errors,
                              errors == 1 ? "" : "s");
      d.related.front().range = first->range;
      d.related.front().message = first->message;
      return false;
    });
  }
}

// What the text rules and the suppression comments make of one file: functions of its text
// alone, so for a large main file they run on a second thread while the model is built (about a
// twentieth of a converter mesh's analysis).
struct TextFindings {
  std::vector<Diagnostic> findings;
  Suppressions suppressions;
};

TextFindings text_findings(std::string_view text, LineEnds line_ends) {
  TextFindings out;
  check_text(text, line_ends, out.findings);
  out.suppressions = parse_suppressions(text);
  return out;
}

// The model's FindingFilter: what the inline suppressions of each file hide, for the findings it
// only counts past a rule's cap (the listed ones are hidden below, as every finding is). Rules a
// file does not report are left alone: their findings are dropped whole, and a suppression that
// names them is not used by them. Each file's suppressions are read when the model first asks
// about one of its findings; what they hid is merged into the file's own below.
class CountedFindingFilter final : public model::FindingFilter {
 public:
  CountedFindingFilter(const Config& config, const CommandLineSettings& cli,
                       const std::string& input_path, const RuleTable& input_rules)
      : config_(config), cli_(cli), input_path_(input_path), input_rules_(input_rules) {}

  bool may_hide(std::string_view, std::string_view text) override {
    return text.find("mgflint") != std::string_view::npos;
  }
  bool hides(std::string_view path, std::string_view text, RuleId rule, Range range) override {
    auto it = files_.find(path);
    if (it == files_.end()) {
      File f{parse_suppressions(text), path == input_path_
                                           ? input_rules_
                                           : settings_for(config_, std::string(path), cli_).rules};
      it = files_.emplace(std::string(path), std::move(f)).first;
    }
    return it->second.rules.on(rule) &&
           it->second.suppressions.suppress(make_diagnostic(rule, range, std::string()));
  }
  // Marks used in `s` (the same file's suppressions, read again) what hid counted findings.
  void merge_used(std::string_view path, Suppressions& s) const {
    const auto it = files_.find(path);
    if (it == files_.end() || it->second.suppressions.entries.size() != s.entries.size()) return;
    for (std::size_t i = 0; i < s.entries.size(); ++i)
      s.entries[i].used = s.entries[i].used || it->second.suppressions.entries[i].used;
  }

 private:
  struct File {
    Suppressions suppressions;
    RuleTable rules;
  };
  const Config& config_;
  const CommandLineSettings& cli_;
  const std::string& input_path_;
  const RuleTable& input_rules_;
  std::map<std::string, File, std::less<>> files_;
};

}  // namespace

void from_working_directory(std::vector<std::string>& paths) {
  std::error_code ec;
  const std::filesystem::path here = std::filesystem::current_path(ec);
  if (ec) return;
  for (std::string& p : paths) {
    const std::filesystem::path path(p);
    if (!path.is_absolute()) continue;
    const std::filesystem::path rel = path.lexically_normal().lexically_relative(here);
    if (!rel.empty() && *rel.begin() != "..") p = rel.string();
  }
}

LintResult lint_text(const std::string& path, std::string_view text, model::FileSource& files,
                     const LintOptions& options) {
  static const CommandLineSettings kNoCommandLine;
  const Config& config = *options.config;
  const CommandLineSettings& cli = options.command_line ? *options.command_line : kNoCommandLine;
  const FileSettings main_settings = settings_for(config, path, cli);

  model::Options mo;
  mo.preload = main_settings.preload;
  mo.include_path = main_settings.include_path;
  if (options.paths_from_working_directory) {
    from_working_directory(mo.preload);
    from_working_directory(mo.include_path);
  }
  mo.record_references = options.keep_model;
  mo.warm_pages = options.warm_pages;
  mo.capped_fix_edits = options.capped_fix_edits;
  mo.from_stdin = options.from_stdin;
  mo.main_key = options.main_key;
  CountedFindingFilter filter(config, cli, path, main_settings.rules);
  mo.filter = &filter;
  std::optional<TextFindings> main_text;
  std::exception_ptr main_text_failure;
  model::Model m;
  {
    std::jthread side;
    if (text.size() >= options.text_rules_thread_bytes && std::thread::hardware_concurrency() > 1)
      try {
        side = std::jthread([&] {
          try {
            main_text = text_findings(text, main_settings.line_ends);
          } catch (...) {
            main_text_failure = std::current_exception();
          }
        });
      } catch (const std::system_error&) {
        // No thread to be had: the text rules run inline below, as for a small file.
      }
    m = model::analyze(path, text, files, mo);
  }  // joined here, and when the analysis throws
  if (main_text_failure) std::rethrow_exception(main_text_failure);

  LintResult result;
  result.problems = m.problems;
  if (options.keep_model) {
    result.model_options = mo;
    result.model_options.filter = nullptr;  // this analysis's, gone with it
  }
  auto add = [&](model::FileId f) {
    FileFindings ff;
    const bool input = f == m.main_file;
    ff.path = input ? path : m.files[f].path;
    ff.key = m.files[f].key;
    ff.text = m.files[f].text;
    ff.is_input = input;
    const FileSettings settings = input ? main_settings : settings_for(config, ff.path, cli);
    ff.rules = settings.rules;
    ff.line_ends = settings.line_ends;
    std::vector<Diagnostic> all = std::move(m.diagnostics[f]);
    add_text_fixes(ff.text, all);
    TextFindings t =
        input && main_text && ff.text.data() == text.data() && ff.text.size() == text.size()
            ? std::move(*main_text)
            : text_findings(ff.text, settings.line_ends);
    all.insert(all.end(), std::make_move_iterator(t.findings.begin()),
               std::make_move_iterator(t.findings.end()));
    ff.suppressions = std::move(t.suppressions);
    filter.merge_used(m.files[f].path, ff.suppressions);
    all.insert(all.end(), ff.suppressions.problems.begin(), ff.suppressions.problems.end());
    sort_findings(all);
    for (Diagnostic& d : all) {
      if (!ff.rules.on(d.rule)) continue;
      // The trailing-blank summary (the linter's own, past its cap) fixes every line it counts:
      // a line suppressed among them, its own too, is left alone and no longer counted (and its
      // suppression is used); the summary moves to the first line left.
      if (d.rule == RuleId::TrailingWhitespace && d.fix.size() > 1 &&
          !ff.suppressions.entries.empty()) {
        std::size_t kept = 0;
        for (std::size_t i = 0; i < d.fix.size(); ++i)
          if (!ff.suppressions.suppress(make_diagnostic(d.rule, d.fix[i].range, std::string())))
            d.fix[kept++] = std::move(d.fix[i]);
        if (kept == 0) continue;
        if (kept < d.fix.size()) {
          d.unlisted -= d.fix.size() - kept;
          d.fix.resize(kept);
          d.range = d.fix[0].range;
          d.message = trailing_summary_message(d.unlisted + 1);
        }
      } else if (ff.suppressions.suppress(d)) {
        continue;
      }
      d.severity = ff.rules.level(d.rule);
      ff.diagnostics.push_back(std::move(d));
    }
    result.files.push_back(std::move(ff));
  };
  add(m.main_file);
  for (model::FileId f = 0; f < m.files.size(); ++f)
    if (f != m.main_file && !m.files[f].preloaded) add(f);
  recount_include_errors(result.files);
  if (options.keep_model) result.model = std::make_shared<const model::Model>(std::move(m));
  return result;
}

void finish_suppressions(FileFindings& f, const std::vector<bool>* used) {
  const auto& entries = f.suppressions.entries;
  const std::size_t n = entries.size();
  std::vector<bool> keep(n);
  for (std::size_t i = 0; i < n; ++i) keep[i] = used ? (*used)[i] : entries[i].used;
  // The candidates: one finding per entry that hid nothing.
  std::vector<Diagnostic> candidate(n);
  for (std::size_t i = 0; i < n; ++i)
    if (!keep[i])
      candidate[i] =
          unused_suppression(entries[i], (entries[i].selector.rules & f.rules.enabled).any());
  // A suppression may hide unused-suppression findings too (`disable-file unused-suppression`);
  // one that does is itself used. An entry never hides its own finding.
  auto covers = [&](std::size_t j, const Diagnostic& d) {
    const SuppressionEntry& e = entries[j];
    return e.selector.rules.test(rule_index(d.rule)) && d.range.start.line >= e.first_line &&
           d.range.start.line <= e.last_line;
  };
  // Only entries that name unused-suppression can hide one (a file of 50,000 directives took
  // seconds when every pair was tried).
  std::vector<std::size_t> naming;
  for (std::size_t j = 0; j < n; ++j)
    if (entries[j].selector.rules.test(rule_index(RuleId::UnusedSuppression))) naming.push_back(j);
  std::vector<bool> hidden(n), hider(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i]) continue;
    for (const std::size_t j : naming)
      if (j != i && covers(j, candidate[i])) {
        hidden[i] = true;
        hider[j] = true;
      }
  }
  // Listed up to the cap every rule has; the first left out counts the rest.
  const std::uint32_t cap = model::Options{}.max_findings_per_rule;
  std::vector<Diagnostic> unused;
  std::uint64_t more = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i] || hidden[i] || hider[i] || !f.rules.on(RuleId::UnusedSuppression)) continue;
    if (unused.size() > cap) {
      ++more;
      continue;
    }
    candidate[i].severity = f.rules.level(RuleId::UnusedSuppression);
    unused.push_back(std::move(candidate[i]));
  }
  if (unused.size() > cap) {
    more += 1;  // the summary itself stands for one
    unused.back().unlisted = more - 1;
    unused.back().message = model::cap_summary_message(RuleId::UnusedSuppression, more, cap);
  }
  if (unused.empty()) return;
  f.diagnostics.insert(f.diagnostics.end(), std::make_move_iterator(unused.begin()),
                       std::make_move_iterator(unused.end()));
  sort_findings(f.diagnostics);
}

}  // namespace mgf::lint
