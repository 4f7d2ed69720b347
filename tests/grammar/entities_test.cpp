// The entity table against REFERENCE.md §2.1–2.2 (external truth written out by hand here).
#include "grammar/entities.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace mgf::syntax {
namespace {

// The reference parser's entity numbering (mgf_parser.h), REFERENCE.md §2.1.
constexpr const char* kReferenceOrder[] = {
    "#",  "c",     "cct", "cone", "cmix",  "cspec", "cxy", "cyl",   "ed", "f",
    "i",  "ies",   "ir",  "m",    "n",     "o",     "p",   "prism", "rd", "ring",
    "rs", "sides", "sph", "td",   "torus", "ts",    "v",   "xf",    "fh"};

TEST(EntityTable, HasTheTwentyNineEntitiesInReferenceOrder) {
  const auto table = entity_table();
  ASSERT_EQ(table.size(), std::size(kReferenceOrder));
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(table[i].keyword, kReferenceOrder[i]) << i;
    EXPECT_EQ(static_cast<std::size_t>(table[i].entity), i);
    EXPECT_EQ(&entity_spec(table[i].entity), &table[i]);
  }
}

TEST(EntityTable, LookupIsExactAndCaseSensitive) {
  for (const char* kw : kReferenceOrder) {
    const auto e = find_entity(kw);
    ASSERT_TRUE(e) << kw;
    EXPECT_EQ(entity_spec(*e).keyword, kw);
  }
  for (const char* not_kw :
       {"F", "Sph", "XF", "", "##", "ce", "sphere", "fhh", "prisms", "\xff", "c ", "cc", "iess"})
    EXPECT_FALSE(find_entity(not_kw)) << not_kw;
}

TEST(EntityTable, OnlyFhIsVersionTwo) {
  for (const EntitySpec& s : entity_table())
    EXPECT_EQ(s.since_version, s.entity == Entity::FaceHoles ? 2 : 1) << s.keyword;
}

TEST(EntityTable, EveryEntryIsDocumented) {
  for (const EntitySpec& s : entity_table()) {
    EXPECT_FALSE(s.summary.empty()) << s.keyword;
    EXPECT_GT(s.description.size(), 60u) << s.keyword;
    EXPECT_TRUE(s.signature.starts_with(s.keyword)) << s.keyword;
    for (auto slots : {s.prefix, s.repeat, s.suffix})
      for (const ArgSlot& slot : slots) {
        EXPECT_FALSE(slot.name.empty()) << s.keyword;
        EXPECT_FALSE(slot.doc.empty()) << s.keyword;
      }
  }
}

// Contexts read and written (REFERENCE.md §2.2, "reads"/"writes" columns).
TEST(EntityTable, ContextsFollowTheReference) {
  const auto& rd = entity_spec(Entity::Rd);
  EXPECT_EQ(rd.reads, kColorContext);
  EXPECT_EQ(rd.writes, kMaterialContext);
  EXPECT_EQ(entity_spec(Entity::Ir).reads, kNoContext);
  EXPECT_EQ(entity_spec(Entity::Cmix).reads, kColorContext);
  EXPECT_EQ(entity_spec(Entity::Cxy).writes, kColorContext);
  EXPECT_EQ(entity_spec(Entity::Point).writes, kVertexContext);
  for (Entity g : {Entity::Face, Entity::FaceHoles, Entity::Sphere, Entity::Cyl, Entity::Cone,
                   Entity::Prism, Entity::Ring, Entity::Torus}) {
    const auto& s = entity_spec(g);
    EXPECT_EQ(s.group, EntityGroup::Geometry);
    EXPECT_TRUE(s.reads & kVertexContext);
    EXPECT_TRUE(s.reads & kMaterialContext);
    EXPECT_TRUE(s.reads & kTransformContext);
    EXPECT_TRUE(s.writes & kGeometryOutput);
  }
  EXPECT_TRUE(entity_spec(Entity::Transform).writes & kObjectContext);  // arrays push objects
}

TEST(TransformOptions, AllOptionsWithOperandCounts) {
  struct Expect {
    const char* word;
    int operands;
    ArgType type;
  };
  const Expect expected[] = {
      {"-t", 3, ArgType::Float},   {"-rx", 1, ArgType::Float}, {"-ry", 1, ArgType::Float},
      {"-rz", 1, ArgType::Float},  {"-s", 1, ArgType::Float},  {"-mx", 0, ArgType::Float},
      {"-my", 0, ArgType::Float},  {"-mz", 0, ArgType::Float}, {"-i", 1, ArgType::Integer},
      {"-a", 1, ArgType::Integer}, {"-m", 1, ArgType::Float}};
  ASSERT_EQ(transform_options().size(), std::size(expected));
  for (const Expect& e : expected) {
    const auto o = find_transform_option(e.word);
    ASSERT_TRUE(o) << e.word;
    EXPECT_EQ(transform_option_spec(*o).operands, e.operands) << e.word;
    EXPECT_EQ(transform_option_spec(*o).operand_type, e.type) << e.word;
  }
  for (const char* w : {"-rxx", "-r", "-q", "t", "--t", "-", "-T", "-sx"})
    EXPECT_FALSE(find_transform_option(w)) << w;
}

}  // namespace
}  // namespace mgf::syntax
