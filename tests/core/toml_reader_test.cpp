#include "core/toml_reader.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace iamatree {

enum class Fruit { Apple, Pear };
inline constexpr EnumName<Fruit> kFruitNames[] = {
    {Fruit::Apple, "apple"}, {Fruit::Pear, "pear"}, {Fruit::Pear, "poire", kAlias}};
constexpr std::span<const EnumName<Fruit>> enum_names(Fruit) { return kFruitNames; }

TEST(TomlReader, ChoiceReadsAClosedVocabularyFromItsNameTable) {
    auto doc = parse_toml_string("a = \"pear\"\nb = \"poire\"\nc = \"fig\"\n", "f.toml");
    auto root = doc.root();
    EXPECT_EQ(root.choice("a", Fruit::Apple), Fruit::Pear);
    EXPECT_EQ(root.choice("b", Fruit::Apple), Fruit::Pear);   // alias
    EXPECT_EQ(root.choice("z", Fruit::Apple), Fruit::Apple);  // missing: the default
    try {
        root.choice("c", Fruit::Apple);
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().line, 3);
        EXPECT_NE(std::string(e.what()).find("expected one of: apple, pear"), std::string::npos)
            << e.what();
    }
}

TEST(TomlReader, ReadsTypedValues) {
    auto doc =
        parse_toml_string("a = 1\nb = 2.5\nc = \"x\"\nv = [1, 2, 3]\n[t]\nk = true\n", "s.toml");
    auto root = doc.root();
    EXPECT_EQ(root.number("a", 0), 1.0);
    EXPECT_EQ(root.number("b", 0), 2.5);
    EXPECT_EQ(root.string("c", ""), "x");
    EXPECT_EQ(root.vec3("v", Vec3(0)), Vec3(1, 2, 3));
    EXPECT_EQ(root.number("missing", 7), 7.0);
    auto t = root.required_table("t");
    EXPECT_TRUE(t.boolean("k", false));
    t.reject_unknown();
    root.reject_unknown();
}

TEST(TomlReader, UnknownKeyReportsFileAndLine) {
    auto doc = parse_toml_string("a = 1\n\nspp_typo = 3\n", "s.toml");
    auto root = doc.root();
    root.number("a", 0);
    try {
        root.reject_unknown();
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().line, 3);
        EXPECT_NE(std::string(e.what()).find("spp_typo"), std::string::npos);
    }
}

TEST(TomlReader, RangeTypeAndSyntaxErrors) {
    auto doc = parse_toml_string("a = 5\ns = 3\n", "s.toml");
    auto root = doc.root();
    EXPECT_THROW(root.number("a", 0, 0, 1), Error);
    EXPECT_THROW(root.string("s", ""), Error);
    EXPECT_THROW(root.choice("s", Fruit::Apple), Error);  // not a string
    try {
        parse_toml_string("a = \n", "bad.toml");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().file, "bad.toml");
        EXPECT_EQ(e.loc().line, 1);
    }
}

}  // namespace iamatree
