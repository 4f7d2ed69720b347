// A scene of in-memory files for model tests:
//   Scene s("i lib/a.mgf\nf x y z\n");
//   s.add("lib/a.mgf", "v x =\n...");
//   EXPECT_EQ(s.findings(), (Findings{"MGF201@2:3", "lib/a.mgf|MGF205@1:3"}));
// Findings in the main file are written CODE@LINE:COLUMN; in other files PATH|CODE@LINE:COLUMN.
#pragma once

#include <string>
#include <vector>

#include "grammar/model/model.hpp"

namespace mgf::test {

using Findings = std::vector<std::string>;

class Scene {
 public:
  explicit Scene(std::string main_text, std::string main_path = "main.mgf");
  Scene& add(std::string path, std::string text);

  model::Model analyze(model::Options options = {});
  // The model stopped before the main file's logical line containing `offset` (analyze_until).
  model::Model analyze_until(std::uint32_t offset, model::Options options = {});
  // Findings of every non-preloaded file: the main file's first, then the others by FileId.
  Findings findings(model::Options options = {});
  // The message of the only finding with `code` (fails the test otherwise).
  std::string message(const std::string& code, model::Options options = {});

  const std::string& main_path() const { return main_path_; }

 private:
  std::string main_path_;
  std::string main_text_;
  model::MemoryFileSource files_;
};

Findings findings_of(const model::Model& m);

}  // namespace mgf::test
