#include "rayset/core/attributes.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace rayset
