// MGF transforms as numbers: the matrix of one `xf` (or `i`/`ies` tail), its array instances, and
// the composition of nested contexts (REFERENCE.md §4).
//
// Conventions are the reference's: points are row vectors, p' = p·M + t, options take effect in
// the order written, an inner context is applied before the enclosing one (world = inner·outer).
//
// Shaped by the hard cases of numerics.md §1d and §2 rows 32-40:
//  * Angles are reduced in degrees before conversion: `-rz 1e20` is exactly `-rz 280`, multiples
//    of 90° give entries that are exactly 0 and ±1, and 30° and 45° give correctly rounded values.
//    Consecutive rotations about one axis add their angles in degrees (`-rz 30 -rz 60` is exactly a
//    quarter turn).
//  * A repeated group (`-i N`, and instance k of an `-a` dimension) is never built by N or k
//    multiplications. MGF groups whose rotations share one axis (every group the reference's own
//    examples use) have a closed form: angle k·θ reduced in degrees, scale s^k, and the translation
//    series Σ s^j·R(jθ) summed exactly in complex form. Their error is a few ulp for every k.
//    Groups that rotate about several axes use binary powering: O(log k) products, error about
//    log2(k)·u.
//  * Mirror parity is tracked (`reversed`): an odd number of mirrors or negative scales flips face
//    winding.
//  * Non-finite operands, scales whose product leaves the double range (tracked as a binary
//    logarithm, so `-s 1e200 -s 1e200` is caught even though each factor is fine), and non-finite
//    results are reported as issues, and such a transform holds the identity instead, so no NaN or
//    infinity can reach geometry.
//  * Instance counts of arrays are products computed with overflow checks, never by iterating.
//
// Work counters: every Transform built by XfProgram::instance() increments transform_builds, and
// every product of two transforms (compose(), the binary powering, joining groups) increments
// matrix_products.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "grammar/entities.hpp"
#include "grammar/geometry/vec.hpp"
#include "grammar/numerics/memo.hpp"

namespace mgf::geometry {

// One transform option with its operands already converted to numbers: xf_steps()
// (xf_steps.hpp) makes them from syntax::parse_transform_words() output. -t has three operands,
// -rx/-ry/-rz/-s one, -i/-a a count; -m (the `ies` multiplier) is not geometric and is ignored.
struct XfStep {
  syntax::TransformOption option = syntax::TransformOption::Translate;
  double operand[3] = {0, 0, 0};
  std::int64_t count = 0;  // -i N, -a N
};

// Conditions found while building a transform (bits of Transform::issues and
// XfProgram::issues()). kTransformErrors marks those that make the transform unusable.
enum TransformIssue : std::uint32_t {
  kXfNonFiniteOperand = 1u << 0,       // error: an operand is inf or NaN (`-t 1e309 0 0`)
  kXfIterateNotPositive = 1u << 1,     // warning: `-i 0` or negative: its options are dropped
                                       // (as the reference does), a negative count does not invert
  kXfArrayCountInvalid = 1u << 2,      // warning: `-a` count below 1: one instance (instance 0),
                                       // as the reference makes
  kXfTooManyDimensions = 1u << 3,      // error: more than 8 `-a` (the reference runs out of memory)
  kXfScaleOverflow = 1u << 4,          // error: the cumulative scale exceeds the double range
  kXfScaleUnderflow = 1u << 5,         // error: the cumulative scale is below the double range
                                       // (singular: every point collapses)
  kXfExtremeScale = 1u << 6,           // warning: cumulative |scale| below 1e-12 or above 1e12
  kXfNonFiniteResult = 1u << 7,        // error: matrix or translation overflowed
  kXfIndexOutOfRange = 1u << 8,        // error (caller's): an instance index outside its dimension
  kXfInstanceCountOverflow = 1u << 9,  // warning: the instance count exceeds 2^64 - 1 (it is a
                                       // count: each instance is still a valid transform)
};
inline constexpr std::uint32_t kTransformErrors = kXfNonFiniteOperand | kXfTooManyDimensions |
                                                  kXfScaleOverflow | kXfScaleUnderflow |
                                                  kXfNonFiniteResult | kXfIndexOutOfRange;

// A similarity transform p' = p·m + t with m = scale·Q, Q orthogonal.
struct Transform {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // m[row][column], row-vector convention
  Vec3 t;                                              // translation (the reference's M[3][0..2])
  double scale = 1;          // length factor (> 0): multiplies radii and lengths
  bool reversed = false;     // handedness flipped: face vertex lists must be traversed backwards
  std::uint32_t issues = 0;  // TransformIssue bits

  // No error issue: the entries are finite and the transform is invertible.
  bool valid() const { return (issues & kTransformErrors) == 0; }

  // Applying a valid transform to a finite point can still overflow (1e308 scaled by 2): callers
  // check is_finite() on results that come from user coordinates.
  Vec3 point(Vec3 p) const;   // p·m + t
  Vec3 vector(Vec3 v) const;  // v·m (directions between points, not normalised)
  Vec3 normal(Vec3 n) const;  // n·Q: rotated and mirrored, length preserved
  double length(double l) const { return l * scale; }
  friend bool operator==(const Transform&, const Transform&) = default;
};

// The transform that applies `inner` first, then `outer` (a nested xf context: world =
// compose(inner, enclosing world)). Issues are combined; an invalid operand gives an invalid
// (identity) result. Counts one matrix product.
Transform compose(const Transform& inner, const Transform& outer);

// Number of instances, saturating: `overflow` is set when the true count exceeds 2^64 - 1.
struct InstanceCount {
  std::uint64_t value = 1;
  bool overflow = false;
};

// log2(2^a + 2^b), rounded up a little: for upper bounds kept as binary logarithms (which
// cannot overflow). -inf stands for 0.
double log2_sum(double a, double b);

// Product of two instance counts (nested arrays), saturating.
InstanceCount multiply_instance_counts(InstanceCount a, InstanceCount b);

// The options of one transform entity, grouped the reference's way: the options before the first
// -i/-a form group 0 (applied once); each -i N or -a N starts a group applied N times or, for -a,
// k times in instance k. Construction stores the steps and checks what the words alone reveal; no
// trigonometry and no matrix work happens until instance() is called.
class XfProgram {
 public:
  XfProgram() = default;
  explicit XfProgram(std::span<const XfStep> steps);

  // Issues visible without building a matrix (non-finite operands, bad counts, too many
  // dimensions, instance count overflow).
  std::uint32_t issues() const { return issues_; }

  // Number of `-a` dimensions and their counts (counts below 1 are reported and taken as 1).
  std::size_t dimensions() const { return dimension_counts_.size(); }
  std::span<const std::int64_t> dimension_counts() const { return dimension_counts_; }
  // The index of the last instance: every dimension at its count minus one (empty without -a).
  std::vector<std::int64_t> last_index() const {
    std::vector<std::int64_t> index;
    for (const std::int64_t n : dimension_counts_) index.push_back(n - 1);
    return index;
  }

  // Product of the dimension counts (1 without -a). O(dimensions), never iterates instances.
  InstanceCount instance_count() const { return instance_count_; }

  // Index vector of the linear instance number `k` (0-based): the last -a varies fastest, like the
  // reference's odometer. k must be below instance_count().value; otherwise every index is 0 and
  // `*ok` (when given) is set to false.
  std::vector<std::int64_t> instance_index(std::uint64_t k, bool* ok = nullptr) const;

  // The transform of one instance; `index` has one entry per dimension (empty for a plain xf, or
  // to mean instance 0). O(groups) products plus O(log k) for groups that rotate about several
  // axes. Never fails: problems are in the result's issues, and an invalid result is the identity.
  Transform instance(std::span<const std::int64_t> index = {}) const;

  // What every instance can reach, from the groups alone (no instance is built). Binary
  // logarithms: of the scale, exact (it is linear in each index, so each group's extremes are
  // at 0 and at its last count), and of an upper bound on the length of the translation (each
  // application of a group adds at most its own translation, times the scales after it).
  struct Bounds {
    double log2_scale_lo = 0, log2_scale_hi = 0;  // of the whole instance
    // Some instance's running scale leaves the range while instance() builds it (instance()
    // then reports it, as for `-a 100 -s 1e-5 -a 100 -s 1e5`, whose parts underflow).
    bool partial_out_of_range = false;
    bool partial_overflow = false;                                  // ... above it (else below)
    double log2_offset = -std::numeric_limits<double>::infinity();  // -inf: no translation
  };
  Bounds bounds() const;

 private:
  struct Group {
    std::vector<XfStep> ops;
    std::int64_t repeat = 1;  // -i count
    int dimension = -1;       // >= 0: an -a group, repeated `index[dimension]` times
  };
  std::vector<Group> groups_;
  std::vector<std::int64_t> dimension_counts_;
  InstanceCount instance_count_;
  std::uint32_t issues_ = 0;
};

// One transform context as the model keeps it: its own program (instance 0 for an array, or the
// instance given at construction) and the enclosing context. world() is the composition
// inner·outer·…, built on the first request only and memoised, for this node and, on the way,
// for every enclosing node that was not built yet (iteratively: deep nesting cannot overflow the
// stack). Thread-safe like numerics::Memo.
class TransformContext {
 public:
  TransformContext(XfProgram program, std::shared_ptr<const TransformContext> parent,
                   std::vector<std::int64_t> instance = {})
      : program_(std::move(program)), parent_(std::move(parent)), index_(std::move(instance)) {}
  // Releases long parent chains iteratively (no recursion through the destructors).
  ~TransformContext();
  TransformContext(const TransformContext&) = delete;
  TransformContext& operator=(const TransformContext&) = delete;
  const XfProgram& program() const { return program_; }
  const std::shared_ptr<const TransformContext>& parent() const { return parent_; }
  // This context's own transform (not composed).
  const Transform& local() const {
    return local_.get([this] { return program_.instance(index_); });
  }
  // The world transform of geometry read in this context.
  const Transform& world() const;
  bool built() const { return world_.ready(); }

 private:
  XfProgram program_;
  // Mutable only so that the destructor can detach the parents it is the last owner of.
  mutable std::shared_ptr<const TransformContext> parent_;
  std::vector<std::int64_t> index_;
  numerics::Memo<Transform> local_;
  numerics::Memo<Transform> world_;
};

// Sine and cosine of an angle in degrees, reduced exactly in degrees first: multiples of 90° give
// exact 0 and ±1, ±30° and ±45° give correctly rounded values. Finite input only (NaN otherwise).
void sincos_degrees(double degrees, double& sine, double& cosine);

}  // namespace mgf::geometry
