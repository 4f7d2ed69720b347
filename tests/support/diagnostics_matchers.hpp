// Small assertions for diagnostics, so tests state expectations as data:
//   EXPECT_FINDINGS("p 0 0\n", "MGF102@1:1");
// A finding is written CODE@LINE:COLUMN with 1-based line and byte column, in source order.
#pragma once

#include <gtest/gtest.h>

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/diagnostic.hpp"

namespace mgf::test {

// Runs the syntax layer over `text`.
std::vector<Diagnostic> syntax_diagnostics(std::string_view text);

// "CODE@LINE:COLUMN" for each diagnostic.
std::vector<std::string> findings(std::span<const Diagnostic> diagnostics);
std::vector<std::string> syntax_findings(std::string_view text);

// The message of the only diagnostic with `code` (fails the test if there is not exactly one).
std::string message_of(std::span<const Diagnostic> diagnostics, std::string_view code);

// Reads a whole file; fails the test if it cannot.
std::string read_file(const std::string& path);

}  // namespace mgf::test

#define EXPECT_FINDINGS(text, ...)                                                       \
  EXPECT_EQ(::mgf::test::syntax_findings(text), (std::vector<std::string>{__VA_ARGS__})) \
      << "input: " << (text)
#define EXPECT_CLEAN(text) EXPECT_FINDINGS(text)
