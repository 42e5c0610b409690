// The viewer's events files (view/view_events.h): compound actions expand to the frames the
// documentation promises; mistakes are reported with their line.
#include <gtest/gtest.h>

#include <sstream>

#include "view/view_events.h"
#include "renderer/error.h"

namespace tcvol {
namespace {

using K = ViewEvent::Kind;

ViewScript parse(const std::string& text) {
  std::istringstream in(text);
  return ViewScript::parse(in, "ev");
}

TEST(ViewEvents, ClickIsMovePressRelease) {
  const ViewScript s = parse("# comment\n5 click right @tracker.pad 0.25 0.75\n");
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_EQ(s.events[0].kind, K::Move);
  EXPECT_EQ(s.events[0].frame, 5);
  EXPECT_EQ(s.events[0].pos.widget, "tracker.pad");
  EXPECT_DOUBLE_EQ(s.events[0].pos.x, 0.25);
  EXPECT_DOUBLE_EQ(s.events[0].pos.y, 0.75);
  EXPECT_EQ(s.events[1].kind, K::Down);
  EXPECT_EQ(s.events[1].frame, 6);
  EXPECT_EQ(s.events[1].button, 1);
  EXPECT_EQ(s.events[2].kind, K::Up);
  EXPECT_EQ(s.events[2].frame, 7);
  EXPECT_EQ(s.lastFrame(), 7);
}

TEST(ViewEvents, DragInterpolatesInTheStartsCoordinates) {
  const ViewScript s = parse("2 drag middle 100 50 200 150 4\n");
  ASSERT_EQ(s.events.size(), 7u);  // move, down, 4 moves, up
  EXPECT_EQ(s.events[1].kind, K::Down);
  EXPECT_EQ(s.events[1].button, 2);
  EXPECT_EQ(s.events[1].frame, 3);
  EXPECT_DOUBLE_EQ(s.events[2].pos.x, 125);
  EXPECT_DOUBLE_EQ(s.events[5].pos.x, 200);
  EXPECT_DOUBLE_EQ(s.events[5].pos.y, 150);
  EXPECT_TRUE(s.events[5].pos.widget.empty());
  EXPECT_EQ(s.events[6].kind, K::Up);
  EXPECT_EQ(s.events[6].frame, 8);
  const ViewScript w = parse("2 drag @tf.canvas 0.1 0.2 0.9 0.2\n");
  EXPECT_EQ(w.events.size(), 13u);  // default 10 steps
  EXPECT_EQ(w.events[11].pos.widget, "tf.canvas");
  EXPECT_DOUBLE_EQ(w.events[11].pos.x, 0.9);
}

// MOD+BUTTON holds the modifiers from the press to the release (a Ctrl+drag).
TEST(ViewEvents, ADragCanHoldModifiers) {
  const ViewScript s = parse("2 drag ctrl+shift+left @view 0.5 0.5 0.5 0.4 2\n");
  ASSERT_EQ(s.events.size(), 5u);
  EXPECT_EQ(s.events[1].kind, K::Down);
  EXPECT_EQ(s.events[1].button, 0);
  EXPECT_EQ(s.events[1].mods, 3);
  EXPECT_EQ(s.events[4].kind, K::Up);
  EXPECT_EQ(s.events[4].mods, 3);
  EXPECT_EQ(parse("2 drag right 1 1 2 2\n").events[1].mods, 0);
  EXPECT_THROW(parse("2 drag ctrl+ 1 1 2 2\n"), Error);
  EXPECT_THROW(parse("2 drag ctrl+up 1 1 2 2\n"), Error);
  EXPECT_THROW(parse("2 drag meta+left 1 1 2 2\n"), Error);
}

TEST(ViewEvents, KeysTextWheelScreenshotQuit) {
  const ViewScript s = parse("3 key ctrl+A\n4 type \"a # b\"\n5 wheel -2 1\n6 screenshot \"x y.png\"\n7 quit\n");
  ASSERT_EQ(s.events.size(), 6u);
  EXPECT_EQ(s.events[0].kind, K::KeyDown);
  EXPECT_EQ(s.events[0].key, 65);
  EXPECT_EQ(s.events[0].mods, 2);
  EXPECT_EQ(s.events[1].kind, K::KeyUp);
  EXPECT_EQ(s.events[1].frame, 4);
  EXPECT_EQ(s.events[2].kind, K::Text);
  EXPECT_EQ(s.events[2].text, "a # b");  // '#' inside quotes is text
  EXPECT_EQ(s.events[3].kind, K::Wheel);
  EXPECT_DOUBLE_EQ(s.events[3].wheelY, -2);
  EXPECT_DOUBLE_EQ(s.events[3].wheelX, 1);
  EXPECT_EQ(s.events[4].text, "x y.png");
  EXPECT_EQ(s.events[5].kind, K::Quit);
}

TEST(ViewEvents, Resize) {
  const ViewScript s = parse("4 resize 640 480\n");
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].kind, K::Resize);
  EXPECT_EQ(s.events[0].width, 640);
  EXPECT_EQ(s.events[0].height, 480);
}

TEST(ViewEvents, SortedByFrameStableWithinAFrame) {
  const ViewScript s = parse("9 quit\n1 move 1 1\n1 down\n");
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_EQ(s.events[0].kind, K::Move);
  EXPECT_EQ(s.events[1].kind, K::Down);
  EXPECT_EQ(s.events[2].kind, K::Quit);
}

TEST(ViewEvents, KeyNames) {
  EXPECT_EQ(keyCode("F1"), 290);
  EXPECT_EQ(keyCode("enter"), 257);
  EXPECT_EQ(keyCode("Escape"), 256);
  EXPECT_EQ(keyCode("9"), 57);
  EXPECT_EQ(keyCode("f13"), -1);
  EXPECT_EQ(keyCode("nokey"), -1);
}

TEST(ViewEvents, ErrorsNameTheLine) {
  for (const char* bad : {"x move 1 1", "-1 quit", "1.5 quit", "1 jump", "1 move 1", "1 move @ 0 0", "1 move @w 0",
                          "1 key nokey", "1 key meta+a", "1 type", "1 drag 0 0 1", "1 drag 0 0 1 1 0", "1 quit now",
                          "1 click sideways 0 0", "1 resize 10 10", "1 resize 640"}) {
    try {
      parse(std::string("1 quit\n") + bad + "\n");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("ev:2:"), std::string::npos) << bad << ": " << e.what();
    }
  }
  EXPECT_THROW(ViewScript::load("/nonexistent.events"), Error);
}

// Numbers from the file stop at the boundary: NaN, Inf and absurd values (a NaN wheel made
// the pose NaN, a -1e8 horizontal wheel tripped an ImGui assertion).
TEST(ViewEvents, WaitNamesAStateAndSteadyItsFrames) {
  const ViewScript s = parse("3 wait levels\n4 wait idle\n5 wait steady 5\n");
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_EQ(s.events[0].kind, ViewEvent::Kind::Wait);
  EXPECT_EQ(s.events[0].text, "levels");
  EXPECT_EQ(s.events[1].text, "idle");
  EXPECT_EQ(s.events[2].text, "steady");
  EXPECT_EQ(s.events[2].count, 5);
  EXPECT_EQ(s.events[2].frame, 5);
  for (const char* bad : {"1 wait", "1 wait soon", "1 wait steady", "1 wait steady 0", "1 wait steady 1.5",
                          "1 wait steady nan", "1 wait steady 1001", "1 wait idle 3"}) {
    try {
      parse(std::string("1 quit\n") + bad + "\n");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("ev:2:"), std::string::npos) << bad << ": " << e.what();
    }
  }
}

TEST(ViewEvents, NonFiniteAndAbsurdNumbersAreRefused) {
  for (const char* bad : {"1 wheel nan", "1 wheel 1 nan", "1 wheel inf", "1 wheel 0 -1e8", "1 wheel 1000", "1 move nan 3",
                          "1 move 1e300 0", "1 move @view inf 0.5", "1 drag 0 0 nan 1", "nan quit", "inf quit",
                          "1e7 quit", "1000001 quit"}) {
    try {
      parse(std::string("1 quit\n") + bad + "\n");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("ev:2:"), std::string::npos) << bad << ": " << e.what();
    }
  }
  EXPECT_NO_THROW(parse("1000000 quit\n"));
  EXPECT_NO_THROW(parse("1 wheel -100 100\n"));
}

TEST(ViewEvents, MessagesAreClearAndEscaped) {
  auto message = [](const std::string& text) {
    try {
      parse(text);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string key = message("0 key f99999999999\n");
  EXPECT_NE(key.find("unknown key 'f99999999999'"), std::string::npos) << key;  // not "stoi"
  const std::string frame = message("1e7 quit\n");
  EXPECT_NE(frame.find("[0, 1000000], got 1e+07"), std::string::npos) << frame;
  const std::string ctrl = message("0 \x1b]0;owned\x07 1 2\n");
  EXPECT_EQ(ctrl.find('\x1b'), std::string::npos) << ctrl;
  EXPECT_NE(ctrl.find("\\x1b]0;owned\\x07"), std::string::npos) << ctrl;
  const std::string line = message(std::string(10000, ' ') + "1 quit\n");
  EXPECT_NE(line.find("line longer than 4096 bytes"), std::string::npos) << line;
}

}  // namespace
}  // namespace tcvol
