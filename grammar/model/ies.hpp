// A structural check of IES LM-63 photometry files, for the `ies` entity. The model never
// converts photometry (that would mean running an external program); it only makes sure the
// file is what the entity promises, so that a translator will not fail on it later.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace mgf::model {

// Checks `text` as an LM-63 file (1986, 1991, 1995 and 2002 variants: an optional `IESNA`
// first line, keyword or free-text header lines, a `TILT=` line, then the numeric data).
// Returns nullopt when the structure and counts are consistent, else a one-line description of
// the first problem ("no TILT= line", "expected 37 vertical angles, found 12", numbers left over
// after the candela values, ...). With `tilt_file`, a `TILT=<file>` line's file name is stored
// there (the tilt data are in that file, relative to the photometry file's folder).
std::optional<std::string> check_ies(std::string_view text, std::string* tilt_file = nullptr);

}  // namespace mgf::model
