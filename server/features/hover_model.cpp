// Hover answers that need the context model (hover.hpp has the contract):
//  * a colour, material or vertex name: the version it binds to there, where that version was
//    defined, and its values *at that line*. A version can change after a use (later field lines
//    modify it in place); the model marks such versions (Version::changed_after_use), and only
//    for them is the model rebuilt up to the line (queries.hpp, analyze_until), so the values are
//    exactly what the use sees. Every other use sees the final values, read from the snapshot at
//    no cost: a hover on every word of a large file stays cheap. A vertex used by geometry also
//    gets its world-space position and normal under the transform in force there. A definition
//    shows the version's values as finally set; in a file read more than once (where a reading
//    sets the same version afresh), as the first reading leaves them (later field lines of that
//    reading change the version wherever they are, after a `c` line or another entity too).
//  * an `i` / `ies` path: the resolved file and what it defines;
//  * an `xf` that opens a block, and the `xf` / `o` words that close one: the composed world
//    transform and the instance count (the keyword's documentation follows, from hover.cpp).
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <vector>

#include "grammar/color/srgb.hpp"
#include "grammar/model/queries.hpp"
#include "server/features/hover.hpp"

namespace mgf::lsp {
namespace {

using analysis::TargetKind;

// Numbers as a person reads them: up to 6 significant digits, no trailing zeros.
std::string num(double v) {
  return fmt::format("{:.6g}", v == 0 ? 0.0 : v);  // never "-0"
}

std::string_view plural(model::NameKind k) {
  switch (k) {
    case model::NameKind::Color:
      return "colours";
    case model::NameKind::Material:
      return "materials";
    case model::NameKind::Vertex:
      return "vertices";
  }
  return "";
}

std::string triple(const geometry::Vec3& v) {
  return fmt::format("({}, {}, {})", num(v.x), num(v.y), num(v.z));
}

std::string where(const DocumentModel& dm, const model::Site& s) {
  if (!s.valid()) return "preloaded";
  if (s.file == dm.file())
    return fmt::format("line {}", dm.snapshot->to_current(s.file, s.range().start).line + 1);
  return fmt::format("{}:{}", file_name(dm.model().files[s.file].path), s.line + 1);
}

// "xy (0.6, 0.3) · sRGB #ff0049", with the caveats of the conversion.
std::string color_meaning(const model::ColorDef& c) {
  if (!c.numeric) return "";
  const color::ColorResult& r = c.numeric->result();
  if (!r.valid()) return "not a valid colour (its diagnostic says why)";
  const color::Srgb rgb = color::to_srgb(r.xyz);
  return fmt::format("CIE xy ({:.4f}, {:.4f}) · sRGB #{:02x}{:02x}{:02x}{}", r.xy.x, r.xy.y,
                     rgb.rgb8[0], rgb.rgb8[1], rgb.rgb8[2],
                     rgb.out_of_gamut ? " (outside the sRGB gamut: clipped)" : "");
}

std::string color_form(const model::ColorDef& c) {
  using Form = model::ColorDef::Form;
  switch (c.form) {
    case Form::Default:
      return "the default (equal-energy grey)";
    case Form::Chromaticity:
      return fmt::format("`cxy {} {}`", num(c.x), num(c.y));
    case Form::Spectrum: {
      // Ends that 6 digits cannot tell apart are shown in full (`380–380 nm` would read as an
      // empty range).
      const bool close = c.lambda_min != c.lambda_max && num(c.lambda_min) == num(c.lambda_max);
      const auto end = [&](double v) { return close ? fmt::format("{}", v) : num(v); };
      return fmt::format("`cspec` {}–{} nm, {} samples", end(c.lambda_min), end(c.lambda_max),
                         c.samples.size());
    }
    case Form::Temperature:
      return fmt::format("`cct {}` K", num(c.temperature));
    case Form::Mixture:
      return fmt::format("`cmix` of {} colours", c.parts.size());
  }
  return "";
}

std::string color_text(const model::ColorDef& c) {
  const std::string meaning = color_meaning(c);
  return (meaning.empty() ? color_form(c) : color_form(c) + " → " + meaning) +
         (c.reference_aliased ? " (Radiance's parser gets another colour: it mixes the current "
                                "colour into itself, MGF512)"
                              : "");
}

std::string material_text(const model::MaterialValue& v) {
  std::string out = fmt::format("{}-sided · rd {} · td {} · ed {} · rs {} (α {}) · ts {} (α {})",
                                v.sides, num(v.rd), num(v.td), num(v.ed), num(v.rs), num(v.alpha_r),
                                num(v.ts), num(v.alpha_t));
  if (v.nr != 1 || v.ni != 0) out += fmt::format(" · ir {} {}", num(v.nr), num(v.ni));
  const double sum = v.reflectance_sum();
  out += fmt::format("\n\nrd + td + rs + ts = {}{}", num(sum),
                     sum >= 1 ? " (the specification asks for less than 1)" : "");
  // The colour of each component that contributes.
  const std::pair<const char*, std::pair<double, const model::Color*>> parts[] = {
      {"rd", {v.rd, &v.rd_color}},
      {"td", {v.td, &v.td_color}},
      {"ed", {v.ed, &v.ed_color}},
      {"rs", {v.rs, &v.rs_color}},
      {"ts", {v.ts, &v.ts_color}}};
  for (const auto& [label, part] : parts)
    if (part.first != 0 && *part.second)
      out += fmt::format("\n\n{} colour: {}", label, color_text(**part.second));
  return out;
}

// The model as it stands just before the logical line of the document containing `offset`:
// rebuilt with the snapshot's options and files (its texts are the snapshot's), geometry on so
// that transforms have their numeric contexts.
model::Model model_before(const DocumentModel& dm, std::uint32_t offset) {
  const analysis::Snapshot& s = *dm.snapshot;
  model::Options o = s.model_options;
  o.record_references = false;
  o.geometry_checks = true;
  return model::analyze_until(s.main_path, s.main_text, *s.files, o,
                              dm.model().files[dm.file()].path, offset);
}

// Replaying more than this to show a use's values is not worth a hover's latency: the final
// values are shown instead, with a note.
constexpr std::size_t kMaxReplayBytes = 32u << 20;

// The innermost transform in force at `s` (a position in a file of the full model): the innermost
// `xf` block of that file around it, else the one in force at the `i` line of the file's first
// reading (that line's own transform, or what is in force around it in the including file: found
// by review, the includer's `xf` blocks were missed and a later reading's transform was taken).
// Records are those of the first reading of each line. kNone for none.
std::uint32_t transform_at(const model::Model& m, const model::Site& s, std::size_t depth = 0) {
  std::uint32_t best = model::kNone;
  const std::string_view text = m.files[s.file].text;
  for (std::uint32_t i = 0; i < m.transforms.size(); ++i) {
    const model::TransformRecord& x = m.transforms[i];
    if (x.at.file != s.file || x.at.offset >= s.offset ||
        text.substr(x.at.offset, x.at.length) != "xf")
      continue;
    if (x.closed.valid() && x.closed.file == s.file && x.closed.offset < s.offset) continue;
    if (best == model::kNone || x.at.offset > m.transforms[best].at.offset) best = i;
  }
  if (best != model::kNone) return best;
  for (const model::IncludeRecord& inc : m.includes) {
    if (inc.to != s.file) continue;
    if (inc.has_transform) {
      for (std::uint32_t i = 0; i < m.transforms.size(); ++i)
        if (m.transforms[i].at.file == inc.from && m.transforms[i].at.line == inc.at.line) return i;
      return model::kNone;
    }
    // (First readings form a chain back to the main file; the depth only guards it.)
    return depth < m.files.size() ? transform_at(m, inc.at, depth + 1) : model::kNone;
  }
  return model::kNone;
}

std::string transform_text(const model::Model& m, std::uint32_t record) {
  const model::TransformRecord& x = m.transforms[record];
  // Instances: this block's own, times those of every enclosing transform.
  bool saturated = false;
  const std::uint64_t total = model::instances_in_force(m, record, saturated);
  std::string out;
  if (x.array_dims > 0 || total > 1)
    out += fmt::format(
        "instances: {}{} here{}", x.saturated ? "more than " : "", x.instances,
        total != x.instances || saturated
            ? fmt::format(", {}{} with the enclosing arrays", saturated ? "more than " : "", total)
            : "");
  else
    out += "instances: 1";
  if (!x.context) return out + "\n\nworld transform: unknown (the transform words are malformed)";
  const geometry::Transform& w = x.context->world();
  if (!w.valid()) return out + "\n\nworld transform: not representable (its diagnostic says why)";
  out += fmt::format("\n\nworld transform{}: p' = p·M + t, t = {}, scale {}{}",
                     x.array_dims > 0 ? " (first instance)" : "", triple(w.t), num(w.scale),
                     w.reversed ? ", mirrored" : "");
  bool identity_rotation = true;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) identity_rotation &= w.m[r][c] == (r == c ? w.scale : 0.0);
  if (!identity_rotation) {
    out += "\n\n```\nM =";
    for (const auto& row : w.m)
      out += fmt::format(" [{:>10} {:>10} {:>10}]\n   ", num(row[0]), num(row[1]), num(row[2]));
    while (!out.empty() && out.back() == ' ') out.pop_back();
    out += "```";
  }
  return out;
}

std::optional<std::string> name_hover(const DocumentModel& dm, const model::Reference& r) {
  const model::Model& m = dm.model();
  const std::string_view name = m.files[r.file].text.substr(r.offset, r.length);
  const std::string head = fmt::format("**`{}`** — {}", name, model::kind_noun(r.kind));
  if (r.version == model::kNone || m.versions[r.version].unknown)
    return head + ", not defined at this line";
  const model::Version& v = m.versions[r.version];
  const model::Symbol& sym = m.symbols[v.symbol];
  // Which version of how many, in the order they were made: the chain from the latest has them
  // all, unless a file read again made one of its versions current again (an include read twice:
  // Model::rebindings), which takes the ones made since off the chain; then all are counted.
  std::size_t count = 0, position = 0;  // position: 1-based, from the first made
  const bool rebound =
      std::any_of(m.rebindings.begin(), m.rebindings.end(),
                  [&](const model::Model::Rebinding& b) { return b.symbol == v.symbol; });
  if (!rebound)
    for (std::uint32_t i = sym.latest; i != model::kNone; i = m.versions[i].previous) {
      ++count;
      if (i == r.version) position = count;
    }
  if (position != 0) {
    position = count - position + 1;
  } else {
    count = 0;
    for (std::uint32_t i = 0; i < m.versions.size(); ++i)
      if (m.versions[i].symbol == v.symbol) {
        ++count;
        if (i == r.version) position = count;
      }
  }
  std::string out = head;
  if (r.role != model::Role::Define) out += ", defined at " + where(dm, v.defined);
  if (count > 1) out += fmt::format(" (version {} of {})", position, count);

  // Values: a definition's as finally set; a use's at its line, which are the final ones unless
  // the version changed after some use.
  const model::Model* values = &m;
  std::uint32_t value = v.value;
  std::optional<model::Model> stopped;
  std::string caveat;
  // A file read more than once (an include read twice) binds its versions again on each
  // reading, with that reading's values; the hover shows the first reading's, as its context
  // note says, so such a version is replayed too.
  // Its definition shows the values the first reading leaves: the replay stops where the file's
  // first reading ends.
  if (rebound || (r.role != model::Role::Define && v.changed_after_use)) {
    if (dm.snapshot->main_text.size() > kMaxReplayBytes) {
      caveat =
          "\n\n(values as finally set: the version changes after some uses, and the file is "
          "too large to replay up to this line for a hover)";
    } else {
      std::uint32_t bound = model::kNone;
      if (r.role == model::Role::Define) {
        // The version this line made (the name may have been bound again since, in the file).
        stopped = model_before(dm, model::Options::kStopAtFileEnd);
        for (std::uint32_t i = 0; i < stopped->versions.size() && bound == model::kNone; ++i)
          if (stopped->versions[i].defined.file == v.defined.file &&
              stopped->versions[i].defined.offset == v.defined.offset)
            bound = i;
      } else {
        stopped = model_before(dm, r.offset);
        bound = model::binding_of(*stopped, r.kind, name);
      }
      if (bound == model::kNone || stopped->versions[bound].unknown) return out;
      values = &*stopped;
      value = stopped->versions[bound].value;
    }
  }
  switch (r.kind) {
    case model::NameKind::Color:
      out += "\n\n" + color_text(*values->colors[value]);
      break;
    case model::NameKind::Material:
      out += "\n\n" + material_text(values->materials[value]);
      break;
    case model::NameKind::Vertex: {
      const model::VertexValue& vv = values->vertices[value];
      const auto p = values->vertex_point(vv);
      const auto n = values->vertex_normal(vv);
      const geometry::Vec3 pv = p ? geometry::Vec3{(*p)[0], (*p)[1], (*p)[2]} : geometry::Vec3{};
      out += fmt::format("\n\np {}{}", triple(pv), p ? "" : " (no `p` line: the origin)");
      // As written (Radiance's parser normalises it); a zero one is no normal to it (|n|² at
      // most 1e-12, REFERENCE §7.1), and gets no world-space normal below.
      const geometry::Vec3 nv = n ? geometry::Vec3{(*n)[0], (*n)[1], (*n)[2]} : geometry::Vec3{};
      const bool has_normal = n && geometry::dot(nv, nv) > 1e-12;
      if (n) {
        out += fmt::format(" · n {}", triple(nv));
        if (!has_normal) out += " (zero: no normal, the surface's own is used)";
      }
      const std::uint32_t in_force = !(r.role == model::Role::Geometry) ? model::kNone
                                     : stopped                          ? stopped->current_transform
                                                                        : transform_at(m, r.at());
      if (in_force != model::kNone) {
        const model::TransformRecord& x = values->transforms[in_force];
        if (x.context && x.context->world().valid()) {
          const geometry::Transform& w = x.context->world();
          // Every transform the position goes through, innermost first (a few, then a count).
          std::string under = fmt::format("`{}`", transform_words_now(dm, *values, x));
          bool arrays = x.array_dims > 0;
          std::size_t shown = 1, more = 0;
          for (std::uint32_t up = x.parent; up != model::kNone;
               up = values->transforms[up].parent) {
            const model::TransformRecord& outer = values->transforms[up];
            arrays |= outer.array_dims > 0;
            if (shown < 3) {
              under += fmt::format(" inside `{}`", transform_words_now(dm, *values, outer));
              ++shown;
            } else {
              ++more;
            }
          }
          if (more > 0) under += fmt::format(" and {} more", more);
          out += fmt::format("\n\nin world space (under {}{}): p {}", under,
                             arrays ? ", first instance" : "", triple(w.point(pv)));
          if (has_normal) out += fmt::format(" · n {}", triple(w.normal(nv)));
        }
      }
      break;
    }
  }
  return out + caveat;
}

std::string include_hover(const model::Model& m, const model::IncludeRecord& inc) {
  if (inc.to == model::kNone && !inc.not_followed.empty())
    return fmt::format("**include** `{}` — not followed: {}", inc.resolved, inc.not_followed);
  if (inc.to == model::kNone)
    return fmt::format("**include** `{}` — could not be read", inc.resolved);
  std::string out = fmt::format("**include** → `{}`", m.files[inc.to].path);
  // The file and what it includes, however deep (a lamp file that includes its vertices).
  std::vector<bool> reached(m.files.size(), false);
  reached[inc.to] = true;
  for (bool grew = true; grew;) {
    grew = false;
    for (const model::IncludeRecord& e : m.includes)
      if (e.to != model::kNone && e.from < reached.size() && reached[e.from] && !reached[e.to])
        reached[e.to] = grew = true;
  }
  // What they define, by kind, first names in reading order.
  constexpr std::size_t kShown = 8;
  std::map<model::NameKind, std::vector<std::string_view>> names;
  bool nested = false;
  for (const model::Version& v : m.versions)
    if (v.defined.valid() && v.defined.file < reached.size() && reached[v.defined.file] &&
        !v.unknown) {
      auto& list = names[v.kind];
      const std::string_view name = m.symbols[v.symbol].name;
      if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
      nested |= v.defined.file != inc.to;
    }
  if (names.empty()) return out + "\n\ndefines no colours, materials or vertices";
  out += nested ? "\n\ndefines, with the files it includes," : "\n\ndefines";
  bool first = true;
  for (const auto& [kind, list] : names) {
    std::string shown;
    for (std::size_t i = 0; i < std::min(list.size(), kShown); ++i)
      shown += (i ? ", `" : "`") + std::string(list[i]) + "`";
    if (list.size() > kShown) shown += ", …";
    out += fmt::format("{} {} {} ({})", first ? "" : ";", list.size(),
                       list.size() == 1 ? model::kind_noun(kind) : plural(kind), shown);
    first = false;
  }
  return out;
}

}  // namespace

std::optional<HoverInfo> model_hover(const DocumentModel& dm, std::uint32_t offset) {
  if (!dm.has_model()) return std::nullopt;
  const std::optional<analysis::Target> t = dm.snapshot->target_at(dm.file(), offset);
  if (!t) return std::nullopt;
  const model::Model& m = dm.model();
  std::optional<std::string> md;
  Range word;
  switch (t->kind) {
    case TargetKind::Name: {
      const model::Reference& r = t->name;
      md = name_hover(dm, r);
      word = r.at().range();
      break;
    }
    case TargetKind::IncludePath:
      md = include_hover(m, m.includes[t->index]);
      word = m.includes[t->index].at.range();
      break;
    case TargetKind::IesPath: {
      const model::IesRecord& ies = m.ies_files[t->index];
      md = ies.readable ? fmt::format("**photometry** → `{}`", ies.resolved)
                        : fmt::format("**photometry** `{}` — could not be read", ies.resolved);
      word = ies.at.range();
      break;
    }
    case TargetKind::TransformOpen:
    case TargetKind::TransformClose: {
      const model::TransformRecord& x = m.transforms[t->index];
      md = fmt::format("**`xf {}`**{}\n\n{}", transform_words_now(dm, m, x),
                       t->kind == TargetKind::TransformClose
                           ? " — closed here, opened at " + where(dm, x.at)
                       : x.closed.valid() ? " — closed at " + where(dm, x.closed)
                                          : " — never closed",
                       transform_text(m, t->index));
      word = t->kind == TargetKind::TransformOpen ? x.at.range() : x.closed.range();
      break;
    }
    case TargetKind::ObjectClose: {
      const model::ObjectNode& o = m.objects[t->index];
      md = fmt::format("closes object **`{}`**, opened at {}", o.name, where(dm, o.opened));
      word = o.closed.range();
      break;
    }
    case TargetKind::ObjectOpen: {
      const model::ObjectNode& o = m.objects[t->index];
      md =
          fmt::format("**object `{}`**{}", o.name,
                      o.closed.valid() ? " — closed at " + where(dm, o.closed) : " — never closed");
      // The keyword is on the name's line, before it (the index found it over blanks only).
      word = {{o.opened.line, o.opened.column - (o.opened.offset - t->offset), t->offset},
              {o.opened.line, o.opened.column - (o.opened.offset - t->offset) + t->length,
               t->offset + t->length}};
      break;
    }
  }
  if (!md) return std::nullopt;
  return HoverInfo{std::move(*md), dm.snapshot->to_current(dm.file(), word),
                   t->kind == TargetKind::TransformOpen || t->kind == TargetKind::ObjectOpen};
}

}  // namespace mgf::lsp
