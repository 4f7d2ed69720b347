// Questions editors ask of a model: what is at this position, where is it defined, where is it
// used, what names can be used here, and what values does this use see. All positions are
// (file, byte offset); the answers are sites in the model's files.
//
// The model must have been built with Options::record_references (the default). Questions about
// the state *at* a position (visible names, values) need a model that stopped there: see
// analyze_until().
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/entities.hpp"
#include "grammar/model/model.hpp"
#include "grammar/syntax/scanner.hpp"

namespace mgf::model {

// The FileId of the file with this path, or kNone.
FileId file_of(const Model& m, std::string_view path);

// The use or definition whose word contains `offset` in `file` (or ends there), or nullopt: a
// recorded one, or a vertex use by one of the main file's geometry lines (main_vertex_use_at).
std::optional<Reference> reference_at(const Model& m, FileId file, std::uint32_t offset);

// The main file's geometry lines' vertex uses are not recorded (Model::references); these find
// them from the main file's text, exactly as the fold would have recorded them.
//  * main_vertex_use_at: the use whose word contains `offset` or ends exactly there, if any.
//    Costs a re-scan of at most Model::kMainLineStride lines, and to resolve the name one pass
//    over the symbols and the versions (milliseconds on a million-line file).
//  * main_vertex_uses: every use of vertex `name`, in offset order. Costs a search of the text
//    for the name, one forward scan of the lines where it occurs, and the same one pass.
// Both answer nothing for a model made with Options::record_main_geometry (its references hold
// those uses already).
std::optional<Reference> main_vertex_use_at(const Model& m, std::uint32_t offset);
std::vector<Reference> main_vertex_uses(const Model& m, std::string_view name);

// The token indices of the vertex uses on a line of surface `e` (`t` its words): its words of
// the name class, which on an accepted line are the vertex slots exactly as
// Interpreter::geometry() reads them (tests compare the two on every example and corpus file),
// and on a line the syntax layer rejected, every name it has (as the fold records them there).
void vertex_arguments(syntax::Entity e, std::span<const syntax::Token> t,
                      std::vector<std::size_t>& out);
// Whether the vertex words of a line the syntax layer rejected are uses to queries: a surface's
// line within the specification's length (a longer one, MGF107, is not read as one line at all).
bool rejected_surface_with_uses(const syntax::LogicalLine& line, syntax::Entity e);

// Where the version a reference binds to was defined: the `K name =` in effect at the use.
// nullopt for undefined names.
std::optional<Site> definition_of(const Model& m, const Reference& r);

// The first definition of the reference's name (its declaration), or nullopt.
std::optional<Site> declaration_of(const Model& m, const Reference& r);

// Every reference to the same name (same kind and spelling) across all files, recorded or
// found in the main file's text, in reading order; definitions are included when asked.
std::vector<Reference> references_to(const Model& m, const Reference& r, bool with_definitions);

// The model of `path` as it stands just before the logical line of `stop_path` that contains
// `stop_offset` (or follows it): the state a use on that line sees.
Model analyze_until(const std::string& path, std::string_view text, FileSource& files,
                    Options options, const std::string& stop_path, std::uint32_t stop_offset);

struct VisibleName {
  std::string_view name;
  std::uint32_t version;  // the version a use here binds to
};

// Names of `kind` that a use at the stop position can refer to (defined, not unknown), sorted by
// name. `stopped` comes from analyze_until().
std::vector<VisibleName> visible_names(const Model& stopped, NameKind kind);

// The same names without a stopped model: those a use on the main file's logical line that
// begins at `line_begin` binds to, found from when each version was bound in the main file
// (Version::bound_at) and the rebindings of re-read includes, exactly as visible_names() of the
// model stopped at that line answers (tests compare the two on every example and corpus file).
// Versions made by that line itself are not visible yet. Costs one pass over the versions and
// the rebindings (a few milliseconds on a million-line file), and replays nothing.
std::vector<VisibleName> visible_in_main(const Model& m, NameKind kind, std::uint32_t line_begin);

// The version `name` binds to in a stopped model, or kNone.
std::uint32_t binding_of(const Model& stopped, NameKind kind, std::string_view name);

// a * b, or UINT64_MAX with `saturated` set when the product overflows (instance counts).
std::uint64_t saturating_multiply(std::uint64_t a, std::uint64_t b, bool& saturated);

// The array instances geometry inside transform record `transform` is made in: its own count
// times those of every enclosing record. `saturated`: the count overflowed, or one of the
// records' did, and the result is a lower bound.
std::uint64_t instances_in_force(const Model& m, std::uint32_t transform, bool& saturated);

}  // namespace mgf::model
