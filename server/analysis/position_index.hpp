// Everything an editor can point at in a model, sorted by (file, offset): names (definitions and
// uses), include and `ies` paths, `xf` keywords that open a transform, and the `o` / `xf` words
// that close a block. Built once per snapshot, on the first request that needs it, so that "what
// is under the cursor" costs a binary search instead of a scan of every recorded reference.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "grammar/model/model.hpp"

namespace mgf::lsp::analysis {

enum class TargetKind : std::uint8_t {
  Name,            // index: Model::references
  IncludePath,     // index: Model::includes
  IesPath,         // index: Model::ies_files
  TransformOpen,   // index: Model::transforms (the `xf` keyword that opens it)
  TransformClose,  // index: Model::transforms (the closing `xf`)
  ObjectClose,     // index: Model::objects (the closing `o`)
};

struct Target {
  model::FileId file;
  std::uint32_t offset;
  std::uint32_t length;
  TargetKind kind;
  std::uint32_t index;
};

class PositionIndex {
 public:
  explicit PositionIndex(const model::Model& m);

  // The target whose word contains `offset` in `file`; failing that, one that ends exactly at
  // `offset` (editors put the cursor just after a word). nullptr when there is none.
  const Target* at(model::FileId file, std::uint32_t offset) const;
  // Every target of `file`, in offset order.
  std::span<const Target> in_file(model::FileId file) const;

 private:
  std::vector<Target> targets_;  // by (file, offset); one per position (a file read twice keeps
                                 // its first reading)
};

}  // namespace mgf::lsp::analysis
