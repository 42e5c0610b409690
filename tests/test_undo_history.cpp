// Undo and redo of camera and TF edits (view/undo_history.h), and in the viewer: Ctrl+Z
// restores the TF after a point was added, Ctrl+Shift+Z brings it back.
#include <gtest/gtest.h>

#include "tests/viewer_run.h"
#include "view/undo_history.h"

namespace tcvol {
namespace {

UndoState state(double azimuth, double v) {
  UndoState s;
  s.camera.azimuth = azimuth;
  s.tf = {{0, 0, 0, 0, 0}, {v, 1, 1, 1, 0.5}, {1, 1, 1, 1, 1}};
  return s;
}

TEST(UndoHistory, StepsBackAndForthAndDropsRedoOnANewEdit) {
  UndoHistory h;
  EXPECT_FALSE(h.undo());
  h.record(state(0, 0.5));
  h.record(state(0, 0.5));  // unchanged: no step
  EXPECT_EQ(h.size(), 1u);
  h.record(state(10, 0.5));
  h.record(state(10, 0.7));
  auto u = h.undo();
  ASSERT_TRUE(u);
  EXPECT_TRUE(sameUndoState(*u, state(10, 0.5)));
  u = h.undo();
  ASSERT_TRUE(u);
  EXPECT_TRUE(sameUndoState(*u, state(0, 0.5)));
  EXPECT_FALSE(h.undo());
  auto r = h.redo();
  ASSERT_TRUE(r);
  EXPECT_TRUE(sameUndoState(*r, state(10, 0.5)));
  h.record(state(20, 0.5));  // a new edit: the old redo step is gone
  EXPECT_FALSE(h.redo());
  EXPECT_EQ(h.size(), 3u);
}

TEST(UndoHistory, KeepsAtMostItsCapacity) {
  UndoHistory h(3);
  for (int i = 0; i < 10; ++i) h.record(state(i, 0.5));
  EXPECT_EQ(h.size(), 3u);
  EXPECT_TRUE(h.undo());
  EXPECT_TRUE(h.undo());
  EXPECT_FALSE(h.undo());
}

#ifdef TCVOL_HAVE_UI
TEST(UndoHistory, CtrlZRestoresTheTfInTheViewer) {
  const std::string add = "2 click @tab.tf 0.5 0.5\n6 click @tf.canvas 0.55 0.1\n10 move @view 0.5 0.5\n";
  const test::ViewRun base = test::runView("view-undo-base", "", "--frames 3");
  const test::ViewRun added = test::runView("view-undo-added", add + "12 move 0 0\n");
  const test::ViewRun undone = test::runView("view-undo", add + "12 key ctrl+z\n16 move 0 0\n");
  const test::ViewRun redone = test::runView("view-redo", add + "12 key ctrl+z\n16 key ctrl+shift+z\n20 move 0 0\n");
  ASSERT_EQ(base.rc, 0) << base.log;
  ASSERT_EQ(added.rc, 0) << added.log;
  ASSERT_EQ(undone.rc, 0) << undone.log;
  ASSERT_EQ(redone.rc, 0) << redone.log;
  ASSERT_EQ(added.state["tf"].size(), base.state["tf"].size() + 1);
  EXPECT_EQ(undone.state["tf"], base.state["tf"]);
  EXPECT_EQ(redone.state["tf"], added.state["tf"]);
}
#endif

}  // namespace
}  // namespace tcvol
