// Everything an editor can point at in a model, sorted by (file, offset): names (definitions and
// uses), include and `ies` paths, `xf` keywords that open a transform, and the `o` / `xf` words
// that close a block. Built once per snapshot, on the first request that needs it, so that "what
// is under the cursor" costs a binary search instead of a scan of every recorded reference.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "grammar/model/model.hpp"

namespace mgf::lsp::analysis {

enum class TargetKind : std::uint8_t {
  Name,            // Target::name
  IncludePath,     // index: Model::includes
  IesPath,         // index: Model::ies_files
  TransformOpen,   // index: Model::transforms (the `xf` keyword that opens it)
  TransformClose,  // index: Model::transforms (the closing `xf`)
  ObjectClose,     // index: Model::objects (the closing `o`)
  ObjectOpen,      // index: Model::objects (the opening `o` keyword and the object's name)
};

struct Target {
  model::FileId file;
  std::uint32_t offset;
  std::uint32_t length;
  TargetKind kind;
  std::uint32_t index;      // into the model's list for `kind` (unused for names)
  model::Reference name{};  // kind Name: the use or definition (recorded or found in the text)
};

class PositionIndex {
 public:
  explicit PositionIndex(const model::Model& m);

  // The target whose word contains `offset` in `file`; failing that, one that ends exactly at
  // `offset` (editors put the cursor just after a word). nullopt when there is none. The main
  // file's geometry vertex uses, which the model does not record, are found from its text.
  std::optional<Target> at(model::FileId file, std::uint32_t offset) const;

  // Bytes held (tests check the index stays small next to the references it covers).
  std::size_t memory_bytes() const;

 private:
  std::optional<Target> name_at(model::FileId file, std::uint32_t offset) const;
  std::optional<Target> other_at(model::FileId file, std::uint32_t offset) const;

  const model::Model& model_;
  // Names are most of the targets (millions in a converter-style mesh), so they are kept as
  // indices into Model::references (4 bytes, not a 20-byte Target each), by (file, offset); one
  // per position (a file read twice keeps its first reading).
  std::vector<std::uint32_t> names_;
  std::vector<Target> others_;  // the rest, by (file, offset)
};

}  // namespace mgf::lsp::analysis
