// The MGF 2.0 entity table: the single source of truth for the 29 entity keywords, their argument
// shapes, the contexts they read and write, and their documentation. The syntax checker, the
// model, hover, completion, signature help and the generated editor grammars all read this table;
// no other file spells a keyword list. The transform options (`-t`, `-rx`, ...) live here too.
//
// Entity numbers equal the reference parser's (mgf_parser.h) so that dumps and tests can be
// compared with it; the list is append-only.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace mgf::syntax {

enum class Entity : std::uint8_t {
  Comment = 0,  // #
  Color,        // c
  Cct,
  Cone,
  Cmix,
  Cspec,
  Cxy,
  Cyl,
  Ed,
  Face,     // f
  Include,  // i
  Ies,
  Ir,
  Material,  // m
  Normal,    // n
  Object,    // o
  Point,     // p
  Prism,
  Rd,
  Ring,
  Rs,
  Sides,
  Sphere,  // sph
  Td,
  Torus,
  Ts,
  Vertex,     // v
  Transform,  // xf
  FaceHoles,  // fh (MGF 2.0)
};

inline constexpr std::size_t kEntityCount = 29;

// What an argument slot holds. References (`*Ref`) are looked up by the model, never
// syntax-checked beyond "could this be a name at all".
enum class ArgType : std::uint8_t {
  Float,           // MGF float syntax (every integer is a float too)
  Integer,         // MGF integer syntax
  NewName,         // a name being defined or selected: must pass isname
  VertexRef,       // name of a vertex
  ColorRef,        // name of a colour
  ContextRef,      // template of c/m/v: a name of the same kind as the entity
  Equals,          // the word `=`
  Path,            // a file path (i, ies)
  TransformWords,  // transform words (see TransformOption)
  Separator,       // `-` between contours of fh
  Text,            // anything (comments)
};

// How the argument list is structured. `Fixed` and `Variadic` are checked generically from the
// slots; the other kinds have a dedicated checker because their structure is not positional.
enum class ShapeKind : std::uint8_t {
  Comment,         // any words
  Fixed,           // exactly the prefix slots
  Variadic,        // prefix, then the repeat group at least min_repeat times, then the suffix
  ContextControl,  // c, m, v:  [name [= [template]]]
  Object,          // o:        [name]
  Transform,       // xf:       [transform words]
  Include,         // i:        path [transform words]
  Ies,             // ies:      path [-m multiplier] [transform words]
  FaceHoles,       // fh:       v1 v2 v3 ... [- h1 h2 h3 ...]...
};

struct ArgSlot {
  ArgType type;
  std::string_view name;  // as shown in signatures: "x", "rho_d", "v1"
  std::string_view doc;   // one short phrase
};

// Contexts an entity reads or writes, as a bit set.
enum Context : std::uint8_t {
  kNoContext = 0,
  kColorContext = 1 << 0,
  kMaterialContext = 1 << 1,
  kVertexContext = 1 << 2,
  kTransformContext = 1 << 3,
  kObjectContext = 1 << 4,
  kGeometryOutput = 1 << 5,  // emits a surface
  kAllContexts = 0x3f,
};

// Broad grouping used by documentation, completion and the editor grammars.
enum class EntityGroup : std::uint8_t {
  Comment,
  Hierarchy,
  Include,
  Color,
  Material,
  Vertex,
  Geometry
};

struct EntitySpec {
  Entity entity;
  std::string_view keyword;
  EntityGroup group;
  ShapeKind shape;
  std::span<const ArgSlot> prefix;
  std::span<const ArgSlot> repeat;  // Variadic: the repeated group
  std::uint16_t min_repeat;         // Variadic: minimum repetitions of `repeat`
  std::span<const ArgSlot> suffix;  // Variadic: slots after the repeat group
  std::uint8_t reads;               // Context bits
  std::uint8_t writes;              // Context bits
  std::string_view signature;       // "cone v1 rad1 v2 rad2"
  std::string_view summary;         // one line
  std::string_view description;     // one paragraph
  std::uint8_t since_version;       // MGF major version that introduced it (1 or 2)
};

// The table, indexed by Entity.
std::span<const EntitySpec> entity_table();
const EntitySpec& entity_spec(Entity e);

// Whether `e` is a surface (the Geometry group: f, fh, sph, cyl, cone, prism, ring, torus).
inline bool is_surface(Entity e) {
  return entity_spec(e).group == EntityGroup::Geometry;
}

// Exact, case-sensitive keyword lookup (as the reference parser does).
std::optional<Entity> find_entity(std::string_view keyword);

// ---- Transform words ---------------------------------------------------------------------------

enum class TransformOption : std::uint8_t {
  Translate,   // -t dx dy dz
  RotateX,     // -rx deg
  RotateY,     // -ry deg
  RotateZ,     // -rz deg
  Scale,       // -s f
  MirrorX,     // -mx
  MirrorY,     // -my
  MirrorZ,     // -mz
  Iterate,     // -i N
  Array,       // -a N
  Multiplier,  // -m f (only first on ies)
};

struct TransformOptionSpec {
  TransformOption option;
  std::string_view word;  // "-t"
  std::uint8_t operands;  // number of operand words
  ArgType operand_type;   // Float or Integer
  std::string_view signature;
  std::string_view summary;
};

std::span<const TransformOptionSpec> transform_options();
const TransformOptionSpec& transform_option_spec(TransformOption o);
// Exact lookup of an option word ("-rx"). `-m` is found too; whether it is allowed is the caller's
// business (only as the first option of `ies`).
std::optional<TransformOption> find_transform_option(std::string_view word);

}  // namespace mgf::syntax
