#include "grammar/entities.hpp"

#include <array>

namespace mgf::syntax {
namespace {

using enum ArgType;

// ---- argument slots ---------------------------------------------------------------------------

constexpr ArgSlot kCommentArgs[] = {{Text, "text", "anything; the line is ignored"}};
constexpr ArgSlot kObjectArgs[] = {{NewName, "name", "object name; omit to close the object"}};
constexpr ArgSlot kTransformArgs[] = {
    {TransformWords, "xform",
     "transform words; omit to close the transform (or advance an array)"}};
constexpr ArgSlot kIncludeArgs[] = {
    {Path, "path", "file to include, relative to this file's directory"},
    {TransformWords, "xform", "optional transform applied to the included geometry"}};
constexpr ArgSlot kIesArgs[] = {
    {Path, "path", "IES LM-63 photometry file, relative to this file's directory"},
    {TransformWords, "xform", "optional `-m multiplier`, then an optional transform"}};
constexpr ArgSlot kContextArgs[] = {
    {NewName, "id", "name to select, or to define when followed by `=`"},
    {Equals, "=", "define (or redefine) the name"},
    {ContextRef, "template", "copy the values of this existing name"}};

constexpr ArgSlot kCxyArgs[] = {{Float, "x", "CIE 1931 chromaticity x"},
                                {Float, "y", "CIE 1931 chromaticity y"}};
constexpr ArgSlot kCspecPrefix[] = {{Float, "l_min", "first wavelength (nm)"},
                                    {Float, "l_max", "last wavelength (nm)"}};
constexpr ArgSlot kCspecRepeat[] = {{Float, "v", "relative spectral value"}};
constexpr ArgSlot kCctArgs[] = {{Float, "temperature", "black-body temperature (K)"}};
constexpr ArgSlot kCmixRepeat[] = {{Float, "w", "relative luminance weight"},
                                   {ColorRef, "c", "colour name"}};

constexpr ArgSlot kSidesArgs[] = {{Integer, "sides", "1 (one-sided) or 2 (two-sided)"}};
constexpr ArgSlot kRdArgs[] = {{Float, "rho_d", "diffuse reflectance, 0 to 1"}};
constexpr ArgSlot kTdArgs[] = {{Float, "tau_d", "diffuse transmittance, 0 to 1"}};
constexpr ArgSlot kEdArgs[] = {{Float, "epsilon_d", "diffuse emittance (lm/m^2), at least 0"}};
constexpr ArgSlot kRsArgs[] = {{Float, "rho_s", "specular reflectance, 0 to 1"},
                               {Float, "alpha_r", "roughness (RMS facet slope), at least 0"}};
constexpr ArgSlot kTsArgs[] = {{Float, "tau_s", "specular transmittance, 0 to 1"},
                               {Float, "alpha_t", "roughness (RMS facet slope), at least 0"}};
constexpr ArgSlot kIrArgs[] = {{Float, "n_real", "real part of the index of refraction"},
                               {Float, "n_imag", "imaginary part (0 for dielectrics)"}};

constexpr ArgSlot kPointArgs[] = {
    {Float, "x", "x (m)"}, {Float, "y", "y (m)"}, {Float, "z", "z (m)"}};
constexpr ArgSlot kNormalArgs[] = {
    {Float, "dx", "normal x"}, {Float, "dy", "normal y"}, {Float, "dz", "normal z"}};

constexpr ArgSlot kFaceRepeat[] = {
    {VertexRef, "v", "vertex, counter-clockwise seen from the front"}};
constexpr ArgSlot kFaceHolesArgs[] = {
    {VertexRef, "v", "outer contour vertex, counter-clockwise seen from the front"},
    {Separator, "-", "starts a hole"},
    {VertexRef, "h", "hole vertex, clockwise seen from the front"}};
constexpr ArgSlot kSphereArgs[] = {{VertexRef, "vc", "centre vertex"},
                                   {Float, "radius", "radius (m); negative for inward normals"}};
constexpr ArgSlot kCylArgs[] = {{VertexRef, "v1", "centre of one end"},
                                {Float, "radius", "radius (m); negative for inward normals"},
                                {VertexRef, "v2", "centre of the other end"}};
constexpr ArgSlot kConeArgs[] = {{VertexRef, "v1", "centre of one end"},
                                 {Float, "rad1", "radius at v1 (m)"},
                                 {VertexRef, "v2", "centre of the other end"},
                                 {Float, "rad2", "radius at v2 (m)"}};
constexpr ArgSlot kPrismRepeat[] = {{VertexRef, "v", "base vertex"}};
constexpr ArgSlot kPrismSuffix[] = {
    {Float, "length", "extrusion length (m), against the base's normal when positive"}};
constexpr ArgSlot kRingArgs[] = {{VertexRef, "vc", "centre vertex; its normal is the axis"},
                                 {Float, "rmin", "inner radius (m), 0 for a disc"},
                                 {Float, "rmax", "outer radius (m)"}};
constexpr ArgSlot kTorusArgs[] = {{VertexRef, "vc", "centre vertex; its normal is the axis"},
                                  {Float, "rmin", "distance from the axis to the inner surface"},
                                  {Float, "rmax", "distance from the axis to the outer surface"}};

constexpr std::span<const ArgSlot> kNone{};

constexpr std::uint8_t kGeometryReads =
    kVertexContext | kMaterialContext | kTransformContext | kObjectContext;

constexpr EntitySpec fixed(Entity e, std::string_view kw, EntityGroup g,
                           std::span<const ArgSlot> args, std::uint8_t reads, std::uint8_t writes,
                           std::string_view sig, std::string_view summary, std::string_view desc) {
  return EntitySpec{e,     kw,     g,   ShapeKind::Fixed, args, kNone, 0, kNone,
                    reads, writes, sig, summary,          desc, 1};
}

constexpr EntitySpec variadic(Entity e, std::string_view kw, EntityGroup g,
                              std::span<const ArgSlot> prefix, std::span<const ArgSlot> repeat,
                              std::uint16_t min_repeat, std::span<const ArgSlot> suffix,
                              std::uint8_t reads, std::uint8_t writes, std::string_view sig,
                              std::string_view summary, std::string_view desc) {
  return EntitySpec{
      e,       kw,   g, ShapeKind::Variadic, prefix, repeat, min_repeat, suffix, reads, writes, sig,
      summary, desc, 1};
}

constexpr EntitySpec special(Entity e, std::string_view kw, EntityGroup g, ShapeKind shape,
                             std::span<const ArgSlot> args, std::uint8_t reads, std::uint8_t writes,
                             std::string_view sig, std::string_view summary, std::string_view desc,
                             std::uint8_t since = 1) {
  return EntitySpec{e,     kw,    g,      shape, args,    kNone, 0,
                    kNone, reads, writes, sig,   summary, desc,  since};
}

using enum Entity;

constexpr std::array<EntitySpec, kEntityCount> kEntities = {
    special(Comment, "#", EntityGroup::Comment, ShapeKind::Comment, kCommentArgs, kNoContext,
            kNoContext, "# [anything ...]", "comment",
            "A comment: the whole logical line is ignored. The `#` is an entity keyword, so it "
            "must be followed by a blank; there are no comments at the end of other lines. A "
            "comment ending in a backslash continues on the next line."),
    special(Color, "c", EntityGroup::Color, ShapeKind::ContextControl, kContextArgs, kColorContext,
            kColorContext, "c [id [= [template]]]", "get or set the colour context",
            "Selects the current colour. Bare `c` selects the unnamed colour, reset to neutral "
            "grey. `c id` re-selects an existing colour; `c id =` (re)defines `id` as neutral "
            "grey; `c id = template` defines it as a copy of `template`. The colour entities "
            "`cxy`, `cspec`, `cct` and `cmix` then modify the current colour."),
    fixed(Cct, "cct", EntityGroup::Color, kCctArgs, kNoContext, kColorContext, "cct temperature",
          "set the current colour to a black-body spectrum",
          "Sets the current colour to the spectrum of a black body (Planck radiator) at the "
          "given temperature in kelvin. The reference parser rejects temperatures below 1000 K."),
    fixed(Cone, "cone", EntityGroup::Geometry, kConeArgs, kGeometryReads, kGeometryOutput,
          "cone v1 rad1 v2 rad2", "truncated right cone (open-ended)",
          "An open truncated cone between the centres `v1` and `v2`, with radius `rad1` at `v1` "
          "and `rad2` at `v2`. One radius may be zero (an apex); both negative gives inward "
          "normals; the radii may not have opposite signs. Uses the current material and "
          "transform."),
    variadic(Cmix, "cmix", EntityGroup::Color, kNone, kCmixRepeat, 2, kNone, kColorContext,
             kColorContext, "cmix w1 c1 w2 c2 ...", "mix named colours into the current colour",
             "Sets the current colour to a mixture of two or more named colours. The weights are "
             "relative luminances (photometric brightness) of the components, not RGB values; "
             "only their ratios matter and their total must be positive."),
    variadic(Cspec, "cspec", EntityGroup::Color, kCspecPrefix, kCspecRepeat, 2, kNone, kNoContext,
             kColorContext, "cspec l_min l_max v1 v2 ...", "set the current colour from a spectrum",
             "Sets the current colour to a relative spectral distribution sampled at evenly "
             "spaced wavelengths from `l_min` to `l_max` nanometres (at least two values). Only "
             "relative values matter; outside the given range the spectrum is zero."),
    fixed(Cxy, "cxy", EntityGroup::Color, kCxyArgs, kNoContext, kColorContext, "cxy x y",
          "set the current colour's CIE chromaticity",
          "Sets the current colour to the CIE 1931 (2 degree observer) chromaticity (x, y). Both "
          "must be non-negative with x + y at most 1, and should lie inside the spectral locus."),
    fixed(Cyl, "cyl", EntityGroup::Geometry, kCylArgs, kGeometryReads, kGeometryOutput,
          "cyl v1 radius v2", "truncated right cylinder (open-ended)",
          "An open cylinder of the given radius between the end centres `v1` and `v2` (no caps: "
          "close it with `ring`). A negative radius gives inward normals. Uses the current "
          "material and transform."),
    fixed(Ed, "ed", EntityGroup::Material, kEdArgs, kColorContext, kMaterialContext, "ed epsilon_d",
          "set the current material's diffuse emittance",
          "Sets the diffuse emittance of the current material in lumens per square metre, "
          "coloured by the current colour at this moment."),
    variadic(Face, "f", EntityGroup::Geometry, kNone, kFaceRepeat, 3, kNone, kGeometryReads,
             kGeometryOutput, "f v1 v2 v3 ...", "polygon",
             "A planar polygon through the named vertices (at least three), connected in order "
             "and closed. Seen from the front the vertices run counter-clockwise. Holes can be "
             "cut with seams, or more simply with `fh`. Uses the current material and transform."),
    special(Include, "i", EntityGroup::Include, ShapeKind::Include, kIncludeArgs, kAllContexts,
            kAllContexts, "i pathname [xform]", "include a file (with a transform)",
            "Reads another MGF file at this point, as if its lines were written here, wrapped in "
            "the optional transform. The path is relative to the directory of the including "
            "file, uses `/` as separator and must not be absolute. Names the file defines stay "
            "defined afterwards."),
    special(Ies, "ies", EntityGroup::Include, ShapeKind::Ies, kIesArgs,
            kTransformContext | kObjectContext, kGeometryOutput, "ies pathname [-m f] [xform]",
            "include an IES luminaire (with a transform)",
            "Places an IES LM-63 luminaire photometry file here. `-m f` multiplies its candela "
            "values and must come first; the transform places the luminaire as if it were "
            "enclosed in `xf`. Many applications ignore `ies`."),
    fixed(Ir, "ir", EntityGroup::Material, kIrArgs, kNoContext, kMaterialContext,
          "ir n_real n_imag", "set the current material's index of refraction",
          "Sets the complex index of refraction of the current material. The default (1, 0) is "
          "vacuum; an imaginary part above zero describes a metal. Solid dielectrics should be "
          "one-sided."),
    special(Material, "m", EntityGroup::Material, ShapeKind::ContextControl, kContextArgs,
            kMaterialContext, kMaterialContext, "m [id [= [template]]]",
            "get or set the material context",
            "Selects the current material, used by every following surface. Bare `m` selects the "
            "unnamed material, reset to a two-sided black absorber. `m id` re-selects; `m id =` "
            "(re)defines `id` from the defaults; `m id = template` copies `template`. `sides`, "
            "`rd`, `td`, `ed`, `rs`, `ts` and `ir` then modify the current material."),
    fixed(Normal, "n", EntityGroup::Vertex, kNormalArgs, kNoContext, kVertexContext, "n dx dy dz",
          "set the current vertex's normal",
          "Sets the surface normal of the current vertex, used for smooth shading and as the "
          "axis of `ring` and `torus`. It is normalised on input; `n 0 0 0` means no normal."),
    special(Object, "o", EntityGroup::Hierarchy, ShapeKind::Object, kObjectArgs, kObjectContext,
            kObjectContext, "o [name]", "begin or end an object",
            "`o name` opens an object: following surfaces belong to it (and to every enclosing "
            "object) until the matching bare `o`. Object names are labels for grouping only; "
            "they need not be unique. Objects must be balanced and must not overlap `xf` "
            "blocks."),
    fixed(Point, "p", EntityGroup::Vertex, kPointArgs, kNoContext, kVertexContext, "p x y z",
          "set the current vertex's position",
          "Sets the position of the current vertex, in metres. The value is stored untransformed: "
          "each surface applies the transform in effect where the surface is written."),
    variadic(Prism, "prism", EntityGroup::Geometry, kNone, kPrismRepeat, 3, kPrismSuffix,
             kGeometryReads, kGeometryOutput, "prism v1 v2 v3 ... length",
             "truncated right prism (closed solid)",
             "A closed prism: the vertices (at least three, coplanar) form one end face, which "
             "is extruded by `length` along its normal. A positive length extrudes away from the "
             "side the face looks at, so all faces point outward."),
    fixed(Rd, "rd", EntityGroup::Material, kRdArgs, kColorContext, kMaterialContext, "rd rho_d",
          "set the current material's diffuse reflectance",
          "Sets the diffuse (Lambertian) reflectance of the current material, a fraction from 0 "
          "to 1 measured photometrically, coloured by the current colour at this moment."),
    fixed(Ring, "ring", EntityGroup::Geometry, kRingArgs, kGeometryReads, kGeometryOutput,
          "ring vc rmin rmax", "circular ring (annulus or disc)",
          "A flat annulus centred on `vc`, perpendicular to its normal (which `vc` must have) "
          "and facing along it, from radius `rmin` (0 for a full disc) to `rmax`."),
    fixed(Rs, "rs", EntityGroup::Material, kRsArgs, kColorContext, kMaterialContext,
          "rs rho_s alpha_r", "set the current material's specular reflectance",
          "Sets the specular reflectance of the current material (0 to 1) and its roughness, "
          "the RMS slope of the surface facets (0 for a perfect mirror; above 0.2 is unusual), "
          "coloured by the current colour at this moment."),
    fixed(Sides, "sides", EntityGroup::Material, kSidesArgs, kNoContext, kMaterialContext,
          "sides {1|2}", "set the current material's number of sides",
          "2 (the default): the surface looks the same from both sides. 1: it is invisible from "
          "the back, as for the surfaces of closed solids and dielectric interfaces."),
    fixed(Sphere, "sph", EntityGroup::Geometry, kSphereArgs, kGeometryReads, kGeometryOutput,
          "sph vc radius", "sphere",
          "A sphere of the given radius around `vc`. A negative radius gives inward normals. "
          "Uses the current material and transform."),
    fixed(Td, "td", EntityGroup::Material, kTdArgs, kColorContext, kMaterialContext, "td tau_d",
          "set the current material's diffuse transmittance",
          "Sets the diffuse transmittance of the current material (0 to 1), coloured by the "
          "current colour at this moment."),
    fixed(Torus, "torus", EntityGroup::Geometry, kTorusArgs, kGeometryReads, kGeometryOutput,
          "torus vc rmin rmax", "torus",
          "A torus around the axis through `vc` along its normal (which `vc` must have). `rmin` "
          "and `rmax` are the distances from the axis to the innermost and outermost points; "
          "negative values give inward normals."),
    fixed(Ts, "ts", EntityGroup::Material, kTsArgs, kColorContext, kMaterialContext,
          "ts tau_s alpha_t", "set the current material's specular transmittance",
          "Sets the specular transmittance of the current material (0 to 1) and its roughness, "
          "coloured by the current colour at this moment."),
    special(Vertex, "v", EntityGroup::Vertex, ShapeKind::ContextControl, kContextArgs,
            kVertexContext, kVertexContext, "v [id [= [template]]]",
            "get or set the vertex context",
            "Selects the current vertex. Bare `v` selects the unnamed vertex, reset to the origin "
            "without a normal. `v id` re-selects; `v id =` (re)defines `id` at the origin; "
            "`v id = template` copies `template`. `p` and `n` then modify the current vertex."),
    special(Transform, "xf", EntityGroup::Hierarchy, ShapeKind::Transform, kTransformArgs,
            kTransformContext, kTransformContext | kObjectContext, "xf [xform]",
            "begin or end a transform",
            "`xf` with transform words pushes a transform that applies to every surface up to "
            "the matching bare `xf`; nested transforms apply inside-out. `-a N` makes an array "
            "of N instances of the enclosed block."),
    special(FaceHoles, "fh", EntityGroup::Geometry, ShapeKind::FaceHoles, kFaceHolesArgs,
            kGeometryReads, kGeometryOutput, "fh v1 v2 v3 ... [- h1 h2 h3 ...] ...",
            "polygon with holes",
            "A planar polygon with holes (MGF 2.0). The outer contour (counter-clockwise seen "
            "from the front) comes first; each hole follows a `-` and runs clockwise. Every "
            "contour needs at least three vertices and contours should not share vertices.",
            2),
};

static_assert(
    [] {
      for (std::size_t i = 0; i < kEntities.size(); ++i)
        if (static_cast<std::size_t>(kEntities[i].entity) != i) return false;
      return true;
    }(),
    "kEntities must list entities in Entity order");

// Keyword lookup: keywords are 1 to 5 bytes long; bucket by (length, first byte).
struct KeywordIndex {
  std::array<std::array<std::int8_t, 128>, 6> first{};  // -1: none; else index into kEntities
  std::array<std::int8_t, kEntityCount> next{};         // chain of entities in the same bucket
  constexpr KeywordIndex() {
    for (auto& row : first) row.fill(-1);
    next.fill(-1);
    for (std::size_t i = kEntities.size(); i-- > 0;) {
      const auto kw = kEntities[i].keyword;
      auto& head = first[kw.size()][static_cast<unsigned char>(kw[0])];
      next[i] = head;
      head = static_cast<std::int8_t>(i);
    }
  }
};
constexpr KeywordIndex kKeywordIndex;

// ---- transform options -------------------------------------------------------------------------

using enum TransformOption;
constexpr std::array kTransformOptions = {
    TransformOptionSpec{Translate, "-t", 3, Float, "-t dx dy dz", "translate"},
    TransformOptionSpec{RotateX, "-rx", 1, Float, "-rx degrees", "rotate about the x axis"},
    TransformOptionSpec{RotateY, "-ry", 1, Float, "-ry degrees", "rotate about the y axis"},
    TransformOptionSpec{RotateZ, "-rz", 1, Float, "-rz degrees", "rotate about the z axis"},
    TransformOptionSpec{Scale, "-s", 1, Float, "-s factor", "scale uniformly (factor not 0)"},
    TransformOptionSpec{MirrorX, "-mx", 0, Float, "-mx", "mirror x (about the y-z plane)"},
    TransformOptionSpec{MirrorY, "-my", 0, Float, "-my", "mirror y (about the x-z plane)"},
    TransformOptionSpec{MirrorZ, "-mz", 0, Float, "-mz", "mirror z (about the x-y plane)"},
    TransformOptionSpec{Iterate, "-i", 1, Integer, "-i N", "apply the following options N times"},
    TransformOptionSpec{Array, "-a", 1, Integer, "-a N",
                        "array of N instances; instance k applies the following options k times"},
    TransformOptionSpec{Multiplier, "-m", 1, Float, "-m factor",
                        "multiply the luminaire's candela values (ies only, first)"},
};

static_assert([] {
  for (std::size_t i = 0; i < kTransformOptions.size(); ++i)
    if (static_cast<std::size_t>(kTransformOptions[i].option) != i) return false;
  return true;
}());

}  // namespace

std::span<const EntitySpec> entity_table() {
  return kEntities;
}

const EntitySpec& entity_spec(Entity e) {
  return kEntities[static_cast<std::size_t>(e)];
}

std::optional<Entity> find_entity(std::string_view keyword) {
  if (keyword.empty() || keyword.size() >= kKeywordIndex.first.size()) return std::nullopt;
  const auto c0 = static_cast<unsigned char>(keyword[0]);
  if (c0 >= 128) return std::nullopt;
  for (std::int8_t i = kKeywordIndex.first[keyword.size()][c0]; i >= 0; i = kKeywordIndex.next[i]) {
    // Keywords are at most five bytes: compare inline rather than calling memcmp.
    const std::string_view k = kEntities[i].keyword;
    std::size_t j = 1;
    while (j < k.size() && k[j] == keyword[j]) ++j;
    if (j == k.size()) return kEntities[i].entity;
  }
  return std::nullopt;
}

std::span<const TransformOptionSpec> transform_options() {
  return kTransformOptions;
}

const TransformOptionSpec& transform_option_spec(TransformOption o) {
  return kTransformOptions[static_cast<std::size_t>(o)];
}

std::optional<TransformOption> find_transform_option(std::string_view word) {
  if (word.size() < 2 || word.size() > 3 || word[0] != '-') return std::nullopt;
  for (const auto& spec : kTransformOptions)
    if (spec.word == word) return spec.option;
  return std::nullopt;
}

}  // namespace mgf::syntax
