// The rule catalog: every diagnostic the tools can produce, with its stable code, kebab-case
// name, family, default severity and documentation. The engine emits rule ids; mgflint and the
// server read everything else from here, and lint/RULES.md is generated from this table.
//
// Codes are stable forever: a retired rule keeps its number. Families own a block of a hundred:
//   1xx syntax, 2xx references, 3xx semantics, 4xx physics, 5xx portability, 6xx style.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace mgf {

enum class Severity : std::uint8_t { Error, Warning, Info, Hint };

enum class RuleFamily : std::uint8_t { Syntax, Reference, Semantics, Physics, Portability, Style };

// Declaration order is catalog order; rule_info() relies on it (checked by a unit test).
enum class RuleId : std::uint16_t {
  UnknownEntity,
  WrongArgumentCount,
  WrongArgumentType,
  IllegalName,
  MalformedTransform,
  MalformedHole,
  LineTooLong,
  TooManyWords,
  NulByte,
  NumberOverflow,
  NumberUnderflow,
  SubnormalNumber,
  IntegerOutOfRange,
  CommentNeedsSpace,
  StrayBackslash,
  EmptyHole,
  CommentSwallowsEntity,
  InvalidUtf8,
  UndefinedVertex,
  UndefinedColor,
  UndefinedMaterial,
  SelfTemplate,
  UnusedDefinition,
  RedefinedBeforeUse,
  ReservedName,
  IllegalValue,
  UnmatchedClose,
  UnclosedContext,
  OverlappingContexts,
  IncludeNotFound,
  IncludeCycle,
  IncludeTooDeep,
  IncludeHasErrors,
  InvalidIes,
  ManyInstances,
  CountNotPositive,
  PointAfterGeometry,
  RepeatedVertex,
  TransformOutOfRange,
  DegenerateFace,
  NonPlanarFace,
  FeatureCollapses,
  InvalidHole,
  ReflectanceExceedsOne,
  ReflectanceReachesOne,
  MixWeight,
  DegenerateChromaticity,
  SpectrumOutsideVisible,
  NegativeSpectrum,
  UnusualRoughness,
  TemperatureRange,
  OutsideSpectralLocus,
  LuminaireMultiplier,
  CrLineEnd,
  CrlfContinuation,
  ReferenceLineLimit,
  NonAscii,
  AbsoluteIncludePath,
  LongIncludePath,
  TooManyArrayDimensions,
  ArrayCountWraps,
  TinyDimension,
  ParserTemporaryName,
  SpectrumRejectedByReference,
  MixAliasing,
  ArrayFromStdin,
  IncludePathSeparator,
  HoleSpliceCrosses,
  CollinearFaceStart,
  UnusedSuppression,
  InvalidSuppression,
  TrailingWhitespace,
  LineEndStyle,
};

struct RuleInfo {
  RuleId id;
  std::string_view code;  // "MGF101"
  std::string_view name;  // "unknown-entity"
  RuleFamily family;
  Severity default_severity;
  bool fixable;
  std::string_view summary;      // one line, no final period
  std::string_view explanation;  // one paragraph
  std::string_view bad;          // MGF text that triggers the rule
  std::string_view good;         // the corrected text
  std::string_view reference;    // what Radiance's parser does with it, or empty
};

// The whole catalog, in code order. The span refers to static storage.
std::span<const RuleInfo> rule_catalog();

// Catalog entry of `id`. Never fails for a declared id.
const RuleInfo& rule_info(RuleId id);

// Looks a rule up by code ("MGF101", case-insensitive) or by name ("unknown-entity").
std::optional<RuleId> find_rule(std::string_view code_or_name);

std::string_view severity_name(Severity s);  // "error", "warning", "info", "hint"
std::string_view family_name(RuleFamily f);  // "syntax", ...

}  // namespace mgf
