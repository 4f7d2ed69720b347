// `mgflint --dump-model`: the resolved model as JSON, for scripts and for reviewing what the
// linter understood. The schema is versioned (kModelDumpVersion) and documented in the README;
// fields are only ever added.
#pragma once

#include <string>

#include "grammar/model/model.hpp"

namespace mgf::lint {

inline constexpr int kModelDumpVersion = 5;

// The whole model as pretty-printed JSON (lines and columns 1-based).
std::string dump_model(const model::Model& m);

}  // namespace mgf::lint
