#include "tests/support/scene.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace mgf::test {

Scene::Scene(std::string main_text, std::string main_path)
    : main_path_(std::move(main_path)), main_text_(std::move(main_text)) {
  files_.add(main_path_, main_text_);
}

Scene& Scene::add(std::string path, std::string text) {
  files_.add(std::move(path), std::move(text));
  return *this;
}

model::Model Scene::analyze(model::Options options) {
  const model::LoadedFile* main = nullptr;
  std::string error;
  main = files_.load(main_path_, error);
  return model::analyze(main_path_, main->text, files_, options);
}

model::Model Scene::analyze_until(std::uint32_t offset, model::Options options) {
  options.stop_file = main_path_;
  options.stop_offset = offset;
  return analyze(std::move(options));
}

Findings findings_of(const model::Model& m) {
  Findings out;
  auto add = [&](model::FileId f) {
    for (const Diagnostic& d : m.diagnostics[f]) {
      const std::string where = fmt::format("{}@{}:{}", rule_info(d.rule).code,
                                            d.range.start.line + 1, d.range.start.column + 1);
      out.push_back(f == m.main_file ? where : m.files[f].path + "|" + where);
    }
  };
  add(m.main_file);
  for (model::FileId f = 0; f < m.files.size(); ++f)
    if (f != m.main_file && !m.files[f].preloaded) add(f);
  return out;
}

Findings Scene::findings(model::Options options) {
  return findings_of(analyze(options));
}

std::string Scene::message(const std::string& code, model::Options options) {
  const model::Model m = analyze(options);
  std::string found;
  int n = 0;
  for (const auto& list : m.diagnostics)
    for (const Diagnostic& d : list)
      if (rule_info(d.rule).code == code) {
        found = d.message;
        ++n;
      }
  EXPECT_EQ(n, 1) << "expected exactly one " << code
                  << "; findings: " << ::testing::PrintToString(findings_of(m));
  return found;
}

}  // namespace mgf::test
