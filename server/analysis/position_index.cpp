#include "server/analysis/position_index.hpp"

#include <algorithm>
#include <tuple>

#include "grammar/model/queries.hpp"

namespace mgf::lsp::analysis {
namespace {

bool before(const Target& a, const Target& b) {
  return std::tie(a.file, a.offset) < std::tie(b.file, b.offset);
}

// The last element starting at or before `offset` in `file` whose word contains `offset` or ends
// exactly there; `key(e)` gives (file, offset, length) of element e. Targets do not overlap, so
// only that element can contain the offset or end at it.
template <typename Range, typename Key>
auto last_covering(const Range& r, model::FileId file, std::uint32_t offset, const Key& key)
    -> decltype(r.begin()) {
  using Probe = std::pair<model::FileId, std::uint32_t>;
  auto it = std::upper_bound(r.begin(), r.end(), Probe{file, offset},
                             [&](const Probe& probe, const auto& e) {
                               const auto [f, o, n] = key(e);
                               return std::tie(probe.first, probe.second) < std::tie(f, o);
                             });
  if (it == r.begin()) return r.end();
  --it;
  const auto [f, o, n] = key(*it);
  if (f != file || offset > o + n) return r.end();
  return it;
}

}  // namespace

PositionIndex::PositionIndex(const model::Model& m) : model_(m) {
  const auto& refs = m.references;
  const auto ref_before = [&](std::uint32_t a, std::uint32_t b) {
    return std::tie(refs[a].file, refs[a].offset) < std::tie(refs[b].file, refs[b].offset);
  };
  names_.resize(refs.size());
  for (std::uint32_t i = 0; i < names_.size(); ++i) names_[i] = i;
  // Reading order is offset order within a file read once; includes interleave other files.
  // Stable: of several readings of one position, the first is kept.
  if (!std::is_sorted(names_.begin(), names_.end(), ref_before))
    std::stable_sort(names_.begin(), names_.end(), ref_before);
  names_.erase(std::unique(names_.begin(), names_.end(),
                           [&](std::uint32_t a, std::uint32_t b) {
                             return refs[a].file == refs[b].file &&
                                    refs[a].offset == refs[b].offset;
                           }),
               names_.end());
  names_.shrink_to_fit();

  const auto add = [&](const model::Site& s, TargetKind kind, std::size_t index) {
    if (s.valid())
      others_.push_back({s.file, s.offset, s.length, kind, static_cast<std::uint32_t>(index)});
  };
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
  for (std::size_t i = 0; i < m.objects.size(); ++i) {
    add(m.objects[i].closed, TargetKind::ObjectClose, i);
    // The opening line: its name word (what the model keeps) and the `o` before it.
    const model::Site& name = m.objects[i].opened;
    if (!name.valid()) continue;
    add(name, TargetKind::ObjectOpen, i);
    const std::string_view text = m.files[name.file].text;
    std::uint32_t k = name.offset;
    while (k > 0 && (text[k - 1] == ' ' || text[k - 1] == '\t' || text[k - 1] == '\v' ||
                     text[k - 1] == '\f'))
      --k;
    if (k > 0 && k < name.offset && text[k - 1] == 'o' &&
        (k == 1 || std::string_view(" \t\v\f\n\r").find(text[k - 2]) != std::string_view::npos))
      add({name.file, k - 1, name.line, name.column - (name.offset - k + 1), 1},
          TargetKind::ObjectOpen, i);
  }
  std::stable_sort(others_.begin(), others_.end(), before);
  others_.erase(std::unique(others_.begin(), others_.end(),
                            [](const Target& a, const Target& b) {
                              return a.file == b.file && a.offset == b.offset;
                            }),
                others_.end());
}

std::optional<Target> PositionIndex::name_at(model::FileId file, std::uint32_t offset) const {
  const auto& refs = model_.references;
  const auto it = last_covering(names_, file, offset, [&](std::uint32_t i) {
    return std::tuple{refs[i].file, refs[i].offset, std::uint32_t{refs[i].length}};
  });
  if (it == names_.end()) return std::nullopt;
  const model::Reference& r = refs[*it];
  return Target{r.file, r.offset, r.length, TargetKind::Name, *it, r};
}

std::optional<Target> PositionIndex::other_at(model::FileId file, std::uint32_t offset) const {
  const auto it = last_covering(others_, file, offset, [](const Target& t) {
    return std::tuple{t.file, t.offset, t.length};
  });
  if (it == others_.end()) return std::nullopt;
  return *it;
}

std::optional<Target> PositionIndex::at(model::FileId file, std::uint32_t offset) const {
  // Of the answers the later start wins, as in one merged list: targets do not overlap, so when
  // two qualify one ends exactly at `offset` and the other starts there.
  std::optional<Target> best;
  const auto consider = [&](std::optional<Target> t) {
    if (t && (!best || t->offset > best->offset)) best = t;
  };
  consider(name_at(file, offset));
  consider(other_at(file, offset));
  if (file == model_.main_file)
    if (const std::optional<model::Reference> r = model::main_vertex_use_at(model_, offset))
      consider(Target{r->file, r->offset, r->length, TargetKind::Name, model::kNone, *r});
  return best;
}

std::size_t PositionIndex::memory_bytes() const {
  return names_.capacity() * sizeof(std::uint32_t) + others_.capacity() * sizeof(Target);
}

}  // namespace mgf::lsp::analysis
