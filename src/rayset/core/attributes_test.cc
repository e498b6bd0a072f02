#include "rayset/core/attributes.h"

#include <gtest/gtest.h>

#include <string>

#include "rayset/core/error.h"

namespace rayset {
namespace {

TEST(AttributeStoreTest, ChannelsOfAnyWidthPerSample) {
  AttributeStore store(10);
  store.Add(channel::kColor, 3, 0.5f);
  store.Add(channel::kDepth, 1);
  store.Get(channel::kColor).at(4)[2] = 1.f;
  EXPECT_EQ(store.Get(channel::kColor).values.size(), 30u);
  EXPECT_EQ(store.Get(channel::kColor).values[14], 1.f);
  EXPECT_EQ(store.Get(channel::kColor).values[13], 0.5f);
  EXPECT_TRUE(store.Has(channel::kDepth));
  EXPECT_FALSE(store.Has(channel::kNormal));
  EXPECT_THROW(store.Get(channel::kNormal), InputError);
  EXPECT_THROW(store.Add(channel::kDepth, 1), InputError);
}

// A channel taken before further Adds is the same channel afterwards (no reallocation moves it).
TEST(AttributeStoreTest, ChannelReferencesSurviveLaterAdds) {
  AttributeStore store(4);
  AttributeChannel& color = store.Add(channel::kColor, 3);
  const float* color_values = color.values.data();
  for (int i = 0; i < 64; ++i) store.Add("extra_" + std::to_string(i), 1);
  EXPECT_EQ(&store.Get(channel::kColor), &color);
  EXPECT_EQ(color.values.data(), color_values);
  color.at(3)[2] = 7.f;
  EXPECT_EQ(store.Get(channel::kColor).values[11], 7.f);
  EXPECT_EQ(store.channels().size(), 65u);
}

}  // namespace
}  // namespace rayset
