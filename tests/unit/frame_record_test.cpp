// FrameRecord (common/lesson/step.h): a step's record of a frame, held in place; what Measured::drawn<T>() reads.
#include <gtest/gtest.h>

#include <memory>

#include "common/lesson/step.h"

using namespace cglab;

namespace {
struct ViewHeight {
  int height = 0;
};
}  // namespace

TEST(FrameRecord, GivesItsValueOnlyAsItsOwnType) {
  const FrameRecord none = FrameRecord(), view = ViewHeight{720};
  EXPECT_EQ(none.get<ViewHeight>(), nullptr);
  ASSERT_NE(view.get<ViewHeight>(), nullptr);
  EXPECT_EQ(view.get<ViewHeight>()->height, 720);
  EXPECT_EQ(view.get<int>(), nullptr);
  const Measured measured(view);
  ASSERT_NE(measured.drawn<ViewHeight>(), nullptr);
  EXPECT_EQ(measured.drawn<ViewHeight>()->height, 720);
}

// A record that holds a shared_ptr shares it with its copies and lets it go with the last of them.
TEST(FrameRecord, CopiesShareTheValueAndTheLastOneReleasesIt) {
  auto text = std::make_shared<const std::string>("403×344 texels");
  {
    FrameRecord a = text;
    EXPECT_EQ(text.use_count(), 2);
    FrameRecord b = a, c;
    c = b;
    EXPECT_EQ(text.use_count(), 4);
    c = FrameRecord(ViewHeight{1});  // another value over it: the pointer it held is released
    EXPECT_EQ(text.use_count(), 3);
    EXPECT_EQ(**b.get<std::shared_ptr<const std::string>>(), "403×344 texels");
  }
  EXPECT_EQ(text.use_count(), 1);
}
