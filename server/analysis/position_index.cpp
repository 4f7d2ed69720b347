#include "server/analysis/position_index.hpp"

#include <algorithm>
#include <tuple>

namespace mgf::lsp::analysis {
namespace {

bool before(const Target& a, const Target& b) {
  return std::tie(a.file, a.offset) < std::tie(b.file, b.offset);
}

}  // namespace

PositionIndex::PositionIndex(const model::Model& m) {
  targets_.reserve(m.references.size() + m.includes.size() + m.ies_files.size() +
                   2 * m.transforms.size() + m.objects.size());
  const auto add = [&](const model::Site& s, TargetKind kind, std::size_t index) {
    if (s.valid())
      targets_.push_back({s.file, s.offset, s.length, kind, static_cast<std::uint32_t>(index)});
  };
  for (std::size_t i = 0; i < m.references.size(); ++i)
    add(m.references[i].at(), TargetKind::Name, i);
  for (std::size_t i = 0; i < m.includes.size(); ++i)
    add(m.includes[i].at, TargetKind::IncludePath, i);
  for (std::size_t i = 0; i < m.ies_files.size(); ++i)
    add(m.ies_files[i].at, TargetKind::IesPath, i);
  for (std::size_t i = 0; i < m.transforms.size(); ++i) {
    // `i` and `ies` transforms are named by the path, which has its own target.
    const model::Site& at = m.transforms[i].at;
    if (at.valid() && m.files[at.file].text.substr(at.offset, at.length) == "xf")
      add(at, TargetKind::TransformOpen, i);
    add(m.transforms[i].closed, TargetKind::TransformClose, i);
  }
  for (std::size_t i = 0; i < m.objects.size(); ++i)
    add(m.objects[i].closed, TargetKind::ObjectClose, i);
  // Stable: of several records at one position (a file read more than once records its uses on
  // every reading), the first in reading order is kept.
  std::stable_sort(targets_.begin(), targets_.end(), before);
  targets_.erase(std::unique(targets_.begin(), targets_.end(),
                             [](const Target& a, const Target& b) {
                               return a.file == b.file && a.offset == b.offset;
                             }),
                 targets_.end());
}

const Target* PositionIndex::at(model::FileId file, std::uint32_t offset) const {
  // The last target starting at or before `offset`: targets do not overlap, so only it can
  // contain the offset, and only it can end exactly there.
  const Target probe{file, offset, 0, TargetKind::Name, 0};
  auto it = std::upper_bound(targets_.begin(), targets_.end(), probe, before);
  if (it == targets_.begin()) return nullptr;
  --it;
  if (it->file != file || offset > it->offset + it->length) return nullptr;
  return &*it;
}

std::span<const Target> PositionIndex::in_file(model::FileId file) const {
  const auto lo =
      std::lower_bound(targets_.begin(), targets_.end(), Target{file, 0, 0, {}, 0}, before);
  const auto hi = std::lower_bound(lo, targets_.end(), Target{file + 1, 0, 0, {}, 0}, before);
  return {lo, hi};
}

}  // namespace mgf::lsp::analysis
