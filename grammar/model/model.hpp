// The context model: what an MGF file means, line by line. analyze() folds over the logical lines
// in reading order, splicing includes, and keeps exactly the state the language defines
// (REFERENCE.md §3–4): the three named-context tables (colours, materials, vertices) with a new
// *version* for every `K name =`, the current context of each kind, the object and transform
// stacks, and the include stack. It never stops at an error: an entity that fails leaves the
// state as it was, and names whose definition failed are "unknown", so their uses are silent.
//
// The result is a snapshot: symbols (every definition, and with `record_references` every use
// with the version it binds to, except the main file's geometry vertex uses, which queries find
// from the text), the final values of every version, objects, transforms, the
// include graph, and the diagnostics of every file involved. Values are kept raw (what the file
// wrote); conversions such as colour to xy or transforms to matrices are computed on demand by
// the numerics layer. Vertex coordinates are not even parsed unless a check needs them.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/color/color.hpp"
#include "grammar/diagnostic.hpp"
#include "grammar/entities.hpp"
#include "grammar/geometry/transform.hpp"
#include "grammar/model/chunked_vector.hpp"
#include "grammar/model/file_source.hpp"
#include "grammar/model/name_table.hpp"
#include "grammar/syntax/scanner.hpp"

namespace mgf::model {

using FileId = std::uint32_t;
inline constexpr std::uint32_t kNone = 0xffffffffu;

// The three name spaces: a vertex and a material may share a name.
enum class NameKind : std::uint8_t { Color, Material, Vertex };
inline constexpr int kNameKinds = 3;
std::string_view kind_noun(NameKind k);  // "colour", "material", "vertex"

// Where a word is. Compact because the model keeps one per definition (and per use when
// references are recorded).
struct Site {
  FileId file = kNone;
  std::uint32_t offset = 0;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::uint32_t length = 0;

  bool valid() const { return file != kNone; }
  Range range() const { return {{line, column, offset}, {line, column + length, offset + length}}; }
};

// ---- values -------------------------------------------------------------------------------------

// A colour as written: one immutable definition, shared by everything that copied it ("later
// changes do not affect earlier uses" is pointer semantics here).
struct ColorDef;
using Color = std::shared_ptr<const ColorDef>;

struct ColorDef {
  enum class Form : std::uint8_t { Default, Chromaticity, Spectrum, Temperature, Mixture };
  struct Part {
    double weight;
    Color color;  // the operand's value when the mixture was made
  };

  Form form = Form::Default;
  double x = 1.0 / 3, y = 1.0 / 3;        // Chromaticity
  double lambda_min = 0, lambda_max = 0;  // Spectrum: evenly spaced samples from min to max (nm)
  std::vector<double> samples;            // Spectrum
  double temperature = 0;                 // Temperature (K)
  std::vector<Part> parts;                // Mixture
  Site site;                              // the cxy/cspec/cct/cmix word that made it
  // The same colour for the numerics layer, made with the definition (making it computes
  // nothing); a mixture's operands are its parts' numeric colours. Evaluated only when a check,
  // the dump or a query calls numeric->result().
  std::shared_ptr<const color::Color> numeric;
  // Whether the colour can lie outside the spectral locus (a cxy outside it, or negative spectral
  // samples or mixture weights anywhere in its making): only such colours need evaluating for
  // MGF409; a mixture of the others with positive weights stays inside (the locus is convex).
  bool may_leave_locus = false;
  // A mixture into the current colour with that colour as a later operand (MGF512): Radiance's
  // parser computes another colour than this one.
  bool reference_aliased = false;
};

// The neutral grey of the unnamed colour and of every new colour.
const Color& default_color();

struct MaterialValue {
  int sides = 2;
  double rd = 0, td = 0, ed = 0, rs = 0, alpha_r = 0, ts = 0, alpha_t = 0, nr = 1, ni = 0;
  Color rd_color = default_color(), td_color = default_color(), ed_color = default_color(),
        rs_color = default_color(), ts_color = default_color();

  double reflectance_sum() const { return rd + td + rs + ts; }
};

// Where a logical line starts: enough to read its words again on demand.
struct TextRef {
  FileId file = kNone;
  std::uint32_t offset = 0;

  bool valid() const { return file != kNone; }
};

// A vertex refers to the `p` and `n` lines that set it; their numbers are read on demand
// (Model::vertex_point() and vertex_normal()), so a file whose checks need no coordinates parses
// none. An invalid reference means "not set": the origin, or no normal.
struct VertexValue {
  TextRef point;
  TextRef normal;
};

// ---- symbols ------------------------------------------------------------------------------------

// One version of a named context: created by `K name =` or `K name = template`, and modified in
// place by the field entities while it is current.
struct Version {
  Site defined;  // the name word of the defining line
  std::uint32_t symbol = kNone;
  std::uint32_t previous = kNone;  // the symbol's version before this one
  std::uint32_t value = kNone;     // index into Model::colors / materials / vertices
  std::uint32_t uses = 0;
  NameKind kind = NameKind::Vertex;
  bool unknown = false;    // never defined, or its definition failed: uses are not reported
  bool preloaded = false;  // defined by a preloaded file
  // A field line changed the value after the version had been used: uses may then have seen
  // other values than the final ones (editors replay the file up to a use only then).
  bool changed_after_use = false;
  // Begin of the main-file logical line at which the version was made (the `i` line for a
  // version made in an include; 0 for preloads): resolves the main file's unrecorded uses.
  std::uint32_t bound_at = 0;
};

struct Symbol {
  std::string_view name;         // points into the defining file's text
  std::uint32_t first = kNone;   // first version (Model::versions index)
  std::uint32_t latest = kNone;  // latest version; follow Version::previous for the others
  NameKind kind = NameKind::Vertex;
};

enum class Role : std::uint8_t {
  Define,    // the name of `K name =` / `K name = template`
  Select,    // `K name`
  Template,  // the template of `K name = template`
  Operand,   // a cmix colour
  Geometry,  // a vertex of f, fh, sph, cyl, cone, prism, ring, torus
};

// A use or definition of a name. The model keeps one per name word read (millions in a
// converter-style mesh), so it is packed into 20 bytes: the column and the length fit in a few
// bits because the model only interprets logical lines of at most 4096 bytes (longer ones are
// MGF107 errors), and the word lies inside its line.
struct Reference {
  static constexpr std::uint32_t kMaxColumn = (1u << 14) - 1;
  static constexpr std::uint32_t kMaxLength = (1u << 13) - 1;

  FileId file = kNone;
  std::uint32_t offset = 0;
  std::uint32_t line = 0;
  std::uint32_t version = kNone;  // what it binds to (an unknown version when undefined)
  std::uint32_t column : 14 = 0;
  std::uint32_t length : 13 = 0;
  Role role : 3 = Role::Define;
  NameKind kind : 2 = NameKind::Vertex;

  Site at() const { return {file, offset, line, column, length}; }

  // The reference to word `t` of `file`; nullopt for a word the packed fields cannot hold (only
  // on lines the model does not interpret).
  static std::optional<Reference> of(FileId file, const syntax::Token& t, NameKind kind, Role role,
                                     std::uint32_t version) {
    if (t.column > kMaxColumn || t.length > kMaxLength) return std::nullopt;
    Reference r;
    r.file = file;
    r.offset = t.offset;
    r.line = t.line;
    r.version = version;
    r.column = t.column & kMaxColumn;
    r.length = t.length & kMaxLength;
    r.role = role;
    r.kind = kind;
    return r;
  }
};
static_assert(sizeof(Reference) == 20);

struct ObjectNode {
  std::string_view name;
  Site opened;  // the name word
  Site closed;  // the closing `o`, invalid if never closed
  std::uint32_t parent = kNone;
  std::vector<std::uint32_t> children;
};

struct TransformRecord {
  Site at;                  // the `xf`, `i` or `ies` keyword
  std::string_view words;   // the transform words as written
  std::uint64_t instances;  // array instances made by this transform alone (1 if no -a)
  std::uint32_t array_dims;
  bool saturated;  // `instances` overflowed and is a lower bound (UINT64_MAX)
  // The context as first read (instance 0 of an array), pointing at the enclosing one; its world
  // transform is built only when geometry inside, the dump or a query asks. Null when the words
  // are malformed (the transform is then unknown, and nothing inside is checked numerically).
  std::shared_ptr<const geometry::TransformContext> context;
  std::uint32_t parent = kNone;  // the enclosing transform record at that read
  Site closed;                   // the closing `xf` (first read), invalid if never closed
};

// One geometric entity as read (Options::record_surfaces): where it is and the transform context
// it lives in (a TransformRecord index, kNone outside any transform).
struct SurfaceRecord {
  Site at;  // the keyword
  syntax::Entity entity;
  std::uint32_t transform = kNone;
};

struct IncludeRecord {
  Site at;  // the path word
  FileId from;
  FileId to = kNone;  // kNone: could not be read, or not followed
  std::string resolved;
  bool has_transform = false;
  // Why a file that may exist was not followed ("it includes itself", ...); empty otherwise.
  std::string_view not_followed;
};

// An `ies` photometry file named by a luminaire line (first read of each line only).
struct IesRecord {
  Site at;  // the path word
  FileId from;
  std::string resolved;
  bool readable = false;  // the file could be read
  std::string tilt;       // the tilt file its TILT= line names, resolved; empty when none
};

struct FileInfo {
  std::string path;  // as resolved (what messages show)
  std::string key;   // identity from the FileSource
  std::string_view text;
  bool preloaded = false;
  // The file has a surface of its own, as written: well formed or not, or a misspelt surface
  // keyword (`Sph`); for a stopped analysis, among the lines read. A file without one is a
  // library (of colours, materials or vertices): what it defines is offered, so MGF205 does not
  // call it unused.
  bool has_geometry = false;
};

// Counts of what the analysis saw, for dumps and the "simulate only what is called for" tests.
struct Statistics {
  std::uint64_t logical_lines = 0;
  std::uint64_t entities[syntax::kEntityCount] = {};
  std::uint64_t surfaces = 0;  // geometric entities read
  // ... times the array instances they are made in; UINT64_MAX (a lower bound) on overflow.
  std::uint64_t surface_instances = 0;
  // Numeric words converted to double. Parsed positions are cached per thread, so with the
  // face thread (Options::face_thread_bytes) the count can differ from a run without it.
  std::uint64_t numbers_parsed = 0;
  std::uint64_t includes_replayed = 0;  // includes whose effect was replayed from a summary
  std::uint64_t faces_threaded = 0;     // faces whose numeric checks ran on the face thread
  // Surface lines the syntax layer rejected (not interpreted; their names count as mentioned).
  std::uint64_t rejected_surfaces = 0;
  bool face_thread_refused = false;  // the face thread was wanted but could not be made
};

struct Model {
  std::vector<FileInfo> files;                       // FileId -> file; preloads first
  std::vector<std::vector<Diagnostic>> diagnostics;  // per FileId, in source order
  std::vector<Symbol> symbols;
  // Name -> symbol per name space, as the fold built them (kept with Options::record_references,
  // for queries and the server's word-edit tier; empty otherwise).
  NameTable name_tables[kNameKinds];
  std::vector<Version> versions;
  // Values by index; index 0 of each is the unnamed context.
  std::vector<Color> colors;
  std::vector<MaterialValue> materials;
  std::vector<VertexValue> vertices;
  // In reading order; empty unless recorded. Vertex uses by the main file's own geometry lines
  // are left out (unless Options::record_main_geometry): they are most of a large file's
  // references, and main_vertex_use_at() / main_vertex_uses() find them from the text.
  ChunkedVector<Reference> references;
  // Bytes that a second core faulted in ahead of the fold (Options::warm_pages): of the arrays
  // above and of the interpreter's own per-name tables, counting what was given back at the
  // end. 0 for a small file, or where the platform cannot.
  std::uint64_t warmed_bytes = 0;
  // What those queries need: a version bound again after it was made (re-read or replayed
  // includes), where in the main file, and how many versions existed then.
  struct Rebinding {
    std::uint32_t symbol, version, at, versions_before;
  };
  std::vector<Rebinding> rebindings;
  // Where in the main file the references recorded in included files were read: from
  // references[first] on (until the next anchor), under the main-file line that begins at `at`.
  // Puts the main file's unrecorded uses into reading order among them (references_to).
  struct Anchor {
    std::uint32_t first, at;
  };
  std::vector<Anchor> reference_anchors;
  // Where the main file's logical lines start, every kMainLineStride-th line: (offset, physical
  // line), so a query re-scans at most that many lines to reach a position.
  static constexpr std::uint32_t kMainLineStride = 256;
  struct LineStart {
    std::uint32_t offset, line;
  };
  std::vector<LineStart> main_lines;
  // The main file's lines before this offset were interpreted (all of it unless stopped).
  std::uint32_t main_interpreted_end = 0;
  // Options::record_main_geometry was set: those uses are in `references` like the others.
  bool main_geometry_recorded = false;
  std::vector<ObjectNode> objects;
  std::vector<TransformRecord> transforms;
  std::vector<IncludeRecord> includes;
  std::vector<IesRecord> ies_files;
  std::vector<SurfaceRecord> surfaces;  // empty unless Options::record_surfaces
  Statistics stats;
  FileId main_file = 0;
  std::vector<std::string> problems;  // preload files that could not be read

  // Current contexts at the end (or at the stop position): a version index, or kNone for the
  // unnamed context.
  std::uint32_t current[kNameKinds] = {kNone, kNone, kNone};
  bool stopped = false;  // analysis ended at Options::stop_at
  // The innermost transform in force at the end (or the stop position): a Model::transforms
  // index, or kNone. Only a stopped model can have one (files end with their transforms closed).
  std::uint32_t current_transform = kNone;

  NameKind kind_of(const Symbol& s) const { return versions[s.first].kind; }
  // Looks a name up in one name space; kNone if absent. (A hash lookup when the model kept its
  // name tables, else linear in the number of symbols.)
  std::uint32_t find_symbol(NameKind kind, std::string_view name) const;
  // Parses the coordinates a vertex value refers to. nullopt if the value is not set.
  std::optional<std::array<double, 3>> vertex_point(const VertexValue& v) const;
  std::optional<std::array<double, 3>> vertex_normal(const VertexValue& v) const;
  // Error-severity findings of a file, a summary past a cap counting those it stands for.
  std::size_t error_count(FileId f) const;
};

// The three numbers of the `p` or `n` line that starts at byte `offset` of `text`, as the
// syntax layer accepted it; nullopt when no such line starts there. Reads only `text`: safe on
// any thread.
std::optional<std::array<double, 3>> read_three_numbers(std::string_view text,
                                                        std::uint32_t offset);

// The message of the related locations that give a finding in an included file its include
// chain (one per include, innermost first).
inline constexpr std::string_view kIncludedFromHere = "included from here";

// What hides findings (the linter's inline suppressions), for those past a rule's cap: the model
// lists the first findings of a rule whether hidden or not (the linter hides listed ones
// itself), but counts only what is not hidden, and puts the summary at the first of those; a
// summary's fix collects only their edits. hides() is asked once per such finding, on the
// fold's thread, and may note what it hid (a suppression that hides only counted findings is
// still used).
class FindingFilter {
 public:
  // Whether anything in file `path` (its text `text`) can be hidden: asked before the others, so
  // that a file without suppressions costs nothing more. Must be cheap.
  virtual bool may_hide(std::string_view path, std::string_view text) = 0;
  // Whether the finding of `rule` at `range` of that file is hidden.
  virtual bool hides(std::string_view path, std::string_view text, RuleId rule, Range range) = 0;

 protected:
  ~FindingFilter() = default;
};

struct Options {
  // Files analysed before the main file, in order: names they define count as defined there
  // (a face file that relies on a vertex library loaded first). Their own findings are kept in
  // the model but belong to them.
  std::vector<std::string> preload;
  bool record_references = true;  // keep every use (for editors); mgflint turns it off
  // Also keep the main file's geometry vertex uses in Model::references (tests compare them with
  // what the queries find from the text).
  bool record_main_geometry = false;
  std::uint32_t max_include_depth = 64;
  // Logical lines of included files read again (a file read a second time, its summary not
  // replayable) beyond which no further include is followed (MGF307): includes that each read
  // the next twice, in a way no summary can stand for (one that reaches the depth limit), would
  // read 2^depth files. (A real scene of trees included thousands of times reads 5M lines with
  // summaries, 190M without; the bound applies only with memoize_includes, below.)
  std::uint64_t max_reread_lines = 50'000'000;
  // Directories searched, in order, for a relative include (not `ies`) that is not found beside
  // the including file, as the reference resolves it. Empty: the reference's behaviour only.
  std::vector<std::string> include_path;
  bool from_stdin = false;  // the main text is standard input (arrays cannot seek)
  std::string main_key;     // the main file's FileSource key (for include cycles)
  // Stop before interpreting the first logical line of `stop_file` that ends after
  // `stop_offset`: the model then shows the state a use at that point sees. kStopAtFileEnd
  // stops where the first reading of `stop_file` ends instead (before its scopes are closed).
  std::optional<std::string> stop_file;
  std::uint32_t stop_offset = 0;
  static constexpr std::uint32_t kStopAtFileEnd = 0xffff'ffffu;
  // Replay an include from a summary of an earlier read when everything it depends on is
  // unchanged (same results, without reading it again). Off only to test exactly that.
  bool memoize_includes = true;
  // Fault a large main file's arrays in on a second core just ahead of the fold
  // (page_warmer.hpp), and give back at the end what is resident past their last elements. The
  // model is the same either way (tests prove it); only where the faults are taken differs.
  // The language server turns it on (lint::LintOptions::warm_pages).
  bool warm_pages = false;
  // From this size of the main file on, the numeric checks of its faces (what positions say:
  // the same-position part of MGF313, MGF314's world-space half, MGF315-MGF318, MGF515, MGF516)
  // run on a second thread while the fold goes on (face_check_thread.hpp), on machines with
  // more than one core. The findings are the same either way (tests prove it, moving the
  // threshold); they only come in later. 0 never uses the thread.
  std::size_t face_thread_bytes = std::size_t{4} << 20;

  // Numeric checks, each skipped with all its work when off (so a linter configuration that
  // disables the rules also saves the time; see set_checks_for_rules()):
  //  * colour_checks: MGF409 and the luminance errors of MGF301 that need a colour evaluated
  //    (only colours with negative parts are ever evaluated), and the raw locus test of `cxy`;
  //  * geometry_checks: MGF314-MGF318, MGF515, MGF516 and the same-position part of MGF313:
  //    vertex positions are parsed and world transforms built only for these.
  bool color_checks = true;
  bool geometry_checks = true;
  // Evaluate every colour when it is made and every transform's world when it is opened, instead
  // of on demand, and give every face the full analysis (not only those the cheap filter cannot
  // clear). Diagnostics are the same either way (tests prove it); only the work differs.
  bool eager_numerics = false;
  // Keep Model::surfaces (for --dump-model): one record per geometric entity read.
  bool record_surfaces = false;
  // Findings listed per file and rule, the first in reading order; the rest are counted in one
  // summary finding at the first left out (Diagnostic::unlisted), whose message says how many
  // and, for undefined names, what such a file usually lacks. Every rule of the model is capped
  // so: a converter's mesh can have a finding per face (warped quads), per vertex (a face file
  // read without its vertex library: 856,560 undefined names in the 100 MB mesh, 13 s and
  // 1.6 GB when all were listed) or per line (a whole file of a misspelt keyword). Past the
  // cap a finding is counted once, however often its file is read, as a listed one is stored
  // once. 0 keeps all.
  std::uint32_t max_findings_per_rule = 1000;
  // A fixable rule's summary fixes every finding it counts: it collects their edits (one each:
  // 10 million `#x` lines make 10 million). False keeps only the first, which still says that it
  // is fixable, for a caller that neither applies nor prints the edits (mgflint's text report).
  bool capped_fix_edits = true;
  // Hides findings past a cap (see FindingFilter); null hides none. Not owned; must outlive the
  // analysis.
  FindingFilter* filter = nullptr;
};

// The message of the finding put at the first one a rule's per-file cap leaves out
// (Options::max_findings_per_rule, and the linter's MGF603): "N more MGF316 findings in this file
// are not listed, from here on (the first K are)". The undefined-name rules and MGF603 add to
// it; the server's word-edit tier rewrites it when N changes.
std::string cap_summary_message(RuleId rule, std::uint64_t more, std::uint32_t kept);

// Turns off the numeric checks whose rules are all disabled: `enabled(rule)` says whether the
// linter's configuration reports a rule.
template <typename Enabled>
void set_checks_for_rules(Options& o, Enabled&& enabled) {
  o.color_checks = enabled(RuleId::OutsideSpectralLocus) || enabled(RuleId::IllegalValue);
  o.geometry_checks = enabled(RuleId::TransformOutOfRange) || enabled(RuleId::DegenerateFace) ||
                      enabled(RuleId::NonPlanarFace) || enabled(RuleId::FeatureCollapses) ||
                      enabled(RuleId::InvalidHole) || enabled(RuleId::HoleSpliceCrosses) ||
                      enabled(RuleId::CollinearFaceStart) || enabled(RuleId::RepeatedVertex);
}

// Analyses `text`, the content of the file named `path`, reading includes, `ies` files and
// preloads through `files`. Never fails and never throws; every problem is a diagnostic.
// The returned model refers into `text` and into the files' texts: keep them alive.
Model analyze(const std::string& path, std::string_view text, FileSource& files,
              const Options& options = {});

}  // namespace mgf::model
