// Quoting of source words inside diagnostic messages. Words come straight from files and may
// hold anything: control bytes, invalid UTF-8, thousands of bytes. Messages must stay readable
// and printable, so words are shown in backticks, escaped and shortened.
#pragma once

#include <string>
#include <string_view>

namespace mgf {

// `word` in backticks; bytes outside printable ASCII as \xNN, and at most `max_bytes` source
// bytes (then "..."). Valid UTF-8 above ASCII is kept as is.
std::string quoted(std::string_view word, std::size_t max_bytes = 40);

}  // namespace mgf
