#include "grammar/rules.hpp"

#include <array>
#include <cctype>

namespace mgf {
namespace {

using enum Severity;
using enum RuleFamily;

constexpr std::array kCatalog = {
    RuleInfo{
        RuleId::UnknownEntity, "MGF101", "unknown-entity", Syntax, Warning, false,
        "Line starts with a word that is not an MGF entity",
        "Every MGF line begins with one of the 29 entity keywords, compared case-sensitively. A "
        "line with any other first word is an unknown entity: the reference parser warns about "
        "the first one of its run (not of each file) and skips the rest silently, so a misspelt "
        "keyword quietly drops "
        "geometry or material data. The diagnostic suggests the keyword you probably meant.",
        "Sph centre 0.5\nsphere centre 0.5", "sph centre 0.5",
        "MG_EUNK \"Unknown entity\" (a warning for the first occurrence only; fatal when the "
        "application disables unknown entities)"},
    RuleInfo{RuleId::WrongArgumentCount, "MGF102", "wrong-argument-count", Syntax, Error, false,
             "Entity has too few or too many arguments",
             "Each entity takes a fixed number of arguments, or a minimum number for the variable "
             "ones (f, fh, prism, cspec, cmix). MGF has no trailing comments: a `#` after the "
             "arguments is just more arguments. The reference parser stops reading the file at the "
             "first such line.",
             "p 0 0\np 1 2 3 # corner", "p 0 0 0\n# corner\np 1 2 3",
             "MG_EARGC \"Wrong number of arguments\""},
    RuleInfo{
        RuleId::WrongArgumentType, "MGF103", "wrong-argument-type", Syntax, Error, false,
        "Argument is not of the type the entity requires",
        "Numeric arguments must be MGF numbers: an optional sign, digits with an optional "
        "decimal point, and an optional exponent (`1`, `-.5`, `2.5e-3`). Hexadecimal, `inf`, "
        "`nan`, decimal commas and Fortran exponents are not numbers. Where an integer is "
        "required (`sides`) a float such as `1.0` is wrong too (in the counts of `-i` and "
        "`-a` it is malformed-transform). A vertex argument must "
        "be a name, never a number. The second argument of `c`, `m` and `v` must be exactly `=`. "
        "In `fh`, a word such as `-x` is reported too: Radiance's parser takes any word that "
        "starts with `-` for a hole separator, where MGF has only `-` itself, and another reader "
        "may take it for a vertex name.",
        "rd 0,5\nsides 1.0\nsph 0.5 centre", "rd 0.5\nsides 1\nsph centre 0.5",
        "MG_ETYPE \"Wrong argument type\""},
    RuleInfo{RuleId::IllegalName, "MGF104", "illegal-name", Syntax, Error, false,
             "Name defined by c, m, v or o is not a legal MGF name",
             "A name is optional underscores, then an ASCII letter, then any printable ASCII "
             "characters except blanks. Names that start with a digit or a sign, consist only of "
             "underscores, or contain non-ASCII bytes are rejected by the reference parser. "
             "References to names are looked up, not checked, so an illegal name can never be "
             "defined and every use of it fails.",
             "v 1st =\nm _ =", "v v1st =\nm mat =", "MG_EILL \"Illegal argument value\""},
    RuleInfo{
        RuleId::MalformedTransform, "MGF105", "malformed-transform", Syntax, Error, false,
        "Transform words of xf, i or ies are malformed",
        "Transform words are options with a fixed number of operands: `-t dx dy dz`, `-rx`, "
        "`-ry`, `-rz` and `-s` with one number (the scale must not be zero), `-mx`, `-my`, "
        "`-mz` with none, `-i N` and `-a N` with an integer count. `-m f` (luminous "
        "multiplier) is allowed only as the first option of `ies`. Anything else, such as an "
        "unknown option, a missing operand or a stray word, makes the whole transform invalid. "
        "Radiance's parser reads an `-a` count with C `atoi` and no check, so `-a 2.5` makes "
        "2 instances and `-a 1e3` one; the message says what it makes of the word, and the "
        "model follows those instances.",
        "xf -t 1 0\nxf -rxx 90\nxf -a", "xf -t 1 0 0\nxf -rx 90\nxf -a 4 -t 1 0 0",
        "MG_ETYPE \"Wrong argument type\"; `-a` without a count crashes the reference parser"},
    RuleInfo{
        RuleId::MalformedHole, "MGF106", "malformed-hole", Syntax, Error, false,
        "Face with holes has a contour of fewer than three vertices",
        "`fh` lists the outer contour, then each hole after a `-` separator. Every contour, the "
        "outer one and each hole, needs at least three vertices.",
        "fh a b - c d e\nfh a b c - d e", "fh a b c - d e f",
        "MG_EARGC \"Wrong number of arguments\""},
    RuleInfo{RuleId::LineTooLong, "MGF107", "line-too-long", Syntax, Error, false,
             "Logical line is longer than the MGF limit of 4096 bytes",
             "A logical line (physical lines joined by backslash continuation), counted with its "
             "line ends and continuation backslashes, may not exceed 4096 bytes. Split long "
             "polygons into several faces and long spectra into coarser samples. The tools keep "
             "parsing the rest of the file.",
             "f v1 v2 v3 ... (5000 bytes)", "f v1 v2 v3 ... (two shorter faces)",
             "MG_ELINE \"Input line too long\" (fatal; the reported line number is one too low)"},
    RuleInfo{
        RuleId::TooManyWords, "MGF108", "too-many-words", Syntax, Error, false,
        "Logical line has more than 1023 words",
        "The reference parser stores at most 1023 words per logical line, the keyword "
        "included. So a face has at most 1022 vertices, a prism 1021, a `cspec` 1020 samples, a "
        "`cmix` 511 pairs, and a comment 1022 words. All words are still read and checked here.",
        "f v1 v2 ... v1100", "f v1 ... v1000\nf ...", "MG_EARGC \"Wrong number of arguments\""},
    RuleInfo{RuleId::NulByte, "MGF109", "nul-byte", Syntax, Error, false,
             "Line contains a NUL byte",
             "MGF is text. The reference parser reads lines as C strings, so a NUL byte silently "
             "ends the line there (and ends the whole file when it starts a line). This usually "
             "means a binary or UTF-16 file was given as MGF. This is the line's one finding "
             "for what follows the keyword: the arguments are not checked, since those Radiance "
             "reads end at the NUL.",
             "p 1 2\\0 3", "p 1 2 3", "silently truncates the line at the NUL"},
    RuleInfo{RuleId::NumberOverflow, "MGF110", "number-overflow", Syntax, Error, false,
             "Number is too large for a double and becomes infinite",
             "A literal beyond about 1.8e308 cannot be represented; the reference parser silently "
             "turns it into infinity, which then spreads NaN through every transform and "
             "computation that uses it.",
             "p 1e999 0 0", "p 1e300 0 0", "accepted silently as infinity"},
    RuleInfo{RuleId::NumberUnderflow, "MGF111", "number-underflow", Syntax, Warning, false,
             "Non-zero number is too small for a double and becomes zero",
             "A non-zero literal below about 4.9e-324 in magnitude rounds to zero. The written "
             "value is lost; write 0 if zero is meant.",
             "rd 1e-400", "rd 0", "accepted silently as 0"},
    RuleInfo{
        RuleId::SubnormalNumber, "MGF112", "subnormal-number", Syntax, Warning, false,
        "Number is subnormal and loses precision",
        "Magnitudes below about 2.2e-308 are stored as subnormal doubles with fewer significant "
        "bits, so the value is not what was written and arithmetic on it is slow and "
        "inaccurate. Such values are almost always a unit or export mistake.",
        "p 4e-320 0 0", "p 0 0 0", "accepted with reduced precision"},
    RuleInfo{RuleId::IntegerOutOfRange, "MGF113", "integer-out-of-range", Syntax, Error, false,
             "Integer argument does not fit in 32 bits",
             "Integer arguments (`sides`, the counts of `-i` and `-a`) are read with C `atoi`, "
             "whose result is undefined for values outside the 32-bit range.",
             "xf -i 99999999999 -rz 1", "xf -i 360 -rz 1", "undefined behaviour in atoi"},
    RuleInfo{
        RuleId::CommentNeedsSpace, "MGF114", "comment-needs-space", Syntax, Warning, true,
        "`#` is not followed by a blank, so the line is not a comment",
        "A comment is the entity `#`, and keywords are whole words: `#note` is the unknown "
        "entity `#note`, not a comment. Many home-grown parsers accept it, the reference parser "
        "does not. The fix inserts a blank after `#`, except where the line would then be longer, "
        "or have more words, than Radiance's parser reads (on its line, which runs on through a "
        "lone CR), and on `#mgflint:` or `#mgflint disable…`, which it would make a suppression "
        "comment.",
        "#reception area", "# reception area",
        "MG_EUNK \"Unknown entity\" (a warning for the first occurrence only)"},
    RuleInfo{RuleId::StrayBackslash, "MGF115", "stray-backslash", Syntax, Warning, false,
             "Backslash at the end of a line does not continue it",
             "Only a backslash immediately before the line end continues a line. With blanks after "
             "it, or at the very end of the file, the backslash is an ordinary character and "
             "becomes part of the arguments.",
             "p 1 2 \\ \n3", "p 1 2 \\\n3",
             "the backslash becomes an argument: MG_ETYPE or MG_EARGC"},
    RuleInfo{RuleId::EmptyHole, "MGF116", "empty-hole", Syntax, Warning, false,
             "Face with holes has a `-` separator with no hole after it",
             "A trailing `-`, or two `-` in a row, describe an empty hole. The reference converter "
             "ignores a trailing separator and turns a doubled one into a repeated vertex.",
             "fh a b c d -\nfh a b c d - - e f g", "fh a b c d\nfh a b c d - e f g",
             "accepted silently"},
    RuleInfo{RuleId::CommentSwallowsEntity, "MGF117", "comment-swallows-entity", Syntax, Warning,
             false,
             "Comment ends with a backslash and swallows the next line, which looks like an entity",
             "Continuation applies to comments too: a comment whose line ends with a backslash "
             "continues on the next physical line, which is then part of the comment. When that "
             "line starts with an entity keyword it was almost certainly meant to be read.",
             "# see C:\\\nf a b c", "# see C:\\ (drive)\nf a b c", "the next line is ignored"},
    RuleInfo{
        RuleId::InvalidUtf8, "MGF118", "invalid-utf8", Syntax, Warning, false,
        "Line contains bytes that are not valid UTF-8",
        "MGF is an ASCII format. Bytes that do not form valid UTF-8 usually come from a legacy "
        "8-bit encoding (Latin-1 names in comments); editors and the language server cannot "
        "show them reliably. Re-encode the file as UTF-8 or ASCII.",
        "# caf\\xE9", "# cafe", ""},
    RuleInfo{
        RuleId::UndefinedVertex, "MGF201", "undefined-vertex", Reference, Error, false,
        "Vertex name is used but not defined before this line",
        "Geometry refers to vertices by name, and a name is usable only after its `v name =` line, "
        "in reading order (includes count where they are read). Colours, materials and vertices "
        "are separate name spaces. Every use of an undefined name is reported, each where it is, "
        "so that a suppression, or a rule turned off for one file, hides only the uses it "
        "covers. A file meant to be read after a vertex library is analysed with `--preload "
        "LIBRARY` (or the same setting in the configuration). A file lists at most 1,000 such "
        "uses, the first in reading order; one more finding, at the first left out, counts the "
        "rest and says what such a file usually lacks (read without its library, a face file "
        "would otherwise get an error per vertex use).",
        "f a b c\nv a =\n\tp 0 0 0", "v a =\n\tp 0 0 0\nf a b c",
        "MG_EUNDEF \"Undefined reference\" (fatal)"},
    RuleInfo{
        RuleId::UndefinedColor, "MGF202", "undefined-color", Reference, Error, false,
        "Colour name is selected, copied or mixed but not defined before this line",
        "`c name`, `c x = name` and the operands of `cmix` need a colour defined earlier with "
        "`c name =`. Material libraries usually define the colours a scene uses: analyse the scene "
        "with `--preload` of the library if it is loaded first by the renderer. As for vertices, a "
        "file lists at most 1,000 uses of undefined colours and counts the rest in one more "
        "finding.",
        "c Asphalt\n\trd .2", "c Asphalt =\n\tcxy .35 .35\nm road =\n\tc Asphalt\n\trd .2",
        "MG_EUNDEF \"Undefined reference\" (fatal)"},
    RuleInfo{
        RuleId::UndefinedMaterial, "MGF203", "undefined-material", Reference, Error, false,
        "Material name is selected or copied but not defined before this line",
        "`m name` and `m x = name` need a material defined earlier with `m name =`. A colour of "
        "the same name does not help: colours and materials are separate name spaces, and the "
        "message says so when that is the likely mistake. As for vertices, each use is reported, "
        "and a file lists at most 1,000 of them and counts the rest in one more finding.",
        "c gold =\n\tcxy .45 .4\nm gold", "c gold =\n\tcxy .45 .4\nm gold =\n\tc gold\n\trs .8 .1",
        "MG_EUNDEF \"Undefined reference\" (fatal)"},
    RuleInfo{
        RuleId::SelfTemplate, "MGF204", "self-template", Reference, Error, false,
        "New name is defined as a copy of itself",
        "`K x = x` copies `x` into itself. When `x` does not exist yet, Radiance's parser copies "
        "freshly allocated, uninitialised memory, so the values are garbage and the result "
        "depends on the platform. Use `K x =` for defaults or name an existing template.",
        "m steel = steel", "m steel =", "accepted, with uninitialised values"},
    RuleInfo{
        RuleId::UnusedDefinition, "MGF205", "unused-definition", Reference, Warning, false,
        "Named context is defined but never used",
        "A vertex that no surface uses, or a colour or material that nothing reads, is usually a "
        "leftover or a typo in a later use. Definitions are reported only in files with "
        "surfaces (well formed or not, or a misspelt surface keyword such as `Sph`), so "
        "libraries of colours, materials or vertices (included, or loaded first with "
        "`--preload`) are not flagged for what they offer. Nor is a name whose uses are on lines "
        "with a syntax error: those lines' errors say what is wrong (the model does not read "
        "such a line, as Radiance's parser stops there). A file lists at most 1,000 of them, "
        "the first in reading order; one more finding, at the first left out, counts the rest "
        "(a scene with a whole vertex library pasted in would otherwise get a warning per "
        "vertex). A definition in an array's body that the body uses before it, such as "
        "`f a b d` then `v d =`, is used: Radiance's parser reads the body again for each "
        "instance, and the next one's face uses it.",
        "v spare =\n\tp 1 1 1\nf a b c", "f a b c", ""},
    RuleInfo{RuleId::RedefinedBeforeUse, "MGF206", "redefined-before-use", Reference, Warning,
             false, "Name is redefined before its previous definition was ever used",
             "`K name =` starts a new version of `name`. When the previous version was never used, "
             "its values were set for nothing, which usually means one of the two definitions has "
             "the wrong name.",
             "v a =\n\tp 0 0 0\nv a =\n\tp 1 0 0", "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0", ""},
    RuleInfo{
        RuleId::ReservedName, "MGF207", "reserved-name", Reference, Warning, false,
        "Name starts with an underscore, which the specification reserves",
        "Names beginning with `_` are reserved for the parser's own use: Radiance's converters "
        "create vertices such as `_cv1` and `_sv2` while expanding curved surfaces.",
        "v _corner =", "v corner =", "accepted"},
    RuleInfo{
        RuleId::IllegalValue, "MGF301", "illegal-value", Semantics, Error, false,
        "Value outside the legal range of the entity",
        "The reference parser rejects values outside each entity's range: chromaticities with "
        "x < 0, y < 0 or x + y > 1; spectra that are reversed, outside the visible range, all "
        "zero, or zero wherever the eye sees (their light all below 360 nm or above 830 nm); "
        "black bodies below 1000 K; mixtures whose weights do not sum to more than 0, and "
        "spectra or mixtures whose "
        "negative parts leave them with no luminance or no chromaticity; `sides` other than 1 or "
        "2; "
        "reflectances and transmittances outside 0..1; negative emittance or roughness; an index "
        "of refraction at or below 1e-6; and geometry that cannot exist: zero radii, radii of "
        "opposite sign, coincident cone ends, rings and tori around a vertex without a normal, "
        "zero-length prisms, prism bases exactly on one line.",
        "rd 1.2\nring c 0.5 0.2", "rd 0.9\nring c 0.2 0.5",
        "MG_EILL \"Illegal argument value\" (fatal)"},
    RuleInfo{
        RuleId::UnmatchedClose, "MGF302", "unmatched-close", Semantics, Error, false,
        "`o` or `xf` closes a context that is not open in this file",
        "A bare `o` or `xf` closes the innermost open object or transform. With none open, or "
        "with only the including file's open, the close is unmatched. In an included file, "
        "closing the includer's transform makes Radiance's parser loop forever when the `i` line "
        "has no transform of its own (or fail with MG_ESEEK when that transform is an array), "
        "and stop with MG_ECNTXT at the `i` line when it has one.",
        "xf -t 1 0 0\nxf\nxf", "xf -t 1 0 0\nxf", "MG_ECNTXT \"Unmatched context close\""},
    RuleInfo{
        RuleId::UnclosedContext, "MGF303", "unclosed-context", Semantics, Error, false,
        "Object or transform is still open at the end of the file",
        "Every `o name` and `xf ...` must be closed in the file that opens it. Radiance's parser "
        "never checks this at the end of a top-level file (the context leaks into the next file "
        "it reads), silently closes it at the end of an include with a transform, and loops "
        "forever at the end of an include without one.",
        "o table\n\tf a b c", "o table\n\tf a b c\no", "not reported; may hang"},
    RuleInfo{
        RuleId::OverlappingContexts, "MGF304", "overlapping-contexts", Semantics, Warning, false,
        "Object and transform scopes overlap instead of nesting",
        "`o` and `xf` scopes may nest in any way but must not overlap: an object opened inside a "
        "transform must be closed before it. With arrays the overlap corrupts the object stack, "
        "because each array instance pops whatever object is on top.",
        "xf -a 2 -t 1 0 0\no panel\nxf\no", "xf -a 2 -t 1 0 0\no panel\no\nxf",
        "not checked; with arrays the object names go wrong"},
    RuleInfo{RuleId::IncludeNotFound, "MGF305", "include-not-found", Semantics, Error, false,
             "Included file cannot be read",
             "The path of `i` is relative to the directory of the including file (not to the "
             "current directory), with `/` as the separator.",
             "i materials/walls.mgf", "i ../materials/walls.mgf",
             "MG_ENOFILE \"Cannot open input file\""},
    RuleInfo{
        RuleId::IncludeCycle, "MGF306", "include-cycle", Semantics, Error, false,
        "File includes itself, directly or through other files",
        "An include cycle never ends. Radiance's parser has no cycle check and crashes with a "
        "stack overflow; here the cycle is reported with the chain of includes and not followed.",
        "# a.mgf\ni a.mgf", "# a.mgf\ni b.mgf", "crashes"},
    RuleInfo{RuleId::IncludeTooDeep, "MGF307", "include-too-deep", Semantics, Error, false,
             "Includes are nested too deeply",
             "Includes may nest 64 files deep here, far beyond any real scene (the corpus goes 4 "
             "deep). Deeper nesting is almost certainly runaway generation, and Radiance's parser "
             "runs out of stack a few hundred levels down.",
             "(66 files each including the next)", "(a flatter include tree)",
             "crashes when deep enough"},
    RuleInfo{
        RuleId::IncludeHasErrors, "MGF308", "include-has-errors", Semantics, Error, false,
        "Included file contains errors",
        "Errors inside an included file are reported in that file, with the include chain as "
        "related locations; this summary at the `i` line says that the include fails and where "
        "the first error is. Its count is of the errors reported in that file, over all its "
        "readings (a file read twice in different states may have an error at one reading "
        "only).",
        "i broken.mgf", "i fixed.mgf", "MG_EINCL \"Error in included file\" (fatal)"},
    RuleInfo{
        RuleId::InvalidIes, "MGF309", "invalid-ies", Semantics, Error, false,
        "IES photometry file is missing or malformed",
        "`ies` names an IES LM-63 photometry file: an optional `IESNA` header and keyword lines, "
        "a `TILT=` line, then the lamp data, the vertical and horizontal angles and the candela "
        "values, with counts that agree (a whole column of numbers left over after the data means "
        "they do not), and a `TILT=` file beside it when the line names one. The file is checked "
        "here; it is never converted.",
        "ies lamp.ies   (lamp.ies missing)", "ies lamp.ies   (a valid LM-63 file)",
        "not checked by the parser; mgf2rad fails with MG_ENOFILE or MG_EINCL"},
    RuleInfo{
        RuleId::ManyInstances, "MGF310", "many-instances", Semantics, Warning, false,
        "Transform makes an enormous number of instances or repetitions",
        "Array counts multiply through nesting, and `-i N` repeats options N times. The count is "
        "computed here in closed form, but Radiance's parser really does the work: it re-reads "
        "an array body once per instance and multiplies N matrices for `-i N`, which for counts "
        "in the millions takes hours or days.",
        "xf -a 30000 -t 1 0 0 -a 30000 -t 0 1 0", "xf -a 300 -t 1 0 0 -a 300 -t 0 1 0",
        "runs, slowly (quadratic in the array length)"},
    RuleInfo{RuleId::CountNotPositive, "MGF311", "count-not-positive", Semantics, Warning, false,
             "Repetition or array count is zero or negative",
             "`-i 0` and negative `-i` counts apply the following options zero times (a negative "
             "count does not invert them); `-a 0` and negative `-a` counts still make one instance "
             "in Radiance's parser. Neither is what was meant.",
             "xf -i -1 -t 1 0 0", "xf -t -1 0 0", "accepted silently"},
    RuleInfo{
        RuleId::PointAfterGeometry, "MGF312", "point-after-geometry", Semantics, Warning, false,
        "`p` or `n` after a surface without selecting a vertex first",
        "`p` and `n` modify the current vertex. Right after a curved surface, what that is "
        "depends on the application: Radiance's converters leave one of their internal vertices "
        "current, so the change goes there instead of to the vertex you meant. Select the "
        "vertex with `v name` first.",
        "sph ctr 0.5\np 0 0 9", "sph ctr 0.5\nv ctr\np 0 0 9",
        "modifies an internal vertex when the surface was converted"},
    RuleInfo{
        RuleId::RepeatedVertex, "MGF313", "repeated-vertex", Semantics, Warning, false,
        "Face lists the same vertex twice in a row",
        "A vertex repeated consecutively (or the last vertex equal to the first) makes an edge "
        "of zero length; so do two differently named vertices at exactly the same position, "
        "which is reported too. Repeats that are not adjacent are seams for holes and are fine.",
        "f a b b c", "f a b c", "accepted; many programs drop the face"},
    RuleInfo{
        RuleId::TransformOutOfRange, "MGF314", "transform-out-of-range", Semantics, Error, false,
        "Transform or world-space geometry leaves the range of double precision",
        "A transform whose scale, composed with the transforms around it, overflows or underflows "
        "the double range (`xf -s 1e-200` inside `xf -s 1e-200`), or whose matrix overflows, is "
        "singular: every point it holds collapses to one or becomes infinite. The finding is at "
        "the `xf` (or transformed `i`) where the composition first fails, once, and is made when "
        "geometry inside it needs its world transform (a transform around nothing transforms "
        "nothing). Arrays are checked in every instance: the first and the last always, and the "
        "ones between wherever bounds on their scales and translations do not rule it out (a "
        "rotating step reaches its farthest offset between them: `xf -a 8 -rz 45 -t 1e308 0 0` "
        "overflows at instance 4). Geometry whose own world-space coordinates overflow, or whose "
        "extent does (a sphere of radius 1e308: its diameter is no double, nor is the size of "
        "any box around it), is reported at its line. The checks inside such a transform are "
        "skipped.",
        "v c =\n\tp 0 0 0\nxf -s 1e-200\nxf -s 1e-200\nsph c 1\nxf\nxf",
        "v c =\n\tp 0 0 0\nxf -s 1e-3\nxf -s 1e-3\nsph c 1\nxf\nxf",
        "accepted; the translator writes zeros, infinities or NaN"},
    RuleInfo{
        RuleId::DegenerateFace, "MGF315", "degenerate-face", Semantics, Warning, false,
        "Face, hole or prism base has no area",
        "A polygon whose vertices all lie on one line, or whose area cannot be told from zero at "
        "double precision (twice the area at most 8·n·2^-53·D², with n vertices and D the "
        "diagonal of its bounding box), has no normal and renders as nothing, or as noise. The "
        "test is relative to the face's own size, so it does not depend on the units. It is made "
        "on the positions as written: the enclosing transforms cannot change the answer, and "
        "what rounding at large world coordinates does to a face is MGF317's. A face that repeats "
        "a vertex name in a row is reported by MGF313 instead, and a prism base exactly on one "
        "line, which Radiance's parser rejects, by MGF301.",
        "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 2 0 0\nf a b c",
        "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 2 1 0\nf a b c",
        "accepted; the face has no normal"},
    RuleInfo{
        RuleId::NonPlanarFace, "MGF316", "non-planar-face", Semantics, Warning, false,
        "Face or prism base is not planar",
        "MGF faces must be planar. A vertex further from the face's plane (Newell's normal through "
        "the centroid) than 1e-6 of the face's bounding-box diagonal makes the surface ambiguous: "
        "translators split it into triangles in different ways and each renders it differently. "
        "The tolerance is relative to the face's size, so units do not matter, and a deviation "
        "must also exceed what writing the coordinates with 6 significant digits (as converters "
        "do with %g) explains, so rounded coordinates are not flagged: half a unit in the sixth "
        "digit of their magnitude's power of ten for the vertex and for the plane, and the tilt "
        "of the plane that this moves (larger for thin or non-convex faces), never less than "
        "4e-6 of the magnitude. That allowance is a bound on the worst rounding can do, not its "
        "typical effect: a unit square written near 1000 (to 0.01) must have a vertex more than "
        "0.05 off its plane, several times what rounding it usually gives. "
        "Triangles are always planar. Split the face into planar parts.",
        "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 1 1 0.2\nv d =\n\tp 0 1 0\n"
        "f a b c d",
        "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 1 1 0.2\nv d =\n\tp 0 1 0\n"
        "f a b c\nf a c d",
        "accepted; the translator's triangulation decides the shape"},
    RuleInfo{
        RuleId::FeatureCollapses, "MGF317", "feature-collapses", Semantics, Warning, false,
        "Radius, edge or length too small for the coordinates it is at",
        "A double has about 16 significant digits, so at a world-space coordinate of 1e15 the "
        "spacing of representable positions is 0.125. A radius, prism length or face edge below "
        "64 times that spacing cannot keep its shape in any double-precision pipeline: a 1 mm "
        "cylinder at 1e15 becomes a jagged stick. Move the geometry near the origin (or model it "
        "there and place it with `xf -t`, which the renderer applies in its own frame).",
        "v a =\n\tp 1e15 0 0\nsph a 0.001", "v a =\n\tp 0 0 0\nsph a 0.001",
        "accepted; the shape is destroyed by rounding"},
    RuleInfo{
        RuleId::InvalidHole, "MGF318", "invalid-hole", Semantics, Warning, false,
        "Hole of `fh` lies outside its outline or crosses another contour",
        "Each hole of a face with holes must lie inside the outline, outside every other hole, and "
        "touch no other contour. Otherwise there is no polygon that the face describes, and every "
        "translator produces a different, wrong one. The test uses exact predicates in the "
        "face's plane.",
        "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 1 1 0\nv d =\n\tp 0 1 0\n"
        "v e =\n\tp 2 2 0\nv f =\n\tp 3 2 0\nv g =\n\tp 2 3 0\nfh a b c d - e g f",
        "v a =\n\tp 0 0 0\nv b =\n\tp 4 0 0\nv c =\n\tp 4 4 0\nv d =\n\tp 0 4 0\n"
        "v e =\n\tp 1 1 0\nv f =\n\tp 2 1 0\nv g =\n\tp 1 2 0\nfh a b c d - e g f",
        "accepted; the spliced face crosses itself"},
    RuleInfo{
        RuleId::ReflectanceExceedsOne, "MGF401", "reflectance-exceeds-one", Physics, Error, false,
        "Material reflects and transmits more light than it receives",
        "The diffuse and specular reflectances and transmittances of a material, rd + td + rs + "
        "ts, must add up to less than 1 (energy conservation). The sum is checked as the "
        "material stands after each field, and the finding is at the field that makes it exceed "
        "1, as the material's definition is where to fix it; a later field that brings it back "
        "below 1 does not withdraw the finding (write the fields in an order that keeps the sum "
        "below 1). mgf2rad rejects a material whose sum exceeds 1 when a surface uses it, unless "
        "the material emits light (ed above 0.1): an emitter's finding is still an error here, "
        "whatever the order of its fields, and its message says that mgf2rad lets it pass.",
        "m x =\n\trd .6\n\trs .5 0", "m x =\n\trd .5\n\trs .4 0",
        "mgf2rad: MG_EBADMAT \"Illegal material specification\""},
    RuleInfo{
        RuleId::ReflectanceReachesOne, "MGF402", "reflectance-reaches-one", Physics, Warning, false,
        "Material reflects and transmits exactly all the light it receives",
        "The specification asks for rd + td + rs + ts strictly below 1; a sum of exactly 1 is a "
        "perfect, lossless surface that real materials never are, and it makes lighting "
        "simulations converge slowly.",
        "m x =\n\trd .5\n\trs .5 0", "m x =\n\trd .5\n\trs .45 0", "accepted"},
    RuleInfo{
        RuleId::MixWeight, "MGF403", "mix-weight", Physics, Warning, false,
        "Mixture weight is zero or negative",
        "`cmix` weights are relative luminances of the components. A zero weight contributes "
        "nothing; a negative one subtracts light, which can give chromaticities outside the "
        "spectral locus. Only the total must be positive, so this is accepted, but rarely meant. "
        "Where the weights nearly cancel (their magnitudes add up to more than a million times "
        "their sum), the mixture is reported once more: its colour, computed here with the "
        "rounding errors kept, rests on a difference that Radiance's plain doubles may lose.",
        "cmix 1 red -0.5 green", "cmix 1 red 0.5 green", "accepted"},
    RuleInfo{
        RuleId::DegenerateChromaticity, "MGF404", "degenerate-chromaticity", Physics, Warning,
        false, "Chromaticity lies on the degenerate boundary (x = 0, y = 0 or x + y = 1)",
        "With y = 0 the colour has no luminance and every conversion to XYZ divides by zero; with "
        "x = 0 its X is zero, and with x + y = 1 its Z. A subnormal y (below 2.2e-308), whose "
        "X and Z overflow, is y = 0 for every conversion. The specification requires 0 < x, 0 < y "
        "and x + y < 1; Radiance's parser accepts the boundary.",
        "cxy 0.4 0", "cxy 0.4 0.35", "accepted; conversions divide by zero"},
    RuleInfo{
        RuleId::SpectrumOutsideVisible, "MGF405", "spectrum-outside-visible", Physics, Warning,
        false, "Spectrum extends beyond the 380-780 nm range",
        "MGF colours are defined over 380-780 nm. Samples outside are ignored; Radiance's parser "
        "also clips in whole sample steps, so with coarse spacing it can drop visible samples "
        "near the ends too.",
        "cspec 300 900 1 1 1 1 1 1 1", "cspec 400 700 1 1 1 1", "clipped in whole steps"},
    RuleInfo{
        RuleId::NegativeSpectrum, "MGF406", "negative-spectrum", Physics, Warning, false,
        "Spectrum has negative samples",
        "Negative spectral values are allowed only for basis functions meant to be combined with "
        "`cmix`; a colour used directly with negative samples is not physical.",
        "cspec 400 700 1 -0.5 1 1", "cspec 400 700 1 0 1 1", "accepted; may fail luminance checks"},
    RuleInfo{
        RuleId::UnusualRoughness, "MGF407", "unusual-roughness", Physics, Info, false,
        "Roughness above 0.2",
        "Roughness is the RMS slope of the surface facets; the specification calls values above "
        "0.2 unusual. Check that a Phong exponent or a percentage was not entered by mistake.",
        "rs 0.05 0.5", "rs 0.05 0.05", "accepted"},
    RuleInfo{
        RuleId::TemperatureRange, "MGF408", "temperature-range", Physics, Warning, false,
        "Black-body temperature above 1e6 K",
        "Above 1e6 K the chromaticity of a black body has all but converged to its limit "
        "(0.23988, 0.23403; within 4e-4 of it from 1e6 K on): every hotter temperature is nearly "
        "the same colour, and such a value is usually a unit mistake. (Below 1000 K, which "
        "Radiance's parser rejects, is an illegal-value error.)",
        "cct 3e7", "cct 30000",
        "accepted; stable to about 1e15 K, drifting around 1e16-1e18 K, and x = y = 1/3 from "
        "about 1e20 K"},
    RuleInfo{
        RuleId::OutsideSpectralLocus, "MGF409", "outside-spectral-locus", Physics, Warning, false,
        "Colour lies outside the spectral locus: not a physical colour",
        "Every colour that light can have lies inside the CIE 1931 spectral locus closed by the "
        "purple line. A `cxy` outside it (such as x 0.08, y 0.9, greener than any light), or a "
        "mixture with negative weights or basis spectra that ends up outside it, has no physical "
        "spectrum: renderers clip it in different ways. The test is exact against the hull of the "
        "tabulated locus (360-830 nm; its points' chromaticities are rounded to doubles, so only "
        "a point within about 1e-17 of an edge could be judged either way); for `cxy` it needs no "
        "conversion at all, and mixtures are only "
        "converted when they have negative parts. A spectrum with negative samples is a basis "
        "function for `cmix`, which MGF406 reports. A `cxy` on the degenerate boundary (x = 0, "
        "y = 0 or x + y = 1) is degenerate-chromaticity's, and is not tested here.",
        "c green =\n\tcxy 0.08 0.9", "c green =\n\tcxy 0.30 0.60", "accepted"},
    RuleInfo{
        RuleId::LuminaireMultiplier, "MGF410", "luminaire-multiplier", Physics, Warning, false,
        "Luminaire multiplier of `ies -m` is zero or negative",
        "`-m` multiplies every candela value of the photometry file. Zero switches the luminaire "
        "off, so its light is missing from the scene without a word; a negative factor makes it "
        "emit negative light, which no real luminaire does. A dimmed luminaire has a small "
        "positive factor.",
        "ies lamp.ies -m 0", "ies lamp.ies -m 0.5",
        "accepted: mgf2rad passes the factor on to ies2rad"},
    RuleInfo{
        RuleId::CrLineEnd, "MGF501", "cr-line-end", Portability, Warning, true,
        "File uses carriage returns alone as line ends",
        "The MGF specification allows LF, CR LF or CR alone to end a line, and these tools "
        "accept all three. The reference parser only recognises LF, so it reads a file with "
        "CR-only line ends (classic Mac OS) as one enormous line and rejects it. Among LF line "
        "ends, it reads a lone CR as a blank, so the lines on either side are one line to "
        "it. The fix replaces the lone CRs by LF, which keeps every line where these tools "
        "see it; in a file with LF line ends too, where Radiance's parser accepts a line as it "
        "reads it (each lone CR a blank), the fix leaves the CRs with words on both sides in "
        "it, or a backslash before them, since LF would change that reading. It is one finding "
        "per file: `disable-file` suppresses it.",
        "v a =\\rp 0 0 0\\r", "v a =\\np 0 0 0\\n",
        "the whole file is one line: MG_EARGC or MG_ELINE"},
    RuleInfo{RuleId::CrlfContinuation, "MGF502", "crlf-continuation", Portability, Warning, true,
             "Backslash continuation before a CR LF line end",
             "The specification allows CR LF line ends, and a backslash before them continues the "
             "line here. The reference parser only checks the byte before LF, which is CR, so on "
             "POSIX systems it does not join the lines: the backslash becomes an argument and the "
             "next physical line is read as a separate, usually unknown, entity. The fix removes "
             "the CR after each continuation backslash; converting the whole file to LF line ends "
             "(line-end-style) also works. A comment gets no fix, from either rule: there the two "
             "readings differ in whether the next line is read at all, and only the author knows "
             "which was meant.",
             "cspec 380 780 1 2 \\\\\\r\\n  3 4\\r\\n", "cspec 380 780 1 2 \\\\\\n  3 4\\n",
             "the lines are not joined: MG_ETYPE, MG_EARGC, MG_EUNK or MG_EUNDEF"},
    RuleInfo{RuleId::ReferenceLineLimit, "MGF503", "reference-line-limit", Portability, Warning,
             false, "Logical line of 4095 or 4096 bytes exceeds the reference parser's limit",
             "The specification allows logical lines of up to 4096 bytes, but the reference parser "
             "rejects lines of more than 4094 bytes (counting line ends and continuation "
             "backslashes). Shorten the line by a few bytes.",
             "(a 4096-byte line)", "(a line of at most 4094 bytes)",
             "MG_ELINE \"Input line too long\""},
    RuleInfo{RuleId::NonAscii, "MGF504", "non-ascii", Portability, Info, false,
             "Line contains non-ASCII characters",
             "MGF is an ASCII format: names must be ASCII, and other programs may not read "
             "non-ASCII text in comments consistently. Inside names or numbers these bytes are "
             "errors of their own; this note covers the rest (comments, paths).",
             "# Größe in Metern", "# size in metres", ""},
    RuleInfo{
        RuleId::AbsoluteIncludePath, "MGF505", "absolute-include-path", Portability, Warning, false,
        "Include path is absolute",
        "The specification forbids absolute include paths: a scene must be movable. Radiance's "
        "parser accepts them, but the scene then works only on the machine it was made on.",
        "i /home/me/scene/tile.mgf", "i tile.mgf", "accepted"},
    RuleInfo{
        RuleId::LongIncludePath, "MGF506", "long-include-path", Portability, Warning, false,
        "Resolved include path is 96 bytes or longer",
        "Radiance's parser copies the resolved file name into a 96-byte buffer without checking "
        "its length; longer names corrupt its memory and break relative includes from that file.",
        "i a/very/deep/directory/tree/.../file.mgf", "i tree/file.mgf", "buffer overflow"},
    RuleInfo{
        RuleId::TooManyArrayDimensions, "MGF507", "too-many-array-dimensions", Portability, Warning,
        false, "Transform has more than 8 array dimensions",
        "Radiance's parser supports at most 8 `-a` options in one transform and reports more as "
        "\"Out of memory\". Split the array over nested transforms.",
        "xf -a 2 -a 2 -a 2 -a 2 -a 2 -a 2 -a 2 -a 2 -a 2",
        "xf -a 2 -a 2 -a 2 -a 2\nxf -a 2 -a 2 ...", "MG_EMEM \"Out of memory\""},
    RuleInfo{RuleId::ArrayCountWraps, "MGF508", "array-count-wraps", Portability, Warning, false,
             "Array count outside the 16-bit range",
             "Radiance's parser stores array counts in a 16-bit integer: counts above 32767 or "
             "below -32768 wrap around (65538 becomes 2, 40000 becomes a negative number and so "
             "one instance, -32769 becomes 32767).",
             "xf -a 40000 -t 1 0 0", "xf -a 200 -t 1 0 0 -a 200 -t 0 1 0", "the count wraps"},
    RuleInfo{
        RuleId::TinyDimension, "MGF509", "tiny-dimension", Portability, Warning, false,
        "Radius or length of 1e-6 or less",
        "Radiance's parser treats radii and prism lengths of magnitude at or below 1e-6 as zero, "
        "whatever the units of the scene: tiny cylinders and cones become illegal, spheres of "
        "radius up to about 3.236e-6 are rejected by its converter (for programs that do not "
        "read spheres themselves, it makes a sphere of cones, and the radii of those at the "
        "poles, 0 and r sin 18 degrees, round to 0), and so are tiny tori (and horn tori with "
        "rmax up to about 4e-5), whose converter's cones lose both radii. The same rounding makes "
        "it "
        "accept a few radii that MGF forbids: a ring's or torus's tiny rmin that breaks the "
        "order or sign rule, a cone whose one tiny radius has the other's opposite sign; those "
        "are reported here too, not as errors. Scale the geometry with `xf -s` instead, and "
        "write 0 where 0 is meant.",
        "sph c 5e-7", "xf -s 1e-3\n\tsph c 5e-4\nxf", "rounded to 0"},
    RuleInfo{
        RuleId::ParserTemporaryName, "MGF510", "parser-temporary-name", Portability, Warning, false,
        "Vertex name collides with Radiance's expansion temporaries",
        "While converting curved surfaces, Radiance's parser creates and overwrites the vertices "
        "`_cv1`..`_cv4`, `_sv1`, `_sv2`, `_tv1`, `_tv2`, `_rv1`..`_rv4` and `_pv1`, `_pv2`, ... "
        "A user vertex with one of these names is silently clobbered.",
        "v _sv2 =", "v top =", "the vertex is overwritten"},
    RuleInfo{
        RuleId::SpectrumRejectedByReference, "MGF511", "spectrum-rejected-by-reference",
        Portability, Warning, false, "Spectrum that Radiance's parser rejects or misreads",
        "Radiance's parser checks a spectrum's luminance with an absolute threshold on the raw "
        "values (so `cspec 380 780 0.1 0.1` fails while `0.2 0.2` passes), pairs the samples "
        "with the wrong wavelengths unless they start at 380 nm every 10 nm, and averages samples "
        "finer than 10 nm into 10-nm bins counted from 380 nm: data that start elsewhere are "
        "shifted or lost, and data that start at 380 nm get one bin fewer than the grid points "
        "read back, so the last of those (at 770 nm for `cspec 380 775` in 5-nm steps) comes "
        "from memory never set. The spectrum is fine here.",
        "cspec 500 540 1 2 3 4 5 6 7 8 9", "cspec 500 540 1 3 5 7 9", "MG_EILL, or a wrong colour"},
    RuleInfo{RuleId::MixAliasing, "MGF512", "mix-aliasing", Portability, Warning, false,
             "`cmix` mixes the current colour into itself",
             "Radiance's parser builds the mixture in the current colour's own storage. When the "
             "current colour is also one of the operands after the first, it has already been "
             "overwritten when it is read: the result is wrong and the colour is destroyed.",
             "c green\n\tcmix 1 red 1 green", "c mix =\n\tcmix 1 red 1 green", "wrong result"},
    RuleInfo{
        RuleId::ArrayFromStdin, "MGF513", "array-from-stdin", Portability, Warning, false,
        "Array read from standard input",
        "Radiance's parser makes array instances by seeking back in the file, which standard "
        "input cannot do: it produces the first instance and then fails. (Standard input named "
        "by `--stdin-filename` stands for that file, which Radiance's parser would read "
        "itself: no finding then.)",
        "cat scene.mgf | mgf2rad -", "mgf2rad scene.mgf", "MG_ESEEK \"Seek failure\""},
    RuleInfo{
        RuleId::IncludePathSeparator, "MGF514", "include-path-separator", Portability, Warning,
        false, "Include path uses backslashes or a drive letter",
        "MGF include paths use `/` as the separator on every system and never name a drive. "
        "Radiance's parser passes the path to the operating system unchanged, so a scene written "
        "with backslashes or `C:` works only on the system it was written on.",
        "i ..\\lib\\tile.mgf", "i ../lib/tile.mgf", "passed to the operating system as is"},
    RuleInfo{
        RuleId::HoleSpliceCrosses, "MGF515", "hole-splice-crosses", Portability, Warning, false,
        "Radiance's conversion of this `fh` gives a wrong polygon",
        "Radiance's parser turns a face with holes into one polygon by replacing each `-` by the "
        "last vertex of the hole after it and appending the outline's last vertex. With one hole "
        "that is a correct seam there and back, unless the seam crosses an edge of the face or "
        "runs through a corner of a hole (and on across it). With "
        "two or more holes the seams run from the outline's last vertex to the last vertex of "
        "each hole in turn and back without retracing, so the polygon between those vertices is "
        "covered twice: the face renders wrongly. The face itself is fine (these tools splice "
        "holes properly). Split the face so that each part has at most one hole, whose last "
        "vertex the outline's last vertex sees.",
        "v a =\n\tp 0 0 0\nv b =\n\tp 10 0 0\nv c =\n\tp 10 10 0\nv d =\n\tp 0 10 0\nv e =\n\tp 9 "
        "3 0\nv f =\n\tp 9 1 0\nv g =\n\tp 8 2 0\n"
        "v h =\n\tp 3 5 0\nv i =\n\tp 4 7 0\nv j =\n\tp 5 5 0\nfh a b c d - e f g - h i j",
        "v a =\n\tp 0 0 0\nv m =\n\tp 6 0 0\nv b =\n\tp 10 0 0\nv c =\n\tp 10 10 0\nv n =\n\tp 6 "
        "10 0\nv d =\n\tp 0 10 0\nv e =\n\tp 9 3 0\nv f =\n\tp 9 1 0\nv g =\n\tp 8 2 0\n"
        "v h =\n\tp 3 5 0\nv i =\n\tp 4 7 0\nv j =\n\tp 5 5 0\nfh m b c n - e f g\nfh n d a m - h "
        "i j",
        "the converted polygon is wrong"},
    RuleInfo{
        RuleId::CollinearFaceStart, "MGF516", "collinear-face-start", Portability, Warning, false,
        "Face with vertex normals starts with three collinear vertices",
        "Radiance's translator decides a face's smoothing from its first three vertices. When "
        "they lie on one line (an edge midpoint inserted by a CAD export) in a quadrilateral whose "
        "four vertices all carry normals (it smooths only such faces and triangles), the face is "
        "silently dropped, while the same face listed from another starting "
        "vertex is kept. Start the vertex list at a corner. The test is exact, on the coordinates "
        "as written (a normal written as 0 0 0 counts as one here, though the translator does not "
        "smooth with it).",
        "v a =\n\tp 0 0 0\n\tn 0 0 1\nv m =\n\tp 1 0 0\n\tn 0 0 1\nv b =\n\tp 2 0 0\n"
        "\tn 0 0 1\nv c =\n\tp 2 2 0\n\tn 0 0 1\nf a m b c",
        "v a =\n\tp 0 0 0\n\tn 0 0 1\nv m =\n\tp 1 0 0\n\tn 0 0 1\nv b =\n\tp 2 0 0\n"
        "\tn 0 0 1\nv c =\n\tp 2 2 0\n\tn 0 0 1\nf m b c a",
        "the face is dropped"},
    RuleInfo{
        RuleId::UnusedSuppression, "MGF601", "unused-suppression", Style, Warning, false,
        "Suppression comment suppresses nothing",
        "An inline suppression (`# mgflint: disable-next-line`, `disable` ... `enable`, "
        "`disable-file`) that hides no finding is either stale, because the problem was fixed, or "
        "misplaced, because it names the wrong rule or the wrong line. Left in place it would "
        "silently hide a future finding. A suppression also counts as unused when the rule it "
        "names is turned off by the configuration. Remove it, or correct the rule or the line.",
        "# mgflint: disable-next-line MGF101\nsph centre 0.5", "sph centre 0.5", ""},
    RuleInfo{
        RuleId::InvalidSuppression, "MGF602", "invalid-suppression", Style, Warning, false,
        "Suppression comment is malformed or names no rule",
        "A comment whose first word is `mgflint:` is a directive to the linter. It must be "
        "`disable-next-line`, `disable`, `enable` or `disable-file`, followed by rule codes or "
        "names separated by commas (a family name such as `portability` or `all` also works), "
        "optionally followed by ` -- ` and a reason. An unknown directive or rule, a missing rule "
        "list, or an `enable` without a matching `disable` is reported instead of being ignored, "
        "so that a typo cannot leave findings visible that were meant to be hidden, or hidden "
        "that were meant to be visible.",
        "# mgflint: disabel MGF101\n# mgflint: disable-next-line MGF1O1",
        "# mgflint: disable MGF101\n# mgflint: disable-next-line MGF101", ""},
    RuleInfo{
        RuleId::TrailingWhitespace, "MGF603", "trailing-whitespace", Style, Info, true,
        "Line ends with blanks",
        "Spaces, tabs, vertical tabs or form feeds before a line end (or at the end of the file) "
        "separate no words, so they mean nothing in MGF; they only make diffs noisy and hide "
        "stray characters. The fix removes them. Blanks after a backslash are left alone: removing "
        "them would turn the backslash into a line continuation and change the file's meaning "
        "(that case is reported as stray-backslash), and so is a line of blanks between a lone CR "
        "and a LF, which removing them would make one CR LF. A file lists at most "
        "1,000 such lines; one "
        "more finding, at the first line left out, counts the rest, and its fix removes the "
        "blanks of all of them (so `--fix` or an editor's fix-all still cleans the whole file).",
        "p 0 0 0   \nf a b c\t", "p 0 0 0\nf a b c", ""},
    RuleInfo{
        RuleId::LineEndStyle, "MGF604", "line-end-style", Style, Warning, true,
        "Line ends differ from the configured style",
        "Only reported when a line-end style is configured (`\"line-ends\": \"lf\"` or "
        "`\"crlf\"` in `.mgflint.json`, or `--line-ends`). Every line end of another kind is "
        "counted and the first one is reported, once for the file (so `disable-file` is the way "
        "to suppress it). The fix rewrites them all, but for a lone CR inside a line that "
        "Radiance's parser accepts (it reads the CR as a blank there, and a line end would split "
        "the line; see cr-line-end). With the `crlf` style a backslash continuation keeps its LF, "
        "because Radiance's parser does not join lines across CR LF (see crlf-continuation).",
        "(with \"line-ends\": \"lf\")\np 0 0 0\\r\\n", "p 0 0 0\\n", ""},
};

static_assert(
    [] {
      for (std::size_t i = 0; i < kCatalog.size(); ++i)
        if (static_cast<std::size_t>(kCatalog[i].id) != i) return false;
      return true;
    }(),
    "kCatalog must list rules in RuleId order");

bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

}  // namespace

std::span<const RuleInfo> rule_catalog() {
  return kCatalog;
}

const RuleInfo& rule_info(RuleId id) {
  return kCatalog[static_cast<std::size_t>(id)];
}

std::optional<RuleId> find_rule(std::string_view code_or_name) {
  for (const RuleInfo& r : kCatalog)
    if (iequal(r.code, code_or_name) || r.name == code_or_name) return r.id;
  return std::nullopt;
}

std::string_view severity_name(Severity s) {
  switch (s) {
    case Severity::Error:
      return "error";
    case Severity::Warning:
      return "warning";
    case Severity::Info:
      return "info";
    case Severity::Hint:
      return "hint";
  }
  return "error";
}

std::string_view family_name(RuleFamily f) {
  switch (f) {
    case RuleFamily::Syntax:
      return "syntax";
    case RuleFamily::Reference:
      return "reference";
    case RuleFamily::Semantics:
      return "semantics";
    case RuleFamily::Physics:
      return "physics";
    case RuleFamily::Portability:
      return "portability";
    case RuleFamily::Style:
      return "style";
  }
  return "syntax";
}

}  // namespace mgf
