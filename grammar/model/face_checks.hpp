// The numeric checks of geometry that read vertex positions: a face's zero-length edges and
// same positions (MGF313's position half), coordinates beyond the double range (MGF314's
// world-space half), degenerate and non-planar polygons (MGF315, MGF316), features lost to
// rounding (MGF317), holes (MGF318, MGF515) and collinear starts (MGF516).
//
// They are a pure function of the text (the `p` lines the vertices refer to), the face's words
// and the world transform it lives in. So they live apart from the fold: the fold runs them
// inline, or, for a large file, hands faces to a second thread that runs its own FaceChecker
// (face_check_thread.hpp). Findings go to a FindingSink, which decides whether a finding is
// stored (the per-rule cap of Options::max_findings_per_rule) and keeps the include summaries'
// bookkeeping of what the geometry depended on.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/diagnostic.hpp"
#include "grammar/geometry/transform.hpp"
#include "grammar/geometry/vec.hpp"
#include "grammar/model/model.hpp"
#include "grammar/syntax/scanner.hpp"

namespace mgf::model {

// Where the checks' findings and facts go. Called on the thread that runs the checker.
class FindingSink {
 public:
  // The text of file `f` (the positions' `p` lines, the words of messages).
  virtual std::string_view file_text(FileId f) = 0;
  // Whether a finding of `rule` in `f` would be stored now: when not, its message is not
  // formatted and report_finding() gets an empty one (it may still be counted).
  virtual bool wants_finding(FileId f, RuleId rule) = 0;
  // A finding, at most once per (place, rule) (Interpreter::report_once's contract).
  virtual void report_finding(FileId f, RuleId rule, Range range, std::string message) = 0;
  // The world magnitude and smallest feature of geometry checked, and that a verdict depended
  // on where the geometry lives (for include summaries; nothing to do on the top level).
  virtual void note_world(double magnitude, double feature) = 0;
  virtual void note_sensitive() = 0;

 protected:
  ~FindingSink() = default;
};

// A vertex's position as the checks need it: its `p` line (invalid: the origin), and a key that
// picks its slot in the checker's cache of parsed positions (dense in file order, such as the
// vertex value's index).
struct PointRef {
  TextRef point;
  std::uint32_t key = 0;
};

class FaceChecker {
 public:
  // `numbers_parsed` counts the numbers converted from text (Statistics::numbers_parsed); it
  // and `sink` must outlive the checker. `eager` gives every polygon the full analysis
  // (Options::eager_numerics).
  FaceChecker(FindingSink& sink, std::uint64_t& numbers_parsed, bool eager);

  // The numeric checks of a face whose names all resolved and repeat no vertex in a row: `t`
  // the line's words, `sizes` the vertices per contour (one contour for `f`), `points` the
  // vertices in order (fh without the `-` words), `world` its world transform (nullptr: the
  // identity; must be valid), `has_normals` whether every vertex has a normal.
  void check_face(FileId f, std::span<const syntax::Token> t, bool holes,
                  std::span<const std::uint32_t> sizes, std::span<const PointRef> points,
                  const geometry::Transform* world, bool has_normals);

  // Positions of `points` as written (local()) and in world space (world()). False when a world
  // position overflows (then reported at `keyword`).
  bool gather(FileId f, const syntax::Token& keyword, std::span<const PointRef> points,
              const geometry::Transform* world);
  std::span<const geometry::Vec3> local() const { return local_; }
  std::span<const geometry::Vec3> world() const { return world_; }

  // MGF315 / MGF316 of a polygon as written; false when degenerate (reported).
  bool polygon_checks(FileId f, const syntax::Token& keyword,
                      std::span<const geometry::Vec3> points, std::string_view what);
  // MGF317 for a feature of `feature` at world coordinates of `magnitude`; true if it applies.
  bool collapses(FileId f, const syntax::Token& keyword, std::string_view what, double feature,
                 double magnitude);
  // MGF314: the geometry at `keyword` reaches beyond the double range in world space, or its
  // extent (a primitive's diameter, say) does not fit in it.
  void beyond_range(FileId f, const syntax::Token& keyword);
  static double magnitude_of(std::span<const geometry::Vec3> points);

 private:
  template <typename... Args>
  void report_once(FileId f, RuleId rule, Range range, fmt::format_string<Args...> format,
                   Args&&... args) {
    sink_.report_finding(f, rule, range,
                         sink_.wants_finding(f, rule)
                             ? fmt::format(format, std::forward<Args>(args)...)
                             : std::string());
  }
  geometry::Vec3 point_of(const PointRef& p);
  void check_holes(FileId f, std::span<const syntax::Token> t,
                   std::span<const std::uint32_t> sizes);
  std::string_view word(FileId f, const syntax::Token& t) { return t.text(sink_.file_text(f)); }

  FindingSink& sink_;
  std::uint64_t& numbers_parsed_;
  bool eager_;
  std::vector<geometry::Vec3> local_;     // positions as written
  std::vector<geometry::Vec3> rescaled_;  // a face far from the unit scale, brought near it
  bool non_planar_ = false;            // the last polygon_checks() reported its polygon not planar
  std::vector<geometry::Vec3> world_;  // ... and in world space
  // A mesh uses each vertex in several faces, defined near them, so a small direct-mapped cache
  // of parsed positions (a pure function of the text) saves most of the parsing.
  struct PointSlot {
    FileId file = kNone;
    std::uint32_t offset = 0;
    geometry::Vec3 point;
  };
  static constexpr std::size_t kPointCacheSize = 16384;  // 512 KiB
  std::vector<PointSlot> point_cache_ = std::vector<PointSlot>(kPointCacheSize);
};

}  // namespace mgf::model
