#include "server/documents/line_table.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

#include "grammar/model/huge_pages.hpp"
#include "grammar/swar.hpp"

namespace mgf::lsp {
namespace {

constexpr std::size_t kReserveFromBytes = 1 << 20;

// Appends the starts of lines that begin inside (from, to] of `text`. A CR immediately followed by
// LF is one line end; the LF may lie beyond `to`, in which case it adds no start here (the start
// after that LF belongs to the caller's unchanged tail).
void scan_starts(std::string_view text, std::size_t from, std::size_t to,
                 std::vector<std::uint32_t>& out) {
  const char* data = text.data();
  // Most files have no CR at all: then memchr for LF does the scan, several times faster than
  // looking at every byte. (One extra byte is looked at for a CR LF pair straddling `to`.)
  const std::size_t cr_limit = std::min(text.size(), to + 1);
  if (from < cr_limit && !std::memchr(data + from, '\r', cr_limit - from)) {
    std::size_t i = from;
    if constexpr (std::endian::native == std::endian::little) {
      // Eight bytes at a time, every LF of a word in turn (lines are short: a memchr per line
      // costs more in calls than the search).
      const auto* bytes = reinterpret_cast<const unsigned char*>(data);
      for (; i + 8 <= to; i += 8)
        for (std::uint64_t m = swar::equal_exact(swar::load(bytes + i), '\n'); m; m &= m - 1)
          out.push_back(static_cast<std::uint32_t>(i + (std::countr_zero(m) >> 3) + 1));
    }
    for (; i < to; ++i)
      if (data[i] == '\n') out.push_back(static_cast<std::uint32_t>(i + 1));
    return;
  }
  for (std::size_t i = from; i < to; ++i) {
    const char c = data[i];
    if (c == '\n') {
      out.push_back(static_cast<std::uint32_t>(i + 1));
    } else if (c == '\r') {
      if (i + 1 < text.size() && data[i + 1] == '\n') continue;
      out.push_back(static_cast<std::uint32_t>(i + 1));
    }
  }
}

// Whether text[from, to) has no byte above 0x7F.
bool all_ascii(std::string_view text, std::size_t from, std::size_t to) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  std::uint64_t high = 0;
  std::size_t i = from;
  for (; i + 8 <= to; i += 8) high |= swar::load(bytes + i);
  for (; i < to; ++i) high |= bytes[i];
  return (high & swar::kHigh) == 0;
}

}  // namespace

void LineTable::rebuild(std::string_view text) {
  ascii_ = all_ascii(text, 0, text.size());
  starts_.clear();
  if (text.size() >= kReserveFromBytes && starts_.capacity() < text.size() / 16) {
    // One start per 16 bytes is more than real files have (mesh lines are about 30): a large
    // table then never copies itself while growing, and sits in huge pages (each fresh 4 KiB
    // page is a fault that costs more than filling it). Untouched capacity costs nothing.
    starts_.reserve(text.size() / 16);
    model::advise_huge_pages(starts_);
  }
  starts_.push_back(0);
  scan_starts(text, 0, text.size(), starts_);
}

void LineTable::apply_edit(std::string_view text, std::uint32_t begin, std::uint32_t old_end,
                           std::uint32_t inserted_length) {
  ascii_ = ascii_ && all_ascii(text, begin, std::size_t{begin} + inserted_length);
  const std::int64_t delta = static_cast<std::int64_t>(inserted_length) - (old_end - begin);
  // First line whose start may change: the one containing `begin`, or the one before it when
  // `begin` starts a line after a CR (an inserted LF would merge with that CR).
  std::size_t first = line_of(begin);
  if (first > 0 && starts_[first] == begin && text[begin - 1] == '\r') --first;
  // Starts after old_end survive the edit (see line_table.hpp), shifted by delta.
  const auto tail = std::upper_bound(starts_.begin(), starts_.end(), old_end);
  std::vector<std::uint32_t> fresh;
  scan_starts(text, starts_[first], begin + inserted_length, fresh);
  const auto head_end = starts_.begin() + static_cast<std::ptrdiff_t>(first) + 1;
  for (auto it = tail; it != starts_.end(); ++it)
    *it = static_cast<std::uint32_t>(static_cast<std::int64_t>(*it) + delta);
  // Replace the starts in (starts_[first], old_end] by the fresh ones, in place.
  const auto replaced = tail - head_end;
  const auto fresh_size = static_cast<std::ptrdiff_t>(fresh.size());
  if (fresh_size <= replaced) {
    std::copy(fresh.begin(), fresh.end(), head_end);
    starts_.erase(head_end + fresh_size, tail);
  } else {
    std::copy(fresh.begin(), fresh.begin() + replaced, head_end);
    starts_.insert(tail, fresh.begin() + replaced, fresh.end());
  }
}

std::uint32_t LineTable::line_of(std::uint32_t offset) const {
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), offset);
  return static_cast<std::uint32_t>(it - starts_.begin() - 1);
}

std::uint32_t LineTable::content_end(std::string_view text, std::uint32_t line) const {
  std::uint32_t end =
      line + 1 < starts_.size() ? starts_[line + 1] : static_cast<std::uint32_t>(text.size());
  const std::uint32_t start = starts_[line];
  if (end > start && text[end - 1] == '\n') --end;
  if (end > start && text[end - 1] == '\r') --end;
  return end;
}

std::string_view LineTable::line_text(std::string_view text, std::uint32_t line) const {
  const std::uint32_t start = starts_[line];
  return text.substr(start, content_end(text, line) - start);
}

}  // namespace mgf::lsp
