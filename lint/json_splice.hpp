// Writing JSON documents whose long arrays are too large to hold as nodes (json_splice.hpp is
// shared by the machine-readable reports and the model dump).
#pragma once

#include <fmt/format.h>

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

namespace mgf::lint {

// Long arrays written after the document around them. As one document of nodes, an element
// costs several times its text: the edits of a summary past its rule's cap (millions for a file
// of millions of `#x` lines: 1.6 KB each, 16 GB for 10 million, where their text takes 300
// bytes), or the vertices of a model dump. The document holds a placeholder string for each
// array; splice() writes the elements in their place, one at a time, exactly as
// nlohmann's dump(2) would have (indented to the placeholder's depth).
class LongArrays {
 public:
  using Element = std::function<nlohmann::ordered_json(std::size_t)>;
  static constexpr std::size_t kLong = 64;  // shorter arrays are built in place

  // A placeholder holds a random key, so that no string of the document (a file name, a word
  // of the scanned file) can pass for one.
  LongArrays() {
    std::random_device random;
    key_ = fmt::format("{:08x}{:08x}", random(), random());
  }

  // The array of `n` elements made by `element`: built here when short, else a placeholder
  // that dump() replaces with it.
  nlohmann::ordered_json array(std::size_t n, Element element) {
    if (n <= kLong) {
      nlohmann::ordered_json out = nlohmann::ordered_json::array();
      for (std::size_t i = 0; i < n; ++i) out.push_back(element(i));
      return out;
    }
    arrays_.push_back({n, std::move(element)});
    return fmt::format("\x01{}-{}\x01", key_, arrays_.size() - 1);
  }

  // `document` as text, indented by 2 and ending in a newline, with each long array in place of
  // its placeholder. Strings from the scanned files may hold bytes that are not UTF-8, which
  // JSON cannot carry: they are replaced (U+FFFD) rather than failing the report.
  std::string dump(const nlohmann::ordered_json& document) const {
    return splice(text_of(document) + "\n");
  }

 private:
  struct Array {
    std::size_t n;
    Element element;
  };

  static std::string text_of(const nlohmann::ordered_json& j) {
    return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  }

  std::string splice(const std::string& dumped) const {
    if (arrays_.empty()) return dumped;
    const std::string open = "\"\\u0001" + key_ + "-", close = "\\u0001\"";
    std::string out;
    out.reserve(dumped.size());
    std::size_t from = 0;
    for (std::size_t at; (at = dumped.find(open, from)) != std::string::npos;) {
      const std::size_t digits = at + open.size(), end = dumped.find(close, digits);
      std::size_t index = 0;
      for (std::size_t i = digits; i < end; ++i) index = index * 10 + (dumped[i] - '0');
      const std::size_t line = dumped.rfind('\n', at) + 1;
      const std::string indent(dumped.find_first_not_of(' ', line) - line, ' ');
      out.append(dumped, from, at - from);
      write(arrays_[index], indent, out);
      from = end + close.size();
    }
    out.append(dumped, from, std::string::npos);
    return out;
  }

  static void write(const Array& a, const std::string& indent, std::string& out) {
    if (a.n == 0) {
      out += "[]";
      return;
    }
    out += "[\n";
    for (std::size_t i = 0; i < a.n; ++i) {
      const std::string element = text_of(a.element(i));
      out += indent;
      out += "  ";
      for (const char c : element) {
        out += c;
        if (c == '\n') out += indent + "  ";
      }
      out += i + 1 < a.n ? ",\n" : "\n";
    }
    out += indent;
    out += ']';
  }

  std::string key_;
  std::vector<Array> arrays_;
};

}  // namespace mgf::lint
