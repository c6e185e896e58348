#include "oasis/base/enum_text.h"

#include <gtest/gtest.h>

namespace oasis {
namespace {

enum class Fruit { kApple, kPear, kPlum };
constexpr EnumName<Fruit> kFruitNames[] = {
    {Fruit::kApple, "apple"}, {Fruit::kPear, "pear"}, {Fruit::kPlum, "plum"}};

TEST(EnumTextTest, NamesAndParsesRoundTrip) {
  for (const Fruit fruit : {Fruit::kApple, Fruit::kPear, Fruit::kPlum}) {
    const StatusOr<Fruit> parsed = ParseEnum(kFruitNames, NameOf(kFruitNames, fruit), "fruit");
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, fruit);
  }
  EXPECT_STREQ(NameOf(kFruitNames, static_cast<Fruit>(7)), "unknown");
}

TEST(EnumTextTest, AnUnknownNameListsTheNames) {
  const StatusOr<Fruit> parsed = ParseEnum(kFruitNames, "Pear", "fruit");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(parsed.status().message(), "fruit must be apple, pear or plum, got 'Pear'");
  EXPECT_EQ(NameList(kFruitNames), "apple, pear or plum");
}

}  // namespace
}  // namespace oasis
