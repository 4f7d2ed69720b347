// The fold behind model::analyze(): one pass over the logical lines in reading order, entering
// includes where they occur. Each entity's handler checks what the reference parser checks (and
// the warnings a careful user wants), then updates the state. A failing entity leaves the state
// as it was; the fold itself never stops.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "grammar/model/ies.hpp"
#include "grammar/model/model.hpp"
#include "grammar/model/name_table.hpp"
#include "grammar/quoted.hpp"
#include "grammar/syntax/line_check.hpp"
#include "grammar/syntax/scanner.hpp"
#include "grammar/syntax/transform_words.hpp"

namespace mgf::model {
namespace {

using syntax::Entity;
using syntax::LogicalLine;
using syntax::Token;
using syntax::TokenClass;

constexpr int index_of(NameKind k) {
  return static_cast<int>(k);
}

// Thresholds, with the reason for each value.
constexpr double kReferenceTiny = 1e-6;    // FTINY: the reference rounds smaller radii to 0
constexpr double kEnergyTolerance = 1e-9;  // "exactly 1" allowing for decimal input
constexpr double kUnusualRoughness = 0.2;  // the specification's "unusual" bound
constexpr double kMinTemperature = 1000;   // the reference's floor for cct
constexpr std::uint64_t kManyInstances = 1'000'000;      // beyond this the reference takes minutes
constexpr std::size_t kReferenceMaxArrayDims = 8;        // XF_MAXDIM
constexpr std::int64_t kReferenceMaxArrayCount = 32767;  // the count is a 16-bit short
constexpr std::size_t kReferencePathBuffer = 96;         // MG_FCTXT.fname
constexpr std::size_t kMaxRelatedUses = 16;              // other uses listed for an undefined name
constexpr std::size_t kSuggestionScanLimit = 50'000;     // names scanned for "did you mean"

std::uint64_t saturating_multiply(std::uint64_t a, std::uint64_t b, bool& saturated) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) {
    saturated = true;
    return std::numeric_limits<std::uint64_t>::max();
  }
  return a * b;
}

std::string format_count(std::uint64_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

// Radiance's converters name their temporaries _cv1.._cv4, _sv1, _sv2, _tv1, _tv2, _rv1.._rv4,
// _pv<n>.
bool is_parser_temporary(std::string_view name) {
  if (name.size() < 4 || name[0] != '_' || name[2] != 'v') return false;
  const std::string_view digits = name.substr(3);
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  const int n = digits.size() > 3 ? 1000 : std::stoi(std::string(digits));
  switch (name[1]) {
    case 'c':
    case 'r':
      return n >= 1 && n <= 4 && digits.size() == 1;
    case 's':
    case 't':
      return (n == 1 || n == 2) && digits.size() == 1;
    case 'p':
      return n >= 1 && digits[0] != '0';
    default:
      return false;
  }
}

// The reference's integer CIE y-bar table at 380..780 nm every 10 nm (REFERENCE.md §5.8), used
// only to reproduce its spectrum luminance check for the portability warning.
constexpr int kReferenceYbar[41] = {
    0,    1,    4,    12,   40,   116,  230,  380,  600,  910,  1390, 2080, 3230, 5030,
    7100, 8620, 9540, 9950, 9950, 9520, 8700, 7570, 6310, 5030, 3810, 2650, 1750, 1070,
    610,  320,  170,  82,   41,   21,   10,   5,    2,    1,    1,    0,    0};

struct Scope {
  bool is_object = false;
  Site at;                         // the opening keyword (or name, for objects)
  std::uint32_t object = kNone;    // ObjectNode index
  std::uint64_t instances = 1;     // instances this transform makes (1 for objects)
  bool include_transform = false;  // pushed by `i file xform`, popped at the end of that file
};

struct Frame {
  FileId file;
  std::size_t scope_base;
  std::uint32_t include = kNone;  // IncludeRecord index; kNone for a top-level file
};

class Interpreter {
 public:
  Interpreter(Model& m, FileSource& files, const Options& options)
      : m_(m), files_(files), options_(options) {
    m_.colors.push_back(default_color());
    m_.materials.emplace_back();
    m_.vertices.emplace_back();
    for (auto& e : value_epoch_) e.push_back(0);
  }

  void run_top_level(const std::string& path, std::string_view text, const std::string& key,
                     bool preloaded) {
    const FileId f = add_file(path, key, text, preloaded);
    if (!preloaded) m_.main_file = f;
    preloading_ = preloaded;
    read_file(f, kNone);
    preloading_ = false;
  }

  void finish();

  bool knows_file(const std::string& key) const { return file_by_key_.count(key) > 0; }

 private:
  // ---- small helpers ----------------------------------------------------------------------------

  std::string_view word(FileId f, const Token& t) const { return t.text(m_.files[f].text); }
  static Site site(FileId f, const Token& t) { return {f, t.offset, t.line, t.column, t.length}; }
  double number(FileId f, const Token& t) {
    ++m_.stats.numbers_parsed;
    return syntax::parse_float(word(f, t));
  }

  FileId add_file(const std::string& path, const std::string& key, std::string_view text,
                  bool preloaded) {
    const auto id = static_cast<FileId>(m_.files.size());
    m_.files.push_back({path, key, text, preloaded});
    m_.diagnostics.emplace_back();
    visits_.push_back(0);
    error_events_.push_back(0);
    seen_.emplace_back();
    has_geometry_.push_back(false);
    if (!key.empty()) file_by_key_.emplace(key, id);
    return id;
  }

  // The include chain of the innermost file, as related locations.
  void add_chain(Diagnostic& d) const {
    for (std::size_t i = frames_.size(); i-- > 1;) {
      const IncludeRecord& inc = m_.includes[frames_[i].include];
      d.related.push_back({m_.files[inc.from].path, inc.at.range(), "included from here"});
    }
  }

  bool inside_include() const { return frames_.size() > 1 && frames_.back().include != kNone; }

  // Reports a finding in file `f`, once per (place, rule, message) however often the file is
  // read. Returns the stored diagnostic, or nullptr if it was a repeat.
  template <typename... Args>
  Diagnostic* report(FileId f, RuleId rule, Range range, fmt::format_string<Args...> format,
                     Args&&... args) {
    if (rule_info(rule).default_severity == Severity::Error) ++error_events_[f];
    std::string message = fmt::format(format, std::forward<Args>(args)...);
    const std::uint64_t key = (std::uint64_t{range.start.offset} << 20) ^
                              (static_cast<std::uint64_t>(rule) << 4) ^
                              (hash_name(message) & 0xfffffffffff00000ull);
    if (!seen_[f].insert(key).second) return nullptr;
    auto& list = m_.diagnostics[f];
    list.push_back(make_diagnostic(rule, range, std::move(message)));
    if (inside_include() && frames_.back().file == f) add_chain(list.back());
    return &list.back();
  }

  // ---- files
  // --------------------------------------------------------------------------------------

  void read_file(FileId f, std::uint32_t include) {
    const std::string_view text = m_.files[f].text;
    frames_.push_back({f, scopes_.size(), include});
    const bool first_visit = visits_[f]++ == 0;
    const bool stop_here = options_.stop_file && *options_.stop_file == m_.files[f].path;
    syntax::Scanner scanner(text);
    LogicalLine line;
    while (!stopped_ && scanner.next(line)) {
      if (stop_here && line.end >= options_.stop_offset) {
        stopped_ = true;
        break;
      }
      ++m_.stats.logical_lines;
      std::vector<Diagnostic>* out = first_visit ? &m_.diagnostics[f] : nullptr;
      const std::size_t before = out ? out->size() : 0;
      const syntax::SyntaxLine verdict = syntax::check_line(line, text, out);
      error_events_[f] += verdict.errors;
      if (out && inside_include())
        for (std::size_t i = before; i < out->size(); ++i) add_chain((*out)[i]);
      if (!verdict.entity) continue;
      ++m_.stats.entities[static_cast<std::size_t>(*verdict.entity)];
      // A malformed `o`, `xf` or `i` still opens its scope (and an include is still read), so
      // one bad word does not turn the matching close, or every name of the file, into errors.
      const bool structural = *verdict.entity == Entity::Object ||
                              *verdict.entity == Entity::Transform ||
                              (*verdict.entity == Entity::Include && line.tokens.size() > 1);
      if (verdict.usable() || structural) interpret(f, line, *verdict.entity);
    }
    if (first_visit && !stopped_) {
      std::vector<Diagnostic>& out = m_.diagnostics[f];
      const std::size_t before = out.size();
      syntax::check_line_ends(scanner.line_ends(), out);
      if (inside_include())
        for (std::size_t i = before; i < out.size(); ++i) add_chain(out[i]);
    }
    if (!stopped_) close_file_scopes(f);
    frames_.pop_back();
  }

  // Every context opened in a file must be closed in it; at its end, close the rest with a
  // finding each (the include's own transform, which ends here legitimately, excepted).
  void close_file_scopes(FileId f) {
    const Frame& frame = frames_.back();
    while (scopes_.size() > frame.scope_base) {
      const Scope s = scopes_.back();
      scopes_.pop_back();
      if (s.is_object) {
        report(f, RuleId::UnclosedContext, s.at.range(), "object {} is never closed in this file{}",
               mgf::quoted(m_.objects[s.object].name),
               inside_include() ? " (Radiance's parser carries it into the including file)" : "");
        restore_innermost_object();
      } else {
        // The same finding whichever include reads the file, so it says what happens in both
        // cases rather than depending on the include at hand.
        report(f, RuleId::UnclosedContext, s.at.range(), "transform is never closed in this file{}",
               inside_include() ? " (at the end of an include, Radiance's parser loops forever, or "
                                  "closes it silently if the include has a transform)"
                                : "");
        recompute_instances();
      }
    }
  }

  // ---- records of repeated reads ----------------------------------------------------------------

  // An included file can be read many times (a needle file read a million times through nested
  // includes). Each textual definition, object, transform and include keeps one record, reused
  // on every later read, so memory follows the text, not its expansion. Keyed per file by the
  // offset of the word and what it records.
  enum class Record : std::uint64_t { Version, Object, Transform, Include };
  std::uint32_t* reused(FileId f, Record kind, std::uint32_t offset) {
    if (!inside_include()) return nullptr;  // top-level files are read once
    auto& slot = records_[f][(std::uint64_t{offset} << 2) | static_cast<std::uint64_t>(kind)];
    return &slot;  // 0 means "not yet": indices are stored plus one
  }

  // ---- include summaries
  // --------------------------------------------------------------------------
  //
  // Reading an included file again in the same circumstances has the same effect, so the fold
  // records, while it reads an include, what the file took from outside (name bindings, value
  // versions, current contexts) and what it left (bindings, current contexts, unnamed values).
  // A later include of the file whose inputs are all unchanged replays those effects instead of
  // reading the file: a scene that includes a needle file a million times through nested
  // includes costs its distinct inputs, not its expansion. Anything a replay could not redo
  // (changing a name's value defined outside, using an undefined name) makes a visit ineligible.
  // Every access to the state below goes through these functions, which do the bookkeeping.

  bool recording() const { return !recorders_.empty(); }

  void binding_read(std::uint32_t symbol) {
    for (auto r = recorders_.rbegin(); r != recorders_.rend() && bind_epoch_[symbol] < r->start;
         ++r)
      r->bindings_in.emplace(symbol, m_.symbols[symbol].latest);
  }
  void bind(std::uint32_t symbol, std::uint32_t version) {
    m_.symbols[symbol].latest = version;
    bind_epoch_[symbol] = ++epoch_;
    for (Recorder& r : recorders_) r.bound.insert(symbol);
  }
  static std::uint64_t value_key(NameKind k, std::uint32_t slot) {
    return (std::uint64_t{slot} << 2) | static_cast<std::uint64_t>(index_of(k));
  }
  void value_read(NameKind k, std::uint32_t slot) {
    const std::uint64_t e = value_epoch_[index_of(k)][slot];
    for (auto r = recorders_.rbegin(); r != recorders_.rend() && e < r->start; ++r)
      r->values_in.emplace(value_key(k, slot), e);
  }
  void value_written(NameKind k, std::uint32_t slot) {
    const std::uint64_t e = value_epoch_[index_of(k)][slot];
    for (auto r = recorders_.rbegin(); r != recorders_.rend() && e < r->start; ++r) {
      if (slot != 0) r->replayable = false;  // a value from outside changed: cannot be replayed
      r->unnamed_written[index_of(k)] |= slot == 0;
    }
    for (Recorder& r : recorders_) r.unnamed_written[index_of(k)] |= slot == 0;
    value_epoch_[index_of(k)][slot] = ++epoch_;
  }
  std::uint32_t current(NameKind k) {
    const int K = index_of(k);
    for (auto r = recorders_.rbegin(); r != recorders_.rend() && current_epoch_[K] < r->start; ++r)
      if (!r->current_read[K]) {
        r->current_read[K] = true;
        r->current_in[K] = current_[K];
      }
    return current_[K];
  }
  void set_current(NameKind k, std::uint32_t v) {
    current_[index_of(k)] = v;
    current_epoch_[index_of(k)] = ++epoch_;
    for (Recorder& r : recorders_) r.current_written[index_of(k)] = true;
  }
  bool geometry_flag() {
    for (auto r = recorders_.rbegin(); r != recorders_.rend() && flag_epoch_ < r->start; ++r)
      if (r->flag_in < 0) r->flag_in = geometry_since_vertex_;
    return geometry_since_vertex_;
  }
  void set_geometry_flag(bool v) {
    geometry_since_vertex_ = v;
    flag_epoch_ = ++epoch_;
    for (Recorder& r : recorders_) r.flag_written = true;
  }
  // Every recorded visit learns which files were read inside it and how deep the nesting went.
  void note_included(FileId f, std::size_t depth_below) {
    for (std::size_t i = 0; i < recorders_.size(); ++i) {
      Recorder& r = recorders_[i];
      r.included.insert(f);
      r.depth = std::max(r.depth, recorders_.size() - i + depth_below);
    }
  }

  // A definition asked whether `name` exists and it did not: a replay needs it still absent, or
  // bound to the replayed file's own version (which a re-read would replace silently).
  void absent_read(NameKind k, std::string_view name) {
    for (Recorder& r : recorders_) r.absent_in.emplace_back(k, name);
  }

  void not_replayable() {
    for (Recorder& r : recorders_) r.replayable = false;
  }

  void begin_recording(FileId f) {
    Recorder r;
    r.error_events = error_events_[f];
    r.start = ++epoch_;
    r.instances = instances_;
    r.stats = m_.stats;
    recorders_.push_back(std::move(r));
  }

  void end_recording(FileId f) {
    Recorder r = std::move(recorders_.back());
    recorders_.pop_back();
    if (!r.replayable || stopped_) {
      summaries_.erase(f);
      return;
    }
    Summary s;
    s.instances = r.instances;
    s.bindings_in.assign(r.bindings_in.begin(), r.bindings_in.end());
    s.values_in.assign(r.values_in.begin(), r.values_in.end());
    for (int k = 0; k < kNameKinds; ++k) {
      s.current_in[k] = r.current_in[k];
      s.current_read[k] = r.current_read[k];
      s.current_written[k] = r.current_written[k];
      s.current_out[k] = current_[k];
      s.unnamed_written[k] = r.unnamed_written[k];
    }
    s.flag_in = r.flag_in;
    s.flag_written = r.flag_written;
    s.flag_out = geometry_since_vertex_;
    s.unnamed_color = m_.colors[0];
    s.unnamed_material = m_.materials[0];
    s.unnamed_vertex = m_.vertices[0];
    for (std::uint32_t sym : r.bound) {
      const std::uint32_t v = m_.symbols[sym].latest;
      s.bindings_out.push_back(
          {sym, v, value_epoch_[index_of(m_.versions[v].kind)][m_.versions[v].value]});
    }
    s.delta = m_.stats;
    s.delta.logical_lines -= r.stats.logical_lines;
    for (std::size_t e = 0; e < syntax::kEntityCount; ++e)
      s.delta.entities[e] -= r.stats.entities[e];
    s.delta.surfaces -= r.stats.surfaces;
    s.delta.surface_instances -= r.stats.surface_instances;
    s.error_events = error_events_[f] - r.error_events;
    s.included.assign(r.included.begin(), r.included.end());
    s.absent_in = std::move(r.absent_in);
    s.depth = r.depth;
    summaries_[f] = std::move(s);
  }

  // Replays file f's summary if everything it read is unchanged. Returns false (doing nothing)
  // otherwise.
  bool replay(FileId f) {
    const auto it = summaries_.find(f);
    if (it == summaries_.end()) return false;
    const Summary& s = it->second;
    if (s.instances != instances_) return false;
    if (frames_.size() + s.depth + 2 > options_.max_include_depth) return false;
    for (FileId g : s.included)
      for (const Frame& fr : frames_)
        if (fr.file == g) return false;
    for (const auto& [k, name] : s.absent_in) {
      const std::uint32_t sym = find_symbol(k, name, hash_name(name));
      if (sym != kNone && m_.versions[m_.symbols[sym].latest].defined.file != f) return false;
    }
    for (const auto& [sym, v] : s.bindings_in)
      if (m_.symbols[sym].latest != v) return false;
    for (const auto& [key, e] : s.values_in)
      if (value_epoch_[key & 3][key >> 2] != e) return false;
    for (int k = 0; k < kNameKinds; ++k)
      if (s.current_read[k] && current_[k] != s.current_in[k]) return false;
    if (s.flag_in >= 0 && geometry_since_vertex_ != (s.flag_in == 1)) return false;
    for (const Summary::Out& o : s.bindings_out)
      if (value_epoch_[index_of(m_.versions[o.version].kind)][m_.versions[o.version].value] !=
          o.value_epoch)
        return false;
    // Equivalent: apply the effects, through the tracked accessors so that enclosing visits
    // being recorded see the reads and writes as if the file had been read.
    for (const auto& [sym, v] : s.bindings_in) binding_read(sym);
    for (const auto& [k, name] : s.absent_in) absent_read(k, name);
    for (const auto& [key, e] : s.values_in)
      value_read(static_cast<NameKind>(key & 3), static_cast<std::uint32_t>(key >> 2));
    for (int k = 0; k < kNameKinds; ++k)
      if (s.current_read[k]) current(static_cast<NameKind>(k));
    if (s.flag_in >= 0) geometry_flag();
    for (const Summary::Out& o : s.bindings_out) bind(o.symbol, o.version);
    for (int k = 0; k < kNameKinds; ++k)
      if (s.current_written[k]) set_current(static_cast<NameKind>(k), s.current_out[k]);
    if (s.unnamed_written[0]) m_.colors[0] = s.unnamed_color, value_written(NameKind::Color, 0);
    if (s.unnamed_written[1])
      m_.materials[0] = s.unnamed_material, value_written(NameKind::Material, 0);
    if (s.unnamed_written[2]) m_.vertices[0] = s.unnamed_vertex, value_written(NameKind::Vertex, 0);
    if (s.flag_written) set_geometry_flag(s.flag_out);
    m_.stats.logical_lines += s.delta.logical_lines;
    for (std::size_t e = 0; e < syntax::kEntityCount; ++e)
      m_.stats.entities[e] += s.delta.entities[e];
    m_.stats.surfaces += s.delta.surfaces;
    m_.stats.surface_instances += s.delta.surface_instances;
    note_included(f, s.depth + 1);
    for (FileId g : s.included) note_included(g, 0);
    ++m_.stats.includes_replayed;
    ++visits_[f];
    error_events_[f] += s.error_events;
    return true;
  }

  // ---- names
  // --------------------------------------------------------------------------------------

  NameTable& table(NameKind k) { return tables_[index_of(k)]; }

  std::uint32_t find_symbol(NameKind k, std::string_view name, std::uint64_t hash) {
    return table(k).find(name, hash, [&](std::uint32_t i) { return m_.symbols[i].name; });
  }

  // The version a use of `name` binds to now, or kNone when the name has never been seen. A use
  // of an absent name cannot be summarised (its outcome depends on everything read before);
  // asking before a definition whether the name exists can (`for_definition`).
  std::uint32_t resolve(NameKind k, std::string_view name, bool for_definition = false) {
    const std::uint32_t s = find_symbol(k, name, hash_name(name));
    if (recording()) {
      if (s != kNone)
        binding_read(s);
      else if (!for_definition)
        not_replayable();
      else
        absent_read(k, name);
    }
    return s == kNone ? kNone : m_.symbols[s].latest;
  }

  std::uint32_t new_version(NameKind k, std::string_view name, Site at, std::uint32_t value,
                            bool unknown) {
    const std::uint64_t h = hash_name(name);
    std::uint32_t s = find_symbol(k, name, h);
    if (s == kNone) {
      s = static_cast<std::uint32_t>(m_.symbols.size());
      m_.symbols.push_back({name, kNone, kNone, k});
      bind_epoch_.push_back(0);
      table(k).insert(h, s);
    }
    const auto v = static_cast<std::uint32_t>(m_.versions.size());
    Version ver;
    ver.defined = at;
    ver.symbol = s;
    ver.previous = m_.symbols[s].latest;
    ver.value = value;
    ver.kind = k;
    ver.unknown = unknown;
    ver.preloaded = preloading_;
    m_.versions.push_back(ver);
    if (m_.symbols[s].first == kNone) m_.symbols[s].first = v;
    bind(s, v);
    return v;
  }

  std::uint32_t new_value(NameKind k, std::uint32_t copy_from) {
    value_epoch_[index_of(k)].push_back(++epoch_);
    if (copy_from != kNone) value_read(k, copy_from);
    switch (k) {
      case NameKind::Color:
        m_.colors.push_back(copy_from == kNone ? default_color() : m_.colors[copy_from]);
        return static_cast<std::uint32_t>(m_.colors.size() - 1);
      case NameKind::Material:
        m_.materials.push_back(copy_from == kNone ? MaterialValue{} : m_.materials[copy_from]);
        return static_cast<std::uint32_t>(m_.materials.size() - 1);
      case NameKind::Vertex:
        m_.vertices.push_back(copy_from == kNone ? VertexValue{} : m_.vertices[copy_from]);
        return static_cast<std::uint32_t>(m_.vertices.size() - 1);
    }
    return kNone;
  }

  void note_reference(FileId f, const Token& t, NameKind k, Role role, std::uint32_t version) {
    if (options_.record_references) m_.references.push_back({site(f, t), k, role, version});
  }

  void use(std::uint32_t version) {
    if (version != kNone) ++m_.versions[version].uses;
  }

  // A use of a name that has no version: report it once (later uses become related locations of
  // that report) and create an unknown version, so nothing cascades from it.
  std::uint32_t undefined(FileId f, const Token& t, NameKind k, Role role) {
    const std::string_view name = word(f, t);
    const std::uint32_t existing = resolve(k, name);
    if (existing != kNone) {  // already reported (or suppressed): just note the use
      auto it = undefined_reports_.find(existing);
      if (it != undefined_reports_.end() && it->second.file != kNone &&
          m_.diagnostics[it->second.file].size() > it->second.index) {
        ++error_events_[f];  // still an error here, reported once with this use as related
        Diagnostic& d = m_.diagnostics[it->second.file][it->second.index];
        if (++it->second.more <= kMaxRelatedUses)
          d.related.push_back({m_.files[f].path, t.range(), "also used here"});
      }
      return existing;
    }
    const std::uint32_t v = new_version(k, name, site(f, t), new_value(k, kNone), true);
    if (failed_include_ != kNone) {
      suppressed_names_.push_back(std::string(name));
      undefined_reports_[v] = {kNone, 0, 0};
      return v;
    }
    static constexpr RuleId kRule[] = {RuleId::UndefinedColor, RuleId::UndefinedMaterial,
                                       RuleId::UndefinedVertex};
    const std::string hint = undefined_hint(k, name);
    Diagnostic* d = report(f, kRule[index_of(k)], t.range(), "{} {} is not defined{}", kind_noun(k),
                           mgf::quoted(name), hint);
    if (d) undefined_reports_[v] = {f, static_cast<std::size_t>(d - m_.diagnostics[f].data()), 0};
    (void)role;
    return v;
  }

  std::string undefined_hint(NameKind k, std::string_view name) {
    for (int other = 0; other < kNameKinds; ++other) {
      if (other == index_of(k)) continue;
      const std::uint32_t v = resolve(static_cast<NameKind>(other), name);
      if (v != kNone && !m_.versions[v].unknown)
        return fmt::format(
            " (a {} of that name exists, but colours, materials and vertices are "
            "separate name spaces)",
            kind_noun(static_cast<NameKind>(other)));
    }
    if (name.size() > 1 && name.back() == '=')
      return " (is the blank before `=` missing? `K name =` defines a name)";
    if (m_.symbols.size() <= kSuggestionScanLimit)
      for (const Symbol& s : m_.symbols)
        if (s.kind == k && s.latest != kNone && !m_.versions[s.latest].unknown &&
            iequal(s.name, name))
          return fmt::format("; did you mean {}? (names are case-sensitive)", mgf::quoted(s.name));
    return {};
  }

  // ---- entities
  // -----------------------------------------------------------------------------------

  void interpret(FileId f, const LogicalLine& line, Entity e) {
    const auto& t = line.tokens;
    switch (e) {
      case Entity::Comment:
        return;
      case Entity::Color:
        return context(f, t, NameKind::Color);
      case Entity::Material:
        return context(f, t, NameKind::Material);
      case Entity::Vertex:
        return context(f, t, NameKind::Vertex);
      case Entity::Point:
      case Entity::Normal:
        return vertex_field(f, line, e);
      case Entity::Cxy:
        return cxy(f, t);
      case Entity::Cspec:
        return cspec(f, t);
      case Entity::Cct:
        return cct(f, t);
      case Entity::Cmix:
        return cmix(f, t);
      case Entity::Sides:
      case Entity::Rd:
      case Entity::Td:
      case Entity::Ed:
      case Entity::Rs:
      case Entity::Ts:
      case Entity::Ir:
        return material_field(f, t, e);
      case Entity::Face:
      case Entity::FaceHoles:
      case Entity::Sphere:
      case Entity::Cyl:
      case Entity::Cone:
      case Entity::Prism:
      case Entity::Ring:
      case Entity::Torus:
        return geometry(f, t, e);
      case Entity::Object:
        return t.size() == 1 ? close_scope(f, t[0], true) : open_object(f, t[1]);
      case Entity::Transform:
        if (t.size() == 1) return close_scope(f, t[0], false);
        return open_transform(f, t, 1, false);
      case Entity::Include:
        return include(f, t);
      case Entity::Ies:
        return ies(f, t);
    }
  }

  std::uint32_t current_value(NameKind k) {
    const std::uint32_t v = current(k);
    return v == kNone ? 0 : m_.versions[v].value;
  }
  bool current_unknown(NameKind k) {
    const std::uint32_t v = current(k);
    return v != kNone && m_.versions[v].unknown;
  }

  void context(FileId f, std::span<const Token> t, NameKind k) {
    if (k == NameKind::Vertex) set_geometry_flag(false);
    if (t.size() == 1) {  // the unnamed context, reset to the defaults
      set_current(k, kNone);
      switch (k) {
        case NameKind::Color:
          m_.colors[0] = default_color();
          break;
        case NameKind::Material:
          m_.materials[0] = MaterialValue{};
          break;
        case NameKind::Vertex:
          m_.vertices[0] = VertexValue{};
          break;
      }
      value_written(k, 0);
      return;
    }
    const Token& name_token = t[1];
    const std::string_view name = word(f, name_token);
    if (t.size() == 2) {  // select an existing name
      std::uint32_t v = resolve(k, name);
      if (v == kNone)
        v = undefined(f, name_token, k, Role::Select);
      else if (m_.versions[v].unknown)
        undefined(f, name_token, k, Role::Select);
      note_reference(f, name_token, k, Role::Select, v);
      set_current(k, v);
      return;
    }
    // `K name =` or `K name = template`
    if (name[0] == '_') {
      if (k == NameKind::Vertex && is_parser_temporary(name))
        report(f, RuleId::ParserTemporaryName, name_token.range(),
               "vertex {} has the name of one of Radiance's expansion temporaries, which its "
               "converters overwrite",
               mgf::quoted(name));
      else
        report(f, RuleId::ReservedName, name_token.range(),
               "{} starts with `_`; the specification reserves such names for the parser",
               mgf::quoted(name));
    }
    const std::uint32_t previous = resolve(k, name, true);
    std::uint32_t* prior = reused(f, Record::Version, name_token.offset);
    const std::uint32_t again = prior && *prior ? *prior - 1 : kNone;
    // On a second read of a file, its own versions from the first read are replaced as a matter
    // of course; the first read already reported what was wrong with them.
    const bool own_earlier =
        previous != kNone && visits_[f] > 1 && m_.versions[previous].defined.file == f;
    if (previous != kNone && previous != again && !own_earlier) {
      const Version& p = m_.versions[previous];
      if (!p.unknown && p.uses == 0 && !p.preloaded)
        if (Diagnostic* d = report(f, RuleId::RedefinedBeforeUse, name_token.range(),
                                   "{} {} is redefined before its previous definition was used",
                                   kind_noun(k), mgf::quoted(name)))
          d->related.push_back(
              {m_.files[p.defined.file].path, p.defined.range(), "previous definition"});
    }
    std::uint32_t copy_from = kNone;
    bool failed = false;
    if (t.size() == 4) {
      const Token& tmpl = t[3];
      const std::string_view tname = word(f, tmpl);
      if (tmpl.cls != TokenClass::Name) {
        failed = true;  // the syntax layer reported it
      } else if (tname == name && previous == kNone) {
        report(f, RuleId::SelfTemplate, tmpl.range(),
               "{} {} is defined as a copy of itself before it exists; Radiance's parser copies "
               "uninitialised memory",
               kind_noun(k), mgf::quoted(name));
      } else {
        std::uint32_t tv = resolve(k, tname);
        if (tv == kNone || m_.versions[tv].unknown) {
          tv = undefined(f, tmpl, k, Role::Template);
          failed = true;
        } else {
          copy_from = m_.versions[tv].value;
          use(tv);
        }
        note_reference(f, tmpl, k, Role::Template, tv);
      }
    }
    std::uint32_t v;
    if (again != kNone) {  // this definition ran before: same version, values set afresh
      v = again;
      Version& ver = m_.versions[v];
      ver.unknown = failed;
      if (copy_from != kNone) value_read(k, copy_from);
      switch (k) {
        case NameKind::Color:
          m_.colors[ver.value] = copy_from == kNone ? default_color() : m_.colors[copy_from];
          break;
        case NameKind::Material:
          m_.materials[ver.value] = copy_from == kNone ? MaterialValue{} : m_.materials[copy_from];
          break;
        case NameKind::Vertex:
          m_.vertices[ver.value] = copy_from == kNone ? VertexValue{} : m_.vertices[copy_from];
          break;
      }
      // The file's own definition running again: not a change to anything from outside.
      value_epoch_[index_of(k)][ver.value] = ++epoch_;
      bind(ver.symbol, v);
    } else {
      v = new_version(k, name, site(f, name_token), new_value(k, copy_from), failed);
      if (prior) *prior = v + 1;
    }
    note_reference(f, name_token, k, Role::Define, v);
    set_current(k, v);
  }

  void vertex_field(FileId f, const LogicalLine& line, Entity e) {
    if (geometry_flag())
      report(f, RuleId::PointAfterGeometry, line.tokens[0].range(),
             "`{}` right after a surface modifies whatever vertex is current; Radiance's "
             "converters leave an internal vertex current after curved surfaces (select the "
             "vertex with `v name` first)",
             syntax::entity_spec(e).keyword);
    const std::uint32_t slot = current_value(NameKind::Vertex);
    value_read(NameKind::Vertex, slot);  // the other half of the value is kept
    VertexValue& v = m_.vertices[slot];
    (e == Entity::Point ? v.point : v.normal) = {f, line.begin};
    value_written(NameKind::Vertex, slot);
  }

  // ---- colour ----

  void set_color(Color c) {
    const std::uint32_t slot = current_value(NameKind::Color);
    m_.colors[slot] = std::move(c);
    value_written(NameKind::Color, slot);
  }

  void cxy(FileId f, std::span<const Token> t) {
    const double x = number(f, t[1]), y = number(f, t[2]);
    if (x < 0 || y < 0 || x + y > 1) {
      report(f, RuleId::IllegalValue, {t[1].start(), t[2].end()},
             "chromaticity ({}, {}) is impossible: x and y must be at least 0 and x + y at most 1",
             word(f, t[1]), word(f, t[2]));
      return;
    }
    if (y == 0 || x == 0 || x + y == 1)
      report(f, RuleId::DegenerateChromaticity, {t[1].start(), t[2].end()},
             "chromaticity ({}, {}) lies on the degenerate boundary ({}); conversions to XYZ "
             "divide by zero or lose a primary",
             word(f, t[1]), word(f, t[2]),
             y == 0   ? "y = 0"
             : x == 0 ? "x = 0"
                      : "x + y = 1");
    auto c = std::make_shared<ColorDef>();
    c->form = ColorDef::Form::Chromaticity;
    c->x = x;
    c->y = y;
    c->site = site(f, t[0]);
    set_color(std::move(c));
  }

  void cspec(FileId f, std::span<const Token> t) {
    const double lo = number(f, t[1]), hi = number(f, t[2]);
    const Range bounds{t[1].start(), t[2].end()};
    std::vector<double> samples;
    samples.reserve(t.size() - 3);
    double max_abs = 0;
    std::size_t negative = kNone;
    for (std::size_t i = 3; i < t.size(); ++i) {
      samples.push_back(number(f, t[i]));
      max_abs = std::max(max_abs, std::abs(samples.back()));
      if (samples.back() < 0 && negative == kNone) negative = i;
    }
    if (!(lo < hi)) {
      report(f, RuleId::IllegalValue, bounds, "spectrum range {}..{} nm is empty or reversed",
             word(f, t[1]), word(f, t[2]));
      return;
    }
    if (hi <= 380 || lo >= 780) {
      report(f, RuleId::IllegalValue, bounds,
             "spectrum {}..{} nm lies entirely outside the visible range 380..780 nm",
             word(f, t[1]), word(f, t[2]));
      return;
    }
    if (max_abs == 0) {
      report(f, RuleId::IllegalValue, {t[3].start(), t.back().end()}, "spectrum is all zero");
      return;
    }
    if (lo < 380 || hi > 780)
      report(f, RuleId::SpectrumOutsideVisible, bounds,
             "spectrum {}..{} nm extends beyond 380..780 nm; the samples outside are ignored "
             "(Radiance's parser drops whole sample steps)",
             word(f, t[1]), word(f, t[2]));
    if (negative != kNone)
      report(f, RuleId::NegativeSpectrum, t[negative].range(),
             "negative spectral value {}: only meaningful in a basis spectrum for `cmix`",
             word(f, t[negative]));
    reference_spectrum_check(f, t, lo, hi, samples);
    auto c = std::make_shared<ColorDef>();
    c->form = ColorDef::Form::Spectrum;
    c->lambda_min = lo;
    c->lambda_max = hi;
    c->samples = std::move(samples);
    c->site = site(f, t[0]);
    set_color(std::move(c));
  }

  // Reproduces the reference's luminance test and its fine-step box filter (REFERENCE.md §5.4),
  // which reject or distort spectra that are perfectly valid, and warns when they would.
  void reference_spectrum_check(FileId f, std::span<const Token> t, double lo, double hi,
                                const std::vector<double>& v) {
    const std::size_t n = v.size();
    const double step = (hi - lo) / static_cast<double>(n - 1);
    const Range all{t[0].start(), t.back().end()};
    // Clip in whole steps, as the reference does.
    std::size_t first = 0, last = n;
    double a = lo, b = hi;
    while (a < 380 && first < last) a += step, ++first;
    while (b > 780 && last > first) b -= step, --last;
    if (last - first < 2 || a >= b) {
      report(f, RuleId::SpectrumRejectedByReference, all,
             "Radiance's parser clips this spectrum in whole {}-nm steps and then rejects it: "
             "fewer than two samples remain inside 380..780 nm",
             fmt::format("{:g}", step));
      return;
    }
    std::vector<double> working(v.begin() + static_cast<std::ptrdiff_t>(first),
                                v.begin() + static_cast<std::ptrdiff_t>(last));
    if (step < 10 - 1e-7 && std::abs(a - 380) > 1e-7)
      report(f, RuleId::SpectrumRejectedByReference, all,
             "samples finer than 10 nm that do not start at 380 nm: Radiance's parser bins them "
             "from 380 nm and so shifts or loses them");
    if (step < 10 - 1e-7) return;  // the luminance below pairs 10-nm bins; not meaningful here
    double y = 0, sum = 0;
    for (int k = 0; k < 41; ++k) sum += kReferenceYbar[k];
    for (std::size_t i = 0; i < working.size() && i < 41; ++i) y += working[i] * kReferenceYbar[i];
    y /= sum;
    if (y <= kReferenceTiny)
      report(
          f, RuleId::SpectrumRejectedByReference, all,
          "Radiance's parser rejects this spectrum: its luminance test (raw values, paired "
          "with the wrong wavelengths unless the data start at 380 nm every 10 nm) gives {:.3g}, "
          "not above 1e-6",
          y);
  }

  void cct(FileId f, std::span<const Token> t) {
    const double temperature = number(f, t[1]);
    if (!(temperature > 0)) {
      report(f, RuleId::IllegalValue, t[1].range(), "temperature {} K is not above 0",
             word(f, t[1]));
      return;
    }
    if (temperature < kMinTemperature)
      report(f, RuleId::TemperatureRange, t[1].range(),
             "black body at {} K is below 1000 K: it emits almost no visible light, and Radiance's "
             "parser rejects it",
             word(f, t[1]));
    auto c = std::make_shared<ColorDef>();
    c->form = ColorDef::Form::Temperature;
    c->temperature = temperature;
    c->site = site(f, t[0]);
    set_color(std::move(c));
  }

  void cmix(FileId f, std::span<const Token> t) {
    auto c = std::make_shared<ColorDef>();
    c->form = ColorDef::Form::Mixture;
    c->site = site(f, t[0]);
    double total = 0;
    bool weight_warned = false, failed = false;
    const std::uint32_t current_color = current(NameKind::Color);
    for (std::size_t i = 1; i + 1 < t.size(); i += 2) {
      const double w = number(f, t[i]);
      total += w;
      if (w <= 0 && !weight_warned) {
        report(f, RuleId::MixWeight, t[i].range(), "mixture weight {} is {}", word(f, t[i]),
               w == 0 ? "zero: the colour contributes nothing" : "negative: it subtracts light");
        weight_warned = true;
      }
      const Token& name = t[i + 1];
      std::uint32_t v = resolve(NameKind::Color, word(f, name));
      if (v == kNone || m_.versions[v].unknown) {
        v = undefined(f, name, NameKind::Color, Role::Operand);
        failed = true;
      } else {
        use(v);
        value_read(NameKind::Color, m_.versions[v].value);
        c->parts.push_back({w, m_.colors[m_.versions[v].value]});
        if (i > 1 && v == current_color && current_color != kNone)
          report(f, RuleId::MixAliasing, name.range(),
                 "{} is the current colour and an operand after the first: Radiance's parser "
                 "overwrites it with the partial mixture before reading it",
                 mgf::quoted(word(f, name)));
      }
      note_reference(f, name, NameKind::Color, Role::Operand, v);
    }
    if (!(total > 0)) {
      report(f, RuleId::IllegalValue, {t[1].start(), t.back().end()},
             "mixture weights add up to {:g}; the total must be above 0", total);
      return;
    }
    if (!failed) set_color(std::move(c));
  }

  // ---- material ----

  void material_field(FileId f, std::span<const Token> t, Entity e) {
    const bool unknown = current_unknown(NameKind::Material);
    const std::uint32_t slot = current_value(NameKind::Material);
    value_read(NameKind::Material, slot);
    MaterialValue& m = m_.materials[slot];
    const double before = m.reflectance_sum();
    const Range args{t[1].start(), t.back().end()};
    const std::string_view kw = syntax::entity_spec(e).keyword;
    auto fraction = [&](double v, const Token& at) {
      if (v >= 0 && v <= 1) return true;
      report(f, RuleId::IllegalValue, at.range(), "`{}` value {} is outside 0..1", kw, word(f, at));
      return false;
    };
    auto current_color = [&]() {
      use(current(NameKind::Color));
      const std::uint32_t c = current_value(NameKind::Color);
      value_read(NameKind::Color, c);
      return m_.colors[c];
    };
    switch (e) {
      case Entity::Sides: {
        const double s = number(f, t[1]);
        if (s != 1 && s != 2) {
          report(f, RuleId::IllegalValue, t[1].range(), "`sides` must be 1 or 2, not {}",
                 word(f, t[1]));
          return;
        }
        m.sides = static_cast<int>(s);
        value_written(NameKind::Material, slot);
        return;
      }
      case Entity::Rd:
      case Entity::Td: {
        const double v = number(f, t[1]);
        if (!fraction(v, t[1])) return;
        (e == Entity::Rd ? m.rd : m.td) = v;
        (e == Entity::Rd ? m.rd_color : m.td_color) = current_color();
        break;
      }
      case Entity::Ed: {
        const double v = number(f, t[1]);
        if (!(v >= 0)) {
          report(f, RuleId::IllegalValue, t[1].range(), "emittance {} is negative", word(f, t[1]));
          return;
        }
        m.ed = v;
        m.ed_color = current_color();
        value_written(NameKind::Material, slot);
        return;
      }
      case Entity::Rs:
      case Entity::Ts: {
        const double rho = number(f, t[1]), alpha = number(f, t[2]);
        if (!fraction(rho, t[1])) return;
        if (!(alpha >= 0)) {
          report(f, RuleId::IllegalValue, t[2].range(), "roughness {} is negative", word(f, t[2]));
          return;
        }
        if (alpha > kUnusualRoughness)
          report(f, RuleId::UnusualRoughness, t[2].range(),
                 "roughness {} is above 0.2, which the specification calls unusual (it is an RMS "
                 "facet slope, not a Phong exponent or a percentage)",
                 word(f, t[2]));
        if (e == Entity::Rs) {
          m.rs = rho;
          m.alpha_r = alpha;
          m.rs_color = current_color();
        } else {
          m.ts = rho;
          m.alpha_t = alpha;
          m.ts_color = current_color();
        }
        break;
      }
      case Entity::Ir: {
        const double nr = number(f, t[1]), ni = number(f, t[2]);
        if (!(nr > kReferenceTiny)) {
          report(f, RuleId::IllegalValue, t[1].range(), "index of refraction {} is not above 0",
                 word(f, t[1]));
          return;
        }
        m.nr = nr;
        m.ni = ni;
        value_written(NameKind::Material, slot);
        return;
      }
      default:
        return;
    }
    value_written(NameKind::Material, slot);
    if (unknown) return;
    const double after = m.reflectance_sum();
    if (after > 1 + kEnergyTolerance && !(before > 1 + kEnergyTolerance))
      report(f, RuleId::ReflectanceExceedsOne, args,
             "rd + td + rs + ts is now {:g}, more than 1: the material reflects and transmits "
             "more light than it receives{}",
             after, m.ed > 0 ? " (mgf2rad skips this check for emitters)" : "");
    else if (after >= 1 - kEnergyTolerance && after <= 1 + kEnergyTolerance &&
             before < 1 - kEnergyTolerance)
      report(f, RuleId::ReflectanceReachesOne, args,
             "rd + td + rs + ts is now exactly 1; the specification asks for less than 1");
  }

  // ---- geometry ----

  std::uint32_t vertex_use(FileId f, const Token& t) {
    std::uint32_t v = resolve(NameKind::Vertex, word(f, t));
    if (v == kNone || m_.versions[v].unknown)
      v = undefined(f, t, NameKind::Vertex, Role::Geometry);
    else
      use(v);
    note_reference(f, t, NameKind::Vertex, Role::Geometry, v);
    return v;
  }

  const VertexValue* vertex_value(std::uint32_t v) {
    if (v == kNone || m_.versions[v].unknown) return nullptr;
    value_read(NameKind::Vertex, m_.versions[v].value);
    return &m_.vertices[m_.versions[v].value];
  }

  void geometry(FileId f, std::span<const Token> t, Entity e) {
    use(current(NameKind::Material));
    ++m_.stats.surfaces;
    m_.stats.surface_instances += instances_;
    has_geometry_[f] = true;
    set_geometry_flag(true);
    switch (e) {
      case Entity::Face:
      case Entity::FaceHoles:
        return face(f, t, e == Entity::FaceHoles);
      case Entity::Prism: {
        for (std::size_t i = 1; i + 1 < t.size(); ++i) vertex_use(f, t[i]);
        const double length = number(f, t.back());
        if (length == 0)
          report(f, RuleId::IllegalValue, t.back().range(), "prism length is 0");
        else if (std::abs(length) <= kReferenceTiny)
          tiny(f, t.back(), "prism length");
        return;
      }
      case Entity::Sphere: {
        vertex_use(f, t[1]);
        const double r = number(f, t[2]);
        if (r == 0)
          report(f, RuleId::IllegalValue, t[2].range(), "sphere radius is 0");
        else if (std::abs(r) <= kReferenceTiny)
          tiny(f, t[2], "sphere radius");
        return;
      }
      case Entity::Cyl:
      case Entity::Cone: {
        const std::uint32_t a = vertex_use(f, t[1]), b = vertex_use(f, t[3]);
        const double r1 = number(f, t[2]), r2 = e == Entity::Cyl ? r1 : number(f, t[4]);
        const Token& r2_token = e == Entity::Cyl ? t[2] : t[4];
        if (r1 == 0 && r2 == 0) {
          report(f, RuleId::IllegalValue, {t[2].start(), r2_token.end()}, "{}",
                 e == Entity::Cyl ? "cylinder radius is 0" : "both cone radii are 0");
          return;
        }
        if ((r1 < 0 && r2 > 0) || (r1 > 0 && r2 < 0)) {
          report(f, RuleId::IllegalValue, {t[2].start(), r2_token.end()},
                 "cone radii {} and {} have opposite signs", word(f, t[2]), word(f, r2_token));
          return;
        }
        for (const Token* r : {&t[2], &r2_token}) {
          const double v = number(f, *r);
          if (v != 0 && std::abs(v) <= kReferenceTiny) {
            tiny(f, *r, "radius");
            break;
          }
        }
        const VertexValue *va = vertex_value(a), *vb = vertex_value(b);
        if (va && vb) {
          const auto pa = m_.vertex_point(*va), pb = m_.vertex_point(*vb);
          m_.stats.numbers_parsed += 6;
          const std::array<double, 3> origin{0, 0, 0};
          if ((pa ? *pa : origin) == (pb ? *pb : origin))
            report(f, RuleId::IllegalValue, {t[1].start(), t[3].end()},
                   "the axis ends {} and {} are at the same point", mgf::quoted(word(f, t[1])),
                   mgf::quoted(word(f, t[3])));
        }
        return;
      }
      case Entity::Ring:
      case Entity::Torus: {
        const std::uint32_t c = vertex_use(f, t[1]);
        const double rmin = number(f, t[2]), rmax = number(f, t[3]);
        if (const VertexValue* vc = vertex_value(c)) {
          const auto n = m_.vertex_normal(*vc);
          m_.stats.numbers_parsed += 3;
          if (!n || (*n)[0] * (*n)[0] + (*n)[1] * (*n)[1] + (*n)[2] * (*n)[2] <= 1e-12)
            report(f, RuleId::IllegalValue, t[1].range(),
                   "{} centre {} has no normal, which gives the {}'s axis",
                   syntax::entity_spec(e).keyword, mgf::quoted(word(f, t[1])),
                   e == Entity::Ring ? "ring" : "torus");
        }
        const Range radii{t[2].start(), t[3].end()};
        if (e == Entity::Ring) {
          if (rmin < 0 || rmax <= rmin)
            report(f, RuleId::IllegalValue, radii,
                   "ring radii must satisfy 0 <= rmin < rmax; found rmin {} and rmax {}",
                   word(f, t[2]), word(f, t[3]));
        } else {
          const double sign = rmin != 0 ? (rmin > 0 ? 1 : -1) : (rmax > 0 ? 1 : rmax < 0 ? -1 : 0);
          if (sign == 0 || sign * (rmax - rmin) <= 0)
            report(
                f, RuleId::IllegalValue, radii,
                "torus radii {} and {} are impossible: use 0 <= rmin < rmax (outward normals) or "
                "rmax < rmin <= 0 (inward)",
                word(f, t[2]), word(f, t[3]));
        }
        return;
      }
      default:
        return;
    }
  }

  void tiny(FileId f, const Token& t, std::string_view what) {
    report(f, RuleId::TinyDimension, t.range(),
           "{} {} is at most 1e-6, which Radiance's parser rounds to 0 whatever the units", what,
           word(f, t));
  }

  void face(FileId f, std::span<const Token> t, bool holes) {
    std::size_t contour_start = 1;
    auto check_contour = [&](std::size_t end) {  // tokens [contour_start, end)
      for (std::size_t i = contour_start; i < end; ++i) {
        const std::size_t next = i + 1 < end ? i + 1 : contour_start;
        if (next != i && end - contour_start > 1 && word(f, t[i]) == word(f, t[next])) {
          report(f, RuleId::RepeatedVertex, t[next == contour_start ? i : next].range(),
                 "vertex {} follows itself{}: a zero-length edge", mgf::quoted(word(f, t[i])),
                 next == contour_start ? " (last and first)" : "");
          break;
        }
      }
    };
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (holes && word(f, t[i]).starts_with('-')) {
        check_contour(i);
        contour_start = i + 1;
        continue;
      }
      vertex_use(f, t[i]);
    }
    check_contour(t.size());
  }

  // ---- objects and transforms ----

  void open_object(FileId f, const Token& name) {
    std::uint32_t* prior = reused(f, Record::Object, name.offset);
    std::uint32_t node;
    if (prior && *prior) {
      node = *prior - 1;
    } else {
      node = static_cast<std::uint32_t>(m_.objects.size());
      ObjectNode o;
      o.name = word(f, name);
      o.opened = site(f, name);
      o.parent = innermost_object_;
      if (o.parent != kNone) m_.objects[o.parent].children.push_back(node);
      m_.objects.push_back(std::move(o));
      if (prior) *prior = node + 1;
    }
    scopes_.push_back({true, site(f, name), node, 1, false});
    innermost_object_ = node;
  }

  void close_scope(FileId f, const Token& keyword, bool object) {
    const std::size_t base = frames_.back().scope_base;
    const std::string_view what = object ? "object" : "transform";
    std::size_t match = scopes_.size();
    while (match > base && scopes_[match - 1].is_object != object) --match;
    if (match == base) {
      // The same finding whichever include reads the file (see close_file_scopes()).
      report(f, RuleId::UnmatchedClose, keyword.range(), "no {} is open in this file{}", what,
             inside_include()
                 ? fmt::format("; an included file cannot close the including file's "
                               "{0}s{1}",
                               what, object ? "" : " (Radiance's parser loops forever then)")
                 : std::string());
      return;
    }
    const Scope s = scopes_[match - 1];
    if (match != scopes_.size()) {
      const Scope& inner = scopes_.back();
      if (Diagnostic* d = report(
              f, RuleId::OverlappingContexts, keyword.range(),
              "this closes the {} opened at line {} while the {} opened inside it at line {} is "
              "still open: scopes must nest, not overlap",
              what, s.at.line + 1, inner.is_object ? "object" : "transform", inner.at.line + 1))
        d->related.push_back({m_.files[inner.at.file].path, inner.at.range(), "opened here"});
    }
    scopes_.erase(scopes_.begin() + static_cast<std::ptrdiff_t>(match - 1));
    if (object) {
      m_.objects[s.object].closed = site(f, keyword);
      restore_innermost_object();
    } else {
      recompute_instances();
    }
  }

  void restore_innermost_object() {
    innermost_object_ = kNone;
    for (std::size_t i = scopes_.size(); i-- > 0;)
      if (scopes_[i].is_object) {
        innermost_object_ = scopes_[i].object;
        break;
      }
  }

  // The product of the open arrays, recomputed (dividing would lose saturation).
  void recompute_instances() {
    bool saturated = false;
    std::uint64_t n = 1;
    for (const Scope& open : scopes_)
      if (!open.is_object) n = saturating_multiply(n, open.instances, saturated);
    instances_ = n;
  }

  // Pushes the transform given by t[first..]; for `i` and `ies` the scope belongs to the include.
  void open_transform(FileId f, std::span<const Token> t, std::size_t first, bool for_include,
                      bool allow_multiplier = false) {
    const std::span<const Token> words = t.subspan(first);
    std::vector<syntax::TransformStep> steps;
    DiagnosticSink dry(nullptr);
    syntax::parse_transform_words(words, m_.files[f].text, allow_multiplier, &steps, dry);
    std::uint64_t mine = 1;
    std::uint32_t dims = 0;
    bool saturated = false;
    std::string factors;
    for (const syntax::TransformStep& step : steps) {
      if (step.option != syntax::TransformOption::Array &&
          step.option != syntax::TransformOption::Iterate)
        continue;
      const Token& count_token = words[step.word + 1];
      const std::int64_t count = syntax::parse_integer(word(f, count_token)).value_or(1);
      const bool array = step.option == syntax::TransformOption::Array;
      if (count <= 0)
        report(f, RuleId::CountNotPositive, {words[step.word].start(), count_token.end()}, "{}",
               array ? fmt::format("`-a {}` makes no instances here; Radiance's parser makes one",
                                   count)
                     : fmt::format("`-i {}` applies the following options zero times (a negative "
                                   "count does not invert them)",
                                   count));
      if (!array) {
        if (count > static_cast<std::int64_t>(kManyInstances))
          report(
              f, RuleId::ManyInstances, {words[step.word].start(), count_token.end()},
              "`-i {}` repeats the following options {} times; Radiance's parser multiplies that "
              "many matrices",
              count, format_count(static_cast<std::uint64_t>(count)));
        continue;
      }
      ++dims;
      if (count > kReferenceMaxArrayCount)
        report(f, RuleId::ArrayCountWraps, count_token.range(),
               "array count {} exceeds 32767: Radiance's parser stores it in 16 bits and gets {}",
               count, static_cast<std::int16_t>(static_cast<std::uint16_t>(count)));
      const auto n = static_cast<std::uint64_t>(std::max<std::int64_t>(count, 1));
      mine = saturating_multiply(mine, n, saturated);
      factors += factors.empty() ? format_count(n) : " x " + format_count(n);
    }
    if (dims > kReferenceMaxArrayDims)
      report(f, RuleId::TooManyArrayDimensions, words.front().range(),
             "{} array dimensions in one transform; Radiance's parser supports at most 8 (and "
             "reports more as \"Out of memory\")",
             dims);
    if (dims > 0 && options_.from_stdin && f == m_.main_file && !stdin_array_warned_) {
      stdin_array_warned_ = true;
      report(f, RuleId::ArrayFromStdin, t[0].range(),
             "arrays need a seekable file: read from standard input, Radiance's parser makes the "
             "first instance and then fails");
    }
    const std::uint64_t outer = instances_;
    instances_ = saturating_multiply(instances_, mine, saturated);
    if (dims > 0 && instances_ > kManyInstances && outer <= kManyInstances)
      report(
          f, RuleId::ManyInstances, t[0].range(),
          "this array makes {}{} instances ({}{}); Radiance's parser re-reads the enclosed lines "
          "once per instance",
          saturated ? "more than " : "", format_count(instances_), factors,
          outer > 1 ? fmt::format(", inside {} enclosing instances", format_count(outer)) : "");
    const std::string_view text = m_.files[f].text;
    std::uint32_t* prior = reused(f, Record::Transform, t[0].offset);
    if (prior && *prior) {
      scopes_.push_back({false, site(f, t[0]), kNone, mine, for_include});
      return;
    }
    if (prior) *prior = static_cast<std::uint32_t>(m_.transforms.size()) + 1;
    m_.transforms.push_back(
        {site(f, t[0]),
         text.substr(words.front().offset,
                     words.back().offset + words.back().length - words.front().offset),
         mine, dims, saturated});
    scopes_.push_back({false, site(f, t[0]), kNone, mine, for_include});
  }

  // ---- includes ----

  std::string resolve_path(FileId f, std::string_view written) const {
    if (!written.empty() && written[0] == '/') return std::string(written);
    return std::string(directory_of(m_.files[f].path)) + std::string(written);
  }

  void check_path(FileId f, const Token& t, const std::string& resolved) {
    const std::string_view w = word(f, t);
    if (!w.empty() && w[0] == '/')
      report(f, RuleId::AbsoluteIncludePath, t.range(),
             "absolute path {}: the specification requires paths relative to this file",
             mgf::quoted(w));
    if (w.find('\\') != std::string_view::npos ||
        (w.size() >= 2 && w[1] == ':' && std::isalpha(static_cast<unsigned char>(w[0]))))
      report(f, RuleId::IncludePathSeparator, t.range(),
             "path {} uses {}; MGF paths use `/` and no drive letters", mgf::quoted(w),
             w.find('\\') != std::string_view::npos ? "backslashes" : "a drive letter");
    if (resolved.size() >= kReferencePathBuffer)
      report(
          f, RuleId::LongIncludePath, t.range(),
          "the resolved path is {} bytes long; Radiance's parser overflows its 96-byte file name "
          "buffer with it",
          resolved.size());
  }

  void include(FileId f, std::span<const Token> t) {
    const Token& path_token = t[1];
    const std::string resolved = resolve_path(f, word(f, path_token));
    check_path(f, path_token, resolved);
    std::uint32_t* prior = reused(f, Record::Include, path_token.offset);
    std::uint32_t record_index;
    if (prior && *prior) {
      record_index = *prior - 1;
    } else {
      record_index = static_cast<std::uint32_t>(m_.includes.size());
      m_.includes.push_back({site(f, path_token), f, kNone, resolved, t.size() > 2});
      if (prior) *prior = record_index + 1;
    }
    if (frames_.size() > options_.max_include_depth) {
      failed_include(f, report(f, RuleId::IncludeTooDeep, path_token.range(),
                               "includes are nested more than {} deep here; not following {}",
                               options_.max_include_depth, mgf::quoted(word(f, path_token))));
      return;
    }
    std::string error;
    const LoadedFile* loaded = files_.load(resolved, error);
    // Not beside the including file: try the configured search directories, in order (relative
    // paths only; Options::include_path).
    const std::string_view written = word(f, path_token);
    if (!loaded && !written.empty() && written[0] != '/')
      for (const std::string& dir : options_.include_path) {
        std::string ignored;
        std::string candidate = dir.empty() || dir.back() == '/' ? dir : dir + '/';
        candidate += written;
        if ((loaded = files_.load(candidate, ignored))) {
          m_.includes[record_index].resolved = candidate;
          break;
        }
      }
    if (!loaded) {
      if (!options_.include_path.empty() && !written.empty() && written[0] != '/')
        error += fmt::format(" (also searched {} include director{})", options_.include_path.size(),
                             options_.include_path.size() == 1 ? "y" : "ies");
      failed_include(f, report(f, RuleId::IncludeNotFound, path_token.range(),
                               "cannot read {}{}: {}", mgf::quoted(word(f, path_token)),
                               resolved != word(f, path_token)
                                   ? fmt::format(" (resolved as {})", mgf::quoted(resolved, 200))
                                   : std::string(),
                               error));
      return;
    }
    for (const Frame& fr : frames_)
      if (m_.files[fr.file].key == loaded->key) {
        // The include chain (the cycle's path) is added as related locations by report().
        failed_include(f,
                       report(f, RuleId::IncludeCycle, path_token.range(),
                              "{} includes itself{}; not following it", mgf::quoted(resolved, 200),
                              fr.file == f ? "" : " through the files that include this one"));
        return;
      }
    FileId target;
    const auto known = file_by_key_.find(loaded->key);
    if (known != file_by_key_.end()) {
      target = known->second;
    } else {
      // Messages show the path normalised (`a/./../b` as `b`); the reference's own, textual
      // resolution is kept in the include record for the path-length check.
      target = add_file(std::filesystem::path(m_.includes[record_index].resolved)
                            .lexically_normal()
                            .generic_string(),
                        loaded->key, loaded->text, preloading_);
    }
    m_.includes[record_index].to = target;
    if (t.size() > 2) open_transform(f, t, 2, true);
    const std::uint64_t events_before = error_events_[target];
    if (!(options_.memoize_includes && !options_.stop_file && replay(target))) {
      note_included(target, 0);
      const bool summarise = options_.memoize_includes && !options_.stop_file;
      if (summarise) begin_recording(target);
      read_file(target, record_index);
      if (summarise) end_recording(target);
    }
    if (t.size() > 2 && !scopes_.empty() && scopes_.back().include_transform) {
      scopes_.pop_back();
      recompute_instances();
    }
    if (error_events_[target] > events_before) {
      const std::size_t errors = m_.error_count(target);
      const Diagnostic* first = nullptr;
      for (const Diagnostic& d : m_.diagnostics[target])
        if (d.severity == Severity::Error) {
          first = &d;
          break;
        }
      if (Diagnostic* d = report(f, RuleId::IncludeHasErrors, path_token.range(),
                                 "included file {} has {} error{}",
                                 mgf::quoted(word(f, path_token)), errors, errors == 1 ? "" : "s");
          d && first)
        d->related.push_back({m_.files[target].path, first->range, first->message});
    }
  }

  // From now on, undefined names are probably the failed include's: they are not reported one by
  // one; the include's diagnostic `d` lists them at the end.
  void failed_include(FileId f, const Diagnostic* d) {
    not_replayable();  // whether an include fails depends on where it is read from
    if (failed_include_ != kNone) return;
    failed_include_ = 1;
    failed_include_file_ = f;
    failed_include_diagnostic_ = d ? static_cast<std::size_t>(d - m_.diagnostics[f].data()) : kNone;
  }

  void ies(FileId f, std::span<const Token> t) {
    const Token& path_token = t[1];
    const std::string resolved = resolve_path(f, word(f, path_token));
    check_path(f, path_token, resolved);
    ++m_.stats.surfaces;
    m_.stats.surface_instances += instances_;
    if (t.size() > 2) {
      open_transform(f, t, 2, true, true);
      scopes_.pop_back();
      recompute_instances();
    }
    std::string error;
    const LoadedFile* loaded = files_.load(resolved, error);
    if (!loaded) {
      report(f, RuleId::InvalidIes, path_token.range(), "cannot read photometry file {}: {}",
             mgf::quoted(word(f, path_token)), error);
      return;
    }
    if (auto problem = check_ies(loaded->text))
      report(f, RuleId::InvalidIes, path_token.range(), "{}: {}", mgf::quoted(word(f, path_token)),
             *problem);
  }

  Model& m_;
  FileSource& files_;
  const Options& options_;
  NameTable tables_[kNameKinds];
  std::uint32_t current_[kNameKinds] = {kNone, kNone, kNone};
  std::vector<Scope> scopes_;
  std::vector<Frame> frames_;
  std::uint32_t innermost_object_ = kNone;
  std::uint64_t instances_ = 1;  // product of the open arrays
  bool geometry_since_vertex_ = false;
  bool preloading_ = false;
  bool stopped_ = false;
  bool stdin_array_warned_ = false;

  std::vector<std::uint32_t> visits_;  // per file: how often it was read
  // Per file: errors found, counting repeats on every read (the findings themselves are kept
  // once), so that each include can tell whether reading the file failed this time.
  std::vector<std::uint64_t> error_events_;
  std::vector<std::unordered_set<std::uint64_t>> seen_;  // per file: findings already reported
  std::vector<bool> has_geometry_;                       // per file
  std::unordered_map<FileId, std::unordered_map<std::uint64_t, std::uint32_t>> records_;

  // Include summaries (see "include summaries" above). Epochs order every change of a binding,
  // a value, a current context or the point-after-geometry flag.
  struct Recorder {
    std::uint64_t start;  // epoch when the visit began
    std::uint64_t instances;
    Statistics stats;            // at the start
    std::uint64_t error_events;  // of the file, at the start
    bool replayable = true;
    std::unordered_map<std::uint32_t, std::uint32_t> bindings_in;  // symbol -> latest at entry
    std::unordered_map<std::uint64_t, std::uint64_t> values_in;    // kind/slot -> epoch at entry
    std::uint32_t current_in[kNameKinds] = {kNone, kNone, kNone};
    bool current_read[kNameKinds] = {};
    bool current_written[kNameKinds] = {};
    bool unnamed_written[kNameKinds] = {};
    int flag_in = -1;  // -1: not read before written
    bool flag_written = false;
    std::unordered_set<std::uint32_t> bound;  // symbols (re)bound during the visit
    std::unordered_set<FileId> included;      // files read (or replayed) during the visit
    std::vector<std::pair<NameKind, std::string_view>>
        absent_in;          // names a definition found absent
    std::size_t depth = 0;  // deepest include nesting below the file
  };
  struct Summary {
    std::uint64_t instances;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> bindings_in;
    std::vector<std::pair<std::uint64_t, std::uint64_t>> values_in;
    std::uint32_t current_in[kNameKinds];
    bool current_read[kNameKinds];
    int flag_in;
    struct Out {
      std::uint32_t symbol, version;
      std::uint64_t value_epoch;  // the version's value must be untouched since
    };
    std::vector<Out> bindings_out;
    bool current_written[kNameKinds];
    std::uint32_t current_out[kNameKinds];
    bool unnamed_written[kNameKinds];
    Color unnamed_color;
    MaterialValue unnamed_material;
    VertexValue unnamed_vertex;
    bool flag_written;
    bool flag_out;
    Statistics delta;
    std::uint64_t error_events;    // of the file itself, during the read
    std::vector<FileId> included;  // a replay is invalid if one of these is being read (a cycle)
    std::vector<std::pair<NameKind, std::string_view>> absent_in;
    std::size_t depth;  // ... or if their nesting would exceed the depth limit
  };
  std::uint64_t epoch_ = 0;
  std::vector<std::uint64_t> bind_epoch_;               // per symbol
  std::vector<std::uint64_t> value_epoch_[kNameKinds];  // per value slot
  std::uint64_t current_epoch_[kNameKinds] = {};
  std::uint64_t flag_epoch_ = 0;
  std::vector<Recorder> recorders_;  // one per include being read
  std::unordered_map<FileId, Summary> summaries_;
  std::unordered_map<std::string, FileId> file_by_key_;

  struct UndefinedReport {
    FileId file;        // kNone when suppressed after a failed include
    std::size_t index;  // in m_.diagnostics[file]
    std::size_t more;   // further uses seen
  };
  std::unordered_map<std::uint32_t, UndefinedReport> undefined_reports_;  // by unknown version
  std::uint32_t failed_include_ = kNone;  // first include that could not be read
  FileId failed_include_file_ = kNone;
  std::size_t failed_include_diagnostic_ = kNone;
  std::vector<std::string> suppressed_names_;
};

void Interpreter::finish() {
  for (int k = 0; k < kNameKinds; ++k) m_.current[k] = current_[k];
  m_.stopped = stopped_;
  if (stopped_) return;
  // Unused definitions: superseded versions were already reported as redefined-before-use.
  for (const Version& v : m_.versions) {
    if (v.unknown || v.preloaded || v.uses > 0 || !v.defined.valid()) continue;
    if (m_.symbols[v.symbol].latest != static_cast<std::uint32_t>(&v - m_.versions.data()))
      continue;
    if (v.kind != NameKind::Vertex && !has_geometry_[v.defined.file]) continue;
    const FileId f = v.defined.file;
    const std::string_view name = m_.symbols[v.symbol].name;
    std::string message =
        fmt::format("{} {} is defined but never used", kind_noun(v.kind), mgf::quoted(name));
    const std::uint64_t key = (std::uint64_t{v.defined.offset} << 20) ^
                              (static_cast<std::uint64_t>(RuleId::UnusedDefinition) << 4);
    if (!seen_[f].insert(key).second) continue;
    m_.diagnostics[f].push_back(
        make_diagnostic(RuleId::UnusedDefinition, v.defined.range(), std::move(message)));
  }
  // An undefined name that is defined later: say so.
  for (const auto& [version, rep] : undefined_reports_) {
    if (rep.file == kNone) continue;
    const Symbol& s = m_.symbols[m_.versions[version].symbol];
    for (std::uint32_t v = s.latest; v != kNone && v != version; v = m_.versions[v].previous)
      if (!m_.versions[v].unknown && m_.versions[v].previous == version) {
        Diagnostic& d = m_.diagnostics[rep.file][rep.index];
        d.message += "; it is defined only later, and names must be defined before they are used";
        d.related.insert(d.related.begin(),
                         {m_.files[m_.versions[v].defined.file].path,
                          m_.versions[v].defined.range(), "defined here, later"});
        break;
      }
  }
  // Names left undefined after a failed include probably came from it.
  if (!suppressed_names_.empty() && failed_include_diagnostic_ != kNone) {
    Diagnostic& d = m_.diagnostics[failed_include_file_][failed_include_diagnostic_];
    std::string names;
    for (std::size_t i = 0; i < suppressed_names_.size() && i < 5; ++i)
      names += (i ? ", " : "") + mgf::quoted(suppressed_names_[i]);
    d.message += fmt::format(
        "; {} name{} used afterwards {} undefined and probably come{} from it "
        "({}{}), so {} not reported",
        suppressed_names_.size(), suppressed_names_.size() == 1 ? "" : "s",
        suppressed_names_.size() == 1 ? "is" : "are", suppressed_names_.size() == 1 ? "s" : "",
        names, suppressed_names_.size() > 5 ? ", ..." : "",
        suppressed_names_.size() == 1 ? "it is" : "they are");
  }
  for (auto& list : m_.diagnostics)
    std::stable_sort(list.begin(), list.end(), [](const Diagnostic& a, const Diagnostic& b) {
      return a.range.start.offset < b.range.start.offset;
    });
}

}  // namespace

Model analyze(const std::string& path, std::string_view text, FileSource& files,
              const Options& options) {
  Model m;
  Interpreter in(m, files, options);
  for (const std::string& p : options.preload) {
    std::string error;
    const LoadedFile* loaded = files.load(p, error);
    if (!loaded) {
      m.problems.push_back(fmt::format("{}: cannot read preload file: {}", p, error));
      continue;
    }
    if (in.knows_file(loaded->key)) continue;
    in.run_top_level(p, loaded->text, loaded->key, true);
  }
  in.run_top_level(path, text, options.main_key.empty() ? path : options.main_key, false);
  in.finish();
  return m;
}

}  // namespace mgf::model
