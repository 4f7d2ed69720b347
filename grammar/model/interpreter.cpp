// The fold behind model::analyze(): one pass over the logical lines in reading order, entering
// includes where they occur. Each entity's handler checks what the reference parser checks (and
// the warnings a careful user wants), then updates the state. A failing entity leaves the state
// as it was; the fold itself never stops.
#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <system_error>
#include <thread>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "grammar/color/color.hpp"
#include "grammar/geometry/face.hpp"
#include "grammar/geometry/holes.hpp"
#include "grammar/geometry/predicates.hpp"
#include "grammar/geometry/primitives.hpp"
#include "grammar/geometry/xf_steps.hpp"
#include "grammar/model/face_check_thread.hpp"
#include "grammar/model/face_checks.hpp"
#include "grammar/model/huge_pages.hpp"
#include "grammar/model/ies.hpp"
#include "grammar/model/model.hpp"
#include "grammar/model/name_table.hpp"
#include "grammar/model/page_warmer.hpp"
#include "grammar/model/queries.hpp"
#include "grammar/numerics/error_free.hpp"
#include "grammar/numerics/work_counters.hpp"
#include "grammar/quoted.hpp"
#include "grammar/swar.hpp"
#include "grammar/syntax/line_check.hpp"
#include "grammar/syntax/scanner.hpp"
#include "grammar/syntax/transform_words.hpp"
#include "grammar/syntax/word_class.hpp"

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
constexpr double kReferenceTiny = 1e-6;  // FTINY: the reference rounds smaller radii to 0

// A radius as Radiance's parser takes it: of magnitude at most 1e-6, 0 (REFERENCE.md §7.5).
double reference_rounded(double r) {
  return std::abs(r) <= kReferenceTiny ? 0.0 : r;
}

// A radius that Radiance's converters hand to their cones, as the cone reads it: written with 12
// digits, read back and rounded (REFERENCE.md §8.4).
double converted_radius(double r) {
  char text[32];
  const auto written = std::to_chars(text, text + sizeof text, r, std::chars_format::general, 12);
  double read = r;
  std::from_chars(text, written.ptr, read);
  return reference_rounded(read);
}

constexpr int kConverterBands = 5;  // N, the bands per quadrant of Radiance's converters
double band_angle(int i) {
  return i * (std::numbers::pi / 2) / kConverterBands;
}

// Whether Radiance's sphere converter rejects a sphere of radius `r`: its polar cones have radii 0
// and r·sin(π/(2N)), which both round to 0 up to about 3.236e-6.
bool sphere_cones_vanish(double r) {
  return std::abs(r) <= 4 * kReferenceTiny &&
         converted_radius(std::abs(r) * std::sin(band_angle(1))) == 0;
}

// Whether Radiance's torus converter rejects the torus: it makes it of 4N cones, outer half
// radii R + a·sin θ from R, inner half -R - a·sin θ from -R (R and a from rmin rounded), and a
// cone whose two radii both round to 0 is illegal (tiny tori, and horn tori up to about 4e-5).
bool torus_cones_vanish(double rmin, double rmax) {
  const double q = reference_rounded(rmin), a = (rmax - q) / 2, big_r = (q + rmax) / 2;
  double rho = converted_radius(big_r);
  for (int i = 1; i <= 4 * kConverterBands; ++i) {
    const bool inner = i > 2 * kConverterBands;
    if (i == 2 * kConverterBands + 1) rho = converted_radius(-big_r);
    const double next = converted_radius(inner ? -big_r - a * std::sin(band_angle(i))
                                               : big_r + a * std::sin(band_angle(i)));
    if (rho == 0 && next == 0) return true;
    rho = next;
  }
  return false;
}
constexpr double kEnergyTolerance = 1e-9;  // "exactly 1" allowing for decimal input
// mgf2rad checks the energy sum only of materials that are not emitters, which it takes to be
// those with ed at most 0.1 (REFERENCE.md §6.2).
constexpr double kEmitterEd = 0.1;
constexpr double kUnusualRoughness = 0.2;             // the specification's "unusual" bound
constexpr double kMinTemperature = 1000;              // the reference's floor for cct
constexpr double kMaxTemperature = 1e6;               // above, the locus has converged to its limit
constexpr std::uint64_t kManyInstances = 1'000'000;   // beyond this the reference takes minutes
constexpr std::size_t kReferenceMaxArrayDims = 8;     // XF_MAXDIM
constexpr std::size_t kReferencePathBuffer = 96;      // MG_FCTXT.fname
constexpr std::size_t kSuggestionScanLimit = 50'000;  // names scanned for "did you mean"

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

using Epoch = std::uint32_t;  // orders changes for include summaries

// What every instance of the arrays in force at a transform can reach, composed with the
// enclosing ones (XfProgram::Bounds along the chain): binary logarithms of the world's scale
// range and of a bound on its translation's length, and whether some transform of the chain
// leaves the range while an instance of it is built.
struct ChainBounds {
  double scale_lo = 0, scale_hi = 0;
  double offset = -std::numeric_limits<double>::infinity();
  bool partial_out = false;
  bool partial_overflow = false;  // ... above the range (else below)

  // Far inside the range, with room for the instances' own arithmetic: no instance can leave it.
  bool far_inside() const {
    return !partial_out && scale_hi < 1000 && scale_lo > -1000 && offset < 1016;
  }
  friend bool operator==(const ChainBounds&, const ChainBounds&) = default;
};

// Open objects and open transforms are two stacks, as in Radiance's parser: `o` closes the
// innermost object and `xf` the innermost transform, whatever was opened after it (MGF304 says
// when something was), so a close costs the same however the two interleave. The order of
// opening, which the overlap finding and the closes at the end of a file need, is `opened`.
struct ObjectScope {
  Site at;                       // the object's name
  std::uint32_t object = kNone;  // ObjectNode index
  std::uint64_t opened = 0;      // Interpreter::scopes_opened_ when it was opened
};

// An open transform.
struct Scope {
  Site at;                      // the opening keyword
  std::uint64_t opened = 0;     // as ObjectScope::opened
  std::uint64_t instances = 1;  // instances this transform makes
  // The product of `instances` of this scope and every one below it (saturating): what
  // Interpreter::instances_ is while this is the innermost transform.
  std::uint64_t instances_here = 1;
  static constexpr std::size_t kNoScope = static_cast<std::size_t>(-1);
  bool include_transform = false;  // pushed by `i file xform`, popped at the end of that file
  // Transforms: the numeric context (null with geometry checks off, or when `opaque`), the
  // TransformRecord, whether its words were malformed (so the world is unknown, here and inside),
  // and whether its world has been checked (MGF314 is reported once, when first needed).
  std::shared_ptr<const geometry::TransformContext> context;
  std::uint32_t record = kNone;
  bool opaque = false;
  bool world_checked = false;
  // The last instance of the arrays in force (null: none), made once (last_of()); whether it
  // has been checked; and what check_worlds() found of the scopes up to this one.
  std::shared_ptr<const geometry::TransformContext> last;
  bool last_built = false;
  bool last_checked = false;
  bool chain_valid = true, chain_last_valid = true;
  // What every instance of the arrays in force can reach (bounds_of(), from the enclosing
  // transform scope's and this one's XfProgram::bounds()), made once; and whether no transform
  // of the chain has reported an instance between its first and its last.
  ChainBounds bounds;
  bool bounds_built = false;
  bool chain_between_valid = true;
  // An array that makes more than one instance, whose body Radiance's parser reads again for
  // each: its number among such arrays (0: not one) and where its body's definitions begin in
  // Interpreter::body_definitions_ (see close_reread()).
  std::uint32_t reread = 0;
  std::size_t reread_from = 0;
};

struct Frame {
  FileId file;
  std::size_t scope_base;         // transforms below this are the including files'
  std::size_t object_base;        // ... and objects
  std::uint32_t include = kNone;  // IncludeRecord index; kNone for a top-level file
};

// What the numeric geometry checks of one include visit took from the world transform around it,
// in world space. A summary of the visit may be replayed under another world only if none of its
// findings can differ there: the similarity-invariant checks (planarity, degeneracy, incidence)
// cannot, and the magnitude checks (MGF314 range, MGF317 collapse) are proved unaffected from
// these bounds, or the file is read again.
struct WorldUse {
  bool geometry = false;   // geometric entities or transforms were read with geometry checks on
  bool sensitive = false;  // a finding depended on the world (range or collapse)
  double magnitude = 0;    // largest world coordinate or translation seen
  double feature = std::numeric_limits<double>::infinity();        // smallest feature tested
  double log2_scale_lo = std::numeric_limits<double>::infinity();  // world scales built
  double log2_scale_hi = -std::numeric_limits<double>::infinity();
  // What the arrays checked inside can reach in all their instances (ChainBounds, including the
  // world around): their scale range and the bound on their translations.
  double between_lo = std::numeric_limits<double>::infinity();
  double between_hi = -std::numeric_limits<double>::infinity();
  double between_offset = -std::numeric_limits<double>::infinity();

  void merge(const WorldUse& o) {
    geometry |= o.geometry;
    sensitive |= o.sensitive;
    magnitude = std::fmax(magnitude, o.magnitude);
    feature = std::fmin(feature, o.feature);
    log2_scale_lo = std::fmin(log2_scale_lo, o.log2_scale_lo);
    log2_scale_hi = std::fmax(log2_scale_hi, o.log2_scale_hi);
    between_lo = std::fmin(between_lo, o.between_lo);
    between_hi = std::fmax(between_hi, o.between_hi);
    between_offset = std::fmax(between_offset, o.between_offset);
  }
};

// The world a visit began in: unknown (no numeric checks inside), or a valid transform
// (identity outside any transform).
struct WorldAtEntry {
  bool unknown = false;
  geometry::Transform transform;
  // The last instance of the arrays in force (each at its last count), when there are any, and
  // what their instances between can reach: the checks inside depend on them too (MGF314's
  // last-instance and between halves).
  bool arrays = false;
  geometry::Transform last;
  ChainBounds between;
};

class Interpreter final : private FindingSink {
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
    reading_main_ = !preloaded;
    read_file(f, kNone);
    preloading_ = false;
    if (!preloaded && !stopped_) m_.main_interpreted_end = static_cast<std::uint32_t>(text.size());
  }

  void finish();

  bool knows_file(const std::string& key) const { return file_by_key_.count(key) > 0; }

  // Reserves room for the names a text of `bytes` may define (one per 64 bytes is generous for
  // real files: converter output defines one vertex per ~120 bytes). Reserved but untouched
  // memory costs nothing, and the tables then never copy themselves while growing.
  void reserve(std::size_t bytes) {
    const std::size_t n = bytes / 64 + 64;
    m_.versions.reserve(n);
    m_.symbols.reserve(n);
    m_.vertices.reserve(n);
    bind_epoch_.reserve(n);
    value_epoch_[index_of(NameKind::Vertex)].reserve(n);
    advise_huge_pages(m_.versions);
    advise_huge_pages(m_.symbols);
    advise_huge_pages(m_.vertices);
    advise_huge_pages(bind_epoch_);
    advise_huge_pages(value_epoch_[index_of(NameKind::Vertex)]);
    if (options_.warm_pages && bytes >= kWarmFromBytes && PageWarmer::supported())
      warmer_ = std::make_unique<PageWarmer>(kWarmedArrays, kWarmLead);
  }

 private:
  // ---- fresh memory -----------------------------------------------------------------------------

  // A large main file grows the arrays reserve() made front to back, by tens of megabytes; a
  // second core faults their pages in just ahead of the fold (page_warmer.hpp). Below a few
  // megabytes the thread would cost more than the faults.
  static constexpr std::size_t kWarmFromBytes = std::size_t{8} << 20;
  static constexpr std::size_t kWarmedVectors = 5;                 // for_each_warmed_array()'s
  static constexpr std::size_t kReferencesTrack = kWarmedVectors;  // the references' next chunk
  static constexpr std::size_t kWarmedArrays = kWarmedVectors + 1;
  static constexpr std::size_t kWarmLead = std::size_t{256} << 10;
  static constexpr std::uint32_t kWarmEveryLines = 1024;

  // Tells the warmer how far the fold has filled each array (it may have moved, if the file
  // defines more names than reserve() allowed for).
  void report_to_warmer() {
    for_each_warmed_array([&](std::size_t i, const void* base, std::size_t capacity,
                              std::size_t used) { warmer_->advance(i, base, capacity, used); });
    // After their first chunk (a vector, which grows as vectors do), the references grow a huge
    // page at a time: past the middle of one, the next is made and warmed whole (with huge
    // pages, its first element would fault it in whole anyway). Only a prefetch: without memory
    // for it, the chunk is made when needed, as without a warmer.
    using References = decltype(m_.references);
    if (m_.references.size() % References::kChunk > References::kChunk / 2) try {
        if (const void* next = m_.references.next_chunk())
          warmer_->advance(kReferencesTrack, next, References::kChunk * sizeof(Reference), 0);
      } catch (const std::bad_alloc&) {
      }
  }

  // Calls f(track, base, capacity bytes, used bytes) for each array the warmer follows ahead.
  template <typename F>
  void for_each_warmed_array(const F& f) {
    std::size_t i = 0;
    const auto track = [&](const auto& v) {
      const std::size_t element = sizeof(*v.data());
      f(i++, v.data(), v.capacity() * element, v.size() * element);
    };
    const auto arrays = std::tie(m_.versions, m_.symbols, m_.vertices, bind_epoch_,
                                 value_epoch_[index_of(NameKind::Vertex)]);
    static_assert(std::tuple_size_v<decltype(arrays)> == kWarmedVectors);
    std::apply([&](const auto&... v) { (track(v), ...); }, arrays);
  }

  // Stops the warmer and gives back what is resident beyond what the fold used: each array's
  // pages past its last element (what the warmer populated ahead, and the rest of the huge page
  // the last element is in), and a references chunk made ahead that the fold never reached.
  // (A buffer an array left behind when it grew is not tracked any more: what the warmer
  // populated of it before it saw the move stays with whoever has that memory now.)
  void finish_warming() {
    if (!warmer_) return;
    warmer_->stop();
    m_.warmed_bytes = warmer_->populated_bytes();
    for_each_warmed_array([&](std::size_t i, const void* base, std::size_t capacity,
                              std::size_t used) { warmer_->trim(i, base, capacity, used); });
    m_.references.release_spare();
    warmer_.reset();
  }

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
    m_.files.push_back({path, key, text, preloaded, false});
    m_.diagnostics.emplace_back();
    visits_.push_back(0);
    error_events_.push_back(0);
    seen_.emplace_back();
    if (!key.empty()) file_by_key_.emplace(key, id);
    return id;
  }

  // The include chain of the innermost file, as related locations.
  void add_chain(Diagnostic& d) const {
    for (std::size_t i = frames_.size(); i-- > 1;) {
      const IncludeRecord& inc = m_.includes[frames_[i].include];
      d.related.push_back(
          {m_.files[inc.from].path, inc.at.range(), std::string(kIncludedFromHere)});
    }
  }

  bool inside_include() const { return frames_.size() > 1 && frames_.back().include != kNone; }

  // Reports a finding in file `f`, once per (place, rule, message) however often the file is
  // read. Returns the stored diagnostic, or nullptr if it was a repeat or past the rule's cap in
  // this file (then it is only counted, and never formatted).
  template <typename... Args>
  Diagnostic* report(FileId f, RuleId rule, Range range, fmt::format_string<Args...> format,
                     Args&&... args) {
    const auto message = [&] {
      return fmt::vformat(fmt::string_view(format), fmt::make_format_args(args...));
    };
    Overflow& o = overflow_[{f, rule}];
    if (capped(o.kept)) {
      count_once_past_cap(f, rule, range, o,
                          read_once(f) ? 0 : message_key(rule, range, message()));
      return nullptr;
    }
    Diagnostic* d = store_message(f, rule, range, message(), false);
    if (d) ++o.kept;
    return d;
  }
  // Once per (place, rule) whatever the message: for the numeric geometry findings
  // (face_checks.hpp), whose numbers differ in the last digits between reads of an include under
  // different transforms. The first read's finding stands (the same read whether later ones are
  // replayed or not).
  //
  // These rules can fire on every face of a big mesh (a terrain of warped quads). Past the cap,
  // nothing is formatted for them (wants() says so to the checks).
  void report_once_now(FileId f, RuleId rule, Range range, std::string message) {
    Overflow& o = overflow_[{f, rule}];
    if (capped(o.kept)) {
      count_once_past_cap(f, rule, range, o, place_key(rule, range));
      return;
    }
    if (store_message(f, rule, range, std::move(message), true)) ++o.kept;
  }
  // A finding past the cap of its rule in `f` is counted once, as a listed one is stored once:
  // `key` is what store_message() would key it by. The main file is read once, so its findings
  // need no key (a flood of them costs no memory). As an error a finding counts on every read,
  // as the listed ones do (an include line says whether its read found errors).
  void count_once_past_cap(FileId f, RuleId rule, Range range, auto& o,
                           std::uint64_t key) {  // o: an Overflow
    if (rule_info(rule).default_severity == Severity::Error) ++error_events_[f];
    if (read_once(f) || seen_[f].insert(key).second) count_past_cap(f, rule, range, o);
  }
  bool read_once(FileId f) const { return reading_main_ && f == m_.main_file; }
  // Counts a finding of `rule` past its cap in file `f`, unless Options::filter hides it: the
  // first one counted becomes the summary (its message is written at the end), and the
  // summary's count follows as they come, so that Model::error_count() is right at any time (an
  // include's MGF308 asks mid-fold). Returns the summary, or nullptr for a hidden finding.
  Diagnostic* count_past_cap(FileId f, RuleId rule, Range range, auto& o) {  // o: an Overflow
    if (hidden(f, rule, range)) return nullptr;
    if (o.more++ == 0) {
      m_.diagnostics[f].push_back(make_diagnostic(rule, range, std::string()));
      o.summary = m_.diagnostics[f].size() - 1;
      if (inside_include() && frames_.back().file == f) add_chain(m_.diagnostics[f].back());
    }
    Diagnostic& summary = m_.diagnostics[f][o.summary];
    summary.unlisted = o.more - 1;
    return &summary;
  }
  bool may_hide(FileId f) {
    if (may_hide_.size() <= f) may_hide_.resize(m_.files.size(), -1);
    if (may_hide_[f] < 0)
      may_hide_[f] = options_.filter->may_hide(m_.files[f].path, m_.files[f].text) ? 1 : 0;
    return may_hide_[f] == 1;
  }
  bool hidden(FileId f, RuleId rule, Range range) {
    return options_.filter && may_hide(f) &&
           options_.filter->hides(m_.files[f].path, m_.files[f].text, rule, range);
  }
  bool capped(std::uint32_t kept) const {
    return options_.max_findings_per_rule != 0 && kept >= options_.max_findings_per_rule;
  }
  // The syntax layer's findings in file `f`, through the same caps.
  struct SyntaxGate final : FindingGate {
    SyntaxGate(Interpreter& interpreter, FileId file) : in(interpreter), f(file) {}
    bool admit(RuleId rule, Range range, Diagnostic*& collect) override {
      Overflow& o = in.overflow_[{f, rule}];
      if (!in.capped(o.kept)) {
        ++o.kept;
        return true;
      }
      // Read once: check_line() only stores on a first read. A fixable rule's summary collects
      // the fix of every finding it counts, so that fixing it fixes them all.
      Diagnostic* summary = in.count_past_cap(f, rule, range, o);
      if (rule_info(rule).fixable && summary &&
          (in.options_.capped_fix_edits || summary->fix.empty()))
        collect = summary;
      return false;
    }
    Interpreter& in;
    FileId f;
  };
  // While the face thread checks this file's faces, the fold's own findings of its rules wait
  // for them (finish_face_thread()).
  bool deferring(FileId f) const { return face_thread_ && f == m_.main_file; }

  // FindingSink, for checks_.
  std::string_view file_text(FileId f) override { return m_.files[f].text; }
  bool wants_finding(FileId f, RuleId rule) override {
    if (deferring(f)) return deferred_.wants(rule);
    return !capped(overflow_[{f, rule}].kept);
  }
  void report_finding(FileId f, RuleId rule, Range range, std::string message) override {
    if (deferring(f))
      deferred_.add(face_thread_->faces(), f, rule, range, std::move(message));
    else
      report_once_now(f, rule, range, std::move(message));
  }

  // Stores a finding in `f` unless it is a repeat, whatever the rule's cap (callers see to it).
  Diagnostic* store_message(FileId f, RuleId rule, Range range, std::string message,
                            bool per_place) {
    if (rule_info(rule).default_severity == Severity::Error) ++error_events_[f];
    const std::uint64_t key =
        per_place ? place_key(rule, range) : message_key(rule, range, message);
    if (!seen_[f].insert(key).second) return nullptr;
    auto& list = m_.diagnostics[f];
    list.push_back(make_diagnostic(rule, range, std::move(message)));
    if (inside_include() && frames_.back().file == f) add_chain(list.back());
    return &list.back();
  }

  static std::uint64_t place_key(RuleId rule, Range range) {
    return (std::uint64_t{range.start.offset} << 20) ^ (static_cast<std::uint64_t>(rule) << 4) ^
           0xfull;
  }
  static std::uint64_t message_key(RuleId rule, Range range, std::string_view message) {
    return place_key(rule, range) ^ 0xfull ^ (hash_name(message) & 0xfffffffffff00000ull);
  }

  // ---- files
  // --------------------------------------------------------------------------------------

  static constexpr std::uint32_t kTextAhead = 2048;
  void read_file(FileId f, std::uint32_t include) {
    const std::string_view text = m_.files[f].text;
    frames_.push_back({f, scopes_.size(), objects_.size(), include});
    const bool first_visit = visits_[f]++ == 0;
    const bool stop_here = options_.stop_file && *options_.stop_file == m_.files[f].path;
    syntax::Scanner scanner(text);
    SyntaxGate gate(*this, f);
    // The line being read and the one after it, read ahead so that the definition hint below
    // knows where the line after that begins without a scan of its own.
    LogicalLine lines[2];
    bool more = scanner.next(lines[0]);
    const bool main_top = reading_main_ && frames_.size() == 1;
    std::uint32_t main_lines = 0;
    for (unsigned current = 0; !stopped_ && more; current ^= 1) {
      const LogicalLine& line = lines[current];
      more = scanner.next(lines[current ^ 1]);
      if (main_top) {
        main_position_ = line.begin;
        if (options_.record_references && main_lines++ % Model::kMainLineStride == 0)
          m_.main_lines.push_back({line.begin, line.first_line});
      }
      if (stop_here && line.end >= options_.stop_offset) {
        stopped_ = true;
        if (reading_main_) m_.main_interpreted_end = main_position_;
        break;
      }
      ++m_.stats.logical_lines;
      if (!first_visit) ++reread_lines_;
      if (main_top && warmer_ && ++lines_since_warm_ == kWarmEveryLines) {
        lines_since_warm_ = 0;
        report_to_warmer();
      }
      // The text a few dozen lines ahead: the hardware's prefetcher stops at page boundaries,
      // and the hint below reads two lines ahead (100 MB mesh: the fold 3% faster).
      if (text.size() - line.next > kTextAhead)
        __builtin_prefetch(text.data() + line.next + kTextAhead);
      if (more) prefetch_vertex_definition(text, lines[current ^ 1].next);
      std::vector<Diagnostic>* out = first_visit ? &m_.diagnostics[f] : nullptr;
      const std::size_t before = out ? out->size() : 0;
      const syntax::SyntaxLine verdict = syntax::check_line(line, text, out, &gate);
      error_events_[f] += verdict.errors;
      if (out && inside_include())  // (a cap's summary made here has its chain already)
        for (std::size_t i = before; i < out->size(); ++i)
          if ((*out)[i].related.empty()) add_chain((*out)[i]);
      if (!verdict.entity) {
        if (!line.blank()) note_misspelt_surface(f, line.tokens[0].text(text));
        continue;
      }
      ++m_.stats.entities[static_cast<std::size_t>(*verdict.entity)];
      // A malformed `o`, `xf` or `i` still opens its scope (and an include is still read), so
      // one bad word does not turn the matching close, or every name of the file, into errors.
      const bool structural = *verdict.entity == Entity::Object ||
                              *verdict.entity == Entity::Transform ||
                              (*verdict.entity == Entity::Include && line.tokens.size() > 1);
      if (verdict.usable() || structural) {
        interpret(f, line, *verdict.entity);
      } else {
        if (syntax::is_surface(*verdict.entity)) {
          m_.files[f].has_geometry = true;  // a malformed surface still makes the file a scene
          ++m_.stats.rejected_surfaces;
        }
        note_rejected_mentions(f, line, *verdict.entity);
      }
    }
    if (stop_here && !stopped_ && options_.stop_offset == Options::kStopAtFileEnd) {
      stopped_ = true;
      if (reading_main_)
        m_.main_interpreted_end =
            main_top ? static_cast<std::uint32_t>(text.size()) : main_position_;
    }
    // The faces of the main file are all read: the thread's findings join the fold's before the
    // findings of the file's end, which an inline run also makes after them.
    if (main_top) finish_face_thread();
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

  // A line the syntax layer rejected is not interpreted (the reference parser stops there), but
  // the names it refers to are not then reported as unused or as redefined before use: its own
  // error says what is wrong with it (a face one vertex short would otherwise also make a
  // warning per vertex). Only the names the line's entity refers to, where they already exist.
  void note_rejected_mentions(FileId f, const LogicalLine& line, Entity e) {
    const std::span<const Token> t = line.tokens;
    const auto mention = [&](NameKind k, const Token& w) {
      if (w.cls != TokenClass::Name) return;
      const std::uint32_t v = resolve(k, word(f, w));
      if (v != kNone && !m_.versions[v].unknown) mentioned_on_rejected_.insert(v);
    };
    if (syntax::is_surface(e)) {
      // Its vertex words (every name on it) are still uses to references, rename and hover (a
      // half-typed line is renamed with the rest), recorded as an interpreted line's are and
      // bound to the version in effect, though not counted as uses; a name not defined yet
      // binds nothing.
      const bool record = options_.record_references && rejected_surface_with_uses(line, e) &&
                          (options_.record_main_geometry || !reading_main_ || frames_.size() != 1);
      for (std::size_t i = 1; i < t.size(); ++i) {
        mention(NameKind::Vertex, t[i]);
        if (record && t[i].cls == TokenClass::Name)
          if (const std::uint32_t v = resolve(NameKind::Vertex, word(f, t[i])); v != kNone)
            note_reference(f, t[i], NameKind::Vertex, Role::Geometry, v);
      }
    } else if (e == Entity::Cmix) {
      for (std::size_t i = 1; i < t.size(); ++i) mention(NameKind::Color, t[i]);
    } else if (e == Entity::Rd || e == Entity::Td || e == Entity::Ed || e == Entity::Rs ||
               e == Entity::Ts) {
      mention_current_color();  // (read by the field, as by one rejected for its value)
    } else if ((e == Entity::Color || e == Entity::Material) && t.size() > 2 &&
               word(f, t[2]) != "=") {
      mention(e == Entity::Color ? NameKind::Color : NameKind::Material, t[1]);
    }
  }
  // A material field that reads the current colour and is rejected still mentions it, as a
  // rejected line mentions the names it refers to: its error says what is wrong, and the colour
  // is not then reported as unused too.
  void mention_current_color() {
    if (const std::uint32_t c = current(NameKind::Color); c != kNone && !m_.versions[c].unknown)
      mentioned_on_rejected_.insert(c);
  }
  bool mentioned_on_rejected(std::uint32_t v) const {
    return !mentioned_on_rejected_.empty() && mentioned_on_rejected_.count(v) > 0;
  }

  // Whether file `f` is a scene rather than a library (FileInfo::has_geometry, what MGF205 looks
  // at) counts its surfaces as written, well formed or not, and unknown keywords that are
  // misspelt surfaces (`Sph`, `sphere`): a vertex whose only uses are on such lines is reported as
  // unused, which points at them, while a file of definitions alone is taken as offered to others.
  void note_misspelt_surface(FileId f, std::string_view keyword) {
    // `#f` and the like are comments missing their blank (MGF114), not misspelt keywords.
    if (m_.files[f].has_geometry || keyword.starts_with('#')) return;
    if (const auto e = syntax::suggest_entity(keyword); e && syntax::is_surface(*e))
      m_.files[f].has_geometry = true;
  }

  // Every context opened in a file must be closed in it; at its end, close the rest with a
  // finding each (the include's own transform, which ends here legitimately, excepted).
  void close_file_scopes(FileId f) {
    const Frame& frame = frames_.back();
    // Closed innermost first, whichever stack it is on; reported afterwards in the order of the
    // text, so that the rule's cap lists the first ones and its summary follows them.
    struct Unclosed {
      Site at;
      bool object;
      std::uint32_t index;  // the ObjectNode of an object
    };
    std::vector<Unclosed> unclosed;
    for (;;) {
      const bool transform = scopes_.size() > frame.scope_base;
      const bool object = objects_.size() > frame.object_base;
      if (!transform && !object) break;
      if (object && (!transform || objects_.back().opened > scopes_.back().opened)) {
        const ObjectScope o = objects_.back();
        objects_.pop_back();
        unclosed.push_back({o.at, true, o.object});
      } else {
        const Scope s = scopes_.back();
        scopes_.pop_back();
        close_reread(s, false);
        unclosed.push_back({s.at, false, kNone});
        recompute_instances();
      }
    }
    for (auto it = unclosed.rbegin(); it != unclosed.rend(); ++it) {
      if (it->object)
        report(f, RuleId::UnclosedContext, it->at.range(),
               "object {} is never closed in this file{}", mgf::quoted(m_.objects[it->index].name),
               inside_include() ? " (Radiance's parser carries it into the including file)" : "");
      else
        // The same finding whichever include reads the file, so it says what happens in both
        // cases rather than depending on the include at hand.
        report(f, RuleId::UnclosedContext, it->at.range(),
               "transform is never closed in this file{}",
               inside_include() ? " (at the end of an include, Radiance's parser loops forever, or "
                                  "closes it silently if the include has a transform)"
                                : "");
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

  // The next epoch. Epochs are 32 bits to keep per-name memory small; in the (adversarial) case
  // that they run out, summaries are dropped and includes are simply read again from then on.
  Epoch tick() {
    if (epoch_ == std::numeric_limits<Epoch>::max() - 1) {
      summaries_.clear();
      epochs_exhausted_ = true;
      for (Recorder& r : recorders_) r.replayable = false;
      return epoch_;
    }
    return ++epoch_;
  }

  void binding_read(std::uint32_t symbol) {
    for (auto r = recorders_.rbegin(); r != recorders_.rend() && bind_epoch_[symbol] < r->start;
         ++r)
      r->bindings_in.emplace(symbol, m_.symbols[symbol].latest);
  }
  void bind(std::uint32_t symbol, std::uint32_t version) {
    m_.symbols[symbol].latest = version;
    bind_epoch_[symbol] = tick();
    for (Recorder& r : recorders_) r.bound.insert(symbol);
  }
  // A version bound again after it was made (a re-read or replayed include): kept for resolving
  // the main file's unrecorded uses (Model::rebindings).
  void rebind(std::uint32_t symbol, std::uint32_t version) {
    bind(symbol, version);
    if (!options_.record_references) return;
    const Model::Rebinding r{symbol, version, binding_position(),
                             static_cast<std::uint32_t>(m_.versions.size())};
    // The same rebinding again (an include replicated many times from one line) changes no
    // answer: kept once, so these stay proportional to the distinct ones.
    const auto [it, fresh] =
        last_rebinding_.try_emplace(symbol, static_cast<std::uint32_t>(m_.rebindings.size()));
    if (!fresh) {
      const Model::Rebinding& last = m_.rebindings[it->second];
      if (last.version == r.version && last.at == r.at && last.versions_before == r.versions_before)
        return;
      it->second = static_cast<std::uint32_t>(m_.rebindings.size());
    }
    m_.rebindings.push_back(r);
  }
  // Where in the main file a binding made now takes effect: the main-file line being read
  // (an include's bindings take effect at its `i` line); preloads bind before the main file.
  std::uint32_t binding_position() const { return reading_main_ ? main_position_ : 0; }
  static std::uint64_t value_key(NameKind k, std::uint32_t slot) {
    return (std::uint64_t{slot} << 2) | static_cast<std::uint64_t>(index_of(k));
  }
  void value_read(NameKind k, std::uint32_t slot) {
    const std::uint64_t e = value_epoch_[index_of(k)][slot];
    for (auto r = recorders_.rbegin(); r != recorders_.rend() && e < r->start; ++r)
      r->values_in.emplace(value_key(k, slot), e);
  }
  void value_written(NameKind k, std::uint32_t slot) {
    if (const std::uint32_t v = current_[index_of(k)];
        v != kNone && m_.versions[v].value == slot &&
        (m_.versions[v].uses > 0 || selected_[index_of(k)]))
      m_.versions[v].changed_after_use = true;
    const std::uint64_t e = value_epoch_[index_of(k)][slot];
    for (auto r = recorders_.rbegin(); r != recorders_.rend() && e < r->start; ++r) {
      if (slot != 0) r->replayable = false;  // a value from outside changed: cannot be replayed
      r->unnamed_written[index_of(k)] |= slot == 0;
    }
    for (Recorder& r : recorders_) r.unnamed_written[index_of(k)] |= slot == 0;
    value_epoch_[index_of(k)][slot] = tick();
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
    if (!rereads_.empty()) rereads_.back().changed[index_of(k)] = true;
    selected_in_body_[index_of(k)] = kNone;
    current_[index_of(k)] = v;
    selected_[index_of(k)] = false;
    current_epoch_[index_of(k)] = tick();
    for (Recorder& r : recorders_) r.current_written[index_of(k)] = true;
  }
  bool geometry_flag() {
    for (auto r = recorders_.rbegin(); r != recorders_.rend() && flag_epoch_ < r->start; ++r)
      if (r->flag_in < 0) r->flag_in = geometry_since_vertex_;
    return geometry_since_vertex_;
  }
  void set_geometry_flag(bool v) {
    geometry_since_vertex_ = v;
    flag_epoch_ = tick();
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
    // Once per name and visit: replays of one summary repeat its names, and kept twice per level
    // they would grow a diamond of includes' summaries as 2^depth.
    for (Recorder& r : recorders_)
      if (r.absent_seen[index_of(k)].insert(name).second) r.absent_in.emplace_back(k, name);
  }

  void not_replayable() {
    for (Recorder& r : recorders_) r.replayable = false;
  }

  // Bookkeeping of the world-dependence of visits being recorded (see WorldUse).
  void note_geometry() {
    for (Recorder& r : recorders_) r.world.geometry = true;
  }
  void note_sensitive() override {
    for (Recorder& r : recorders_) r.world.sensitive = true;
  }
  void note_world(double magnitude, double feature) override {
    for (Recorder& r : recorders_) {
      r.world.magnitude = std::fmax(r.world.magnitude, magnitude);
      if (feature > 0) r.world.feature = std::fmin(r.world.feature, feature);
    }
  }
  void note_world_scale(const geometry::Transform& w) {
    const double l = std::log2(w.scale);
    for (Recorder& r : recorders_) {
      r.world.log2_scale_lo = std::fmin(r.world.log2_scale_lo, l);
      r.world.log2_scale_hi = std::fmax(r.world.log2_scale_hi, l);
      r.world.magnitude = std::fmax(r.world.magnitude, geometry::max_abs(w.t));
    }
  }

  // The world geometry read now lives in, for summaries (builds it if needed).
  WorldAtEntry world_now() {
    WorldAtEntry e;
    const Scope* s = innermost_transform();
    if (!s) return e;
    if (s->opaque || !s->context || !s->context->world().valid()) {
      e.unknown = true;
      return e;
    }
    e.transform = s->context->world();
    e.between = bounds_of(static_cast<std::size_t>(s - scopes_.data()));
    if (const auto& last = last_of(static_cast<std::size_t>(s - scopes_.data()))) {
      e.arrays = true;
      e.last = last->world();
    }
    return e;
  }

  // `use`, recorded under the world `then`, re-expressed under the world `now`; false when a
  // finding could differ there. Bounds: a point p recorded at |p|∞ <= M under (s0, t0) is at most
  // 4·(s1/s0)·(M + |t0|∞) + |t1|∞ under (s1, t1); features scale by s1/s0.
  static bool carry_world(const WorldUse& use, const WorldAtEntry& then, const WorldAtEntry& now,
                          WorldUse& out) {
    out = use;
    if (!use.geometry) return true;
    // Under an unknown world nothing inside is checked, but the transforms inside still report
    // where the composition fails: read the file again.
    if (then.unknown || now.unknown) return false;
    // Other arrays around (or none where there were some): their last instances are not bounded
    // by these figures, read the file again.
    // (Out of range, a last instance holds no transform, so two such compare equal: refused.)
    if (then.arrays != now.arrays ||
        (then.arrays && (!then.last.valid() || !now.last.valid() || !(then.last == now.last) ||
                         !(then.between == now.between))))
      return false;
    if (then.transform == now.transform) return true;
    if (use.sensitive) return false;
    const double k = now.transform.scale / then.transform.scale, lk = std::log2(k);
    const double bound = 4 * k * (use.magnitude + geometry::max_abs(then.transform.t)) +
                         geometry::max_abs(now.transform.t);
    // Far inside the range (areas of radius-sized squares must stay finite too), and features
    // at least twice the resolvable length at the bound.
    if (!(bound < 0x1p480)) return false;
    if (std::isfinite(use.feature) && !(k * use.feature >= 2 * geometry::resolvable_length(bound)))
      return false;
    if (use.log2_scale_lo <= use.log2_scale_hi &&
        !(use.log2_scale_lo + lk > -1000 && use.log2_scale_hi + lk < 1000))
      return false;
    // The arrays inside stay far inside the range in every instance (as they were, or the visit
    // would be sensitive): their scales move by the same factor, and their translations' bound
    // by at most that factor plus what the new world's own bound adds.
    if (use.between_lo <= use.between_hi) {
      out.between_lo = use.between_lo + lk;
      out.between_hi = use.between_hi + lk;
      out.between_offset =
          geometry::log2_sum(use.between_offset + std::fmax(lk, 0.0), now.between.offset);
      const ChainBounds moved{out.between_lo, out.between_hi, out.between_offset,
                              now.between.partial_out};
      if (!moved.far_inside()) return false;
    }
    out.magnitude = bound;
    out.feature = k * use.feature;
    out.log2_scale_lo = use.log2_scale_lo + lk;
    out.log2_scale_hi = use.log2_scale_hi + lk;
    return true;
  }

  void begin_recording(FileId f) {
    Recorder r;
    r.error_events = error_events_[f];
    r.start = tick();
    r.instances = instances_;
    r.stats = m_.stats;
    if (const Scope* sc = innermost_transform()) {
      r.entry_context = sc->context;
      r.entry_unknown = sc->opaque || !sc->context;
      r.entry_scope = static_cast<std::size_t>(sc - scopes_.data());
    }
    recorders_.push_back(std::move(r));
  }

  void end_recording(FileId f) {
    Recorder r = std::move(recorders_.back());
    recorders_.pop_back();
    if (!r.replayable || stopped_ || epochs_exhausted_) {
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
          {sym, v, value_epoch_[index_of(m_.versions[v].kind)][m_.versions[v].value], carried(v)});
    }
    s.delta = m_.stats;
    s.delta.logical_lines -= r.stats.logical_lines;
    for (std::size_t e = 0; e < syntax::kEntityCount; ++e)
      s.delta.entities[e] -= r.stats.entities[e];
    s.delta.surfaces -= r.stats.surfaces;
    // (Once the count has saturated, the visit's share is unknown: it saturates a replay too.)
    s.delta.surface_instances = m_.stats.surface_instances == kSaturated
                                    ? kSaturated
                                    : m_.stats.surface_instances - r.stats.surface_instances;
    s.error_events = error_events_[f] - r.error_events;
    s.included.assign(r.included.begin(), r.included.end());
    s.absent_in = std::move(r.absent_in);
    s.depth = r.depth;
    s.world = r.world;
    s.between_work = r.between_work;
    if (s.world.geometry) {
      s.entry.unknown = r.entry_unknown || (r.entry_context && !r.entry_context->world().valid());
      if (!s.entry.unknown && r.entry_context) s.entry.transform = r.entry_context->world();
      // The entry scope is still open below the file's own (made only now, for visits that
      // check geometry).
      if (!s.entry.unknown && r.entry_context) {
        const bool open =
            r.entry_scope < scopes_.size() && scopes_[r.entry_scope].context == r.entry_context;
        const std::shared_ptr<const geometry::TransformContext> last =
            open ? last_of(r.entry_scope) : last_instance(r.entry_context, nullptr);
        s.entry.between = open ? bounds_of(r.entry_scope) : bounds_along(*r.entry_context);
        if (last) {
          s.entry.arrays = true;
          s.entry.last = last->world();
        }
      }
    }
    summaries_[f] = std::move(s);
  }

  // Replays file f's summary if everything it read is unchanged. Returns false (doing nothing)
  // otherwise.
  bool replay(FileId f) {
    const auto it = summaries_.find(f);
    if (it == summaries_.end()) return false;
    const Summary& s = it->second;
    if (s.instances != instances_) return false;
    // Reading it would check the depth at its deepest include line, frames_.size() + s.depth:
    // past the limit, that reading must happen, to report it.
    if (frames_.size() + s.depth > options_.max_include_depth) return false;
    for (FileId g : s.included)
      for (const Frame& fr : frames_)
        if (fr.file == g) return false;
    // A name absent then may exist now only as a version that this visit's own lines made: in
    // the file or in one it read (a diamond of includes, each file reading the next twice, is
    // replayed at every level, not read 2^depth times).
    for (const auto& [k, name] : s.absent_in) {
      const std::uint32_t sym = find_symbol(k, name, hash_name(name));
      if (sym == kNone) continue;
      const FileId by = m_.versions[m_.symbols[sym].latest].defined.file;
      if (by != f && std::find(s.included.begin(), s.included.end(), by) == s.included.end())
        return false;
    }
    for (const auto& [sym, v] : s.bindings_in)
      if (m_.symbols[sym].latest != v) return false;
    for (const auto& [key, e] : s.values_in)
      if (value_epoch_[key & 3][key >> 2] != e) return false;
    for (int k = 0; k < kNameKinds; ++k)
      if (s.current_read[k] && current_[k] != s.current_in[k]) return false;
    if (s.flag_in >= 0 && geometry_since_vertex_ != (s.flag_in == 1)) return false;
    WorldUse carried;
    if (s.world.geometry && !carry_world(s.world, s.entry, world_now(), carried)) return false;
    for (const Summary::Out& o : s.bindings_out)
      if (value_epoch_[index_of(m_.versions[o.version].kind)][m_.versions[o.version].value] !=
          o.value_epoch)
        return false;
    // The between-instance searches it made cost the same again; where the budget no longer
    // holds them, reading it again finds what a reading finds.
    if (s.between_work > 0 && between_work_ + s.between_work > kBetweenWork) return false;
    // The transforms around it are checked as its first geometry would have them checked (a
    // visit's findings are its own; theirs, the enclosing arrays', come from the check).
    if (s.world.geometry && options_.geometry_checks) {
      bool skip = false;
      (void)geometry_world(skip);
    }
    between_work_ += s.between_work;
    for (Recorder& r : recorders_) r.between_work += s.between_work;
    // In an array's body, what the next instance depends on (close_reread()): a summary keeps
    // which names were read, not which were used, so every name read counts as used, and every
    // current context read as used before it was set (which can only hide an MGF205 or MGF206;
    // reading such a file again instead made a diamond of includes in a body cost 25 s).
    if (!rereads_.empty()) {
      for (const auto& [sym, v] : s.bindings_in) note_use_in_reread(v);
      for (int k = 0; k < kNameKinds; ++k)
        if (s.current_read[k] && !rereads_.back().changed[k]) rereads_.back().used_first[k] = true;
      for (const Summary::Out& o : s.bindings_out)
        note_definition_in_reread(o.symbol, m_.symbols[o.symbol].latest);
    }
    // Equivalent: apply the effects, through the tracked accessors so that enclosing visits
    // being recorded see the reads and writes as if the file had been read.
    for (const auto& [sym, v] : s.bindings_in) binding_read(sym);
    for (const auto& [k, name] : s.absent_in) absent_read(k, name);
    for (const auto& [key, e] : s.values_in)
      value_read(static_cast<NameKind>(key & 3), static_cast<std::uint32_t>(key >> 2));
    for (int k = 0; k < kNameKinds; ++k)
      if (s.current_read[k]) current(static_cast<NameKind>(k));
    if (s.flag_in >= 0) geometry_flag();
    for (const Summary::Out& o : s.bindings_out) {
      rebind(o.symbol, o.version);
      // (As reading it would leave it: carried for this reading only if its own array did.)
      if (o.carried)
        carry(o.version);
      else if (o.version < carried_.size())
        carried_[o.version] = false;
    }
    for (int k = 0; k < kNameKinds; ++k)
      if (s.current_written[k]) set_current(static_cast<NameKind>(k), s.current_out[k]);
    if (s.unnamed_written[0]) m_.colors[0] = s.unnamed_color, value_written(NameKind::Color, 0);
    if (s.unnamed_written[1])
      m_.materials[0] = s.unnamed_material, value_written(NameKind::Material, 0);
    if (s.unnamed_written[2]) m_.vertices[0] = s.unnamed_vertex, value_written(NameKind::Vertex, 0);
    if (s.flag_written) set_geometry_flag(s.flag_out);
    // (Saturating: a diamond of includes 64 deep reads 2^64 lines as Radiance's parser reads.)
    saturating_add(m_.stats.logical_lines, s.delta.logical_lines);
    for (std::size_t e = 0; e < syntax::kEntityCount; ++e)
      saturating_add(m_.stats.entities[e], s.delta.entities[e]);
    saturating_add(m_.stats.surfaces, s.delta.surfaces);
    add_surface_instances(s.delta.surface_instances);
    // As reading it would: f one level below each recorder, its own nesting below that (one
    // more here made every replayed level count twice, and a deep diamond of includes too deep
    // to replay).
    note_included(f, s.depth);
    for (FileId g : s.included) note_included(g, 0);
    for (Recorder& r : recorders_) r.world.merge(carried);
    ++m_.stats.includes_replayed;
    ++visits_[f];
    error_events_[f] += s.error_events;
    return true;
  }

  // ---- names
  // --------------------------------------------------------------------------------------

  NameTable& table(NameKind k) { return tables_[index_of(k)]; }

  // A hint, read from the raw text: when the line that begins at `at` (two lines after the one
  // being read, whose next line the fold has read ahead) looks like `v NAME ...`, starts loading
  // the vertex table's slot where NAME's lookup will begin. A definition of a new name probes a
  // slot nobody has touched, a wait for memory per vertex of a converter's mesh; issued two lines
  // early (`v`, `p`, `n` make a vertex), the load overlaps the work on those lines (measured on
  // the 100 MB unique-name mesh: the fold 8% faster one line early, 12% two lines early). A wrong
  // guess (a `v` line that selects rather than defines) costs one needless load and changes
  // nothing else. The blanks and the name are read within 64 bytes, so no text costs more than a
  // few words' reads per logical line.
  void prefetch_vertex_definition(std::string_view text, std::uint32_t at) {
    constexpr std::size_t kLongestHint = 64;
    const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
    if (text.size() - at < 4 || bytes[at] != 'v' || !syntax::is_blank(bytes[at + 1])) return;
    // Blanks and word ends as the scanner has them (a name with other than ASCII graphics hashes
    // short here, which only wastes the hint).
    const std::size_t limit = std::min(text.size(), at + 2 + kLongestHint);
    std::size_t b = at + 2;
    while (b < limit && syntax::is_blank(bytes[b])) ++b;
    const std::size_t length =
        syntax::detail::clean_prefix(bytes + b, std::min(text.size() - b, kLongestHint));
    if (length > 0) table(NameKind::Vertex).prefetch(hash_name(text.substr(b, length)));
  }

  // The symbol of `name`, or kNone. The last lookup is remembered, because a definition first
  // asks whether the name exists and then creates its version: one hash and probe, not two.
  std::uint32_t find_symbol(NameKind k, std::string_view name, std::uint64_t hash) {
    if (name.data() == last_.name.data() && name.size() == last_.name.size() && k == last_.kind)
      return last_.symbol;
    const std::uint32_t s =
        table(k).find(name, hash, [&](std::uint32_t i) { return m_.symbols[i].name; });
    last_ = {name, hash, k, s};
    return s;
  }
  std::uint64_t hash_of(std::string_view name) const {
    if (name.data() == last_.name.data() && name.size() == last_.name.size()) return last_.hash;
    return hash_name(name);
  }

  // The version a use of `name` binds to now, or kNone when the name has never been seen. A use
  // of an absent name cannot be summarised (its outcome depends on everything read before);
  // asking before a definition whether the name exists can (`for_definition`).
  std::uint32_t resolve(NameKind k, std::string_view name, bool for_definition = false) {
    return resolve_hashed(k, name, hash_of(name), for_definition);
  }
  // The same, with the name's hash already known (a face's names are hashed once, to prefetch).
  std::uint32_t resolve_hashed(NameKind k, std::string_view name, std::uint64_t hash,
                               bool for_definition = false) {
    const std::uint32_t s = find_symbol(k, name, hash);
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

  // A name table about to grow, a mebibyte or more into the main file: sized at once for the
  // names the rest of the file will bring at the rate seen so far (and a tenth more), instead of
  // doubling again and again. Each growth re-places every name so far, a cache miss each once
  // the table outgrows the caches; a unique-name mesh would pay that a few times over. A file
  // whose names recur (the table stops growing) or that has few never gets here.
  void grow_for_the_rest(NameTable& t) const {
    if (!reading_main_ || frames_.size() != 1 || main_position_ < (1u << 20)) return;
    const std::uint64_t size = m_.files[frames_.back().file].text.size();
    const std::uint64_t expected = t.size() * size / main_position_ * 11 / 10;
    t.reserve(static_cast<std::size_t>(std::max<std::uint64_t>(expected, t.size() + 1)));
  }

  std::uint32_t new_version(NameKind k, std::string_view name, Site at, std::uint32_t value,
                            bool unknown) {
    const std::uint64_t h = hash_of(name);
    std::uint32_t s = find_symbol(k, name, h);
    if (s == kNone) {
      s = static_cast<std::uint32_t>(m_.symbols.size());
      m_.symbols.push_back({name, kNone, kNone});
      bind_epoch_.push_back(0);
      if (table(k).full()) grow_for_the_rest(table(k));
      table(k).insert(h, s);
      last_ = {name, h, k, s};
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
    ver.bound_at = binding_position();
    m_.versions.push_back(ver);
    if (m_.symbols[s].first == kNone) m_.symbols[s].first = v;
    bind(s, v);
    return v;
  }

  std::uint32_t new_value(NameKind k, std::uint32_t copy_from) {
    value_epoch_[index_of(k)].push_back(tick());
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
    if (!options_.record_references) return;
    const std::optional<Reference> r = Reference::of(f, t, k, role, version);
    if (!r) return;
    if (reading_main_ && f != m_.main_file &&
        (m_.reference_anchors.empty() || m_.reference_anchors.back().at != main_position_))
      m_.reference_anchors.push_back(
          {static_cast<std::uint32_t>(m_.references.size()), main_position_});
    m_.references.push_back(*r);
  }

  // A use of a version by its name (a surface's vertex, a template, a mixture's colour).
  void use(std::uint32_t version) {
    if (version == kNone) return;
    ++m_.versions[version].uses;
    if (!rereads_.empty()) note_use_in_reread(version);
  }
  // A use of the current colour or material (a surface's material, a material's colour): what is
  // current, not what a name means, which the next instance of an array sees differently.
  void use_current(NameKind k) {
    const std::uint32_t version = current(k);
    if (version != kNone) ++m_.versions[version].uses;
    if (rereads_.empty()) return;
    if (!rereads_.back().changed[index_of(k)]) rereads_.back().used_first[index_of(k)] = true;
    if (selected_in_body_[index_of(k)] == version && version != kNone) {
      note_use_in_reread(version);
      selected_in_body_[index_of(k)] = kNone;
    }
  }

  // ---- array bodies read once for every instance ----
  //
  // The fold reads an array's body once, but Radiance's parser reads it once per instance, and
  // each instance after the first starts with the names as the one before left them. So a body
  // that uses a name and only then redefines it uses, from the second instance on, the version
  // it made itself: that version is used (no MGF205), and a redefinition of it after the array
  // does not discard an unused one (no MGF206). Found at the body's end from two facts kept
  // while a body is open: which version each name had at its first definition in the body
  // (body_definitions_), and whether that version was used by its name since the body began
  // (use_reread_). The same for what is current: a body whose surfaces use the current material
  // before it selects or defines one uses, from the second instance on, the one current at its
  // end (Reread::used_first, Reread::changed).

  void note_use_in_reread(std::uint32_t version) {
    if (version >= use_reread_.size())
      use_reread_.resize(std::max<std::size_t>(m_.versions.size(), version + 1), 0);
    use_reread_[version] = reread_count_;
  }

  // A definition of `symbol` in an open body, replacing `before` (kNone: the name was new).
  void note_definition_in_reread(std::uint32_t symbol, std::uint32_t before) {
    if (rereads_.empty()) return;
    const std::uint32_t innermost = rereads_.back().number;
    if (symbol >= defined_in_reread_.size())
      defined_in_reread_.resize(std::max<std::size_t>(m_.symbols.size(), symbol + 1), 0);
    if (defined_in_reread_[symbol] == innermost) return;  // only the first in a body counts
    if (symbol >= outer_stamp_.size()) outer_stamp_.resize(defined_in_reread_.size(), 0);
    outer_stamp_[symbol] = defined_in_reread_[symbol];
    defined_in_reread_[symbol] = innermost;
    body_definitions_.push_back({symbol, before});
  }

  void open_reread(Scope& scope) {
    scope.reread = ++reread_count_;
    scope.reread_from = body_definitions_.size();
    Reread r;
    r.number = scope.reread;
    for (int k = 0; k < kNameKinds; ++k)
      r.outer_unchanged[k] = !rereads_.empty() && !rereads_.back().changed[k];
    rereads_.push_back(r);
  }

  // Marks `version` used by a later instance (for MGF206 in this reading of its file, and for
  // MGF205 in any).
  void carry(std::uint32_t version) {
    if (version >= carried_.size()) {
      carried_.resize(std::max<std::size_t>(m_.versions.size(), version + 1));
      ever_carried_.resize(carried_.size());
    }
    carried_[version] = true;
    ever_carried_[version] = true;
  }

  // At the end of the body of `scope` (a transform scope leaving the stack): with
  // `next_instance`, the names the body used before redefining them keep their last version
  // used, as the next instance's read of the body uses it. (Without: the scope ends at an end of
  // file, where Radiance's parser reads no further instance, or it has no body.) Bounded work:
  // each body looks at its own first definitions and hands the enclosing one only those it
  // lacks; past kRereadBudget in all, the arrays left are treated as read once.
  void close_reread(const Scope& scope, bool next_instance) {
    if (scope.reread == 0) return;
    // (Usually the innermost: searched from there.)
    const auto found = std::find_if(rereads_.rbegin(), rereads_.rend(),
                                    [&](const Reread& r) { return r.number == scope.reread; });
    const Reread r = *found;
    const bool innermost = found == rereads_.rbegin();
    rereads_.erase(found.base() - 1);
    // What is current: the enclosing body's view of this one (when it closes in order).
    if (innermost && !rereads_.empty())
      for (int k = 0; k < kNameKinds; ++k) {
        Reread& outer = rereads_.back();
        outer.used_first[k] |= r.outer_unchanged[k] && r.used_first[k];
        outer.changed[k] |= r.changed[k];
      }
    if (next_instance)
      for (int k = 0; k < kNameKinds; ++k)
        if (r.used_first[k] && r.changed[k] && current_[k] != kNone) carry(current_[k]);
    if (next_instance && reread_work_ < kRereadBudget) {
      const std::uint32_t close = ++reread_closes_;
      if (seen_at_close_.size() < m_.symbols.size()) seen_at_close_.resize(m_.symbols.size(), 0);
      for (std::size_t i = scope.reread_from; i < body_definitions_.size(); ++i) {
        if (++reread_work_ > kRereadBudget) break;
        const auto [symbol, before] = body_definitions_[i];
        if (seen_at_close_[symbol] == close) continue;
        seen_at_close_[symbol] = close;
        if (before == kNone || before >= use_reread_.size() || use_reread_[before] < scope.reread)
          continue;
        const std::uint32_t last = m_.symbols[symbol].latest;
        if (last != before) carry(last);
      }
    }
    if (rereads_.empty()) {
      body_definitions_.clear();
    } else if (innermost) {
      // What the enclosing body needs of this one's: the first definition of each name that it
      // has none of yet (a body that replays a library in each of 80,000 inner arrays kept 80
      // million entries).
      const std::uint32_t outer = rereads_.back().number, close = ++reread_closes_;
      if (seen_at_close_.size() < m_.symbols.size()) seen_at_close_.resize(m_.symbols.size(), 0);
      std::size_t kept = scope.reread_from;
      for (std::size_t i = scope.reread_from; i < body_definitions_.size(); ++i) {
        const std::uint32_t symbol = body_definitions_[i].first;
        const bool first = seen_at_close_[symbol] != close;
        seen_at_close_[symbol] = close;
        if (first && outer_stamp_[symbol] != outer)
          body_definitions_[kept++] = body_definitions_[i];
        defined_in_reread_[symbol] = outer;
      }
      body_definitions_.resize(kept);
    }
  }

  // Whether a later instance of an array uses `version` (see above): in the reading of its file
  // that made it last (carried), or in any (ever_carried).
  bool carried(std::uint32_t version) const {
    return version < carried_.size() && carried_[version];
  }
  bool ever_carried(std::uint32_t version) const {
    return version < ever_carried_.size() && ever_carried_[version];
  }

  // A use of a name that has no version. Every use is an error of its own (so a suppression, a
  // rule turned off in one file, or a preloaded file whose findings are not shown hides that use
  // only), and its place binds an unknown version made at the first, so that nothing cascades
  // from it. Uses of an unknown version that stands for a failed definition, or for a name a
  // failed include probably defined, are not reported.
  std::uint32_t undefined(FileId f, const Token& t, NameKind k) {
    const std::string_view name = word(f, t);
    std::uint32_t v = resolve(k, name);
    if (!rereads_.empty() && v != kNone) note_use_in_reread(v);
    if (v == kNone) {
      v = new_version(k, name, site(f, t), new_value(k, kNone), true);
      // As the first definition in an open array body, made by a use: the name's real
      // definition later in the body is what the next instance's use reads.
      if (!rereads_.empty()) {
        note_definition_in_reread(m_.versions[v].symbol, v);
        note_use_in_reread(v);
      }
      if (failed_include_ != kNone) {
        suppressed_names_.push_back(std::string(name));
        return v;
      }
      if (reported_undefined_.size() <= v)
        reported_undefined_.resize(std::max<std::size_t>(v + 1, reported_undefined_.size() * 2));
      reported_undefined_[v] = true;
    } else if (v >= reported_undefined_.size() || !reported_undefined_[v]) {
      return v;
    }
    static constexpr RuleId kRule[] = {RuleId::UndefinedColor, RuleId::UndefinedMaterial,
                                       RuleId::UndefinedVertex};
    const RuleId rule = kRule[index_of(k)];
    // Past the cap of its rule in this file (a face file read without its vertex library has an
    // undefined name per vertex), the use is only counted; the summary stands at the first.
    Overflow& o = overflow_[{f, rule}];
    if (capped(o.kept)) {
      count_once_past_cap(f, rule, t.range(), o, read_once(f) ? 0 : place_key(rule, t.range()));
      return v;
    }
    // The hint is made for each listed use, from what is defined then (so a use reads the same
    // whatever the cap left out before it); there are at most the cap's number per file.
    std::string message = fmt::format("{} {} is not defined{}", kind_noun(k), mgf::quoted(name),
                                      undefined_hint(k, name));
    if (Diagnostic* d = store_message(f, rule, t.range(), std::move(message), true)) {
      undefined_uses_[v].push_back({f, static_cast<std::size_t>(d - m_.diagnostics[f].data())});
      ++o.kept;
    }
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
        if (s.latest != kNone && m_.kind_of(s) == k && !m_.versions[s.latest].unknown &&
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
        return geometry(f, line, e);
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
        v = undefined(f, name_token, k);
      else if (m_.versions[v].unknown)
        undefined(f, name_token, k);
      note_reference(f, name_token, k, Role::Select, v);
      set_current(k, v);
      selected_[index_of(k)] = true;
      // In an array's body, a select reads the name: the next instance's selects the version
      // the body left, which is used if a surface (or a material's colour) uses it while it is
      // current (use_current()). A vertex select only makes `p` and `n` write there.
      if (!rereads_.empty() && k != NameKind::Vertex) selected_in_body_[index_of(k)] = v;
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
    // `K name = name` copies the previous version into the new one: that is a use of it.
    const bool copies_itself = t.size() == 4 && word(f, t[3]) == name;
    if (previous != kNone && previous != again && !own_earlier && !copies_itself) {
      const Version& p = m_.versions[previous];
      if (!p.unknown && p.uses == 0 && !p.preloaded && !carried(previous) &&
          !mentioned_on_rejected(previous))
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
          tv = undefined(f, tmpl, k);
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
      if (v < carried_.size()) carried_[v] = false;  // (this reading's own, from now on)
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
      value_epoch_[index_of(k)][ver.value] = tick();
      rebind(ver.symbol, v);
    } else {
      v = new_version(k, name, site(f, name_token), new_value(k, copy_from), failed);
      if (prior) *prior = v + 1;
    }
    note_reference(f, name_token, k, Role::Define, v);
    note_definition_in_reread(m_.versions[v].symbol, previous);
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
    // A subnormal y is the boundary y = 0 for every conversion (x / y, or sums of such,
    // overflow).
    const bool overflows = y > 0 && y < std::numeric_limits<double>::min();
    const bool boundary = y == 0 || overflows || x == 0 || x + y == 1;
    if (boundary)
      report(f, RuleId::DegenerateChromaticity, {t[1].start(), t[2].end()},
             "chromaticity ({}, {}) lies on the degenerate boundary {}; the specification "
             "requires x > 0, y > 0 and x + y < 1",
             word(f, t[1]), word(f, t[2]),
             y == 0 ? "y = 0: the colour has no luminance, and conversions to XYZ divide by zero"
             : overflows ? "y = 0 for every conversion: y is subnormal, so small that its XYZ "
                           "(x / y, z / y) overflows the double range, and the colour has no "
                           "luminance"
             : x == 0    ? "x = 0: its X is zero"
                         : "x + y = 1: its Z is zero");
    auto c = std::make_shared<ColorDef>();
    c->form = ColorDef::Form::Chromaticity;
    c->x = x;
    c->y = y;
    c->site = site(f, t[0]);
    c->numeric = color::Color::make(color::ChromaticityDef{x, y});
    if (options_.eager_numerics) (void)c->numeric->result();
    // The raw values decide, without converting anything.
    if (options_.color_checks && !boundary && !color::inside_spectral_locus({x, y})) {
      c->may_leave_locus = true;
      report(f, RuleId::OutsideSpectralLocus, {t[1].start(), t[2].end()},
             "chromaticity ({}, {}) lies outside the spectral locus: no light has this colour, and "
             "renderers clip it each in their own way",
             word(f, t[1]), word(f, t[2]));
    }
    set_color(std::move(c));
  }

  // Checks that need a colour's value (only colours that may leave the locus get here), and the
  // eager mode's evaluation. Returns false when the colour has no value: the entity then fails.
  bool evaluated_checks(FileId f, Range at, const ColorDef& c) {
    if (options_.eager_numerics) (void)c.numeric->result();
    if (!options_.color_checks || !c.may_leave_locus) return true;
    const color::ColorResult& r = c.numeric->result();
    if (r.issues & (color::kColorNoLuminance | color::kColorUndefinedMix)) {
      report(f, RuleId::IllegalValue, at, "{}",
             r.issues & color::kColorNoLuminance
                 ? "the spectrum's negative samples outweigh the rest: it has no luminance"
             : c.form == ColorDef::Form::Spectrum
                 ? "the spectrum's negative samples leave it with no chromaticity (its X + Y + Z "
                   "is not above 0)"
                 : "the mixture's negative weights cancel it: it has no chromaticity");
      return false;
    }
    // Computed with the rounding errors kept, the colour is right; Radiance's parser mixes in
    // plain doubles, and loses the difference that is left (found by review: no finding).
    if (r.valid() && (r.issues & color::kColorCancellingWeights))
      report(f, RuleId::MixWeight, at,
             "the weights nearly cancel (their magnitudes add up to more than a million times "
             "their sum): the colour, ({:.4f}, {:.4f}) when mixed exactly, rests on a difference "
             "that Radiance's parser, mixing in plain doubles, may lose",
             r.xy.x, r.xy.y);
    // A spectrum with negative samples is a basis function for cmix, which MGF406 says; only
    // the mixtures made of them must end up inside the locus.
    // (The numerics flag a mixture outside only for negative weights; an operand outside the
    // locus can carry it there too.)
    if (r.valid() && c.form == ColorDef::Form::Mixture &&
        ((r.issues & color::kColorOutsideLocus) || !color::inside_spectral_locus(r.xy)))
      report(f, RuleId::OutsideSpectralLocus, at,
             "this mixture has chromaticity ({:.4f}, {:.4f}), outside the spectral locus: no light "
             "has this colour",
             r.xy.x, r.xy.y);
    return true;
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
    if (negative == kNone && !lit_where_seen(lo, hi, samples, max_abs)) {
      report(f, RuleId::IllegalValue, {t[3].start(), t.back().end()},
             "the spectrum is zero wherever the eye sees (360..830 nm): it has no luminance");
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
    c->numeric = color::Color::make(color::SpectrumDef{lo, hi, samples});
    c->samples = std::move(samples);
    c->site = site(f, t[0]);
    c->may_leave_locus = negative != kNone;
    if (!evaluated_checks(f, {t[1].start(), t.back().end()}, *c)) return;
    set_color(std::move(c));
  }

  // Whether a spectrum without negative samples has light where the CIE observer is not zero:
  // some sample above zero at an end of a sample interval that overlaps 360..830 nm. Between
  // two samples that are not negative the evaluated spectrum is not negative either, and zero
  // between two zero ones (color/spectrum.cpp), so this decides its luminance without
  // evaluating it. Samples are scaled as there (peak to [1, 2)): one too small beside the peak
  // to survive that is zero. Positions are kept in halves, finite for any range of doubles.
  static bool lit_where_seen(double lo, double hi, const std::vector<double>& v, double peak) {
    const std::size_t n = v.size();
    const double half_step = (hi / 2 - lo / 2) / static_cast<double>(n - 1);
    const int exponent = std::ilogb(peak);
    const auto lit = [&](double s) { return std::ldexp(s, -exponent) > 0; };
    for (std::size_t j = 0; j + 1 < n; ++j) {
      if (!(lit(v[j]) || lit(v[j + 1]))) continue;
      const double a = lo / 2 + half_step * static_cast<double>(j);
      const double b = j + 2 == n ? hi / 2 : lo / 2 + half_step * static_cast<double>(j + 1);
      if (a < 415 && b > 180) return true;
    }
    return false;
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
    if (!std::isfinite(step)) {
      report(f, RuleId::SpectrumRejectedByReference, all,
             "Radiance's parser rejects this spectrum: its sample step, ({} - {}) / {}, overflows "
             "the double range, so clipping to 380..780 nm leaves no sample",
             word(f, t[2]), word(f, t[1]), n - 1);
      return;
    }
    if (last - first < 2 || a >= b) {
      report(f, RuleId::SpectrumRejectedByReference, all,
             "Radiance's parser clips this spectrum in whole {}-nm steps and then rejects it: "
             "fewer than two samples remain inside 380..780 nm",
             fmt::format("{:g}", step));
      return;
    }
    std::vector<double> working(v.begin() + static_cast<std::ptrdiff_t>(first),
                                v.begin() + static_cast<std::ptrdiff_t>(last));
    // Samples finer than 10 nm go through the reference's box filter, which counts its bins from
    // 380 nm whatever the first wavelength, and makes one bin fewer than the grid points it then
    // reads back.
    bool unset_slot = false, shifted_bins = false;
    if (step < 10 - 1e-7) {
      const auto bins = static_cast<std::size_t>(std::floor((b - a) / 10 + 1e-7));
      if (bins == 0) {
        report(f, RuleId::SpectrumRejectedByReference, all,
               "Radiance's parser rejects this spectrum: it averages samples finer than 10 nm "
               "into 10-nm bins, and {}..{} nm fills none",
               word(f, t[1]), word(f, t[2]));
        return;
      }
      // Sample j goes into the first bin i not yet filled with (a - 380) / 10 + j step / 10
      // below i + 1/2: bins are counted from 380 nm whatever the first wavelength.
      const double start = (a - 380) / 10;
      const bool shifted = std::abs(a - 380) > 1e-7;
      if (shifted && start >= static_cast<double>(bins) - 0.5) {
        // Even the first sample is past the last bin: every bin is empty, and the spectrum is
        // all zero to the parser.
        report(f, RuleId::SpectrumRejectedByReference, all,
               "Radiance's parser rejects this spectrum: it puts samples finer than 10 nm into "
               "{} 10-nm bin{} counted from 380 nm instead of from {:g} nm, and no sample falls "
               "into any of them, so the spectrum is all zero to it",
               bins, bins == 1 ? "" : "s", a);
        return;
      }
      std::vector<double> binned;
      binned.reserve(bins);
      for (std::size_t i = 0, j = 0; i < bins; ++i) {
        double sum = 0;
        std::size_t count = 0;
        for (; j < working.size() &&
               start + static_cast<double>(j) * step / 10 < static_cast<double>(i) + 0.5;
             ++j)
          sum += working[j], ++count;
        binned.push_back(count == 0 ? 0 : sum / static_cast<double>(count));
      }
      working = std::move(binned);
      unset_slot = !shifted;
      shifted_bins = shifted;
    }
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
    else if (shifted_bins)
      report(f, RuleId::SpectrumRejectedByReference, all,
             "samples finer than 10 nm that do not start at 380 nm: Radiance's parser bins them "
             "from 380 nm and so shifts or loses them");
    else if (unset_slot)
      report(f, RuleId::SpectrumRejectedByReference, all,
             "Radiance's parser misreads this spectrum: it averages samples finer than 10 nm "
             "into {} bins of 10 nm, then reads its sample at {:g} nm from a bin it never set, "
             "so that sample is whatever the memory held (use 10-nm steps)",
             working.size(), a + 10 * static_cast<double>(working.size()));
  }

  void cct(FileId f, std::span<const Token> t) {
    const double temperature = number(f, t[1]);
    if (!(temperature > 0)) {
      report(f, RuleId::IllegalValue, t[1].range(), "temperature {} K is not above 0",
             word(f, t[1]));
      return;
    }
    // The reference's own check (EILL): an error like its other illegal values, and the colour
    // is left as it was.
    if (temperature < kMinTemperature) {
      report(f, RuleId::IllegalValue, t[1].range(),
             "black body at {} K is below 1000 K, which Radiance's parser rejects (it emits almost "
             "no visible light)",
             word(f, t[1]));
      return;
    }
    // Radiance's exp(C2/λT) − 1 cancels at such temperatures (notes/numerics.md §4): it drifts
    // from about 1e18 K, its denominators reach 0 from about 1.7e20 K, at every grid wavelength
    // from about 3.5e20 K (REFERENCE.md §5.5: grey).
    if (temperature > kMaxTemperature)
      report(f, RuleId::TemperatureRange, t[1].range(),
             "black body at {} K is above 1e6 K, where every temperature has the same colour "
             "(x 0.23988, y 0.23403){}; is the unit right?",
             word(f, t[1]),
             temperature >= 1e18
                 ? ", which Radiance's parser misses: its Planck formula loses precision from "
                   "about 1e18 K (0.01 off at 1e20 K) and breaks down from about 1.7e20 K "
                   "(infinite samples; equal-energy grey (1/3, 1/3) from about 3.5e20 K)"
                 : "");
    auto c = std::make_shared<ColorDef>();
    c->form = ColorDef::Form::Temperature;
    c->temperature = temperature;
    c->site = site(f, t[0]);
    c->numeric = color::Color::make(color::BlackbodyDef{temperature});
    (void)evaluated_checks(f, t[1].range(), *c);
    set_color(std::move(c));
  }

  void cmix(FileId f, std::span<const Token> t) {
    auto c = std::make_shared<ColorDef>();
    c->form = ColorDef::Form::Mixture;
    c->site = site(f, t[0]);
    double total = 0;              // as Radiance's parser adds the weights: in order, rounded
    numerics::CompensatedSum sum;  // the same with the rounding errors kept
    bool failed = false;
    const std::uint32_t current_color = current(NameKind::Color);
    for (std::size_t i = 1; i + 1 < t.size(); i += 2) {
      const double w = number(f, t[i]);
      total += w;
      sum.add(w);
      if (w <= 0)  // each weight: a zero and a negative one on a line are two mistakes
        report(f, RuleId::MixWeight, t[i].range(), "mixture weight {} is {}", word(f, t[i]),
               w == 0 ? "zero: the colour contributes nothing" : "negative: it subtracts light");
      const Token& name = t[i + 1];
      std::uint32_t v = resolve(NameKind::Color, word(f, name));
      if (v == kNone || m_.versions[v].unknown) {
        v = undefined(f, name, NameKind::Color);
        failed = true;
      } else {
        use(v);
        value_read(NameKind::Color, m_.versions[v].value);
        c->parts.push_back({w, m_.colors[m_.versions[v].value]});
        c->may_leave_locus |= w < 0 || c->parts.back().color->may_leave_locus;
        if (i > 1 && v == current_color && current_color != kNone) {
          c->reference_aliased = true;
          report(f, RuleId::MixAliasing, name.range(),
                 "{} is the current colour and an operand after the first: Radiance's parser "
                 "overwrites it with the partial mixture before reading it",
                 mgf::quoted(word(f, name)));
        }
      }
      note_reference(f, name, NameKind::Color, Role::Operand, v);
    }
    if (!(total > 0)) {
      const double exact = sum.value();
      if (exact > 0)
        report(f, RuleId::IllegalValue, {t[1].start(), t.back().end()},
               "mixture weights add up to {:g}, but Radiance's parser adds them in order in "
               "doubles and gets {:g}: it rejects the mixture (the weights cancel)",
               exact, total);
      else
        report(f, RuleId::IllegalValue, {t[1].start(), t.back().end()},
               "mixture weights add up to {:g}; the total must be above 0", exact);
      return;
    }
    if (failed) return;
    color::MixDef mix;
    mix.terms.reserve(c->parts.size());
    for (const ColorDef::Part& part : c->parts)
      mix.terms.push_back({part.weight, part.color->numeric});
    c->numeric = color::Color::make(std::move(mix));
    if (!evaluated_checks(f, {t[1].start(), t.back().end()}, *c)) return;
    set_color(std::move(c));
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
      mention_current_color();
      return false;
    };
    auto current_color = [&]() {
      use_current(NameKind::Color);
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
          mention_current_color();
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
          mention_current_color();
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
          report(f, RuleId::IllegalValue, t[1].range(), "index of refraction {} is {}",
                 word(f, t[1]),
                 nr > 0 ? "too small: Radiance's parser rejects values at or below 1e-6"
                        : "not above 0");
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
             after,
             m.ed > kEmitterEd ? " (mgf2rad skips this check for emitters: ed above 0.1)" : "");
    else if (after >= 1 - kEnergyTolerance && after <= 1 + kEnergyTolerance &&
             before < 1 - kEnergyTolerance)
      report(f, RuleId::ReflectanceReachesOne, args,
             "rd + td + rs + ts is now exactly 1; the specification asks for less than 1");
  }

  // ---- geometry ----

  std::uint32_t vertex_use(FileId f, const Token& t) {
    return vertex_use(f, t, hash_of(word(f, t)));
  }
  std::uint32_t vertex_use(FileId f, const Token& t, std::uint64_t hash) {
    std::uint32_t v = resolve_hashed(NameKind::Vertex, word(f, t), hash);
    if (v == kNone || m_.versions[v].unknown)
      v = undefined(f, t, NameKind::Vertex);
    else
      use(v);
    // The main file's geometry uses are most of a large file's references; queries find them
    // from the text when asked (main_vertex_use_at), so they are not kept unless a test wants
    // them for comparison.
    if (options_.record_main_geometry || !reading_main_ || frames_.size() != 1)
      note_reference(f, t, NameKind::Vertex, Role::Geometry, v);
    return v;
  }

  const VertexValue* vertex_value(std::uint32_t v) {
    if (v == kNone || m_.versions[v].unknown) return nullptr;
    value_read(NameKind::Vertex, m_.versions[v].value);
    return &m_.vertices[m_.versions[v].value];
  }

  void geometry(FileId f, const LogicalLine& line, Entity e) {
    const std::span<const Token> t = line.tokens;
    use_current(NameKind::Material);
    ++m_.stats.surfaces;
    add_surface_instances(instances_);
    m_.files[f].has_geometry = true;
    set_geometry_flag(true);
    if (options_.record_surfaces) {
      const Scope* s = innermost_transform();
      m_.surfaces.push_back({site(f, t[0]), e, s ? s->record : kNone});
    }
    if (options_.geometry_checks && recording()) note_geometry();
    switch (e) {
      case Entity::Face:
      case Entity::FaceHoles:
        return face(f, line, e == Entity::FaceHoles);
      case Entity::Prism: {
        shape_.clear();
        for (std::size_t i = 1; i + 1 < t.size(); ++i) shape_.push_back(vertex_use(f, t[i]));
        const double length = number(f, t.back());
        if (length == 0) {
          report(f, RuleId::IllegalValue, t.back().range(), "prism length is 0");
          return;
        }
        if (std::abs(length) <= kReferenceTiny) tiny(f, t.back(), "prism length");
        check_prism(f, t, length);
        return;
      }
      case Entity::Sphere: {
        const std::uint32_t c = vertex_use(f, t[1]);
        const double r = number(f, t[2]);
        if (r == 0) {
          report(f, RuleId::IllegalValue, t[2].range(), "sphere radius is 0");
          return;
        }
        if (sphere_cones_vanish(r))
          report(f, RuleId::TinyDimension, t[2].range(),
                 "sphere radius {} is at most {}: Radiance's parser, for programs that do not read "
                 "spheres themselves, makes a sphere of cones, and rounds the radius of the cones "
                 "at its poles (r times sin 18 degrees) to 0 whatever the units; it then rejects "
                 "the sphere",
                 word(f, t[2]), std::abs(r) <= kReferenceTiny ? "1e-6" : "about 3.236e-6");
        const std::uint32_t vs[] = {c};
        check_curved(f, t, e, vs, r, 0);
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
        // The signs are compared as Radiance's parser compares them, after its rounding: a radius
        // of at most 1e-6 is an apex there, whatever its sign (reported below).
        // Both tiny and of opposite signs: illegal in MGF and rejected there (both are 0).
        const double q1 = reference_rounded(r1), q2 = reference_rounded(r2);
        const bool signs_differ = (r1 < 0 && r2 > 0) || (r1 > 0 && r2 < 0);
        if ((q1 < 0 && q2 > 0) || (q1 > 0 && q2 < 0) || (signs_differ && q1 == 0 && q2 == 0)) {
          report(f, RuleId::IllegalValue, {t[2].start(), r2_token.end()},
                 "cone radii {} and {} have opposite signs", word(f, t[2]), word(f, r2_token));
          return;
        }
        // Radiance's parser rounds a radius at or below 1e-6 to 0: when that leaves no radius
        // (a cylinder's, or both of a cone's), it rejects the surface. Valid MGF, so a
        // portability finding (MGF509), which says what happens.
        if (std::abs(r1) <= kReferenceTiny && std::abs(r2) <= kReferenceTiny) {
          report(f, RuleId::TinyDimension, {t[2].start(), r2_token.end()},
                 "{} at most 1e-6, which Radiance's parser rounds to 0 whatever the units: it "
                 "then rejects the {}",
                 e == Entity::Cyl ? "the radius is" : "both radii are",
                 e == Entity::Cyl ? "cylinder" : "cone");
        } else
          for (const Token* r : {&t[2], &r2_token}) {
            const double v = number(f, *r);
            if (v != 0 && std::abs(v) <= kReferenceTiny) {
              if (signs_differ)
                report(f, RuleId::TinyDimension, r->range(),
                       "radius {} is at most 1e-6, which Radiance's parser rounds to 0 whatever "
                       "the units; only so does it accept the cone, whose radii MGF requires to "
                       "have one sign: write 0",
                       word(f, *r));
              else
                tiny(f, *r, "radius");
              break;
            }
          }
        const VertexValue *va = vertex_value(a), *vb = vertex_value(b);
        if (va && vb) {
          const auto pa = m_.vertex_point(*va), pb = m_.vertex_point(*vb);
          m_.stats.numbers_parsed += 6;
          const std::array<double, 3> origin{0, 0, 0};
          const std::array<double, 3>& p1 = pa ? *pa : origin;
          const std::array<double, 3>& p2 = pb ? *pb : origin;
          // Radiance's parser rejects the axis when its squared length is 0, which ends a
          // little apart (1e-163) also give: their square underflows.
          const double dx = p1[0] - p2[0], dy = p1[1] - p2[1], dz = p1[2] - p2[2];
          if (dx * dx + dy * dy + dz * dz == 0) {
            report(f, RuleId::IllegalValue, {t[1].start(), t[3].end()},
                   "the axis ends {} and {} {}", mgf::quoted(word(f, t[1])),
                   mgf::quoted(word(f, t[3])),
                   p1 == p2 ? "are at the same point"
                            : "are so close that the square of their distance underflows to 0: "
                              "Radiance's parser takes them for one point");
            return;
          }
        }
        const std::uint32_t vs[] = {a, b};
        check_curved(f, t, e, vs, r1, r2);
        return;
      }
      case Entity::Ring:
      case Entity::Torus: {
        const std::uint32_t c = vertex_use(f, t[1]);
        const double rmin = number(f, t[2]), rmax = number(f, t[3]);
        bool ok = true;
        if (const VertexValue* vc = vertex_value(c)) {
          const auto n = m_.vertex_normal(*vc);
          m_.stats.numbers_parsed += 3;
          // The squared length as Radiance's parser computes it when it normalises the `n`
          // line (REFERENCE.md §7.1): a normal so short that it underflows to 0 (1e-200) is kept
          // unnormalised, and one so long that it overflows (1e200) is zeroed; either is then no
          // normal to it. Any other (1e-7 included) becomes a unit vector.
          const double squared = n ? (*n)[0] * (*n)[0] + (*n)[1] * (*n)[1] + (*n)[2] * (*n)[2] : 0;
          const bool given = n && ((*n)[0] != 0 || (*n)[1] != 0 || (*n)[2] != 0);
          if (!given || squared == 0 || !std::isfinite(squared)) {
            report(f, RuleId::IllegalValue, t[1].range(),
                   "{} centre {} has no normal{}: the normal gives the {}'s axis",
                   syntax::entity_spec(e).keyword, mgf::quoted(word(f, t[1])),
                   !given ? ""
                   : squared == 0
                       ? " that Radiance's parser can use (it is too short: its squared length "
                         "underflows)"
                       : " that Radiance's parser can use (it is too long: its squared "
                         "length overflows)",
                   e == Entity::Ring ? "ring" : "torus");
            ok = false;
          }
        }
        const Range radii{t[2].start(), t[3].end()};
        // Radiance's parser tests the radii with rmin rounded (at most 1e-6 is 0), so it accepts
        // a few pairs that MGF forbids (a tiny negative rmin): those are portability findings.
        const double qmin = reference_rounded(rmin);
        bool legal;  // what MGF allows, with the radii as written
        if (e == Entity::Ring) {
          legal = rmin >= 0 && rmax > rmin;
          if (qmin < 0 || rmax <= qmin) {
            report(f, RuleId::IllegalValue, radii,
                   "ring radii must satisfy 0 <= rmin < rmax; found rmin {} and rmax {}",
                   word(f, t[2]), word(f, t[3]));
            ok = false;
          }
        } else {
          legal = (rmin >= 0 && rmax > rmin) || (rmax < rmin && rmin <= 0);
          const double sign = qmin != 0 ? (qmin > 0 ? 1 : -1) : (rmax > 0 ? 1 : rmax < 0 ? -1 : 0);
          if (sign == 0 || sign * (rmax - qmin) <= 0) {
            report(
                f, RuleId::IllegalValue, radii,
                "torus radii {} and {} are impossible: use 0 <= rmin < rmax (outward normals) or "
                "rmax < rmin <= 0 (inward)",
                word(f, t[2]), word(f, t[3]));
            ok = false;
          }
        }
        if (ok && e == Entity::Torus && torus_cones_vanish(rmin, rmax))
          report(f, RuleId::TinyDimension, radii,
                 "torus radii {} and {} are so small that Radiance's parser, for programs that do "
                 "not read tori themselves, makes the torus of cones of which one has both radii "
                 "at most 1e-6; it rounds them to 0 whatever the units and rejects the torus",
                 word(f, t[2]), word(f, t[3]));
        else if (ok && !legal)
          report(f, RuleId::TinyDimension, radii,
                 "{} radii {} and {} break MGF's rule ({}); Radiance's parser accepts them only "
                 "because it rounds an rmin of at most 1e-6 to 0: write 0",
                 e == Entity::Ring ? "ring" : "torus", word(f, t[2]), word(f, t[3]),
                 e == Entity::Ring ? "0 <= rmin < rmax"
                                   : "0 <= rmin < rmax, or rmax < rmin <= 0 for inward normals");
        const std::uint32_t vs[] = {c};
        if (ok) check_curved(f, t, e, vs, rmin, rmax);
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

  void face(FileId f, const LogicalLine& line, bool holes) {
    const std::span<const Token> t = line.tokens;
    // Consecutive repeats are found by comparing the versions the names resolved to (the same
    // name resolves to the same version), which is cheaper than comparing the words.
    contour_.clear();
    shape_.clear();
    sizes_.clear();
    bool repeated = false;
    auto check_contour = [&]() {
      const std::size_t n = contour_.size();
      for (std::size_t i = 0; n > 1 && i < n; ++i) {
        const std::size_t next = i + 1 < n ? i + 1 : 0;
        if (contour_[i].second != contour_[next].second) continue;
        const Token& at = t[contour_[next == 0 ? i : next].first];
        // Through the face checks' sink: with theirs, these findings wait for the face thread
        // and keep their place among its own under the rule's cap.
        report_finding(f, RuleId::RepeatedVertex, at.range(),
                       fmt::format("vertex {} follows itself{}: a zero-length edge",
                                   mgf::quoted(word(f, at)), next == 0 ? " (last and first)" : ""));
        repeated = true;
        break;
      }
      if (n > 0) sizes_.push_back(static_cast<std::uint32_t>(n));
      contour_.clear();
    };
    hashes_.clear();
    for (std::size_t i = 1; i < t.size(); ++i) {
      hashes_.push_back(hash_name(word(f, t[i])));
      table(NameKind::Vertex).prefetch(hashes_.back());
    }
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (holes && word(f, t[i]).starts_with('-')) {
        check_contour();
        continue;
      }
      shape_.push_back(vertex_use(f, t[i], hashes_[i - 1]));
      contour_.emplace_back(i, shape_.back());
    }
    check_contour();
    if (options_.geometry_checks && !repeated) check_face(f, t, holes, line);
  }

  // ---- numeric geometry checks ----
  //
  // Positions are parsed from the vertices' `p` lines only here, and transformed to world space
  // with the innermost transform's world (built on the first geometry that needs it, memoised).
  // What depends on where the geometry lives uses world space: the range of the coordinates
  // (MGF314) and features lost to rounding at their magnitude (MGF317). What a similarity
  // cannot change (degeneracy, planarity, same positions, collinear starts, hole splicing) uses
  // the positions as written, so that the rounding of a transform can neither invent nor hide
  // it, and every read of an include gives the same verdict.

  // The world transform of geometry read now: nullptr for none (identity). `skip` is set when
  // the world is unknown (malformed transform words) or invalid (reported at its xf by MGF314,
  // or by the rules of its words).
  const geometry::Transform* geometry_world(bool& skip) {
    skip = false;
    Scope* s = innermost_transform();
    if (!s) return nullptr;
    if (s->opaque || !s->context) {
      skip = true;
      return nullptr;
    }
    const geometry::Transform& w = s->context->world();
    if (!s->world_checked) check_worlds();
    if (!w.valid()) {
      skip = true;
      return nullptr;
    }
    return &w;
  }

  // Reports MGF314 at the outermost open transform whose world (its own matrix composed with the
  // enclosing ones) is out of range, once; the worlds are already built by the innermost's.
  void check_worlds() {
    // Scopes are checked outermost first and stay so until popped: from the innermost one
    // checked, with what it found (a deep nest costs its depth once, not per scope).
    if (scopes_.empty()) return;
    build_along_chain(
        scopes_.size() - 1, unchecked_, [](const Scope& t) { return t.last_checked; },
        [&](Scope& s, const Scope* around) { check_world(s, around); });
  }

  // check_worlds() for transform scope `s`, whose enclosing one `around` is checked.
  void check_world(Scope& s, const Scope* around) {
    constexpr std::uint32_t kRange =
        geometry::kXfScaleOverflow | geometry::kXfScaleUnderflow | geometry::kXfNonFiniteResult;
    // (Inside a malformed transform everything is: nothing to check, here or further in.)
    if (s.opaque || !s.context) return;
    const auto i = static_cast<std::size_t>(&s - scopes_.data());
    bool parent_valid = !around || around->chain_valid;
    bool last_valid = !around || around->chain_last_valid;
    s.chain_between_valid = !around || around->chain_between_valid;
    const geometry::Transform& w = s.context->world();
    if (!s.world_checked) {
      s.world_checked = true;
      if (w.valid()) {
        note_world_scale(w);
      } else if (parent_valid) {
        if (w.issues & kRange) {
          const bool own = !s.context->local().valid();
          const std::string_view whose =
              own ? "this transform's" : "this transform's composed (with the enclosing ones)";
          if (w.issues & geometry::kXfScaleUnderflow)
            report_finding(
                s.at.file, RuleId::TransformOutOfRange, s.at.range(),
                fmt::format(
                    "{} scale underflows the double range: everything inside collapses to one "
                    "point (the geometry inside is not checked)",
                    whose));
          else if (w.issues & geometry::kXfScaleOverflow)
            report_finding(
                s.at.file, RuleId::TransformOutOfRange, s.at.range(),
                fmt::format(
                    "{} scale overflows the double range: everything inside is sent to infinity "
                    "(the geometry inside is not checked)",
                    whose));
          else
            report_finding(
                s.at.file, RuleId::TransformOutOfRange, s.at.range(),
                fmt::format(
                    "{} matrix overflows the double range (the geometry inside is not checked)",
                    whose));
          if (!own) note_sensitive();
        }
      }
    }
    parent_valid = parent_valid && w.valid();
    // Instance 0 is what the geometry inside is checked in; the other instances of the arrays
    // in force have their own scales and offsets (`-a 3 -s 1e200` makes 1e400 in its third).
    // The last instance of every array is checked here, the ones between by check_between().
    const std::shared_ptr<const geometry::TransformContext>& last = last_of(i);
    if (!s.last_checked && parent_valid && last) {
      const geometry::Transform& lw = last->world();
      // Whether this transform's own array leaves the range, with the enclosing transforms at
      // instance 0 (made only for a last instance out of range).
      const auto own_array_leaves = [&] {
        const geometry::XfProgram& program = s.context->program();
        return program.dimensions() > 0 &&
               !geometry::TransformContext(program, s.context->parent(), program.last_index())
                    .world()
                    .valid();
      };
      // (A valid last instance bounds what a summary of an include read here may be replayed
      // under, as instance 0's world does.)
      if (lw.valid()) {
        note_world_scale(lw);
      } else if (lw.issues & kRange) {
        // Reported where it first goes out of range; inside, only a transform whose own array
        // does so again (the enclosing one's part is in WorldAtEntry for summaries).
        const bool own = own_array_leaves();
        if (last_valid || own)
          report_finding(
              s.at.file, RuleId::TransformOutOfRange, s.at.range(),
              fmt::format(
                  "in the last instance of {} (each array at its last count), the {} the double "
                  "range (the geometry inside is checked in instance 0 only)",
                  own ? "this transform's array"
                      : "the arrays in force here (composed with the enclosing transforms)",
                  lw.issues & geometry::kXfScaleUnderflow  ? "scale underflows"
                  : lw.issues & geometry::kXfScaleOverflow ? "scale overflows"
                                                           : "transform overflows"));
        note_sensitive();  // (reported here or not, what is reported depends on the world)
      }
    }
    s.last_checked = true;
    last_valid = last_valid && (!last || last->world().valid());
    s.chain_valid = parent_valid;
    s.chain_last_valid = last_valid;
    if (last) check_between(i);
  }

  // What the instances of the arrays in force at transform scope scopes_[i] can reach; built
  // once per scope, from the nearest enclosing scope's (a deep nest is built once, front to back).
  const ChainBounds& bounds_of(std::size_t i) {
    if (!scopes_[i].bounds_built)
      build_along_chain(
          i, bounds_pending_, [](const Scope& t) { return t.bounds_built; },
          [](Scope& t, const Scope* enclosing) {
            t.bounds =
                extend_bounds(enclosing ? &enclosing->bounds : nullptr, t.context->program());
            t.bounds_built = true;
          });
    return scopes_[i].bounds;
  }

  // Makes a value of the transform scopes on the chain ending at scopes_[i] that lack it
  // (`done`), outermost first, each from the one around it (`make(scope, enclosing or null)`),
  // starting at the nearest enclosing scope that has it. `pending` is the caller's own work
  // list: check_worlds() calls bounds_of() and last_of() from its `make`.
  template <typename Done, typename Make>
  void build_along_chain(std::size_t i, std::vector<std::size_t>& pending, Done done, Make make) {
    pending.clear();
    std::size_t j = i;
    for (; j != Scope::kNoScope && !done(scopes_[j]); j = enclosing_transform(j))
      pending.push_back(j);
    const Scope* enclosing = j != Scope::kNoScope ? &scopes_[j] : nullptr;
    for (auto it = pending.rbegin(); it != pending.rend(); ++it) {
      Scope& t = scopes_[*it];
      make(t, enclosing);
      enclosing = &t;
    }
  }

  // The transform scope enclosing transform scope scopes_[i], or kNoScope.
  std::size_t enclosing_transform(std::size_t i) const { return i == 0 ? Scope::kNoScope : i - 1; }

  // The bounds of a context whose enclosing ones have `outer` (null: none) and whose own
  // transform is `p`.
  static ChainBounds extend_bounds(const ChainBounds* outer, const geometry::XfProgram& p) {
    const geometry::XfProgram::Bounds b = p.bounds();
    ChainBounds c;
    const double outer_hi = outer ? outer->scale_hi : 0;
    c.scale_lo = (outer ? outer->scale_lo : 0) + b.log2_scale_lo;
    c.scale_hi = outer_hi + b.log2_scale_hi;
    // world = local·outer: t = t_local·m_outer + t_outer.
    c.offset = geometry::log2_sum(b.log2_offset + outer_hi,
                                  outer ? outer->offset : -std::numeric_limits<double>::infinity());
    c.partial_out = (outer && outer->partial_out) || b.partial_out_of_range;
    c.partial_overflow = (outer && outer->partial_overflow) || b.partial_overflow;
    return c;
  }

  // The same for context `c` and its chain, from the contexts alone (for a scope closed since).
  static ChainBounds bounds_along(const geometry::TransformContext& c) {
    std::vector<const geometry::XfProgram*> chain;
    for (const geometry::TransformContext* p = &c; p; p = p->parent().get())
      chain.push_back(&p->program());
    ChainBounds b;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
      b = extend_bounds(it == chain.rbegin() ? nullptr : &b, **it);
    return b;
  }

  // The instances between the first and the last of the arrays in force at transform scope `s`
  // (`around`: the transform scope enclosing it): a rotating step reaches its farthest offset
  // in one between (`xf -a 8 -rz 45 -t 1e308 0 0`), and of two dimensions that scale in
  // opposite senses neither instance 0 nor the last is the extreme (`xf -s 1e200 -a 2 -s 1e-200
  // -a 2 -s 1e200` has 1e400 at [0, 1]). Bounds rule it out for every sane file; where they do
  // not, each instance is built (up to a budget), and past it the bounds decide where exact.
  void check_between(std::size_t i) {
    Scope& s = scopes_[i];
    // Only where instance 0 and the last are in range (else they are what is reported), and
    // once per chain.
    if (!s.chain_between_valid || !s.chain_valid || !s.chain_last_valid) return;
    const ChainBounds& bounds = bounds_of(i);
    for (Recorder& r : recorders_) {  // (for replays under another world: carry_world())
      r.world.between_lo = std::fmin(r.world.between_lo, bounds.scale_lo);
      r.world.between_hi = std::fmax(r.world.between_hi, bounds.scale_hi);
      r.world.between_offset = std::fmax(r.world.between_offset, bounds.offset);
    }
    if (bounds.far_inside()) return;
    const bool scale_out =
        bounds.partial_out || bounds.scale_hi > 1023.99 || bounds.scale_lo < -1022;
    note_sensitive();  // (what is found depends on the arrays around: no replay elsewhere)
    std::vector<std::vector<std::int64_t>> at;
    std::uint32_t issues = 0;
    const std::uint64_t spent = between_work_;
    const BetweenSearch found = first_invalid_instance(*s.context, between_work_, at, issues);
    for (Recorder& r : recorders_) r.between_work += between_work_ - spent;
    // Too many instances to build: the bounds decide, where they are exact. The scale's are
    // (up to the rounding of its logarithm); the translation's is only an upper bound (8 steps
    // of -rz 45 reach 2.6 steps, the bound says 8·√3), and an error for what may not happen
    // would be worse than the silence of before, so that case stays unreported.
    if (found == BetweenSearch::AllValid || (found == BetweenSearch::TooMany && !scale_out)) return;
    s.chain_between_valid = false;  // (reported: not again inside)
    // Its own array alone, or with others around.
    bool others = false;
    for (auto c = s.context->parent(); c && !others; c = c->parent())
      others = c->program().dimensions() > 0;
    const std::string_view whose =
        !others ? "this transform's array"
                : "the arrays in force here (composed with the enclosing transforms)";
    if (found == BetweenSearch::Found) {
      std::string index;
      for (const std::vector<std::int64_t>& dims : at)
        for (const std::int64_t k : dims)
          index += fmt::format("{}{}", index.empty() ? "" : ", ", k);
      report_finding(
          s.at.file, RuleId::TransformOutOfRange, s.at.range(),
          fmt::format("in instance [{}] of {}, between the first and the last, the {} the double "
                      "range (the geometry inside is checked in instance 0 only)",
                      index, whose,
                      issues & geometry::kXfScaleUnderflow  ? "scale underflows"
                      : issues & geometry::kXfScaleOverflow ? "scale overflows"
                                                            : "transform overflows"));
      return;
    }
    report_finding(
        s.at.file, RuleId::TransformOutOfRange, s.at.range(),
        fmt::format(
            "in an instance of {} between the first and the last, the scale {} the "
            "double range (the geometry inside is checked in instance 0 only)",
            whose,
            bounds.scale_hi > 1023.99 || bounds.partial_overflow ? "overflows" : "underflows"));
  }

  enum class BetweenSearch { AllValid, Found, TooMany };
  // Instances built per chain, at most (every count Radiance's parser takes, 32767, in one
  // dimension: a few milliseconds); chains this deep at most; transforms built per chain and in
  // all (a second or two: past it, what is found depends on the order of the arrays).
  static constexpr std::uint64_t kBetweenInstances = std::uint64_t{1} << 16;
  static constexpr std::size_t kBetweenDepth = 4096;
  static constexpr std::uint64_t kBetweenChainWork = std::uint64_t{1} << 20;
  static constexpr std::uint64_t kBetweenWork = std::uint64_t{1} << 23;
  // Builds the world of every instance of the arrays on `c`'s chain (each context's program at
  // every index of its dimensions, the innermost fastest), within the budgets above (`work`
  // counts the transforms built so far); the first invalid one's index vectors (outermost
  // first) and issues.
  static BetweenSearch first_invalid_instance(const geometry::TransformContext& c,
                                              std::uint64_t& work,
                                              std::vector<std::vector<std::int64_t>>& at,
                                              std::uint32_t& issues) {
    if (work >= kBetweenWork) return BetweenSearch::TooMany;
    std::vector<const geometry::XfProgram*> chain;  // outermost first
    for (const geometry::TransformContext* p = &c; p; p = p->parent().get()) {
      if (chain.size() == kBetweenDepth) return BetweenSearch::TooMany;
      chain.push_back(&p->program());
    }
    std::reverse(chain.begin(), chain.end());
    std::uint64_t total = 1;
    for (const geometry::XfProgram* p : chain) {
      const geometry::InstanceCount n = p->instance_count();
      if (n.overflow || n.value > kBetweenInstances || total * n.value > kBetweenInstances)
        return BetweenSearch::TooMany;
      total *= n.value;
    }
    const std::uint64_t cost = total * chain.size();
    if (cost > kBetweenChainWork || work + cost > kBetweenWork) return BetweenSearch::TooMany;
    work += cost;
    // Transforms without arrays have one instance: built once.
    std::vector<geometry::Transform> fixed(chain.size());
    for (std::size_t j = 0; j < chain.size(); ++j)
      if (chain[j]->dimensions() == 0) fixed[j] = chain[j]->instance();
    std::vector<std::uint64_t> number(chain.size());
    for (std::uint64_t k = 0; k < total; ++k) {
      std::uint64_t rest = k;
      for (std::size_t j = chain.size(); j-- > 0;) {
        const std::uint64_t n = chain[j]->instance_count().value;
        number[j] = rest % n;
        rest /= n;
      }
      geometry::Transform w;
      for (std::size_t j = 0; j < chain.size(); ++j) {
        const geometry::Transform local =
            chain[j]->dimensions() == 0 ? fixed[j]
                                        : chain[j]->instance(chain[j]->instance_index(number[j]));
        w = j == 0 ? local : geometry::compose(local, w);
        if (w.valid()) continue;
        at.clear();
        for (std::size_t d = 0; d < chain.size(); ++d)
          if (chain[d]->dimensions() > 0) at.push_back(chain[d]->instance_index(number[d]));
        issues = w.issues;
        return BetweenSearch::Found;
      }
    }
    return BetweenSearch::AllValid;
  }

  // The context of the last instance of the arrays in force in scopes_[i] (a transform scope),
  // or null when none is; built once per scope, from the nearest enclosing scope's (so a deep
  // nest is built once, front to back).
  const std::shared_ptr<const geometry::TransformContext>& last_of(std::size_t i) {
    if (!scopes_[i].last_built)
      build_along_chain(
          i, last_pending_, [](const Scope& t) { return t.last_built; },
          [](Scope& t, const Scope* enclosing) {
            t.last = last_instance(t.context, enclosing);
            t.last_built = true;
          });
    return scopes_[i].last;
  }

  // The context of the last instance of every array on `c`'s chain (each `-a` at its count
  // minus one), or null when the chain has no array. `enclosing` is the enclosing scope when it
  // holds c's parent, whose own answer is then reused (a deep nest is built once).
  static std::shared_ptr<const geometry::TransformContext> last_instance(
      const std::shared_ptr<const geometry::TransformContext>& c, const Scope* enclosing) {
    std::vector<std::shared_ptr<const geometry::TransformContext>> chain{c};
    std::shared_ptr<const geometry::TransformContext> base;
    if (!(enclosing && enclosing->context == c->parent() && enclosing->last_built))
      for (auto p = c->parent(); p; p = p->parent()) chain.push_back(p);
    else
      base = enclosing->last;
    bool arrays = base != nullptr;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const geometry::XfProgram& program = (*it)->program();
      arrays |= program.dimensions() > 0;
      if (!arrays) continue;
      base = std::make_shared<const geometry::TransformContext>(
          program, base ? base : (*it)->parent(), program.last_index());
    }
    return base;
  }

  // The positions of `versions` for the checks (face_checks.hpp) into points_, and whether
  // every one has a normal (an `n` line). False when a vertex is unknown.
  bool point_refs(std::span<const std::uint32_t> versions, bool* has_normals = nullptr) {
    points_.clear();
    bool normals = true;
    for (std::uint32_t v : versions) {
      const VertexValue* vv = vertex_value(v);
      if (!vv) return false;
      points_.push_back({vv->point, m_.versions[v].value});
      normals &= vv->normal.valid();
    }
    if (has_normals) *has_normals = normals;
    return true;
  }
  bool gather(FileId f, const Token& keyword, std::span<const std::uint32_t> versions,
              const geometry::Transform* w) {
    return point_refs(versions) && checks_.gather(f, keyword, points_, w);
  }

  // A face of a large main file goes to the face thread (started at the first one); anything
  // else, or when no thread can be had, is checked here.
  void check_face(FileId f, std::span<const Token> t, bool holes, const LogicalLine& line) {
    bool skip = false;
    const geometry::Transform* w = geometry_world(skip);
    bool normals = false;
    if (skip || !point_refs(shape_, &normals)) return;
    if (FaceCheckThread* thread = face_thread_for(f)) {
      bool known = true;
      for (const PointRef& p : points_) known &= !p.point.valid() || thread->knows(p.point.file);
      if (known) {
        // The world lives in its transform context, which the main file's transform record
        // keeps until the model goes: past the thread's end.
        thread->add(line.begin, line.first_line, holes, normals, w, sizes_, points_);
        return;
      }
    }
    checks_.check_face(f, t, holes, sizes_, points_, w, normals);
  }

  // The face thread, if faces of file `f` read now go to it: the main file's own lines (where
  // no include is being recorded), from Options::face_thread_bytes on, with a second core.
  FaceCheckThread* face_thread_for(FileId f) {
    if (!reading_main_ || frames_.size() != 1 || recording()) return nullptr;
    if (face_thread_ || face_thread_tried_) return face_thread_.get();
    face_thread_tried_ = true;
    const std::size_t bytes = m_.files[f].text.size();
    // Not for a stopped analysis (analyze_until): its diagnostics are not sorted at the end, so
    // the merged ones would not be where an inline run puts them; and it is a query's, short.
    if (options_.face_thread_bytes == 0 || bytes < options_.face_thread_bytes ||
        options_.stop_file || std::thread::hardware_concurrency() < 2)
      return nullptr;
    std::vector<std::string_view> texts;
    for (const FileInfo& info : m_.files) texts.push_back(info.text);
    try {
      // Where a filter may hide findings past the cap, both sides keep those too, for the merge
      // to ask it about each in order.
      const bool keep_counted = options_.filter && may_hide(f);
      face_thread_ =
          std::make_unique<FaceCheckThread>(std::move(texts), f, options_.max_findings_per_rule,
                                            keep_counted, options_.eager_numerics);
      deferred_ = CappedFindings(options_.max_findings_per_rule, keep_counted);
    } catch (const std::exception&) {
      // No thread (or memory for it) to be had: checked inline, as for a small file.
      m_.stats.face_thread_refused = true;
      return nullptr;
    }
    return face_thread_.get();
  }

  // Waits for the face thread and stores its findings, in the order an inline run would have
  // made them (interleaved with the fold's own findings of those rules in that file).
  void finish_face_thread() {
    if (!face_thread_) return;
    m_.stats.faces_threaded += face_thread_->faces();
    FaceCheckThread::Result r = face_thread_->finish();
    face_thread_.reset();
    numerics::work_counters() += r.work;
    m_.stats.numbers_parsed += r.numbers_parsed;
    CappedFindings mine = std::exchange(deferred_, CappedFindings(options_.max_findings_per_rule));
    const auto store = [&](CappedFindings::Finding& x) {
      report_once_now(x.file, x.rule, x.range, std::move(x.message));
    };
    std::size_t next = 0;
    for (CappedFindings::Finding& x : r.findings.findings) {
      for (; next < mine.findings.size() && mine.findings[next].face <= x.face; ++next)
        store(mine.findings[next]);
      store(x);
    }
    for (; next < mine.findings.size(); ++next) store(mine.findings[next]);
    // Either side's counted findings: left out, as they would have been inline (the summary is
    // already at the first one left out).
    for (const std::vector<std::uint64_t>* more : {&r.findings.more, &mine.more})
      for (std::size_t i = 0; i < more->size(); ++i) {
        if ((*more)[i] == 0) continue;
        const auto rule = static_cast<RuleId>(i);
        Overflow& o = overflow_[{m_.main_file, rule}];
        assert(capped(o.kept) && o.summary != kNone);
        o.more += (*more)[i];
        if (rule_info(rule).default_severity == Severity::Error)
          error_events_[m_.main_file] += (*more)[i];
      }
  }

  void check_prism(FileId f, std::span<const Token> t, double length) {
    if (!options_.geometry_checks) return;
    bool skip = false;
    const geometry::Transform* w = geometry_world(skip);
    if (skip || shape_.size() < 3 || !gather(f, t[0], shape_, w)) return;
    const double world_length = w ? w->length(length) : length;
    geometry::Prism prism{{checks_.world().begin(), checks_.world().end()}, world_length};
    const double at = FaceChecker::magnitude_of(checks_.world());
    // (Only whether it has a place at all: the base's analysis is polygon_checks()', below, and
    // its cheap filter spares most bases that analysis.)
    if (geometry::prism_beyond_range(prism)) return checks_.beyond_range(f, t[0]);
    if (checks_.collapses(f, t[0], "prism length", std::fabs(world_length), at)) return;
    // Radiance's parser takes the base's normal as the sum of its fan's cross products and
    // rejects the prism when that is zero (EILL): a base on one line, or one whose parts cancel
    // (a bow tie). A base merely too thin to tell from a line is MGF315's warning.
    if (geometry::reference_fan_normal_is_zero(checks_.local())) {
      report(f, RuleId::IllegalValue, {t[1].start(), t[t.size() - 2].end()},
             "the prism's base has no normal (its vertices lie on one line, or its parts cancel "
             "out), and Radiance's parser rejects the prism");
      return;
    }
    (void)checks_.polygon_checks(f, t[0], checks_.local(), "the prism's base");
  }

  // sph, cyl, cone, ring, torus whose raw values passed MGF301: world-space range and collapse.
  void check_curved(FileId f, std::span<const Token> t, Entity e,
                    std::span<const std::uint32_t> versions, double r1, double r2) {
    if (!options_.geometry_checks) return;
    bool skip = false;
    const geometry::Transform* w = geometry_world(skip);
    if (skip || !gather(f, t[0], versions, w)) return;
    auto len = [&](double r) { return w ? w->length(r) : r; };
    geometry::Vec3 axis;
    if (e == Entity::Ring || e == Entity::Torus) {
      const auto n = m_.vertex_normal(*vertex_value(versions[0]));
      if (n) axis = {(*n)[0], (*n)[1], (*n)[2]};
      if (w) axis = w->normal(axis);
    }
    geometry::Primitive prim;
    double feature = 0;
    std::string_view what = "radius";
    switch (e) {
      case Entity::Sphere:
        prim = geometry::Sphere{checks_.world()[0], len(r1)};
        feature = std::fabs(len(r1));
        break;
      case Entity::Cyl:
      case Entity::Cone: {
        const double a1 = std::fabs(len(r1)), a2 = std::fabs(len(r2));
        const double ax = len(geometry::length(checks_.local()[0] - checks_.local()[1]));
        if (e == Entity::Cyl)
          prim = geometry::Cylinder{checks_.world()[0], len(r1), checks_.world()[1]};
        else
          prim = geometry::Cone{checks_.world()[0], len(r1), checks_.world()[1], len(r2)};
        feature = std::fmax(a1, a2);
        if (std::fmin(a1, a2) > 0) feature = std::fmin(a1, a2);
        if (ax < feature) feature = ax, what = "axis";
        break;
      }
      case Entity::Ring:
        prim = geometry::Ring{checks_.world()[0], axis, len(r1), len(r2)};
        feature = len(r2) - len(r1);
        if (r1 > 0) feature = std::fmin(feature, len(r1));
        what = "ring width";
        break;
      default:
        prim = geometry::Torus{checks_.world()[0], axis, len(r1), len(r2)};
        feature = std::fabs(len(r2) / 2 - len(r1) / 2);
        what = "tube radius";
        break;
    }
    // The other error bits are MGF301's, already checked on the raw values (or a consequence of
    // the collapse, such as cone ends that round to one point).
    if (geometry::check_primitive(prim) & geometry::kPrimNonFinite)
      return checks_.beyond_range(f, t[0]);
    (void)checks_.collapses(f, t[0], what, feature, FaceChecker::magnitude_of(checks_.world()));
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
      o.parent = innermost_object();
      if (o.parent != kNone) m_.objects[o.parent].children.push_back(node);
      m_.objects.push_back(std::move(o));
      if (prior) *prior = node + 1;
    }
    objects_.push_back({site(f, name), node, scopes_opened_++});
  }

  void close_scope(FileId f, const Token& keyword, bool object) {
    const std::string_view what = object ? "object" : "transform";
    const bool open = object ? objects_.size() > frames_.back().object_base
                             : scopes_.size() > frames_.back().scope_base;
    if (!open) {
      // The same finding whichever include reads the file (see close_file_scopes()).
      report(
          f, RuleId::UnmatchedClose, keyword.range(), "no {} is open in this file{}", what,
          inside_include()
              ? fmt::format("; an included file cannot close the including file's "
                            "{0}s{1}",
                            what,
                            object ? ""
                                   : " (Radiance's parser then loops forever if the `i` line has "
                                     "no transform, or fails with a seek error if what this "
                                     "closes is an array, and stops with an unmatched-close "
                                     "error at the `i` line if it has one)")
              : std::string());
      return;
    }
    // Something of the other kind opened inside it and still open: `opened` and `at` of the
    // innermost such, if any.
    const std::uint64_t opened = object ? objects_.back().opened : scopes_.back().opened;
    const bool overlaps = object ? !scopes_.empty() && scopes_.back().opened > opened
                                 : !objects_.empty() && objects_.back().opened > opened;
    if (overlaps) {
      const Site& outer = object ? objects_.back().at : scopes_.back().at;
      const Site& inner = object ? scopes_.back().at : objects_.back().at;
      if (Diagnostic* d = report(
              f, RuleId::OverlappingContexts, keyword.range(),
              "this closes the {} opened at line {} while the {} opened inside it at line {} is "
              "still open: scopes must nest, not overlap",
              what, outer.line + 1, object ? "transform" : "object", inner.line + 1))
        d->related.push_back({m_.files[inner.file].path, inner.range(), "opened here"});
    }
    if (object) {
      m_.objects[objects_.back().object].closed = site(f, keyword);
      objects_.pop_back();
      return;
    }
    const Scope s = scopes_.back();
    scopes_.pop_back();
    close_reread(s, true);
    // Include transforms are closed by the end of their file, not by a word.
    if (!s.include_transform && s.record != kNone && !m_.transforms[s.record].closed.valid())
      m_.transforms[s.record].closed = site(f, keyword);
    recompute_instances();
  }

  // The ObjectNode of the innermost open object, or kNone.
  std::uint32_t innermost_object() const {
    return objects_.empty() ? kNone : objects_.back().object;
  }

  // Statistics::surface_instances stops at its maximum (a lower bound then), as the instance
  // counts it sums do.
  static constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();
  static void saturating_add(std::uint64_t& total, std::uint64_t n) {
    total = n > kSaturated - total ? kSaturated : total + n;
  }
  void add_surface_instances(std::uint64_t n) { saturating_add(m_.stats.surface_instances, n); }

  // The product of the open arrays after a scope left the stack (kept per scope: dividing
  // would lose saturation, and multiplying them all again made closing cost the nesting depth).
  void recompute_instances() { instances_ = scopes_.empty() ? 1 : scopes_.back().instances_here; }

  // Pushes the transform given by t[first..]; for `i` and `ies` the scope belongs to the include.
  void open_transform(FileId f, std::span<const Token> t, std::size_t first, bool for_include,
                      bool allow_multiplier = false) {
    const std::span<const Token> words = t.subspan(first);
    std::vector<syntax::TransformStep> steps;
    DiagnosticSink dry(nullptr);
    const bool well_formed =
        syntax::parse_transform_words(words, m_.files[f].text, allow_multiplier, &steps, dry);
    std::uint64_t mine = 1;
    bool reread_by_reference = false;  // some count makes more than one instance for Radiance
    std::uint32_t dims = 0;
    bool saturated = false;
    bool wrapped = false;  // a count Radiance's parser gets otherwise (MGF508)
    std::string factors;
    for (const syntax::TransformStep& step : steps) {
      if (step.option != syntax::TransformOption::Array &&
          step.option != syntax::TransformOption::Iterate)
        continue;
      const Token& count_token = words[step.word + 1];
      const bool array = step.option == syntax::TransformOption::Array;
      std::optional<std::int64_t> written = count_token.cls == TokenClass::Integer
                                                ? syntax::parse_integer(word(f, count_token))
                                                : std::nullopt;
      if (written && (*written > std::numeric_limits<std::int32_t>::max() ||
                      *written < std::numeric_limits<std::int32_t>::min()))
        written.reset();  // MGF113
      if (!written && array) {
        // A count that is no 32-bit integer (MGF105, MGF113 say so): as many instances as
        // Radiance's parser makes of it (atoi, then 16 bits: `2.5` is 2, `1e3` 1, `x` none),
        // without the count findings below, which are about integers as written.
        const auto n = static_cast<std::uint64_t>(
            syntax::reference_array_instances(syntax::reference_atoi(word(f, count_token))));
        ++dims;
        reread_by_reference |= n > 1;
        mine = saturating_multiply(mine, n, saturated);
        factors += factors.empty() ? format_count(n) : " x " + format_count(n);
        continue;
      }
      const std::int64_t count = written.value_or(1);
      // What Radiance's parser makes of an array count: 16 bits (so -32769 is 32767), and one
      // instance for a value below 1.
      const bool wraps = array && static_cast<std::int16_t>(count) != count;
      if (count <= 0)
        report(f, RuleId::CountNotPositive, {words[step.word].start(), count_token.end()}, "{}",
               array ? fmt::format("`-a {}` asks for no instances; {}", count,
                                   wraps ? "instance 0 is what is checked here (Radiance's parser "
                                           "wraps the count, MGF508)"
                                         : "Radiance's parser makes one (instance 0), which is "
                                           "what is checked here")
                     : fmt::format("`-i {}` applies the following options zero times{}", count,
                                   count < 0 ? " (a negative count does not invert them)" : ""));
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
      const std::int64_t made = syntax::reference_array_instances(count);
      wrapped |= wraps;
      if (wraps)
        report(f, RuleId::ArrayCountWraps, count_token.range(),
               "array count {} is outside -32768..32767: Radiance's parser stores it in 16 bits "
               "and gets {} ({} instance{})",
               count, static_cast<std::int16_t>(count), made, made == 1 ? "" : "s");
      reread_by_reference |= made > 1;
      const auto n = static_cast<std::uint64_t>(std::max<std::int64_t>(count, 1));
      mine = saturating_multiply(mine, n, saturated);
      factors += factors.empty() ? format_count(n) : " x " + format_count(n);
    }
    if (dims > kReferenceMaxArrayDims)
      report(f, RuleId::TooManyArrayDimensions, words.front().range(),
             "{} array dimensions in one transform; Radiance's parser supports at most 8 (and "
             "reports more as \"Out of memory\")",
             dims);
    // (Only an `xf` array re-reads the file it is in; an `i ... -a` one re-reads the include.)
    const bool stdin_xf = options_.from_stdin && f == m_.main_file && word(f, t[0]) == "xf";
    if (dims > 0 && stdin_xf && !stdin_array_warned_) {
      stdin_array_warned_ = true;
      report(f, RuleId::ArrayFromStdin, t[0].range(),
             "arrays need a seekable file: read from standard input, Radiance's parser makes the "
             "first instance and then fails");
    }
    const std::uint64_t outer = instances_;
    instances_ = saturating_multiply(instances_, mine, saturated);
    if (dims > 0 && instances_ > kManyInstances && outer <= kManyInstances)
      report(f, RuleId::ManyInstances, t[0].range(), "this array makes {}{} instances ({}{}); {}",
             saturated ? "more than " : "", format_count(instances_), factors,
             outer > 1 ? fmt::format(", inside {} enclosing instances", format_count(outer)) : "",
             wrapped
                 ? "Radiance's parser wraps a count above 32767 (MGF508) and makes another number"
             : word(f, t[0]) == "ies"
                 ? "each instance is a copy of the luminaire"
                 : "Radiance's parser re-reads the enclosed lines once per instance");
    const std::string_view text = m_.files[f].text;
    Scope scope;
    scope.at = site(f, t[0]);
    scope.instances = mine;
    scope.opened = scopes_opened_++;
    scope.instances_here = instances_;
    scope.include_transform = for_include;
    const Scope* enclosing = innermost_transform();
    scope.opaque = !well_formed || (enclosing && enclosing->opaque);
    if (options_.geometry_checks && !scope.opaque) {
      // Cheap: groups the steps; no matrix is built until geometry inside asks for the world.
      scope.context = std::make_shared<const geometry::TransformContext>(
          geometry::XfProgram(geometry::xf_steps(words, text, steps)),
          enclosing ? enclosing->context : nullptr);
      if (options_.eager_numerics) (void)scope.context->world();
    }
    std::uint32_t* prior = reused(f, Record::Transform, t[0].offset);
    if (prior && *prior) {
      scope.record = *prior - 1;
    } else {
      scope.record = static_cast<std::uint32_t>(m_.transforms.size());
      if (prior) *prior = scope.record + 1;
      TransformRecord record{
          site(f, t[0]),
          text.substr(words.front().offset,
                      words.back().offset + words.back().length - words.front().offset),
          mine,
          dims,
          saturated,
          scope.context,
          enclosing ? enclosing->record : kNone,
          Site{}};
      m_.transforms.push_back(std::move(record));
    }
    if (recording() && options_.geometry_checks) note_geometry();
    // Radiance's parser reads the body again for the next instance: not from standard input,
    // where it fails after the first (MGF513).
    if (reread_by_reference && !stdin_xf) open_reread(scope);
    scopes_.push_back(std::move(scope));
  }

  // The innermost open transform, or nullptr.
  Scope* innermost_transform() { return scopes_.empty() ? nullptr : &scopes_.back(); }

  // ---- includes ----

  // Radiance's parser names an included file by the includer's name up to its last `/` and the
  // path as written, and opens that: `link/../x.mgf` follows a symbolic link `link`, and the
  // 96-byte limit counts that name. So an include in an included file is resolved from the name
  // of this reading (its include record's), not from the file's path as shown (normalised).
  std::string resolve_path(FileId f, std::string_view written) const {
    if (!written.empty() && written[0] == '/') return std::string(written);
    std::string_view name = m_.files[f].path;
    if (!frames_.empty() && frames_.back().file == f && frames_.back().include != kNone)
      name = m_.includes[frames_.back().include].resolved;
    return std::string(directory_of(name)) + std::string(written);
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
      m_.includes.push_back({site(f, path_token), f, kNone, resolved, t.size() > 2, {}});
      if (prior) *prior = record_index + 1;
    }
    if (options_.memoize_includes && reread_lines_ > options_.max_reread_lines) {
      // (Stored once per include line, however often it is reached, as every finding is.)
      m_.includes[record_index].not_followed = "the includes read files again too often";
      failed_include(
          f, report(f, RuleId::IncludeTooDeep, path_token.range(),
                    "the includes read so far have read files again for more than {} lines; not "
                    "following {} (each file here reads the next more than once: Radiance's "
                    "parser would read 2^depth files)",
                    format_count(options_.max_reread_lines), mgf::quoted(word(f, path_token))));
      return;
    }
    if (frames_.size() > options_.max_include_depth) {
      m_.includes[record_index].not_followed = "includes are nested too deep here";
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
        m_.includes[record_index].not_followed = "the file includes itself";
        failed_include(f, report(f, RuleId::IncludeCycle, path_token.range(),
                                 "{} includes itself{}; not following it",
                                 mgf::quoted(m_.files[fr.file].path, 200),
                                 fr.file == f ? "" : " through the files that include this one"));
        return;
      }
    FileId target;
    const auto known = file_by_key_.find(loaded->key);
    if (known != file_by_key_.end()) {
      target = known->second;
    } else {
      // Messages show the path normalised (`a/./../b` as `b`); the reference's own, textual
      // resolution is kept in the include record for the path-length check. Where `a` is a
      // symbolic link, `a/../b` is not `b` but b beside what `a` points to: then the file is
      // shown by its key (for the disk, its canonical path), which names what was read.
      const std::string& as_read = m_.includes[record_index].resolved;
      std::string shown = std::filesystem::path(as_read).lexically_normal().generic_string();
      if (shown != as_read && as_read.find("..") != std::string::npos &&
          files_.identity(shown) != loaded->key)
        shown = loaded->key;
      target = add_file(std::move(shown), loaded->key, loaded->text, preloading_);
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
    // (A stopped analysis keeps the include's transform: it is in force where the stop is.)
    if (t.size() > 2 && !stopped_ && !scopes_.empty() && scopes_.back().include_transform) {
      close_reread(scopes_.back(), true);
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
          d && first)  // first, before the include chain of this file (the linter reads it)
        d->related.insert(d->related.begin(),
                          {m_.files[target].path, first->range, first->message});
    }
  }

  // From now on, undefined names are probably the failed include's: they are not reported one by
  // one; the include's diagnostic `d` lists them at the end.
  void failed_include(FileId f, const Diagnostic* d) {
    not_replayable();  // whether an include fails depends on where it is read from
    // A preload's findings are not reported (it is linted on its own), but this one hides the
    // undefined names of the inputs read after it: it is a problem of the run (found by review:
    // a library's missing include made a scene full of undefined names pass).
    if (preloading_ && d)
      m_.problems.push_back(fmt::format(
          "{}:{}: {} (in a preload file: the names it would define are unknown, so undefined "
          "names are not reported)",
          m_.files[f].path, d->range.start.line + 1, d->message));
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
    if (t.size() > 2) {
      open_transform(f, t, 2, true, true);
      // Counted under its own arrays too: as if enclosed in `xf` (found by review).
      add_surface_instances(instances_);
      close_reread(scopes_.back(), false);
      scopes_.pop_back();
      recompute_instances();
      // The syntax layer has checked that a `-m` in first place has a number after it.
      if (t.size() > 3 && word(f, t[2]) == "-m") {
        const double m = syntax::parse_float(word(f, t[3]));
        if (m == 0)
          report(f, RuleId::LuminaireMultiplier, {t[2].start(), t[3].end()},
                 "`-m {}` scales every candela value to zero: the luminaire emits no light",
                 word(f, t[3]));
        else if (m < 0)
          report(f, RuleId::LuminaireMultiplier, {t[2].start(), t[3].end()},
                 "`-m {}` makes every candela value negative: the luminaire would emit negative "
                 "light",
                 word(f, t[3]));
      }
    } else {
      add_surface_instances(instances_);
    }
    std::string error;
    const LoadedFile* loaded = files_.load(resolved, error);
    // One record per line, however often its file is read (include and ies paths never share
    // an offset, so the include slot serves both).
    std::size_t record = m_.ies_files.size();  // this line's record, if made now
    if (std::uint32_t* prior = reused(f, Record::Include, path_token.offset); !prior || !*prior) {
      m_.ies_files.push_back({site(f, path_token), f, resolved, loaded != nullptr, {}});
      if (prior) *prior = static_cast<std::uint32_t>(m_.ies_files.size());
    }
    if (!loaded) {
      report(f, RuleId::InvalidIes, path_token.range(), "cannot read photometry file {}: {}",
             mgf::quoted(word(f, path_token)), error);
      return;
    }
    std::string tilt;
    if (auto problem = check_ies(loaded->text, &tilt)) {
      report(f, RuleId::InvalidIes, path_token.range(), "{}: {}", mgf::quoted(word(f, path_token)),
             *problem);
    } else if (!tilt.empty()) {
      // The tilt file is found as ies2rad finds it: an absolute path, or beside the photometry.
      const std::string at = tilt[0] == '/' ? tilt : std::string(directory_of(resolved)) + tilt;
      if (record < m_.ies_files.size()) m_.ies_files[record].tilt = at;  // (its date is watched)
      std::string tilt_error;
      if (!files_.load(at, tilt_error))
        report(f, RuleId::InvalidIes, path_token.range(),
               "{}: its TILT= line names the tilt file {}, which cannot be read: {}",
               mgf::quoted(word(f, path_token)), mgf::quoted(tilt, 200), tilt_error);
    }
  }

  Model& m_;
  FileSource& files_;
  const Options& options_;
  NameTable tables_[kNameKinds];
  std::uint32_t current_[kNameKinds] = {kNone, kNone, kNone};
  // The current version was made current by a selection (`K name`), which is a reference whose
  // hover shows the values at its line: field lines after it change the version after a use.
  bool selected_[kNameKinds] = {false, false, false};
  std::vector<Scope> scopes_;  // open transforms
  std::vector<ObjectScope> objects_;
  std::uint64_t scopes_opened_ = 0;  // objects and transforms opened so far
  std::vector<Frame> frames_;
  std::uint64_t instances_ = 1;  // product of the open arrays
  bool geometry_since_vertex_ = false;
  bool preloading_ = false;
  bool reading_main_ = false;  // the main file is being read (not a preload)
  std::unordered_map<std::uint32_t, std::uint32_t> last_rebinding_;  // symbol -> m_.rebindings
  std::uint64_t reread_lines_ = 0;  // logical lines of files read again (Options::max_reread_lines)
  std::uint32_t main_position_ = 0;  // begin of the main-file logical line being read
  bool stopped_ = false;
  bool stdin_array_warned_ = false;

  std::vector<std::uint32_t> visits_;  // per file: how often it was read
  struct Overflow {
    std::uint32_t kept = 0;       // findings stored
    std::uint64_t more = 0;       // left out, on the first read
    std::size_t summary = kNone;  // index of the summary in m_.diagnostics[file]
  };
  // Every rule's cap, per file (Options::max_findings_per_rule).
  std::map<std::pair<FileId, RuleId>, Overflow> overflow_;
  std::vector<signed char> may_hide_;  // per file: Options::filter's may_hide(), -1 unasked
  // Per file: errors found, counting repeats on every read (the findings themselves are kept
  // once), so that each include can tell whether reading the file failed this time.
  std::vector<std::uint64_t> error_events_;
  std::vector<std::unordered_set<std::uint64_t>> seen_;  // per file: findings already reported
  std::unordered_map<FileId, std::unordered_map<std::uint64_t, std::uint32_t>> records_;

  // Include summaries (see "include summaries" above). Epochs order every change of a binding,
  // a value, a current context or the point-after-geometry flag.
  struct Recorder {
    Epoch start;  // epoch when the visit began
    std::uint64_t instances;
    Statistics stats;            // at the start
    std::uint64_t error_events;  // of the file, at the start
    bool replayable = true;
    std::unordered_map<std::uint32_t, std::uint32_t> bindings_in;  // symbol -> latest at entry
    std::unordered_map<std::uint64_t, Epoch> values_in;            // kind/slot -> epoch at entry
    std::uint32_t current_in[kNameKinds] = {kNone, kNone, kNone};
    bool current_read[kNameKinds] = {};
    bool current_written[kNameKinds] = {};
    bool unnamed_written[kNameKinds] = {};
    int flag_in = -1;  // -1: not read before written
    bool flag_written = false;
    std::unordered_set<std::uint32_t> bound;  // symbols (re)bound during the visit
    std::unordered_set<FileId> included;      // files read (or replayed) during the visit
    std::vector<std::pair<NameKind, std::string_view>>
        absent_in;  // names a definition found absent
    std::unordered_set<std::string_view> absent_seen[kNameKinds];  // ... each once
    std::size_t depth = 0;  // deepest include nesting below the file
    WorldUse world;
    std::uint64_t between_work = 0;  // transforms built for MGF314's between-instance searches
    // The transform scope at entry, its world taken only if the visit checks geometry.
    std::shared_ptr<const geometry::TransformContext> entry_context;
    std::size_t entry_scope = 0;  // its index in scopes_, for WorldAtEntry::last
    bool entry_unknown = false;
  };
  struct Summary {
    std::uint64_t instances;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> bindings_in;
    std::vector<std::pair<std::uint64_t, Epoch>> values_in;
    std::uint32_t current_in[kNameKinds];
    bool current_read[kNameKinds];
    int flag_in;
    struct Out {
      std::uint32_t symbol, version;
      Epoch value_epoch;  // the version's value must be untouched since
      bool carried;       // a later instance of an array in the file uses it (close_reread())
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
    WorldUse world;
    WorldAtEntry entry;
    std::uint64_t between_work;  // spent again by a replay, as by a reading (the budget)
  };
  Epoch epoch_ = 0;
  std::vector<Epoch> bind_epoch_;               // per symbol
  std::vector<Epoch> value_epoch_[kNameKinds];  // per value slot
  Epoch current_epoch_[kNameKinds] = {};
  Epoch flag_epoch_ = 0;
  bool epochs_exhausted_ = false;
  struct Lookup {
    std::string_view name;
    std::uint64_t hash = 0;
    NameKind kind = NameKind::Vertex;
    std::uint32_t symbol = kNone;
  } last_;
  // For a large main file, when the platform can. Declared after the arrays it follows (the
  // Model's outlive the interpreter), so that its thread is joined before they go.
  std::unique_ptr<PageWarmer> warmer_;
  std::uint64_t between_work_ = 0;  // transforms built by first_invalid_instance(), in all
  // Work lists of check_worlds(), bounds_of() and last_of(): transform scopes not yet done.
  std::vector<std::size_t> unchecked_, bounds_pending_, last_pending_;
  std::uint32_t lines_since_warm_ = 0;
  std::vector<std::pair<std::size_t, std::uint32_t>> contour_;  // face(): token index, version
  std::vector<std::uint32_t> shape_;   // f, fh, prism: vertex versions (fh without `-`)
  std::vector<std::uint32_t> sizes_;   // f, fh: vertices per contour
  std::vector<PointRef> points_;       // ... their positions (point_refs())
  std::vector<std::uint64_t> hashes_;  // face(): the hash of each word after the keyword
  std::vector<Recorder> recorders_;    // one per include being read
  std::unordered_map<FileId, Summary> summaries_;
  std::unordered_map<std::string, FileId> file_by_key_;

  // By version: the unknown versions undefined() made for names whose uses it reports (a bit
  // each, as a face file read without its library has one per vertex).
  std::vector<bool> reported_undefined_;
  // Array bodies read again (see close_reread()): the open ones' numbers, innermost
  // last; by version, the number of the last such array opened when it was used (0: never in
  // one); by symbol, the innermost array that saw its first definition; the first definitions in
  // the open bodies (symbol, the version it replaced); by version, used by a later instance.
  struct Reread {
    std::uint32_t number = 0;
    // By kind: what is current was set (defined or selected) in the body; used before that;
    // the enclosing body had not set it when this one opened.
    bool changed[kNameKinds] = {};
    bool used_first[kNameKinds] = {};
    bool outer_unchanged[kNameKinds] = {};
  };
  std::vector<Reread> rereads_;
  std::uint32_t reread_count_ = 0;
  std::uint32_t selected_in_body_[kNameKinds] = {kNone, kNone, kNone};  // by a select, until used
  std::vector<std::uint32_t> use_reread_;
  std::vector<std::uint32_t> defined_in_reread_;
  std::vector<std::uint32_t> outer_stamp_;  // by symbol: defined_in_reread_ before the last entry
  std::vector<std::pair<std::uint32_t, std::uint32_t>> body_definitions_;
  std::vector<bool> carried_, ever_carried_;
  std::vector<std::uint32_t> seen_at_close_;
  std::uint32_t reread_closes_ = 0;
  std::uint64_t reread_work_ = 0;
  static constexpr std::uint64_t kRereadBudget = std::uint64_t{1} << 28;
  std::unordered_set<std::uint32_t> mentioned_on_rejected_;  // versions (note_rejected_mentions)
  struct ListedUse {
    FileId file;
    std::size_t index;  // in m_.diagnostics[file]
  };
  // By unknown version, for the names with listed findings only (so bounded by the caps): where
  // those findings are.
  std::unordered_map<std::uint32_t, std::vector<ListedUse>> undefined_uses_;
  std::uint32_t failed_include_ = kNone;  // first include that could not be read
  FileId failed_include_file_ = kNone;
  std::size_t failed_include_diagnostic_ = kNone;
  std::vector<std::string> suppressed_names_;

  // The numeric checks of geometry (face_checks.hpp), reporting to this interpreter.
  FaceChecker checks_{*this, m_.stats.numbers_parsed, options_.eager_numerics};
  // A large main file's faces are checked on a second thread. While it runs, the fold's own
  // findings of those rules in that file wait here, numbered by the faces handed over before
  // them, to be merged with the thread's in order (finish_face_thread()).
  CappedFindings deferred_{options_.max_findings_per_rule};
  bool face_thread_tried_ = false;
  std::unique_ptr<FaceCheckThread> face_thread_;
};

void Interpreter::finish() {
  finish_warming();
  finish_face_thread();
  for (int k = 0; k < kNameKinds; ++k) m_.current[k] = current_[k];
  if (options_.record_references)
    for (int k = 0; k < kNameKinds; ++k) m_.name_tables[k] = std::move(tables_[k]);
  m_.stopped = stopped_;
  if (const Scope* s = innermost_transform()) m_.current_transform = s->record;
  if (stopped_) return;
  // Unused definitions: superseded versions were already reported as redefined-before-use. Only
  // in files with geometry: a library's definitions are there to be used by others. Listed per
  // file in reading order up to Options::max_findings_per_rule, and only those are formatted (a
  // scene with a pasted vertex library has hundreds of thousands). A file's versions are made in
  // reading order, except that an include read again can make a version at an earlier place than
  // the last one; one place defines one name, so a place is listed once.
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> unused(m_.files.size());
  for (const Version& v : m_.versions) {
    if (v.unknown || v.preloaded || v.uses > 0 || !v.defined.valid()) continue;
    const auto index = static_cast<std::uint32_t>(&v - m_.versions.data());
    if (ever_carried(index)) continue;
    if (mentioned_on_rejected(index)) continue;
    if (m_.symbols[v.symbol].latest != index || !m_.files[v.defined.file].has_geometry) continue;
    unused[v.defined.file].emplace_back(v.defined.offset, index);
  }
  for (FileId f = 0; f < unused.size(); ++f) {
    auto& list = unused[f];
    if (list.empty()) continue;
    std::stable_sort(list.begin(), list.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    list.erase(std::unique(list.begin(), list.end(),
                           [](const auto& a, const auto& b) { return a.first == b.first; }),
               list.end());
    // Through the same cap as every rule (its summary is written with the others' below).
    Overflow& o = overflow_[{f, RuleId::UnusedDefinition}];
    for (const auto& entry : list) {
      const Version& v = m_.versions[entry.second];
      if (capped(o.kept)) {
        count_past_cap(f, RuleId::UnusedDefinition, v.defined.range(), o);
        continue;
      }
      m_.diagnostics[f].push_back(
          make_diagnostic(RuleId::UnusedDefinition, v.defined.range(),
                          fmt::format("{} {} is defined but never used", kind_noun(v.kind),
                                      mgf::quoted(m_.symbols[v.symbol].name))));
      ++o.kept;
    }
  }
  // An undefined name that is defined later: say so at each of its listed uses.
  for (const auto& [version, uses] : undefined_uses_) {
    const Symbol& s = m_.symbols[m_.versions[version].symbol];
    for (std::uint32_t v = s.latest; v != kNone && v != version; v = m_.versions[v].previous)
      if (!m_.versions[v].unknown && m_.versions[v].previous == version) {
        for (const ListedUse& u : uses) {
          Diagnostic& d = m_.diagnostics[u.file][u.index];
          d.message += "; it is defined only later, and names must be defined before they are used";
          d.related.insert(d.related.begin(),
                           {m_.files[m_.versions[v].defined.file].path,
                            m_.versions[v].defined.range(), "defined here, later"});
        }
        break;
      }
  }
  for (const auto& [at, o] : overflow_) {
    if (o.more == 0) continue;
    Diagnostic& d = m_.diagnostics[at.first][o.summary];
    d.message = cap_summary_message(at.second, o.more, o.kept);
    const RuleId r = at.second;
    if (r == RuleId::UndefinedVertex || r == RuleId::UndefinedColor ||
        r == RuleId::UndefinedMaterial)
      d.message +=
          "; a file that uses this many names it does not define is usually meant to be read "
          "after a library that defines them (mgflint --preload LIBRARY, or \"preload\" in "
          ".mgflint.json)";
    d.unlisted = o.more - 1;  // with the face thread's, merged since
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

std::string cap_summary_message(RuleId rule, std::uint64_t more, std::uint32_t kept) {
  return fmt::format(
      "{} more {} finding{} in this file {} not listed, from here on (the first {} {})",
      format_count(more), rule_info(rule).code, more == 1 ? "" : "s", more == 1 ? "is" : "are",
      format_count(kept), kept == 1 ? "is" : "are");
}

Model analyze(const std::string& path, std::string_view text, FileSource& files,
              const Options& options) {
  Model m;
  m.main_geometry_recorded = options.record_main_geometry;
  Interpreter in(m, files, options);
  in.reserve(text.size());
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
  // (Without a key, the path tidied, as MemoryFileSource keys its files.)
  in.run_top_level(path, text,
                   options.main_key.empty()
                       ? std::filesystem::path(path).lexically_normal().generic_string()
                       : options.main_key,
                   false);
  in.finish();
  return m;
}

}  // namespace mgf::model
