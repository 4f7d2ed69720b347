#include "grammar/model/queries.hpp"

#include <algorithm>
#include <limits>

namespace mgf::model {

FileId file_of(const Model& m, std::string_view path) {
  for (FileId f = 0; f < m.files.size(); ++f)
    if (m.files[f].path == path) return f;
  return kNone;
}

const Reference* reference_at(const Model& m, FileId file, std::uint32_t offset) {
  for (const Reference& r : m.references)
    if (r.file == file && r.offset <= offset && offset < r.offset + r.length) return &r;
  // A cursor just after the word (as editors place it at the end of a name) counts too.
  for (const Reference& r : m.references)
    if (r.file == file && offset == r.offset + r.length) return &r;
  return nullptr;
}

std::optional<Site> definition_of(const Model& m, const Reference& r) {
  if (r.version == kNone || m.versions[r.version].unknown) return std::nullopt;
  return m.versions[r.version].defined;
}

std::optional<Site> declaration_of(const Model& m, const Reference& r) {
  if (r.version == kNone) return std::nullopt;
  const Symbol& s = m.symbols[m.versions[r.version].symbol];
  std::optional<Site> first;
  for (std::uint32_t v = s.latest; v != kNone; v = m.versions[v].previous)
    if (!m.versions[v].unknown) first = m.versions[v].defined;
  return first;
}

std::vector<const Reference*> references_to(const Model& m, const Reference& r,
                                            bool with_definitions) {
  std::vector<const Reference*> out;
  const std::string_view name = m.files[r.file].text.substr(r.offset, r.length);
  for (const Reference& x : m.references) {
    if (x.kind != r.kind || (!with_definitions && x.role == Role::Define)) continue;
    if (m.files[x.file].text.substr(x.offset, x.length) == name) out.push_back(&x);
  }
  return out;
}

Model analyze_until(const std::string& path, std::string_view text, FileSource& files,
                    Options options, const std::string& stop_path, std::uint32_t stop_offset) {
  options.stop_file = stop_path;
  options.stop_offset = stop_offset;
  return analyze(path, text, files, options);
}

std::vector<VisibleName> visible_names(const Model& stopped, NameKind kind) {
  std::vector<VisibleName> out;
  for (const Symbol& s : stopped.symbols)
    if (s.latest != kNone && stopped.kind_of(s) == kind && !stopped.versions[s.latest].unknown)
      out.push_back({s.name, s.latest});
  std::sort(out.begin(), out.end(),
            [](const VisibleName& a, const VisibleName& b) { return a.name < b.name; });
  return out;
}

std::uint32_t binding_of(const Model& stopped, NameKind kind, std::string_view name) {
  const std::uint32_t s = stopped.find_symbol(kind, name);
  return s == kNone ? kNone : stopped.symbols[s].latest;
}

std::uint64_t saturating_multiply(std::uint64_t a, std::uint64_t b, bool& saturated) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) {
    saturated = true;
    return std::numeric_limits<std::uint64_t>::max();
  }
  return a * b;
}

std::uint64_t instances_in_force(const Model& m, std::uint32_t transform, bool& saturated) {
  std::uint64_t total = 1;
  for (std::uint32_t r = transform; r != kNone; r = m.transforms[r].parent) {
    saturated |= m.transforms[r].saturated;
    total = saturating_multiply(total, m.transforms[r].instances, saturated);
  }
  return total;
}

}  // namespace mgf::model
