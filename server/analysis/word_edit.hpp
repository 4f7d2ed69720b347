// Incremental analysis, second tier: an edit of the words of one line.
//
// Most keystrokes in a large scene change one word of one line: a coordinate of a `p` or `n`
// line, a vertex name or a radius of a surface, the name of a `v name =` definition. What such an
// edit can change is small and can be named (ARCHITECTURE "Incremental analysis": names and
// values are separate levels):
//  * values: a `p`/`n` line changes the vertex that is current there, so the numeric checks of the
//    surfaces that use that vertex version (and only those) may change;
//  * names: the uses, definitions and undefined-name findings of the (at most two) vertex names
//    whose word changed, wherever those names occur;
//  * the checks of the edited line itself, and of the surfaces whose vertex bindings the names
//    change.
// Instead of folding the whole file again, the tier re-runs the real engine (lint::lint_text) on
// small extracts of the text: for a name, every line that mentions it, in order (its whole story:
// definitions, uses, the first undefined use and the later ones); for a surface, the transform
// lines around it, the definitions and field lines of each vertex it uses as they stand at that
// line, and the line itself. Their findings replace the earlier ones at the places they concern;
// every other finding of the last full analysis is kept, shifted by the edit.
//
// The check is conservative: anything it cannot prove equivalent sends the edit to a full
// analysis. The document must be analysed alone (no includes, preloads, `ies` files or includer
// context, no suppression comments, no CR, no transform line that continues, no transform out of
// range); the edited line must keep its entity and word count and, unless it is a `v` line,
// stay free of syntax findings (a `v` line the syntax layer rejects is not interpreted: its field
// lines then set the vertex before it, which the tier follows); it must be a `p`/`n` line, a
// surface, a `v name =` line or an object name. A name involved must occur only as a
// `v name =` definition or a surface's vertex (not on a surface the syntax layer rejected, which
// still mentions it), must not also name a colour or material, and must have no case variant
// (which "did you mean" could name). Geometry rules past their per-file cap are followed (their
// summary moves). tests/server/word_edit_test.cpp checks, over random edits
// of generated meshes and corpus scenes, that whatever the tier accepts gives exactly the
// findings of a full analysis, and that it accepts most edits of a mesh.
//
// The model is not rebuilt: the snapshot keeps the last full analysis's model and says so
// (Snapshot::model_behind), and the server analyses in full before a request reads it, or when
// the document has been idle for a moment.
#pragma once

#include <memory>
#include <optional>

namespace mgf::lsp::analysis {

struct AnalysisInput;
struct AnalysisResult;
struct Snapshot;

// The findings of `input` from `previous` (the last analysis of the document: a full one, or a
// snapshot made by this function from one, with the same settings and files) when the document's
// text differs from that full analysis's text in the words of one line only, as above; nullopt
// when that cannot be proven. The result's snapshot shares the full analysis's model and has
// model_behind set. Never throws for any text.
std::optional<AnalysisResult> reanalyze_words(const std::shared_ptr<const Snapshot>& previous,
                                              const AnalysisInput& input);

// Makes now what the tier needs of the full analysis `full` (a pass over its symbols and
// references), which the first word edit would otherwise pay for. Call when idle; never throws
// beyond allocation failure.
void prepare_word_edits(const Snapshot& full);

}  // namespace mgf::lsp::analysis
