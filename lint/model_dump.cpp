#include "lint/model_dump.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "grammar/color/srgb.hpp"
#include "lint/json_splice.hpp"

namespace mgf::lint {
namespace {

using nlohmann::ordered_json;

// JSON has no infinities or NaN; the syntax layer reports those, and the dump shows them as
// strings rather than as invalid JSON.
ordered_json number(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
}

ordered_json where(const model::Site& s) {
  if (!s.valid()) return nullptr;
  return {{"file", s.file}, {"line", s.line + 1}, {"column", s.column + 1}};
}

// Colours as JSON. A mixture's operands are colour values of their own, shared (a value mixed
// into many mixtures, or into one mixture twice), so printed inline they would make the dump of
// a chain of mixtures grow with the square of its length and nest as deep, and of a tree with
// 2^depth (found by review: a 407-byte file gave 720 MB). So every value some mixture mixes is
// listed once, by id, in `mixed_colors`, and a mixture's part names its colour by that id: no
// value is printed inside another, and the dump stays linear in the model whatever order its
// arrays are written in.
class ColorPrinter {
 public:
  explicit ColorPrinter(const model::Model& m) {
    std::vector<const model::ColorDef*> pending;
    std::unordered_set<const model::ColorDef*> seen;
    const auto visit = [&](const model::ColorDef* c) {
      if (c && seen.insert(c).second) pending.push_back(c);
    };
    // (Ids in the order found: deterministic for a model.)
    const auto walk = [&](const model::Color& top) {
      visit(top.get());
      while (!pending.empty()) {
        const model::ColorDef* c = pending.back();
        pending.pop_back();
        for (const auto& p : c->parts) {
          if (!p.color) continue;
          if (ids_.emplace(p.color.get(), mixed_.size()).second) mixed_.push_back(p.color.get());
          visit(p.color.get());
        }
      }
    };
    for (const model::Color& c : m.colors) walk(c);
    for (const model::MaterialValue& v : m.materials)
      for (const model::Color* c :
           {&v.rd_color, &v.td_color, &v.ed_color, &v.rs_color, &v.ts_color})
        walk(*c);
  }

  ordered_json operator()(const model::Color& c) const { return print(*c); }

  // The values mixtures mix, by id: `{"id", ...the value}`.
  std::size_t mixed_count() const { return mixed_.size(); }
  ordered_json mixed(std::size_t id) const {
    ordered_json j{{"id", id}};
    j.update(print(*mixed_[id]));
    return j;
  }

 private:
  ordered_json print(const model::ColorDef& c) const {
    using Form = model::ColorDef::Form;
    ordered_json j;
    switch (c.form) {
      case Form::Default:
        j["form"] = "default";
        break;
      case Form::Chromaticity:
        j["form"] = "chromaticity";
        j["x"] = number(c.x);
        j["y"] = number(c.y);
        break;
      case Form::Spectrum: {
        j["form"] = "spectrum";
        j["lambda_min"] = number(c.lambda_min);
        j["lambda_max"] = number(c.lambda_max);
        ordered_json samples = ordered_json::array();
        for (double s : c.samples) samples.push_back(number(s));
        j["samples"] = std::move(samples);
        break;
      }
      case Form::Temperature:
        j["form"] = "temperature";
        j["kelvin"] = number(c.temperature);
        break;
      case Form::Mixture: {
        j["form"] = "mixture";
        ordered_json parts = ordered_json::array();
        for (const auto& p : c.parts)
          parts.push_back({{"weight", number(p.weight)},
                           {"color", p.color ? ordered_json(ids_.at(p.color.get())) : nullptr}});
        j["parts"] = std::move(parts);
        break;
      }
    }
    if (c.site.valid()) j["defined"] = where(c.site);
    // What the colour means, evaluated here (the analysis evaluates only what its checks need).
    if (c.numeric) {
      const color::ColorResult& r = c.numeric->result();
      j["valid"] = r.valid();
      if (r.valid()) {
        j["cie_xy"] = {number(r.xy.x), number(r.xy.y)};
        const color::Srgb rgb = color::to_srgb(r.xyz);
        j["srgb"] = {{"rgb8", {rgb.rgb8[0], rgb.rgb8[1], rgb.rgb8[2]}},
                     {"out_of_gamut", rgb.out_of_gamut}};
      }
    }
    return j;
  }

  std::vector<const model::ColorDef*> mixed_;  // by id
  std::unordered_map<const model::ColorDef*, std::size_t> ids_;
};

ordered_json transform_issues(std::uint32_t bits) {
  static constexpr std::pair<std::uint32_t, const char*> kNames[] = {
      {geometry::kXfNonFiniteOperand, "non-finite-operand"},
      {geometry::kXfIterateNotPositive, "iterate-not-positive"},
      {geometry::kXfArrayCountInvalid, "array-count-invalid"},
      {geometry::kXfTooManyDimensions, "too-many-dimensions"},
      {geometry::kXfScaleOverflow, "scale-overflow"},
      {geometry::kXfScaleUnderflow, "scale-underflow"},
      {geometry::kXfExtremeScale, "extreme-scale"},
      {geometry::kXfNonFiniteResult, "non-finite-result"},
      {geometry::kXfIndexOutOfRange, "index-out-of-range"},
      {geometry::kXfInstanceCountOverflow, "instance-count-overflow"}};
  ordered_json out = ordered_json::array();
  for (const auto& [bit, name] : kNames)
    if (bits & bit) out.push_back(name);
  return out;
}

// The world transform of a context (instance 0 of arrays): the matrix in the reference's
// row-vector convention (p' = p·matrix + translation), the length scale and the mirror parity.
ordered_json world_json(const model::TransformRecord& t) {
  if (!t.context) return nullptr;
  const geometry::Transform& w = t.context->world();
  ordered_json j;
  if (w.valid()) {
    ordered_json rows = ordered_json::array();
    for (const auto& row : w.m) rows.push_back({number(row[0]), number(row[1]), number(row[2])});
    j["matrix"] = std::move(rows);
    j["translation"] = {number(w.t.x), number(w.t.y), number(w.t.z)};
    j["scale"] = number(w.scale);
    j["reversed"] = w.reversed;
  }
  j["valid"] = w.valid();
  j["issues"] = transform_issues(w.issues | t.context->local().issues);
  return j;
}

ordered_json material_json(const model::MaterialValue& m, const ColorPrinter& color_json) {
  return {{"sides", m.sides},
          {"rd", number(m.rd)},
          {"td", number(m.td)},
          {"ed", number(m.ed)},
          {"rs", number(m.rs)},
          {"alpha_r", number(m.alpha_r)},
          {"ts", number(m.ts)},
          {"alpha_t", number(m.alpha_t)},
          {"nr", number(m.nr)},
          {"ni", number(m.ni)},
          {"reflectance_sum", number(m.reflectance_sum())},
          {"colors",
           {{"rd", color_json(m.rd_color)},
            {"td", color_json(m.td_color)},
            {"ed", color_json(m.ed_color)},
            {"rs", color_json(m.rs_color)},
            {"ts", color_json(m.ts_color)}}}};
}

ordered_json triple(const std::optional<std::array<double, 3>>& v) {
  if (!v) return nullptr;
  return {number((*v)[0]), number((*v)[1]), number((*v)[2])};
}

ordered_json value_json(const model::Model& m, const model::Version& v,
                        const ColorPrinter& color_json) {
  switch (v.kind) {
    case model::NameKind::Color:
      return color_json(m.colors[v.value]);
    case model::NameKind::Material:
      return material_json(m.materials[v.value], color_json);
    case model::NameKind::Vertex: {
      const model::VertexValue& x = m.vertices[v.value];
      return {{"point", triple(m.vertex_point(x))}, {"normal", triple(m.vertex_normal(x))}};
    }
  }
  return nullptr;
}

// Every object in definition order, with its parent and children as indices into the list, as
// the transforms are: flat, so that a file nesting objects thousands deep gives a dump of its
// own size (a pretty-printed tree is indented quadratically in the depth).
ordered_json object_list(const model::Model& m) {
  ordered_json out = ordered_json::array();
  for (const model::ObjectNode& o : m.objects)
    out.push_back(
        {{"name", o.name},
         {"opened", where(o.opened)},
         {"closed", where(o.closed)},
         {"parent", o.parent == model::kNone ? ordered_json(nullptr) : ordered_json(o.parent)},
         {"children", o.children}});
  return out;
}

}  // namespace

std::string dump_model(const model::Model& m) {
  // The names, surfaces and transforms are written one by one into the document around them:
  // as one document of nodes, a dump took 26 times its input in memory.
  LongArrays long_arrays;
  ordered_json j;
  j["schema"] = "mgflint-model";
  j["version"] = kModelDumpVersion;
  ordered_json files = ordered_json::array();
  for (std::size_t f = 0; f < m.files.size(); ++f)
    files.push_back({{"id", f},
                     // (Empty only for standard input without --stdin-filename, which the
                     // reports name so too.)
                     {"path", m.files[f].path.empty() ? "<stdin>" : m.files[f].path},
                     {"preloaded", m.files[f].preloaded},
                     {"main", f == m.main_file}});
  j["files"] = std::move(files);

  std::vector<std::uint32_t> of_kind[model::kNameKinds];
  for (std::uint32_t s = 0; s < m.symbols.size(); ++s)
    of_kind[static_cast<int>(m.kind_of(m.symbols[s]))].push_back(s);
  const ColorPrinter color_json(m);
  const auto name = [&m, &color_json](std::uint32_t symbol) {
    const model::Symbol& s = m.symbols[symbol];
    std::vector<std::uint32_t> chain;
    for (std::uint32_t v = s.latest; v != model::kNone; v = m.versions[v].previous)
      chain.push_back(v);
    ordered_json versions = ordered_json::array();
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const model::Version& v = m.versions[*it];
      ordered_json e{{"defined", where(v.defined)}, {"uses", v.uses}};
      if (v.unknown) e["undefined"] = true;
      if (v.preloaded) e["preloaded"] = true;
      e["value"] = value_json(m, v, color_json);
      versions.push_back(std::move(e));
    }
    return ordered_json{{"name", s.name}, {"versions", std::move(versions)}};
  };
  const char* const kinds[] = {"colors", "materials", "vertices"};
  for (int k = 0; k < model::kNameKinds; ++k)
    j[kinds[k]] =
        long_arrays.array(of_kind[k].size(), [&, k](std::size_t i) { return name(of_kind[k][i]); });
  j["mixed_colors"] = long_arrays.array(color_json.mixed_count(),
                                        [&](std::size_t id) { return color_json.mixed(id); });

  j["objects"] = object_list(m);

  ordered_json includes = ordered_json::array();
  for (const model::IncludeRecord& inc : m.includes)
    includes.push_back(
        {{"at", where(inc.at)},
         {"resolved", inc.resolved},
         {"file", inc.to == model::kNone ? ordered_json(nullptr) : ordered_json(inc.to)},
         {"transform", inc.has_transform}});
  j["includes"] = std::move(includes);

  j["transforms"] = long_arrays.array(m.transforms.size(), [&m](std::size_t i) {
    const model::TransformRecord& t = m.transforms[i];
    ordered_json e{{"at", where(t.at)},
                   {"words", t.words},
                   {"array_dimensions", t.array_dims},
                   {"instances", t.instances}};
    if (t.saturated) e["instances_saturated"] = true;
    e["parent"] = t.parent == model::kNone ? ordered_json(nullptr) : ordered_json(t.parent);
    e["world"] = world_json(t);
    return e;
  });

  // One compact row per geometric entity read: [file, line, column, keyword, transform or null].
  j["surfaces"] = long_arrays.array(m.surfaces.size(), [&m](std::size_t i) {
    const model::SurfaceRecord& s = m.surfaces[i];
    return ordered_json{
        s.at.file, s.at.line + 1, s.at.column + 1, syntax::entity_spec(s.entity).keyword,
        s.transform == model::kNone ? ordered_json(nullptr) : ordered_json(s.transform)};
  });

  ordered_json entities = ordered_json::object();
  for (const auto& spec : syntax::entity_table())
    if (const auto n = m.stats.entities[static_cast<std::size_t>(spec.entity)])
      entities[std::string(spec.keyword)] = n;
  j["statistics"] = {{"logical_lines", m.stats.logical_lines},
                     {"entities", std::move(entities)},
                     {"surfaces", m.stats.surfaces},
                     {"surface_instances", m.stats.surface_instances},
                     {"surface_instances_saturated",
                      m.stats.surface_instances == std::numeric_limits<std::uint64_t>::max()},
                     {"includes_replayed", m.stats.includes_replayed}};
  // (Names, words and paths come from the files: bytes that are not UTF-8 become U+FFFD.)
  return long_arrays.dump(j);
}

}  // namespace mgf::lint
