// Checks that the main file's geometry vertex uses, which the model does not record, are found
// from the text exactly as the fold records them when asked to (Options::record_main_geometry):
// same references, same versions, same reading order in references_to(). Used on the examples
// and on the corpus. Large files are sampled (see the limits) to keep the suites fast.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "grammar/model/queries.hpp"
#include "grammar/syntax/scanner.hpp"
#include "tests/support/scene.hpp"

namespace mgf::test {

inline bool same_reference(const model::Reference& a, const model::Reference& b) {
  return a.file == b.file && a.offset == b.offset && a.line == b.line && a.column == b.column &&
         a.length == b.length && a.role == b.role && a.kind == b.kind && a.version == b.version;
}

inline std::string describe(const model::Reference& r) {
  return "file " + std::to_string(r.file) + " offset " + std::to_string(r.offset) + " line " +
         std::to_string(r.line) + ":" + std::to_string(r.column) + " version " +
         std::to_string(r.version);
}

// `lazy` and `recorded` are analyses of the same input, without and with record_main_geometry.
// Returns how many unrecorded uses were compared.
inline std::size_t expect_unrecorded_uses_found(const model::Model& lazy,
                                                const model::Model& recorded,
                                                const std::string& label,
                                                std::size_t max_uses = 4000,
                                                std::size_t max_names = 40) {
  EXPECT_EQ(lazy.versions.size(), recorded.versions.size()) << label;
  EXPECT_EQ(findings_of(lazy), findings_of(recorded)) << label;
  std::vector<model::Reference> unrecorded;
  std::size_t kept = 0;
  for (std::uint32_t i = 0; i < recorded.references.size(); ++i) {
    const model::Reference& r = recorded.references[i];
    if (r.file == recorded.main_file && r.role == model::Role::Geometry) {
      unrecorded.push_back(r);
      continue;
    }
    // Everything else is recorded by both, in the same order.
    if (kept >= lazy.references.size()) {
      ADD_FAILURE() << label << ": the lazy model lacks " << describe(r);
      return 0;
    }
    const model::Reference& l = lazy.references[kept++];
    if (!same_reference(l, r)) {
      ADD_FAILURE() << label << ": recorded " << describe(r) << ", lazy " << describe(l);
      return 0;
    }
  }
  EXPECT_EQ(kept, lazy.references.size()) << label;
  // Every (or every k-th) unrecorded use is found at its word and just after it.
  const std::size_t step = std::max<std::size_t>(1, unrecorded.size() / max_uses);
  std::size_t compared = 0;
  for (std::size_t i = 0; i < unrecorded.size(); i += step) {
    const model::Reference& r = unrecorded[i];
    for (const std::uint32_t at : {r.offset, r.offset + r.length - 1, r.offset + r.length}) {
      const auto found = model::main_vertex_use_at(lazy, at);
      if (!found || !same_reference(*found, r)) {
        ADD_FAILURE() << label << ": at " << at << " expected " << describe(r) << ", found "
                      << (found ? describe(*found) : "nothing");
        return compared;
      }
    }
    ++compared;
  }
  // All uses of a name, and the reading order of every reference to it.
  std::map<std::string, std::vector<model::Reference>> by_name;
  const std::string_view text = recorded.files[recorded.main_file].text;
  for (const model::Reference& r : unrecorded)
    by_name[std::string(text.substr(r.offset, r.length))].push_back(r);
  const std::size_t name_step = std::max<std::size_t>(1, by_name.size() / max_names);
  std::size_t n = 0;
  for (const auto& [name, uses] : by_name) {
    if (n++ % name_step != 0) continue;
    const std::vector<model::Reference> found = model::main_vertex_uses(lazy, name);
    EXPECT_EQ(found.size(), uses.size()) << label << ": uses of " << name;
    for (std::size_t k = 0; k < std::min(found.size(), uses.size()); ++k)
      EXPECT_TRUE(same_reference(found[k], uses[k]))
          << label << ": use " << k << " of " << name << ": " << describe(found[k]) << " vs "
          << describe(uses[k]);
    for (bool with_definitions : {false, true}) {
      const auto a = model::references_to(lazy, uses[0], with_definitions);
      const auto b = model::references_to(recorded, uses[0], with_definitions);
      EXPECT_EQ(a.size(), b.size()) << label << ": references to " << name;
      for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k)
        EXPECT_TRUE(same_reference(a[k], b[k]))
            << label << ": reference " << k << " to " << name << ": " << describe(a[k]) << " vs "
            << describe(b[k]);
    }
  }
  return compared;
}

// Checks model::visible_in_main() against visible_names() of models stopped at up to
// `max_lines` of the main file's logical lines (evenly spaced, the first and last included):
// same names, binding the same versions, for every kind. `stopped_at(offset)` builds the model
// stopped at a line beginning. Returns how many (line, kind) pairs were compared.
inline std::size_t expect_visible_names_as_stopped(
    const model::Model& full, const std::function<model::Model(std::uint32_t)>& stopped_at,
    const std::string& label, std::size_t max_lines = 40) {
  const std::string_view text = full.files[full.main_file].text;
  std::vector<std::uint32_t> begins;
  syntax::Scanner scanner(text);
  syntax::LogicalLine line;
  while (scanner.next(line)) begins.push_back(line.begin);
  begins.push_back(static_cast<std::uint32_t>(text.size()));
  const std::size_t step = std::max<std::size_t>(1, begins.size() / max_lines);
  std::vector<std::uint32_t> sample;
  for (std::size_t i = 0; i < begins.size(); i += step) sample.push_back(begins[i]);
  if (sample.back() != begins.back()) sample.push_back(begins.back());
  std::size_t compared = 0;
  for (const std::uint32_t at : sample) {
    const model::Model stopped = stopped_at(at);
    for (const model::NameKind kind :
         {model::NameKind::Color, model::NameKind::Material, model::NameKind::Vertex}) {
      const auto want = model::visible_names(stopped, kind);
      const auto got = model::visible_in_main(full, kind, at);
      EXPECT_EQ(got.size(), want.size())
          << label << ": names of kind " << int(kind) << " before offset " << at;
      for (std::size_t k = 0; k < std::min(got.size(), want.size()); ++k)
        EXPECT_TRUE(got[k].name == want[k].name && got[k].version == want[k].version)
            << label << " before offset " << at << ": " << got[k].name << " v" << got[k].version
            << " vs " << want[k].name << " v" << want[k].version;
      ++compared;
    }
  }
  return compared;
}

}  // namespace mgf::test
