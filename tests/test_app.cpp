// The painting app, driven as a user would: synthetic SDL mouse, finger and key events go
// through the app's real event loop (SDL's offscreen video driver: a real Mesa GL context,
// no display), and the tests check what the painting holds afterwards.
#include "app/app.h"
#include "app/app_args.h"
#include "app/pointer_input.h"
#include "app/sim_thread.h"
#include "app/termination.h"
#include "io/painting_file.h"
#include "io/recovery.h"
#include "model/ink.h"
#include "replay/replay.h"
#include "sim/history.h"
#include "sim/tilt.h"
#include "support/sdl_events.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>
#include <thread>
#include <utility>
#include <vector>

namespace wp {
namespace {

using test::P;
using test::TempDir;

// Distance from p to the segment a-b.
double toSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

class AppTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A real GL context without a display: SDL's offscreen driver makes an EGL one on Mesa.
    ::setenv("SDL_VIDEODRIVER", "offscreen", 1);
    std::string error;
    ASSERT_TRUE(window_.open("test", 1280, 800, error)) << error;
    options_.playing = false;       // steps only when a test asks: exact, repeatable results
    options_.waitWhenIdle = false;  // every frame() runs at once
    options_.recoveryFolder = recovery_.path().string();  // never the user's own autosaves
    options_.settingsFile = (recovery_.path() / "settings.json").string();  // nor settings
    app_.emplace(window_, options_);
  }
  void TearDown() override {
    app_.reset();
    window_.close();
  }

  App& app() { return *app_; }

  TempDir recovery_;
  AppOptions options_;

  // Starts on a new, empty painting that saves to `file`.
  // The view at zoom 1, so canvas points land on whole screen points: exact positions.
  // Strokes go between the panels (x 450 to 950 at zoom 1), where a user can paint.
  void startEmpty(const std::string& file) {
    app().start(file);
    app().view() = ViewSettings{};
    frames(2);
  }

  // One frame; `mouse` places ImGui's mouse (it does not follow pushed events), `down`
  // holds its `button` (0 left, 1 right).
  void frame(std::optional<ImVec2> mouse = std::nullopt, bool down = false, int button = 0) {
    app().processEvents();
    app().beginFrame();
    if (mouse) {
      ImGuiIO& io = ImGui::GetIO();
      io.MousePos = *mouse;
      io.MouseDown[button] = down;
    }
    app().endFrame();
  }
  // A click at screen point `at` (on a panel, the tool bar, a menu) as both see it: SDL's
  // press and release for the app, ImGui's mouse for the panels.
  void click(const ImVec2& at, int button = 0) {
    const Vec2 c = screenToCanvas(app().view(), app().screen(), Vec2(at.x, at.y));
    frames(2, at);
    if (button == 0) mouseButton(SDL_MOUSEBUTTONDOWN, c);
    frame(at, true, button);
    if (button == 0) mouseButton(SDL_MOUSEBUTTONUP, c);
    frame(at, false, button);
    frames(2, at);
  }
  static ImVec2 centreOf(const ScreenRect& r) {
    return ImVec2(static_cast<float>((r.x0 + r.x1) * 0.5), static_cast<float>((r.y0 + r.y1) * 0.5));
  }
  void frames(int n, std::optional<ImVec2> mouse = std::nullopt) {
    for (int i = 0; i < n; ++i) frame(mouse);
  }

  Vec2 screenOf(const Vec2& canvas) { return canvasToScreen(app().view(), app().screen(), canvas); }

  void push(SDL_Event e) { ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError(); }

  Uint32 windowId() const { return SDL_GetWindowID(window_.sdl()); }
  void mouseButton(Uint32 type, const Vec2& canvas, Uint32 which = 0) {
    push(events::mouseButton(windowId(), type, screenOf(canvas), SDL_BUTTON_LEFT, which));
  }
  // `buttons`: the buttons held during the move, as SDL reports them.
  void mouseMotion(const Vec2& canvas, Uint32 which = 0, Uint32 buttons = SDL_BUTTON_LMASK) {
    push(events::mouseMotion(windowId(), screenOf(canvas), buttons, which));
  }
  void finger(Uint32 type, SDL_FingerID id, const Vec2& canvas, SDL_TouchID touch = 1,
              float pressure = 1) {
    const ScreenSize size = app().screen();
    push(events::finger(windowId(), type, id, screenOf(canvas), size.width, size.height, touch,
                        pressure));
  }
  void windowEvent(SDL_WindowEventID what) { push(events::windowEvent(windowId(), what)); }
  void keyEvent(Uint32 type, SDL_Keycode sym, Uint16 mod = 0) {
    push(events::key(windowId(), type, sym, mod));
  }
  void typeText(const std::string& text) {
    ASSERT_LT(text.size(), sizeof(SDL_TextInputEvent::text));
    push(events::text(windowId(), text));
  }
  // The mouse wheel turned `notches` clicks (positive away from the user) with the pointer
  // at `canvas`, or a touchpad's scroll of `precise` notches (a fraction, with no whole
  // click), as SDL reports them: the pointer's move there (no button held), then the wheel.
  void wheel(const Vec2& canvas, int notches, std::optional<float> precise = std::nullopt) {
    mouseMotion(canvas, 0, 0);
    push(events::wheel(windowId(), screenOf(canvas), notches,
                       precise ? *precise : static_cast<float>(notches)));
  }
  void key(SDL_Keycode sym, Uint16 mod) {
    keyEvent(SDL_KEYDOWN, sym, mod);
    keyEvent(SDL_KEYUP, sym, mod);
  }
  // A key held down for a frame: ImGui 1.86 reads the keys' state once a frame.
  void holdKey(SDL_Keycode sym) {
    keyEvent(SDL_KEYDOWN, sym);
    frame();
    keyEvent(SDL_KEYUP, sym);
    frames(2);
  }

  // The left button held at `canvas` for `seconds` of real time, a frame every 20 ms (the
  // dropper's drop grows with the time held).
  void holdButton(const Vec2& canvas, double seconds) {
    mouseButton(SDL_MOUSEBUTTONDOWN, canvas);
    frame();
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      frame();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    mouseButton(SDL_MOUSEBUTTONUP, canvas);
    frame();
  }

  // A mouse drag from a to b in `moves` motion events, one frame each.
  void drag(const Vec2& a, const Vec2& b, int moves) {
    mouseButton(SDL_MOUSEBUTTONDOWN, a);
    frame();
    for (int i = 1; i <= moves; ++i) {
      mouseMotion(a + (b - a) * (static_cast<double>(i) / moves));
      frame();
    }
    mouseButton(SDL_MOUSEBUTTONUP, b);
    frame();
    app().sim().waitIdle();
  }

  // Runs frames until the autosaver has written its file (a finished stroke saves soon).
  bool waitForAutosave() {
    for (int i = 0; i < 300 && !std::filesystem::exists(app().autosaver().path()); ++i) {
      frame();
      SDL_Delay(10);
      app().autosaver().flush();
    }
    return std::filesystem::exists(app().autosaver().path());
  }

  // Particles within the brush (and a little) of the segment a-b.
  std::size_t waterNear(const Vec2& a, const Vec2& b) {
    std::size_t count = 0;
    for (const Vec2& p : water().position) count += toSegment(p, a, b) <= app().brush().radius + 2;
    return count;
  }
  // A mouse stroke on open canvas: pressed at a in the frame that the pointer arrives there
  // (as a quick hand does), then moved towards b over `moves` frames; the button stays down.
  void pressAndMove(const Vec2& a, const Vec2& b, int moves) {
    mouseMotion(a, 0, 0);
    mouseButton(SDL_MOUSEBUTTONDOWN, a);
    frame();
    for (int i = 1; i <= moves; ++i) {
      mouseMotion(a + (b - a) * (static_cast<double>(i) / moves));
      frame();
    }
  }

  // A mouse stroke and a finger's stroke under way: from (500, 300) and (500, 600) to x 600.
  void strokeWithMouseAndFinger(SDL_FingerID id) {
    pressAndMove(Vec2(500, 300), Vec2(600, 300), 3);
    finger(SDL_FINGERDOWN, id, Vec2(500, 600));
    frame();
    finger(SDL_FINGERMOTION, id, Vec2(600, 600));
    frame();
  }
  // Both go on to x 800 and lift there; checks that they painted nothing past x 600.
  void moveOnAndExpectNoPaint(SDL_FingerID id, const std::string& why) {
    for (int i = 1; i <= 4; ++i) {
      mouseMotion(Vec2(600 + 50 * i, 300));
      finger(SDL_FINGERMOTION, id, Vec2(600 + 50 * i, 600));
      frame();
    }
    mouseButton(SDL_MOUSEBUTTONUP, Vec2(800, 300));
    finger(SDL_FINGERUP, id, Vec2(800, 600));
    frame();
    const double past = 600 + 2 * app().brush().radius + 10;  // beyond what was painted
    EXPECT_GT(waterNear(Vec2(500, 300), Vec2(600, 300)), 0u) << "kept what it painted";
    EXPECT_GT(waterNear(Vec2(500, 600), Vec2(600, 600)), 0u);
    EXPECT_EQ(waterNear(Vec2(past, 300), Vec2(800, 300)), 0u) << "the mouse painted " << why;
    EXPECT_EQ(waterNear(Vec2(past, 600), Vec2(800, 600)), 0u) << "the finger painted " << why;
  }
  // A stroke from (500, 300) leaves the window at the top, and the pointer comes back at
  // (700, 400) and moves on to (790, 400) with `buttons` held.
  void leaveAndComeBack(Uint32 buttons) {
    pressAndMove(Vec2(500, 300), Vec2(600, 300), 3);
    mouseMotion(Vec2(600, -40));
    windowEvent(SDL_WINDOWEVENT_LEAVE);
    frame();
    windowEvent(SDL_WINDOWEVENT_ENTER);
    for (int i = 0; i <= 3; ++i) {
      mouseMotion(Vec2(700 + 30 * i, 400), 0, buttons);
      frame();
    }
  }
  // The next stroke on open canvas paints, and is undo step `undoSteps`.
  void expectTheNextStrokePaints(std::size_t undoSteps) {
    const std::size_t before = water().size();
    pressAndMove(Vec2(500, 450), Vec2(700, 450), 3);
    mouseButton(SDL_MOUSEBUTTONUP, Vec2(700, 450));
    frame();
    EXPECT_GT(water().size(), before) << "the next stroke painted";
    EXPECT_EQ(app().session().undo.undoCount(), undoSteps);
  }

  const Particles& water() {
    app().sim().waitIdle();
    state_ = app().sim().current();
    return state_->water;
  }

  TempDir dir_;
  Window window_;
  std::optional<App> app_;
  std::shared_ptr<const SimState> state_;
};

TEST_F(AppTest, PaintStrokeAddsWaterAlongItsPath) {
  startEmpty(dir_.file("p.json"));
  ASSERT_EQ(app().brush().tool, Tool::Paint);  // the default tool
  const Vec2 a(450, 400), b(850, 420);
  drag(a, b, 10);
  const Particles& w = water();
  ASSERT_GT(w.size(), 100u);
  double minX = 1e9, maxX = -1e9;
  for (const Vec2& p : w.position) {
    EXPECT_LE(toSegment(p, a, b), app().brush().radius + 1e-6);
    minX = std::min(minX, p.x());
    maxX = std::max(maxX, p.x());
  }
  EXPECT_LT(minX, a.x());  // from one end of the stroke to the other
  EXPECT_GT(maxX, b.x());
  EXPECT_TRUE(app().session().dirty);
}

TEST_F(AppTest, PaintReleasesTheSameWaterWhateverThePointerSpeed) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(850, 300), 2);  // a fast drag: two motion events
  const std::size_t fast = water().size();
  drag(Vec2(450, 500), Vec2(850, 500), 40);  // a slow one
  const std::size_t slow = water().size() - fast;
  EXPECT_GT(fast, 100u);
  EXPECT_EQ(fast, slow);
}

TEST_F(AppTest, FlowSetsHowMuchWaterAStrokeReleases) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(850, 300), 10);
  const std::size_t normal = water().size();
  app().brush().flow = 4.0;
  drag(Vec2(450, 500), Vec2(850, 500), 10);
  EXPECT_GT(water().size() - normal, 3 * normal);
}

TEST_F(AppTest, PushMovesWaterOutOfTheBrush) {
  const std::string file = dir_.file("drops.json");
  Document d;
  d.painting.water = test::makeWater({{500, 400, 0}, {600, 402, 1}, {700, 398, 2}, {1000, 700, 3}});
  std::string error;
  ASSERT_TRUE(saveDocument(file, d, error)) << error;
  app().start(file);
  app().view() = ViewSettings{};  // zoom 1: canvas points are screen points
  frames(2);
  app().brush().tool = Tool::Push;
  app().brush().radius = 20;
  const Vec2 a(450, 400), b(750, 400);
  drag(a, b, 30);
  const Particles& w = water();
  ASSERT_EQ(w.size(), 4u);
  // S11, S14: out to the rim of every sample. Samples are r/4 apart, so between two of them
  // the swept band is r·cos(asin(1/8)) wide.
  const double band = 20 * std::cos(std::asin(0.125));
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_GE(toSegment(w.position[i], a, b), band - 1e-9) << i;
  }
  EXPECT_EQ(w.position[3], Vec2(1000, 700));  // far away: untouched (S10)
}

TEST_F(AppTest, EraseRemovesTheWaterUnderTheBrush) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 450), Vec2(950, 450), 20);
  const std::size_t painted = water().size();
  app().brush().tool = Tool::Erase;
  app().brush().radius = 40;
  drag(Vec2(700, 350), Vec2(700, 550), 10);
  const Particles& w = water();
  EXPECT_LT(w.size(), painted);
  EXPECT_GT(w.size(), painted / 3);
  for (const Vec2& p : w.position) EXPECT_GE(std::abs(p.x() - 700), 40 - 1e-9);
}

// The dropper (4): a drop laid as a compact disc, one particle at a quick click,
// larger the longer the button is held, up to the brush's disc (dropCount).
TEST_F(AppTest, TheDroppersDropGrowsWithTheTimeHeldUpToItsCap) {
  startEmpty(dir_.file("p.json"));
  key(SDLK_4, 0);
  frame();
  ASSERT_EQ(app().brush().tool, Tool::Dropper);
  const Params params = app().sim().current()->params;
  const std::size_t cap = dropCount(1e9, app().brush(), params);
  EXPECT_EQ(cap, 28u) << "radius 12, lattice 4: floor(pi * 144 / 16)";
  auto hold = [&](const Vec2& at, double seconds) {
    const std::size_t before = water().size();
    holdButton(at, seconds);
    return water().size() - before;
  };
  const std::size_t quick = hold(Vec2(500, 300), 0);
  const std::size_t middling = hold(Vec2(700, 300), 0.6);
  const std::size_t held = hold(Vec2(600, 500), kDropGrowSeconds + 0.5);
  EXPECT_LE(quick, 4u);
  EXPECT_GT(middling, quick);
  EXPECT_LT(middling, cap);
  EXPECT_EQ(held, cap);
  // The long one's particles: the dropper's disc about where it was pressed, on the
  // samples' grid of 1/16 unit.
  const Particles& w = water();
  const std::vector<Vec2> expected = dropPoints(Vec2(600, 500), cap, params);
  ASSERT_GE(w.size(), cap);
  for (std::size_t i = 0; i < cap; ++i) {
    const Vec2 onGrid(std::round(expected[i].x() * 16) / 16, std::round(expected[i].y() * 16) / 16);
    EXPECT_EQ(w.position[w.size() - cap + i], onGrid) << i;
  }
  EXPECT_EQ(app().session().undo.undoCount(), 3u) << "each drop one undo step";
}

// The needle (5): dragged out of a drop, it draws the water under it along.
TEST_F(AppTest, TheNeedleDrawsWaterOutOfADrop) {
  startEmpty(dir_.file("p.json"));
  app().brush().tool = Tool::Dropper;
  mouseButton(SDL_MOUSEBUTTONDOWN, Vec2(600, 400));
  frame();
  std::this_thread::sleep_for(std::chrono::duration<double>(kDropGrowSeconds + 0.2));
  mouseButton(SDL_MOUSEBUTTONUP, Vec2(600, 400));
  frame();
  app().sim().requestSteps(20);  // the drop settles into one body
  const Particles drop = water();
  ASSERT_GT(drop.size(), 20u);
  ASSERT_EQ(std::set<RegionId>(drop.region.begin(), drop.region.end()).size(), 1u);
  key(SDLK_5, 0);
  frame();
  app().brush().radius = 8;  // it holds 12 drops (needleCapacity), under half of the drop
  // From inside the drop out to the right at an artist's speed: 8 canvas units a step of
  // the simulation (160 a second as it plays).
  const Vec2 a(600, 400), b(680, 400);
  mouseButton(SDL_MOUSEBUTTONDOWN, a);
  frame();
  for (int i = 1; i <= 10; ++i) {
    mouseMotion(a + (b - a) * (i / 10.0));
    frame();
    app().sim().requestSteps(1);
  }
  mouseButton(SDL_MOUSEBUTTONUP, b);
  frame();
  const Particles pulled = water();
  ASSERT_EQ(pulled.size(), drop.size()) << "the needle neither adds nor removes water";
  // Recorded as pulls, which replay to the same water.
  PaintingHistory history;
  app().sim().current(history);
  Replay replay(history);
  replay.runToEnd();
  EXPECT_TRUE(test::sameBits(replay.water(), pulled));
  // Left to flow, the water drawn out lies along the way: a line, not only a drop moved.
  app().sim().requestSteps(30);
  const Particles& flowed = water();
  std::size_t onTheWay = 0;
  double reach = 0;
  for (const Vec2& p : flowed.position) {
    onTheWay += p.x() > 625 && p.x() < 655 && std::abs(p.y() - 400) < 4;
    reach = std::max(reach, p.x());
  }
  EXPECT_GE(onTheWay, 4u) << "a line along the middle of the way";
  // The drop's rim is at about 610. How far the line reaches depends on which steps the
  // needle's moves fell in (requestSteps(1) does not wait for its step): 652 to 662 seen,
  // 649.9 under the sanitizers.
  EXPECT_GT(reach, 640) << "drawn out towards the needle: " << reach;
  // The drop stays where it was, less what the needle held: drawn out, not carried off.
  std::size_t stayed = 0;
  for (const Vec2& p : flowed.position) stayed += (p - Vec2(600, 400)).norm() < 16;
  EXPECT_GE(stayed, drop.size() - needleCapacity(8, app().sim().current()->params));
}

// Symmetry through the real event loop: radial 6 makes six copies of a click's particle,
// each turned by 60 degrees about the centre; mirror both makes four.
TEST_F(AppTest, SymmetryLaysEveryStrokeAtItsCopies) {
  startEmpty(dir_.file("p.json"));
  Symmetry& s = app().brush().symmetry;
  s.kind = Symmetry::Kind::Radial;
  s.folds = 6;
  s.center = Vec2(640, 400);
  app().brush().radius = 1;  // narrower than the lattice: one particle a click
  drag(Vec2(700, 400), Vec2(700, 400), 0);
  const Particles six = water();
  ASSERT_EQ(six.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    const double t = 3.14159265358979323846 / 3 * static_cast<double>(k);
    EXPECT_NEAR(six.position[k].x(), 640 + 60 * std::cos(t), 1e-9) << k;
    EXPECT_NEAR(six.position[k].y(), 400 + 60 * std::sin(t), 1e-9) << k;
  }
  key(SDLK_z, KMOD_LCTRL);
  frame();
  s.kind = Symmetry::Kind::Mirror;
  s.axes = Symmetry::Axes::Both;
  drag(Vec2(700, 430), Vec2(700, 430), 0);
  const Particles& four = water();
  ASSERT_EQ(four.size(), 4u);
  EXPECT_EQ(four.position[1], Vec2(580, 430));
  EXPECT_EQ(four.position[2], Vec2(700, 370));
  EXPECT_EQ(four.position[3], Vec2(580, 370));
  // Saved with the painting.
  ASSERT_TRUE(app().files().saveAs(dir_.file("sym.wpaint")));
  Document saved;
  std::string error;
  ASSERT_TRUE(loadDocument(dir_.file("sym.wpaint"), saved, error)) << error;
  EXPECT_EQ(saved.brush.symmetry, s);
}

// A beaded line (Paint or Dropper): drops of the brush's disc every beadSpacing along the
// stroke, from where it starts, however the path is cut into moves, and nothing between.
TEST_F(AppTest, ABeadedLineSetsDropsAtEvenSpacing) {
  startEmpty(dir_.file("p.json"));
  app().brush().radius = 6;
  app().brush().beadSpacing = 40;
  drag(Vec2(450, 400), Vec2(850, 400), 17);
  const std::size_t bead =
      dropCount(kDropGrowSeconds, app().brush(), app().sim().current()->params);
  ASSERT_GT(bead, 3u);
  const Particles& w = water();
  ASSERT_EQ(w.size(), 11 * bead) << "beads at x = 450, 490, ..., 850";
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double x = w.position[i].x(), nearest = 450 + 40 * std::round((x - 450) / 40);
    EXPECT_LE(std::hypot(x - nearest, w.position[i].y() - 400), 6 + 4) << i;
  }
  EXPECT_EQ(app().session().undo.undoCount(), 1u) << "one stroke, one undo step";
}

// Shift+click draws a straight stroke from where the last one ended, with the tool.
TEST_F(AppTest, ShiftClickDrawsAStraightLineFromTheLastStroke) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(500, 320), 5);
  const std::size_t first = water().size();
  ASSERT_EQ(app().lastStrokeEnd(), Vec2(500, 320));
  keyEvent(SDL_KEYDOWN, SDLK_LSHIFT, KMOD_LSHIFT);
  frame();
  SDL_SetModState(KMOD_LSHIFT);
  mouseButton(SDL_MOUSEBUTTONDOWN, Vec2(800, 500));
  frame();
  mouseButton(SDL_MOUSEBUTTONUP, Vec2(800, 500));
  frame();
  SDL_SetModState(KMOD_NONE);
  keyEvent(SDL_KEYUP, SDLK_LSHIFT);
  frame();
  const Particles& w = water();
  ASSERT_GT(w.size(), first + 40) << "the whole line, not a dot";
  for (std::size_t i = first; i < w.size(); ++i)
    EXPECT_LE(toSegment(w.position[i], Vec2(500, 320), Vec2(800, 500)), 12 + 1e-9) << i;
  double far = 0;
  for (std::size_t i = first; i < w.size(); ++i) far = std::max(far, w.position[i].x());
  EXPECT_GT(far, 790);
  EXPECT_EQ(app().session().undo.undoCount(), 2u);
}

// A touch's pressure, where the device reports one that varies, scales the brush's radius;
// a device whose pressure never varies changes nothing.
TEST_F(AppTest, TouchPressureScalesTheRadius) {
  Document d;
  for (int i = 0; i < 9; ++i) {
    d.painting.water.add(Vec2(600 + 2 * i, 400), static_cast<RegionId>(i));
    d.painting.water.add(Vec2(600 + 2 * i, 600), static_cast<RegionId>(9 + i));
  }
  std::string error;
  ASSERT_TRUE(saveDocument(dir_.file("dots.json"), d, error)) << error;
  app().start(dir_.file("dots.json"));
  app().view() = ViewSettings{};
  frames(2);
  app().brush().tool = Tool::Erase;
  app().brush().radius = 12;
  auto tap = [&](SDL_TouchID device, const Vec2& at, float pressure) {
    finger(SDL_FINGERDOWN, 5, at, device, pressure);
    frame();
    finger(SDL_FINGERUP, 5, at, device, pressure);
    frame();
  };
  auto left = [&](double y) {
    std::size_t n = 0;
    for (const Vec2& p : water().position) n += p.y() == y;
    return n;
  };
  tap(7, Vec2(100, 100), 1.0f);  // device 7 reports 1 ...
  tap(7, Vec2(600, 400), 0.5f);  // ... then 0.5: it varies, the radius is 6
  EXPECT_EQ(left(400), 6u) << "D < 6: x 600, 602, 604 erased";
  tap(8, Vec2(100, 100), 0.5f);  // device 8 always reports 0.5: no pressure
  tap(8, Vec2(600, 600), 0.5f);
  EXPECT_EQ(left(600), 3u) << "the full radius 12: x 600 to 610 erased";
}

TEST_F(AppTest, TwoFingersPaintTwoStrokesAndOneUndoStep) {
  startEmpty(dir_.file("p.json"));
  // Right of the panels on the left.
  finger(SDL_FINGERDOWN, 1, Vec2(500, 300));
  finger(SDL_FINGERDOWN, 2, Vec2(500, 600));
  frame();
  for (int i = 1; i <= 10; ++i) {
    finger(SDL_FINGERMOTION, 1, Vec2(500 + 30 * i, 300));
    finger(SDL_FINGERMOTION, 2, Vec2(500 + 30 * i, 600));
    frame();
  }
  finger(SDL_FINGERUP, 1, Vec2(800, 300));
  finger(SDL_FINGERUP, 2, Vec2(800, 600));
  frame();
  const Particles& w = water();
  std::size_t top = 0, bottom = 0;
  for (const Vec2& p : w.position) {
    if (std::abs(p.y() - 300) <= 12) ++top;
    if (std::abs(p.y() - 600) <= 12) ++bottom;
  }
  EXPECT_GT(top, 100u);
  EXPECT_EQ(top, bottom);
  EXPECT_EQ(top + bottom, w.size());
  EXPECT_EQ(app().session().undo.undoCount(), 1u);  // both fingers: one stroke
}

TEST_F(AppTest, WithFingersNavigatingTwoFingersPinchToZoomAndPaintNothing) {
  startEmpty(dir_.file("p.json"));
  app().fingersNavigate() = true;
  const double zoom = app().view().zoom;
  // Screen points: the view changes under the fingers.
  auto at = [&](double x, double y) {
    return screenToCanvas(app().view(), app().screen(), Vec2(x, y));
  };
  finger(SDL_FINGERDOWN, 1, at(600, 400));
  finger(SDL_FINGERDOWN, 2, at(700, 400));
  frame();
  for (int i = 1; i <= 5; ++i) {
    finger(SDL_FINGERMOTION, 2, at(700 + 20 * i, 400));  // the fingers spread: zoom in
    frame();
  }
  finger(SDL_FINGERUP, 1, at(600, 400));
  finger(SDL_FINGERUP, 2, at(800, 400));
  frame();
  EXPECT_NEAR(app().view().zoom, zoom * 2, 1e-3);
  EXPECT_EQ(water().size(), 0u);
}

TEST_F(AppTest, TouchIsNotAlsoAMouseStroke) {
  startEmpty(dir_.file("p.json"));
  // SDL's mouse copy of a touch (which == SDL_TOUCH_MOUSEID) is ignored...
  mouseButton(SDL_MOUSEBUTTONDOWN, Vec2(450, 400), SDL_TOUCH_MOUSEID);
  mouseMotion(Vec2(750, 400), SDL_TOUCH_MOUSEID);
  mouseButton(SDL_MOUSEBUTTONUP, Vec2(750, 400), SDL_TOUCH_MOUSEID);
  // ...and so is SDL's touch copy of the mouse.
  finger(SDL_FINGERDOWN, 7, Vec2(450, 500), SDL_MOUSE_TOUCHID);
  finger(SDL_FINGERMOTION, 7, Vec2(750, 500), SDL_MOUSE_TOUCHID);
  finger(SDL_FINGERUP, 7, Vec2(750, 500), SDL_MOUSE_TOUCHID);
  frames(3);
  EXPECT_EQ(water().size(), 0u);
}

TEST_F(AppTest, AStrokeOverAPanelPaintsNothing) {
  startEmpty(dir_.file("p.json"));
  ImGuiWindow* panel = ImGui::FindWindowByName("Panels (right)");  // the Method panel's column
  ASSERT_NE(panel, nullptr);
  const ImVec2 inside(panel->Pos.x + panel->Size.x * 0.5f, panel->Pos.y + panel->Size.y * 0.5f);
  frames(3, inside);  // ImGui's mouse over the panel: it wants the mouse
  ASSERT_TRUE(ImGui::GetIO().WantCaptureMouse);
  const Vec2 a = screenToCanvas(app().view(), app().screen(), Vec2(inside.x, inside.y));
  mouseButton(SDL_MOUSEBUTTONDOWN, a);
  frame(inside, true);
  mouseMotion(a + Vec2(20, 0));
  frame(inside, true);
  mouseButton(SDL_MOUSEBUTTONUP, a + Vec2(20, 0));
  frame(inside, false);
  finger(SDL_FINGERDOWN, 3, a);
  finger(SDL_FINGERMOTION, 3, a + Vec2(0, 20));
  finger(SDL_FINGERUP, 3, a + Vec2(0, 20));
  frames(2, inside);
  EXPECT_EQ(water().size(), 0u);
  EXPECT_EQ(app().session().undo.undoCount(), 0u);
}

TEST_F(AppTest, AClickOnAPanelInTheFrameTheMouseArrivesPaintsNothing) {
  startEmpty(dir_.file("p.json"));
  ImGuiWindow* panel = ImGui::FindWindowByName("Tools");
  ASSERT_NE(panel, nullptr);
  // ImGui last saw the mouse over the canvas; the move and the click come in one frame.
  frames(2, ImVec2(700, 600));
  ASSERT_FALSE(ImGui::GetIO().WantCaptureMouse);
  const Vec2 a =
      screenToCanvas(app().view(), app().screen(),
                     Vec2(panel->Pos.x + panel->Size.x - 40, panel->Pos.y + panel->Size.y * 0.5));
  mouseMotion(a);
  mouseButton(SDL_MOUSEBUTTONDOWN, a);
  mouseMotion(a + Vec2(10, 0));
  mouseButton(SDL_MOUSEBUTTONUP, a + Vec2(10, 0));
  frames(2);
  EXPECT_EQ(water().size(), 0u);
}

TEST_F(AppTest, UndoAndRedoRestoreTheExactParticles) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(750, 300), 10);
  app().sim().requestSteps(3);  // the water moves: what undo restores is not just "fewer"
  const Particles afterFirst = water();
  drag(Vec2(450, 500), Vec2(750, 520), 10);
  app().sim().requestSteps(2);
  const Particles afterSecond = water();
  ASSERT_GT(afterSecond.size(), afterFirst.size());

  key(SDLK_z, KMOD_LCTRL);
  frame();
  EXPECT_TRUE(test::sameBits(water(), afterFirst));
  EXPECT_EQ(water().region, afterFirst.region);
  key(SDLK_z, KMOD_LCTRL);
  frame();
  EXPECT_EQ(water().size(), 0u);
  key(SDLK_z, KMOD_LCTRL | KMOD_LSHIFT);
  frame();
  EXPECT_TRUE(test::sameBits(water(), afterFirst));
  key(SDLK_y, KMOD_LCTRL);
  frame();
  EXPECT_TRUE(test::sameBits(water(), afterSecond));
  EXPECT_EQ(water().region, afterSecond.region);
}

TEST_F(AppTest, OpenPaintSaveReopenFindsTheStroke) {
  const std::string file = dir_.file("painting.json");
  Document d;
  d.painting.water = test::makeWater({{100, 100, 0}, {103, 100, 0}});
  std::string error;
  ASSERT_TRUE(saveDocument(file, d, error)) << error;
  app().start(file);
  app().view() = ViewSettings{};  // zoom 1: canvas points are screen points
  frames(2);
  EXPECT_FALSE(app().session().dirty);
  const Vec2 a(450, 600), b(850, 600);
  drag(a, b, 10);
  const std::size_t painted = water().size() - 2;
  ASSERT_GT(painted, 0u);
  key(SDLK_s, KMOD_LCTRL);  // saves to the file it was opened from
  frame();
  EXPECT_FALSE(app().session().dirty);
  Document reopened;
  ASSERT_TRUE(loadDocument(file, reopened, error)) << error;
  const Particles& w = reopened.painting.water;
  ASSERT_EQ(w.size(), painted + 2);
  EXPECT_TRUE(test::sameBits(w, water()));
  for (std::size_t i = 2; i < w.size(); ++i) EXPECT_LE(toSegment(w.position[i], a, b), 12 + 1e-9);
}

TEST_F(AppTest, AKilledAppGivesItsPaintingBackOnTheNextStart) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(850, 300), 10);
  const Particles painted = water();
  ASSERT_GT(painted.size(), 10u);
  ASSERT_TRUE(waitForAutosave()) << app().autosaver().lastError();

  // Killed: no clean exit, so the recovery file stays, named after a process that is gone.
  const std::string left = app().autosaver().path();
  app_.reset();
  ASSERT_TRUE(std::filesystem::exists(left));
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const std::string orphan = recovery_.file("recovery-" + std::to_string(gone) + ".json");
  std::filesystem::rename(left, orphan);

  app_.emplace(window_, options_);
  app().start("");  // the default painting, as a user starting the app again would
  frames(2);
  ASSERT_TRUE(app().askingRestore());
  app().answerRestore(true);
  frames(1);
  EXPECT_FALSE(app().askingRestore());
  EXPECT_TRUE(test::sameBits(water(), painted));
  EXPECT_EQ(water().region, painted.region);
  EXPECT_EQ(app().session().path, dir_.file("p.json"));  // Ctrl+S saves where it belongs
  EXPECT_TRUE(app().session().dirty);
  EXPECT_FALSE(std::filesystem::exists(orphan));
  EXPECT_TRUE(std::filesystem::exists(app().autosaver().path()));  // kept safe again at once
}

TEST_F(AppTest, ARecoveryWhoseUnderlayIsGoneComesBackWithAWarning) {
  Document d;
  d.painting.water = test::makeWater({{500, 300, 0}, {520, 300, 0}, {700, 400, 1}});
  d.sheet.underlay = "outline.png";  // beside p.json, where it is not
  std::string error;
  // Left by a process that is gone, for a painting that belongs in p.json.
  ASSERT_TRUE(RecoveryFile(recovery_.path().string()).write(d, dir_.file("p.json"), true, error))
      << error;
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const std::string orphan = recovery_.file("recovery-" + std::to_string(gone) + ".json");
  std::filesystem::rename(RecoveryFile(recovery_.path().string()).path(), orphan);

  startEmpty(dir_.file("other.json"));
  ASSERT_TRUE(app().askingRestore());
  app().answerRestore(true);
  frames(2);  // drawn without the picture
  EXPECT_FALSE(app().askingRestore());
  EXPECT_TRUE(test::sameBits(water(), d.painting.water));
  EXPECT_EQ(app().session().document.sheet.underlay, "outline.png");
  EXPECT_EQ(app().session().path, dir_.file("p.json"));
  EXPECT_TRUE(app().session().dirty);
  // The user is told, naming the picture and where it was looked for.
  EXPECT_EQ(app().message().find("could not be restored"), std::string::npos) << app().message();
  EXPECT_NE(app().message().find(dir_.file("outline.png")), std::string::npos) << app().message();
  EXPECT_FALSE(std::filesystem::exists(orphan));
  EXPECT_TRUE(std::filesystem::exists(app().autosaver().path()));  // kept safe again at once
}

TEST_F(AppTest, DiscardingARecoveryDeletesIt) {
  Document d;
  d.painting.water = test::makeWater({{1, 2, 0}});
  std::string error;
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  // A recovery file as another, dead process would have left it.
  const std::string orphan = recovery_.file("recovery-" + std::to_string(gone) + ".json");
  ASSERT_TRUE(saveDocument(orphan, d, error)) << error;
  startEmpty(dir_.file("p.json"));
  ASSERT_TRUE(app().askingRestore());
  app().answerRestore(false);
  EXPECT_FALSE(std::filesystem::exists(orphan));
  EXPECT_EQ(water().size(), 0u);
}

TEST_F(AppTest, SavingOrQuittingCleanlyLeavesNoRecoveryFile) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(850, 300), 10);
  ASSERT_TRUE(waitForAutosave());
  key(SDLK_s, KMOD_LCTRL);
  frame();
  EXPECT_FALSE(app().session().dirty);
  EXPECT_FALSE(std::filesystem::exists(app().autosaver().path()));

  drag(Vec2(450, 500), Vec2(850, 500), 10);
  ASSERT_TRUE(waitForAutosave());
  app().files().request(FileCommands::Command::Quit);
  frame();
  ASSERT_TRUE(app().files().askingUnsaved());
  app().files().answerUnsaved(UnsavedAnswer::Discard);
  EXPECT_FALSE(app().running());
  EXPECT_FALSE(std::filesystem::exists(app().autosaver().path()));
}

// A TERM (a desktop session ending; INT and HUP alike) with unsaved changes, mid-stroke:
// the painting, the stroke in it, goes to the recovery file and the app quits without
// asking; the next start offers it back. With nothing unsaved it leaves nothing behind.
TEST_F(AppTest, ATerminationSignalKeepsThePaintingAndQuitsWithoutAsking) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(850, 300), 10);
  mouseButton(SDL_MOUSEBUTTONDOWN, Vec2(450, 500));
  mouseMotion(Vec2(650, 500));
  frame();
  catchTerminationSignals();
  std::raise(SIGTERM);
  frame();
  catchTerminationSignals(false);
  EXPECT_FALSE(app().running()) << "it quit";
  EXPECT_FALSE(app().files().askingUnsaved()) << "without asking";
  const Particles painted = water();
  const std::string left = app().autosaver().path();
  Document kept;
  std::string error;
  ASSERT_TRUE(loadDocument(left, kept, error)) << error;
  EXPECT_TRUE(test::sameBits(kept.painting.water, painted)) << "both strokes, the second cut short";
  EXPECT_GT(painted.size(), 0u);

  app_.emplace(window_, options_);
  startEmpty(dir_.file("q.json"));
  catchTerminationSignals();
  std::raise(SIGINT);
  frame();
  catchTerminationSignals(false);
  EXPECT_FALSE(app().running());
  EXPECT_FALSE(std::filesystem::exists(app().autosaver().path())) << "nothing to recover";
}

// `waterpaint PICTURE`: a new painting with the picture's import panel open, its preview
// ready, as when the picture is dropped on the window; nothing is added until Apply.
TEST_F(AppTest, APictureGivenAtStartIsImported) {
  const std::string picture = std::string(WATERPAINT_ASSETS) + "/contour-house.png";
  app().start(picture);
  frames(2);
  EXPECT_TRUE(app().contourImport().active()) << app().message();
  EXPECT_GT(app().contourImport().preview().particleCount(), 20u);
  EXPECT_EQ(water().size(), 0u);
  EXPECT_TRUE(app().session().path.empty()) << "the picture is not the painting's file";
  EXPECT_FALSE(app().session().dirty);
}

// `waterpaint --shading cpu|gpu` (AppOptions::shading): the window's renderer runs that
// backend, whatever the GL, and draws frames with it.
TEST_F(AppTest, TheShadingAskedForAtStartIsTheRenderersBackend) {
  for (const auto& [choice, expected] :
       {std::pair(ShadingChoice::Cpu, Shading::Cpu), std::pair(ShadingChoice::Gpu, Shading::Gpu)}) {
    app_.reset();
    options_.shading = choice;
    app_.emplace(window_, options_);
    startEmpty(dir_.file("p.json"));
    EXPECT_EQ(app().renderer().shading(), expected) << shadingName(expected);
    EXPECT_EQ(app().renderer().path(), RenderPath::Water) << app().renderer().shaderLog();
    EXPECT_TRUE(app().running());
  }
}

TEST_F(AppTest, ImportingAContourPicturePreviewsThenAddsItsParticles) {
  startEmpty(dir_.file("p.json"));
  const std::string picture = std::string(WATERPAINT_ASSETS) + "/contour-circles.png";
  ASSERT_TRUE(app().startImport(picture)) << app().message();
  const std::size_t previewed = app().contourImport().preview().particleCount();
  ASSERT_GT(previewed, 20u);
  frames(2);
  EXPECT_EQ(water().size(), 0u);  // a preview only, until Apply

  app().contourImport().options.spacing *= 2;  // a wider spacing: fewer particles
  app().contourImport().update();
  const std::size_t wider = app().contourImport().preview().particleCount();
  EXPECT_LT(wider, previewed * 3 / 4);
  EXPECT_GT(wider, previewed / 3);

  // The preview shows the picture under its particles, where Apply will keep it, or
  // only the particles when it is not to be kept.
  const SimState state = *app().sim().current();
  Document shown = app().shownDocument(state);
  EXPECT_EQ(shown.sheet.underlay, app().contourImport().path());
  EXPECT_EQ(shown.sheet.underlayScale, app().contourImport().preview().scale);
  EXPECT_TRUE(app().session().document.sheet.underlay.empty()) << "not yet the painting's";
  app().contourImport().keepAsUnderlay = false;
  EXPECT_TRUE(app().shownDocument(state).sheet.underlay.empty());
  app().contourImport().keepAsUnderlay = true;
  frames(2);

  ASSERT_TRUE(app().applyImport());
  EXPECT_EQ(water().size(), wider);
  EXPECT_EQ(countRegions(water()), wider);  // each particle a region of its own
  EXPECT_FALSE(app().contourImport().active());
  EXPECT_EQ(app().session().document.sheet.underlay,
            std::filesystem::absolute(picture).lexically_normal().string());
  app().undo();
  EXPECT_EQ(water().size(), 0u);
}

// An import that keeps its picture under the water carries the picture inside the
// painting: saved once however many undo steps there are, reopened the same with the
// picture file gone. The Render panel's Link to the file and Embed the picture switch.
TEST_F(AppTest, AnImportedPictureTravelsInsideThePainting) {
  startEmpty(dir_.file("p.json"));
  std::filesystem::copy_file(std::string(WATERPAINT_ASSETS) + "/contour-circles.png",
                             dir_.file("circles.png"));
  ASSERT_TRUE(app().startImport(dir_.file("circles.png"))) << app().message();
  frames(2);
  ASSERT_TRUE(app().applyImport());
  const SheetSettings& sheet = app().session().document.sheet;
  EXPECT_EQ(sheet.underlay, "circles.png") << "in the painting's folder: relative";
  ASSERT_TRUE(sheet.picture);
  EXPECT_EQ(sheet.picture->bytes, test::readText(dir_.file("circles.png")));
  for (int k = 0; k < 4; ++k) drag(Vec2(480 + 60 * k, 560), Vec2(510 + 60 * k, 620), 4);
  app().undo();
  EXPECT_GE(app().session().undo.undoCount(), 3u);
  ASSERT_TRUE(app().files().save());
  const std::string text = test::readText(dir_.file("p.json"));
  const std::size_t first = text.find("\"base64\"");
  ASSERT_NE(first, std::string::npos);
  EXPECT_EQ(text.find("\"base64\"", first + 1), std::string::npos) << "the picture once";

  std::filesystem::remove(dir_.file("circles.png"));
  app().files().request(FileCommands::Command::Open, dir_.file("p.json"));
  frames(3);
  EXPECT_EQ(app().missingPicture(), "") << "carried: nothing is missing";
  ASSERT_TRUE(app().session().document.sheet.picture);
  EXPECT_EQ(app().renderer().underlayError(), "");

  app().linkPicture();
  EXPECT_FALSE(app().session().document.sheet.picture);
  EXPECT_TRUE(app().session().dirty);
  frames(2);
  EXPECT_NE(app().renderer().underlayError().find("circles.png"), std::string::npos)
      << "linked to the file that has gone";
  EXPECT_FALSE(app().embedPicture()) << "nothing to read";
  EXPECT_NE(app().message().find("circles.png"), std::string::npos) << app().message();
  app().dismissMessage();
  std::filesystem::copy_file(std::string(WATERPAINT_ASSETS) + "/contour-circles.png",
                             dir_.file("circles.png"));
  EXPECT_TRUE(app().embedPicture());
  EXPECT_TRUE(app().session().document.sheet.picture);
}

// The file browser takes a typed name at once, as every file dialog does: no click on the
// name field first. Enter confirms, however quickly it is pressed and released; a
// folder's name and Enter go into the folder.
TEST_F(AppTest, ATypedFileNameAndEnterOpenAndImport) {
  startEmpty(dir_.file("p.json"));
  std::filesystem::create_directory(dir_.file("pictures"));
  std::filesystem::copy_file(std::string(WATERPAINT_ASSETS) + "/contour-fish.png",
                             dir_.file("pictures/fish.png"));
  Document other;
  other.painting.water = test::makeWater({{10, 10, 0}, {40, 10, 1}});
  std::string error;
  ASSERT_TRUE(saveDocument(dir_.file("other.json"), other, error)) << error;

  key(SDLK_o, KMOD_LCTRL);
  frames(2);
  ASSERT_TRUE(app().files().browsing());
  typeText("other.json");
  frame();
  key(SDLK_RETURN, 0);  // down and up within one frame
  frames(3);
  EXPECT_FALSE(app().files().browsing());
  EXPECT_EQ(app().session().path, dir_.file("other.json"));
  EXPECT_EQ(water().size(), 2u);

  app().files().browseToImport();
  frames(2);
  ASSERT_TRUE(app().files().browsing());
  typeText("pictures");
  frame();
  key(SDLK_RETURN, 0);
  frames(2);
  ASSERT_TRUE(app().files().browsing()) << "into the folder, still browsing";
  typeText("fish.png");
  frame();
  key(SDLK_RETURN, 0);
  frames(3);
  EXPECT_FALSE(app().files().browsing());
  EXPECT_TRUE(app().contourImport().active()) << app().message();
  EXPECT_GT(app().contourImport().preview().particleCount(), 20u);
}

// File > Open Recent: what was opened or saved, newest first, kept across starts; a file
// that has gone says so, once, and leaves the list.
TEST_F(AppTest, OpenRecentReopensAndDropsWhatIsGone) {
  startEmpty(dir_.file("first.json"));
  drag(Vec2(450, 300), Vec2(650, 300), 5);
  ASSERT_TRUE(app().files().save());
  frames(2);
  ASSERT_TRUE(app().files().saveAs(dir_.file("second.json")));
  frames(2);
  const std::vector<std::string> both = {dir_.file("second.json"), dir_.file("first.json")};
  EXPECT_EQ(app().recentFiles().files(), both);

  app().openRecent(dir_.file("first.json"));
  frames(2);
  EXPECT_EQ(app().session().path, dir_.file("first.json"));
  EXPECT_EQ(app().recentFiles().files().front(), dir_.file("first.json"));
  EXPECT_GT(water().size(), 0u);

  std::filesystem::remove(dir_.file("second.json"));
  app().openRecent(dir_.file("second.json"));
  frames(2);
  EXPECT_NE(app().message().find("no longer there"), std::string::npos) << app().message();
  EXPECT_EQ(app().session().path, dir_.file("first.json")) << "the painting stays";
  EXPECT_EQ(app().recentFiles().files(), std::vector<std::string>{dir_.file("first.json")});

  app_.reset();  // the next start finds the list
  app_.emplace(window_, options_);
  EXPECT_EQ(app().recentFiles().files(), std::vector<std::string>{dir_.file("first.json")});
}

// Started without a painting (as from a desktop icon), the app offers the last painting
// worked on; Open (or Enter) opens it, Escape keeps the demo. A painting that has gone is not
// offered, and neither is anything when a painting is named at start.
TEST_F(AppTest, TheLastPaintingIsOfferedAtStart) {
  startEmpty(dir_.file("yesterday.json"));
  drag(Vec2(450, 300), Vec2(650, 300), 5);
  ASSERT_TRUE(app().files().save());
  frames(2);
  const std::size_t painted = water().size();
  ASSERT_GT(painted, 0u);
  EXPECT_TRUE(app().offeredLast().empty()) << "a painting was named at start";

  app_.reset();
  app_.emplace(window_, options_);
  app().start("");
  frames(2);
  EXPECT_EQ(app().offeredLast(), dir_.file("yesterday.json"));
  EXPECT_NE(ImGui::FindWindowByName("Welcome back"), nullptr);
  key(SDLK_ESCAPE, 0);
  frames(2);
  EXPECT_TRUE(app().offeredLast().empty());
  EXPECT_TRUE(app().session().path.empty()) << "the demo stays";

  app_.reset();
  app_.emplace(window_, options_);
  app().start("");
  frames(2);
  ASSERT_EQ(app().offeredLast(), dir_.file("yesterday.json"));
  key(SDLK_RETURN, 0);  // Enter opens it
  frames(2);
  EXPECT_EQ(app().session().path, dir_.file("yesterday.json"));
  EXPECT_EQ(water().size(), painted);

  app_.reset();
  std::filesystem::remove(dir_.file("yesterday.json"));
  app_.emplace(window_, options_);
  app().start("");
  frames(2);
  EXPECT_TRUE(app().offeredLast().empty()) << "a painting that has gone";
}

// The Render panel starts folded, out of the painting's way: one click on its title
// unfolds it, and the click paints nothing.
TEST_F(AppTest, AClickOnAFoldedPanelsTitleUnfoldsIt) {
  startEmpty(dir_.file("p.json"));
  frames(2);
  ASSERT_FALSE(app().workspace().layout()[PanelId::Render].open);
  const ScreenRect title = app().workspace().headerRect(PanelId::Render);
  ASSERT_GT(title.width(), 0);
  click(centreOf(title));
  EXPECT_TRUE(app().workspace().layout()[PanelId::Render].open);
  EXPECT_EQ(water().size(), 0u);
}

// Help > Shortcuts, tools and parameters, or F1: a window that lists them, a panel like
// the others (a press over it paints nothing); F1 again closes it.
TEST_F(AppTest, F1ShowsTheHelpWindow) {
  startEmpty(dir_.file("p.json"));
  EXPECT_FALSE(app().helpShown());
  holdKey(SDLK_F1);
  ASSERT_TRUE(app().helpShown());
  frames(2);
  ImGuiWindow* help = ImGui::FindWindowByName("Help");
  ASSERT_NE(help, nullptr);
  EXPECT_TRUE(help->WasActive);
  const ImVec2 inside(help->Pos.x + help->Size.x * 0.5f, help->Pos.y + help->Size.y * 0.5f);
  const Vec2 p(inside.x, inside.y);  // canvas = screen at zoom 1
  mouseButton(SDL_MOUSEBUTTONDOWN, p);
  frame(inside, true);
  mouseMotion(p + Vec2(30, 0));
  frame(ImVec2(inside.x + 30, inside.y), true);
  mouseButton(SDL_MOUSEBUTTONUP, p + Vec2(30, 0));
  frame(ImVec2(inside.x + 30, inside.y), false);
  EXPECT_EQ(water().size(), 0u);
  holdKey(SDLK_F1);
  EXPECT_FALSE(app().helpShown());
}

TEST_F(AppTest, ExportWritesAPngOfTheCanvasAtTheChosenScale) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(850, 300), 10);
  const std::string png = dir_.file("out.png");
  ASSERT_TRUE(app().exportPng(png, 0.5)) << app().message();
  const std::string bytes = test::readText(png);
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  // The IHDR chunk: width and height, big-endian, at bytes 16 and 20.
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) |
           (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) |
           static_cast<unsigned char>(bytes[at + 3]);
  };
  const Canvas& c = app().session().document.painting.canvas;
  EXPECT_EQ(be32(16), static_cast<unsigned>(c.width / 2));
  EXPECT_EQ(be32(20), static_cast<unsigned>(c.height / 2));
  // A folder that does not exist: the reason is shown, nothing crashes.
  EXPECT_FALSE(app().exportPng(dir_.file("gone/out.png"), 1.0));
  EXPECT_NE(app().message().find("The picture was not exported."), std::string::npos);
}

TEST_F(AppTest, BigFilesOpenAndSaveBehindAProgressBar) {
  // Every file counts as big here, so the background path runs on a small painting.
  app_.reset();
  options_.backgroundFileBytes = 1;
  app_.emplace(window_, options_);
  const std::string file = dir_.file("big.json");
  Document d;
  d.painting.water = test::randomWater(3000, 1280, 800, 4, 3000);
  std::string error;
  ASSERT_TRUE(saveDocument(file, d, error)) << error;
  startEmpty(dir_.file("p.json"));
  app().files().request(FileCommands::Command::Open, file);
  EXPECT_TRUE(app().busy());
  for (int i = 0; i < 500 && app().busy(); ++i) frame();
  ASSERT_FALSE(app().busy());
  EXPECT_TRUE(test::sameBits(water(), d.painting.water));
  EXPECT_EQ(app().session().path, file);

  drag(Vec2(450, 300), Vec2(850, 300), 10);
  const std::size_t painted = water().size();
  key(SDLK_s, KMOD_LCTRL);
  frame();
  EXPECT_TRUE(app().busy());
  for (int i = 0; i < 500 && app().busy(); ++i) frame();
  EXPECT_FALSE(app().session().dirty);
  Document back;
  ASSERT_TRUE(loadDocument(file, back, error)) << error;
  EXPECT_EQ(back.painting.water.size(), painted);

  // A big file that cannot be read says why and keeps the painting.
  test::writeText(dir_.file("bad.json"), "{ not json");
  app().files().request(FileCommands::Command::Open, dir_.file("bad.json"));
  for (int i = 0; i < 500 && app().busy(); ++i) frame();
  frames(2);
  EXPECT_NE(app().message().find("not valid JSON"), std::string::npos) << app().message();
  EXPECT_EQ(water().size(), painted);
}

TEST_F(AppTest, APictureThatCannotBeImportedSaysWhy) {
  startEmpty(dir_.file("p.json"));
  test::writeText(dir_.file("broken.png"), "not a picture");
  EXPECT_FALSE(app().startImport(dir_.file("broken.png")));
  EXPECT_NE(app().message().find("The picture cannot be imported."), std::string::npos);
  EXPECT_FALSE(app().contourImport().active());
}

TEST_F(AppTest, AFileThatCannotBeOpenedSaysWhyAndKeepsThePainting) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(650, 300), 5);
  const Particles before = water();
  app().session().dirty = false;  // so the open is not held by the unsaved-changes question
  const std::string bad = dir_.file("bad.json");
  test::writeText(bad, "{\"format\": \"waterpaint\", \"version\": 1, \"particles\": [1, 2");
  app().files().request(FileCommands::Command::Open, bad);
  frames(2);
  EXPECT_NE(app().message().find("bad.json"), std::string::npos) << app().message();
  EXPECT_TRUE(test::sameBits(water(), before));
  EXPECT_EQ(app().session().path, dir_.file("p.json"));
}

// A painting sent without its underlay picture opens: its water shows on the bare sheet,
// its sheet still names the picture, and the app says which picture is missing and where it
// was looked for. Locate finds it through the file browser (named relative to the painting,
// as it lies in the painting's folder); Forget clears it; Not now keeps the name.
TEST_F(AppTest, APaintingWhosePictureIsMissingOpensWithItsWaterAndOffersToLocateIt) {
  startEmpty(dir_.file("p.json"));
  Document d;
  d.painting.water = test::makeWater({{500, 300, 0}, {520, 300, 0}, {700, 400, 1}});
  d.sheet.underlay = "outline.png";  // beside sent.json, where it is not
  std::string error;
  ASSERT_TRUE(saveDocument(dir_.file("sent.json"), d, error)) << error;
  auto openSent = [&] {
    app().session().dirty = false;
    app().files().request(FileCommands::Command::Open, dir_.file("sent.json"));
    frames(3);
    EXPECT_EQ(app().session().path, dir_.file("sent.json"));
    EXPECT_TRUE(test::sameBits(water(), d.painting.water));
    EXPECT_EQ(app().session().document.sheet.underlay, "outline.png");
    EXPECT_NE(app().missingPicture().find(dir_.file("outline.png")), std::string::npos)
        << app().missingPicture();
  };
  openSent();
  // Not now (Escape): the name stays, and a save keeps it.
  key(SDLK_ESCAPE, 0);
  frames(2);
  EXPECT_EQ(app().missingPicture(), "");
  EXPECT_FALSE(app().session().dirty);
  app().files().saveAs(dir_.file("resaved.json"));
  frames(2);
  Document back;
  ASSERT_TRUE(loadDocument(dir_.file("resaved.json"), back, error)) << error;
  EXPECT_EQ(back.sheet.underlay, "outline.png");

  // Locate: the browser, at the painting's folder; the picture chosen in a folder inside it.
  std::filesystem::create_directory(dir_.file("found"));
  std::filesystem::copy_file(std::string(WATERPAINT_ASSETS) + "/contour-fish.png",
                             dir_.file("found/fish.png"));
  openSent();
  app().answerMissingPicture(App::PictureAnswer::Locate);
  frames(2);
  ASSERT_TRUE(app().files().browsing());
  typeText("found/fish.png");
  frame();
  key(SDLK_RETURN, 0);
  frames(3);
  EXPECT_FALSE(app().files().browsing());
  EXPECT_EQ(app().session().document.sheet.underlay, "found/fish.png");
  EXPECT_TRUE(app().session().dirty);
  EXPECT_EQ(app().message(), "");

  // Forget: no picture any more.
  openSent();
  app().answerMissingPicture(App::PictureAnswer::Forget);
  frames(2);
  EXPECT_EQ(app().session().document.sheet.underlay, "");
  EXPECT_TRUE(app().session().dirty);
  // A picture outside the painting's folder is named by its absolute path.
  app().usePicture(std::string(WATERPAINT_ASSETS) + "/contour-fish.png");
  EXPECT_EQ(app().session().document.sheet.underlay,
            std::filesystem::path(std::string(WATERPAINT_ASSETS) + "/contour-fish.png")
                .lexically_normal()
                .string());
}

// A painting naming a picture outside its folder (as a stranger's may): the app asks once,
// naming the picture, and until the answer is Show it neither draws nor exports it, nor
// even opens its file; the painting keeps naming it. Show it: drawn from then on.
TEST_F(AppTest, APictureOutsideThePaintingsFolderIsShownOnlyOnceAgreed) {
  startEmpty(dir_.file("p.json"));
  std::filesystem::create_directory(dir_.file("art"));
  std::filesystem::copy_file(std::string(WATERPAINT_ASSETS) + "/contour-fish.png",
                             dir_.file("photo.png"));
  Document d;
  d.painting.water = test::makeWater({{500, 300, 0}, {520, 300, 0}});
  d.sheet.underlay = "../photo.png";
  std::string error;
  ASSERT_TRUE(saveDocument(dir_.file("art/sent.json"), d, error)) << error;
  test::OpenWatch watch(dir_.file("photo.png"));
  ASSERT_TRUE(watch.watching());
  app().session().dirty = false;
  app().files().request(FileCommands::Command::Open, dir_.file("art/sent.json"));
  frames(3);
  EXPECT_EQ(app().session().path, dir_.file("art/sent.json"));
  EXPECT_EQ(app().outsidePicture(), dir_.file("photo.png"));
  EXPECT_EQ(app().shownDocument(*app().sim().current()).sheet.underlay, "");
  ASSERT_TRUE(app().exportPng(dir_.file("export.png"), 0.25));
  EXPECT_EQ(watch.opens(), 0) << "not opened before the user agrees";
  EXPECT_EQ(app().session().document.sheet.underlay, "../photo.png") << "still named";

  app().answerOutsidePicture(true);
  frames(3);
  EXPECT_EQ(app().outsidePicture(), "");
  EXPECT_EQ(app().shownDocument(*app().sim().current()).sheet.underlay, "../photo.png");
  EXPECT_GT(watch.opens(), 0) << "drawn now";
  EXPECT_FALSE(app().session().dirty);
}

// A decompression bomb dropped on the window (or opened as a picture to import) is refused
// from its header, the limit named, and the painting stays as it was.
TEST_F(AppTest, ADecompressionBombIsNotImported) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(650, 300), 5);
  const Particles before = water();
  test::writeText(dir_.file("bomb.png"), test::pngDeclaring(30000, 30000));
  test::writeText(dir_.file("bomb.jpg"), test::jpegDeclaring(30000, 30000));
  for (const char* bomb : {"bomb.png", "bomb.jpg"}) {
    app().dismissMessage();
    EXPECT_FALSE(app().startImport(dir_.file(bomb)));
    frames(2);
    EXPECT_FALSE(app().contourImport().active());
    EXPECT_NE(app().message().find("30000x30000 pixels, larger than the limit"), std::string::npos)
        << bomb << ": " << app().message();
    EXPECT_TRUE(test::sameBits(water(), before));
  }
}

TEST_F(AppTest, OpeningWithUnsavedChangesAsksFirst) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(650, 300), 5);
  const std::string other = dir_.file("other.json");
  Document d;
  d.painting.water = test::makeWater({{10, 10, 0}});
  std::string error;
  ASSERT_TRUE(saveDocument(other, d, error)) << error;

  app().files().request(FileCommands::Command::Open, other);
  frames(2);
  ASSERT_TRUE(app().files().askingUnsaved());
  EXPECT_GT(water().size(), 1u);  // nothing opened yet
  app().files().answerUnsaved(UnsavedAnswer::Cancel);
  EXPECT_GT(water().size(), 1u);

  app().files().request(FileCommands::Command::Open, other);
  app().files().answerUnsaved(UnsavedAnswer::Discard);
  frames(1);
  EXPECT_EQ(water().size(), 1u);
  EXPECT_EQ(app().session().path, other);
}

// Ctrl+O with unsaved changes asks once: answered Don't save, the painting chosen in the
// browser opens (the soak found it asked again).
TEST_F(AppTest, CtrlOWithUnsavedChangesAsksOnce) {
  startEmpty(dir_.file("p.json"));
  const std::string other = dir_.file("other.json");
  Document d;
  d.painting.water = test::makeWater({{10, 10, 0}});
  std::string error;
  ASSERT_TRUE(saveDocument(other, d, error)) << error;
  drag(Vec2(450, 300), Vec2(650, 300), 5);
  key(SDLK_o, KMOD_LCTRL);
  frames(2);
  ASSERT_TRUE(app().files().askingUnsaved());
  app().files().answerUnsaved(UnsavedAnswer::Discard);
  frames(2);
  ASSERT_TRUE(app().files().browsing());
  app().files().fileChosen(FileBrowser::Purpose::Open, other);
  frames(2);
  EXPECT_FALSE(app().files().askingUnsaved()) << "asked again";
  EXPECT_EQ(app().session().path, other);
  EXPECT_EQ(water().size(), 1u);
}

// A painting never saved: Save in the unsaved-changes question asks for a file first, and
// once the painting is saved there, what the question was for goes on (here: quit).
// Cancelling the file browser keeps the painting and drops the quit, for good.
TEST_F(AppTest, SavingAnUntitledPaintingFromTheUnsavedQuestionThenGoesOn) {
  startEmpty(dir_.file("p.json"));
  app().session().path.clear();  // never saved
  drag(Vec2(450, 300), Vec2(650, 300), 5);
  app().files().request(FileCommands::Command::Quit);
  ASSERT_TRUE(app().files().askingUnsaved());
  app().files().answerUnsaved(UnsavedAnswer::Save);
  frames(2);
  ASSERT_TRUE(app().files().browsing());
  // K is what ImGuiKey_Escape's number is as a scancode: typing it in a file name
  // cancelled the browser once.
  holdKey(SDLK_k);
  EXPECT_TRUE(app().files().browsing());
  holdKey(SDLK_ESCAPE);
  EXPECT_FALSE(app().files().browsing());
  EXPECT_TRUE(app().running());
  EXPECT_TRUE(app().files().saveAs(dir_.file("later.json")));  // saved some other way: no quit
  frames(2);
  EXPECT_TRUE(app().running());

  app().session().path.clear();
  drag(Vec2(450, 500), Vec2(650, 500), 5);
  const Particles painted = water();
  app().files().request(FileCommands::Command::Quit);
  ASSERT_TRUE(app().files().askingUnsaved());
  app().files().answerUnsaved(UnsavedAnswer::Save);
  frames(2);
  ASSERT_TRUE(app().files().browsing());
  EXPECT_TRUE(app().running()) << "not before the painting is saved";
  app().files().fileChosen(FileBrowser::Purpose::Save, dir_.file("named.json"));
  EXPECT_FALSE(app().running());
  Document saved;
  std::string error;
  ASSERT_TRUE(loadDocument(dir_.file("named.json"), saved, error)) << error;
  EXPECT_TRUE(test::sameBits(saved.painting.water, painted));
}

// Save As is one command (FileCommands::browseToSaveAs) from the menu and from Ctrl+Shift+S:
// the browser opens at the painting's folder, offering its name; for a painting never
// saved, at the working folder, offering painting.json, as Save does.
// Paintings have their own file type: a name typed without an extension is saved as
// .wpaint (JSON inside), and it opens again through the browser as .json paintings do.
TEST_F(AppTest, SaveAddsWpaintAndBothKindsOfPaintingOpen) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(650, 300), 5);
  const Particles painted = water();
  app().files().browseToSaveAs();
  frames(2);
  ASSERT_TRUE(app().files().browsing());
  for (std::size_t k = 0; k < std::string("p.json").size(); ++k) {  // the name offered, gone
    key(SDLK_BACKSPACE, 0);
    frame();
  }
  typeText("drops");
  frame();
  key(SDLK_RETURN, 0);
  frames(3);
  EXPECT_FALSE(app().files().browsing());
  EXPECT_EQ(app().session().path, dir_.file("drops.wpaint"));
  Document saved;
  std::string error;
  ASSERT_TRUE(loadDocument(dir_.file("drops.wpaint"), saved, error)) << error;
  EXPECT_EQ(saved.painting.water.size(), painted.size());
  EXPECT_EQ(test::readText(dir_.file("drops.wpaint")).rfind("{\n  \"format\": \"waterpaint\"", 0),
            0u);

  drag(Vec2(450, 500), Vec2(650, 500), 5);  // changed since, and the change dropped
  app().session().dirty = false;
  key(SDLK_o, KMOD_LCTRL);
  frames(2);
  ASSERT_TRUE(app().files().browsing());
  typeText("drops.wpaint");
  frame();
  key(SDLK_RETURN, 0);
  frames(3);
  EXPECT_EQ(app().session().path, dir_.file("drops.wpaint"));
  EXPECT_TRUE(test::sameBits(water(), painted));
}

// Tab hides every panel, the tool bar and the menu bar, so the painting can be seen, and
// painted, alone: a press where the tool bar was paints; Tab again brings them back, and
// the bar takes the press again.
TEST_F(AppTest, TabHidesAndShowsThePanels) {
  startEmpty(dir_.file("p.json"));
  frames(2);
  const Vec2 onBrushPanel(1200, app().workspace().menuBarHeight() + 10);  // the bar's blank end
  auto press = [&] { drag(onBrushPanel, onBrushPanel + Vec2(2, 0), 1); };
  press();
  EXPECT_EQ(water().size(), 0u) << "the panel took it";
  key(SDLK_TAB, 0);
  frames(2);
  EXPECT_FALSE(app().panelsShown());
  press();
  const std::size_t painted = water().size();
  EXPECT_GT(painted, 0u) << "painted where the panel was";
  key(SDLK_TAB, 0);
  frames(2);
  EXPECT_TRUE(app().panelsShown());
  press();
  EXPECT_EQ(water().size(), painted) << "the panel takes the press again";
}

// The tool bar, clicked as a user would: its tool buttons change the tool, its undo and
// redo undo and redo a stroke, its play button plays; none of the clicks paints.
TEST_F(AppTest, TheToolBarsButtonsChangeTheToolAndUndo) {
  startEmpty(dir_.file("p.json"));
  auto button = [&](ToolButton b) {
    const ScreenRect r = app().toolButton(b);
    EXPECT_GT(r.width(), 20) << static_cast<int>(b);
    return centreOf(r);
  };
  EXPECT_EQ(app().brush().tool, Tool::Paint);
  click(button(ToolButton::Push));
  EXPECT_EQ(app().brush().tool, Tool::Push);
  click(button(ToolButton::Erase));
  EXPECT_EQ(app().brush().tool, Tool::Erase);
  click(button(ToolButton::Paint));
  EXPECT_EQ(app().brush().tool, Tool::Paint);
  EXPECT_EQ(water().size(), 0u) << "the clicks painted";
  drag(Vec2(450, 400), Vec2(750, 400), 10);
  const Particles painted = water();
  ASSERT_GT(painted.size(), 0u);
  click(button(ToolButton::Undo));
  EXPECT_EQ(water().size(), 0u);
  click(button(ToolButton::Redo));
  EXPECT_TRUE(test::sameBits(water(), painted));
  ASSERT_FALSE(app().sim().playing());
  click(button(ToolButton::Play));
  EXPECT_TRUE(app().sim().playing());
}

// The tool bar's symmetry pop-up: chosen in it, radial is set; Escape closes it, and the
// keys work again (while it is open it has the keyboard).
TEST_F(AppTest, EscapeClosesTheSymmetryPopUp) {
  startEmpty(dir_.file("p.json"));
  click(centreOf(app().toolButton(ToolButton::Symmetry)));
  frame();
  ASSERT_FALSE(ImGui::GetCurrentContext()->OpenPopupStack.empty()) << "the pop-up opened";
  key(SDLK_ESCAPE, 0);
  frame();
  EXPECT_TRUE(ImGui::GetCurrentContext()->OpenPopupStack.empty()) << "Escape closed it";
  key(SDLK_4, 0);
  frame();
  EXPECT_EQ(app().brush().tool, Tool::Dropper);
}

// Fit to window (the View panel's button, or Ctrl+0) and the first view of a painting put
// the whole canvas inside the area the bars and the docked column leave, centred there.
TEST_F(AppTest, FitToWindowLeavesThePanelsAreaFree) {
  startEmpty(dir_.file("p.json"));
  const ScreenRect free = app().freeArea();
  ImGuiWindow* column = ImGui::FindWindowByName("Panels (right)");
  ASSERT_NE(column, nullptr);
  EXPECT_NEAR(free.x1, column->Pos.x, 1) << "the free area ends where the column starts";
  EXPECT_NEAR(free.y0, app().toolButton(ToolButton::Paint).y1, 12) << "it starts under the bar";
  auto checkFitted = [&](const char* how) {
    const Canvas& canvas = app().session().document.painting.canvas;
    const Vec2 a = screenOf(Vec2(0, 0)), b = screenOf(Vec2(canvas.width, canvas.height));
    EXPECT_GE(a.x(), free.x0) << how;
    EXPECT_GE(a.y(), free.y0) << how;
    EXPECT_LE(b.x(), free.x1) << how;
    EXPECT_LE(b.y(), free.y1) << how;
    EXPECT_NEAR((a.x() + b.x()) * 0.5, (free.x0 + free.x1) * 0.5, 1) << how;
    EXPECT_NEAR((a.y() + b.y()) * 0.5, (free.y0 + free.y1) * 0.5, 1) << how;
    // It fills the free area's tighter side, less a small margin.
    EXPECT_GT(std::max((b.x() - a.x()) / free.width(), (b.y() - a.y()) / free.height()), 0.9)
        << how;
  };
  app().view() = ViewSettings{};  // the whole window, under the column
  key(SDLK_0, KMOD_LCTRL);
  frame();
  checkFitted("Ctrl+0");
  // The View panel's button: unfold the panel, then click "Fit to window" in it.
  app().view() = ViewSettings{};
  click(centreOf(app().workspace().headerRect(PanelId::View)));
  ASSERT_TRUE(app().workspace().layout()[PanelId::View].open);
  frames(2);
  const ScreenRect view = app().workspace().headerRect(PanelId::View);
  // Under the header: the zoom slider, then the button (one frame height and a spacing each).
  const float line = ImGui::GetFrameHeightWithSpacing();
  click(ImVec2(static_cast<float>(view.x0) + 40, static_cast<float>(view.y1) + line * 1.5f + 4));
  checkFitted("the View panel's button");
  // A painting opened without a view of its own is fitted the same way.
  const std::string file = dir_.file("no-view.json");
  Document d;
  d.painting.water = test::makeWater({{100, 100, 0}});
  std::string error;
  ASSERT_TRUE(saveDocument(file, d, error)) << error;
  app().files().request(FileCommands::Command::Open, file);
  frames(2);
  checkFitted("opened");
}

// The panels' layout is the user's: moved to the other edge (a right click on a panel's
// title), unfolded, hidden, it comes back so after a restart, from the settings file.
TEST_F(AppTest, ThePanelsLayoutSurvivesARestart) {
  startEmpty(dir_.file("p.json"));
  // Method to the left edge: right click its title, then the menu's first item.
  click(centreOf(app().workspace().headerRect(PanelId::Method)), 1);
  ImGuiContext& g = *ImGui::GetCurrentContext();
  ASSERT_FALSE(g.OpenPopupStack.empty()) << "the right click opened the panel's menu";
  ImGuiWindow* menu = g.OpenPopupStack.back().Window;
  ASSERT_NE(menu, nullptr);
  click(ImVec2(menu->Pos.x + menu->Size.x * 0.5f,
               menu->Pos.y + ImGui::GetStyle().WindowPadding.y + ImGui::GetFontSize() * 0.5f));
  EXPECT_EQ(app().workspace().layout()[PanelId::Method].edge, Edge::Left);
  frames(2);
  EXPECT_TRUE(app().workspace().layout()[PanelId::Method].open) << "moved, still unfolded";
  click(centreOf(app().workspace().headerRect(PanelId::Stats)));  // unfolds Stats
  EXPECT_TRUE(app().workspace().layout()[PanelId::Stats].open);
  const Layout chosen = app().workspace().layout();
  EXPECT_LT(app().workspace().headerRect(PanelId::Method).x1, 640) << "drawn on the left";
  EXPECT_GT(app().freeArea().x0, 100) << "the left column takes its room";
  ASSERT_TRUE(std::filesystem::exists(options_.settingsFile));

  app_.reset();
  app_.emplace(window_, options_);
  app().start(dir_.file("p.json"));
  frames(3);
  EXPECT_EQ(app().workspace().layout(), chosen);
  EXPECT_LT(app().workspace().headerRect(PanelId::Method).x1, 640);
  EXPECT_TRUE(app().workspace().layout()[PanelId::Stats].open);
  // Panels > Reset the layout brings back the defaults, and that is kept too.
  app().workspace().setLayout(Layout{});
  frames(2);
  Layout reread;
  std::string error;
  ASSERT_TRUE(loadLayout(options_.settingsFile, reread, error)) << error;
  EXPECT_EQ(reread, Layout{});
}

// A settings file that makes no sense costs nothing: the default layout, and a message
// that names the file and what is wrong; the app starts as ever.
TEST_F(AppTest, ABadSettingsFileGivesTheDefaultLayout) {
  const std::pair<std::string, std::string> cases[] = {
      {"not json", "not a JSON object"},
      {R"({"version": 7, "panels": {}})", "not a version 1 settings file"},
      {R"({"version": 1})", "no \"panels\" object"},
      {R"({"version": 1, "panels": {"Method": {"edge": "top", "open": true, "shown": true}}})",
       "panel Method's edge is \"top\""},
      {R"({"version": 1, "panels": {"View": {"edge": "left"}}})", "panel View needs"},
      {R"({"version": 1, "panels": {}, "right_width": 5})", "\"right_width\" is not a width"},
  };
  for (const auto& [text, why] : cases) {
    test::writeText(options_.settingsFile, text);
    Layout layout;
    layout[PanelId::Stats].open = true;
    std::string error;
    EXPECT_FALSE(loadLayout(options_.settingsFile, layout, error)) << text;
    EXPECT_NE(error.find(why), std::string::npos) << error;
    EXPECT_NE(error.find(options_.settingsFile), std::string::npos) << error;
    EXPECT_EQ(layout, Layout{});
  }
  app_.reset();
  app_.emplace(window_, options_);
  startEmpty(dir_.file("p.json"));
  EXPECT_EQ(app().workspace().layout(), Layout{});
  drag(Vec2(450, 400), Vec2(750, 400), 5);
  EXPECT_GT(water().size(), 0u);
}

// The theme's font is DejaVu Sans (fonts-dejavu-core), rasterised at the size it is drawn
// at; at --ui-scale 2 (a 192 DPI display) the text, the bars and the columns are twice as
// large, and the text is rasterised at twice the size (sharp, not magnified).
TEST_F(AppTest, AtUiScaleTwoTheTextAndTheBarsAreTwiceAsLarge) {
  startEmpty(dir_.file("p.json"));
  EXPECT_NE(window_.fontFile().find("DejaVuSans.ttf"), std::string::npos) << window_.fontFile();
  const float font = ImGui::GetFontSize();
  EXPECT_FLOAT_EQ(ImGui::GetIO().Fonts->Fonts[0]->FontSize, font);
  const double menu = app().workspace().menuBarHeight(), bar = app().workspace().toolBarHeight();
  const double column = app().workspace().columnWidth(Edge::Right);
  const double button = app().toolButton(ToolButton::Paint).width();

  app_.reset();
  window_.close();
  std::string error;
  ASSERT_TRUE(window_.open("test", 1280, 800, error, 2.0f)) << error;
  app_.emplace(window_, options_);
  startEmpty(dir_.file("p.json"));
  EXPECT_FLOAT_EQ(ImGui::GetFontSize(), 2 * font);
  EXPECT_FLOAT_EQ(ImGui::GetIO().Fonts->Fonts[0]->FontSize, 2 * font);
  EXPECT_DOUBLE_EQ(app().workspace().menuBarHeight(), 2 * menu);
  EXPECT_DOUBLE_EQ(app().workspace().toolBarHeight(), 2 * bar);
  EXPECT_DOUBLE_EQ(app().workspace().columnWidth(Edge::Right), 2 * column);
  EXPECT_NEAR(app().toolButton(ToolButton::Paint).width(), 2 * button, 1);
  ImGuiWindow* menuBar = ImGui::FindWindowByName("##MainMenuBar");
  ASSERT_NE(menuBar, nullptr);
  EXPECT_NEAR(menuBar->Size.y, app().workspace().menuBarHeight(), 1) << "as drawn";
}

TEST_F(AppTest, SaveAsFromTheShortcutAndTheMenuIsOneCommand) {
  const std::string file = dir_.file("p.json");
  startEmpty(file);
  ASSERT_TRUE(app().files().saveAs(file));
  key(SDLK_s, KMOD_LCTRL | KMOD_LSHIFT);
  frames(2);
  ASSERT_TRUE(app().files().browsing());
  const FileBrowser& browser = app().files().browser();
  EXPECT_EQ(browser.purpose(), FileBrowser::Purpose::Save);
  EXPECT_EQ(browser.folder(), std::filesystem::path(file).parent_path().string());
  EXPECT_EQ(browser.fileName(), "p.json");
  holdKey(SDLK_ESCAPE);
  ASSERT_FALSE(app().files().browsing());

  app().files().browseToSaveAs();  // what File > Save As... calls
  frames(2);
  ASSERT_TRUE(app().files().browsing());
  EXPECT_EQ(browser.folder(), std::filesystem::path(file).parent_path().string());
  EXPECT_EQ(browser.fileName(), "p.json");
  app().files().fileChosen(FileBrowser::Purpose::Save, dir_.file("copy.json"));  // as its OK does
  EXPECT_EQ(app().session().path, dir_.file("copy.json"));
  EXPECT_TRUE(std::filesystem::exists(dir_.file("copy.json")));
  holdKey(SDLK_ESCAPE);  // the browser, still up (its OK was not pressed), goes
  ASSERT_FALSE(app().files().browsing());

  app().session().path.clear();  // never saved: Save and Save As ask alike
  app().files().save();
  frames(2);
  ASSERT_TRUE(app().files().browsing());
  const std::string saveFolder = browser.folder(), saveName = browser.fileName();
  holdKey(SDLK_ESCAPE);
  key(SDLK_s, KMOD_LCTRL | KMOD_LSHIFT);
  frames(2);
  ASSERT_TRUE(app().files().browsing());
  EXPECT_EQ(browser.folder(), saveFolder);
  EXPECT_EQ(browser.fileName(), saveName);
  EXPECT_EQ(saveName, "painting.wpaint");
  holdKey(SDLK_ESCAPE);
}

// The app waits for input (AppOptions::waitWhenIdle) only when nothing moves and nothing
// is asked: paused, no stroke held, no new state from the simulation, no events.
TEST_F(AppTest, TheAppIsIdleOnlyWhenNothingMoves) {
  startEmpty(dir_.file("p.json"));
  frames(4);
  EXPECT_TRUE(app().idle());
  mouseMotion(Vec2(500, 300));
  frame();
  EXPECT_FALSE(app().idle()) << "an event";
  frames(4);
  ASSERT_TRUE(app().idle());

  mouseButton(SDL_MOUSEBUTTONDOWN, Vec2(500, 300));
  frames(5);
  EXPECT_FALSE(app().idle()) << "a stroke held down";
  mouseButton(SDL_MOUSEBUTTONUP, Vec2(500, 300));
  app().sim().waitIdle();
  frames(5);
  ASSERT_TRUE(app().idle());

  app().sim().requestSteps(1);
  app().sim().waitIdle();
  frame();
  EXPECT_FALSE(app().idle()) << "a new state to show";
  frames(4);
  ASSERT_TRUE(app().idle());

  app().sim().setPlaying(true);
  frames(5);
  EXPECT_FALSE(app().idle()) << "the water moves";
  app().sim().setPlaying(false);
}

// Idle with waiting on, a frame with nothing new draws nothing (the picture on screen is
// still right); an event, or a state the simulation finishes, is drawn.
TEST_F(AppTest, AnIdleAppDrawsOnlyWhatIsNew) {
  app_.reset();
  options_.waitWhenIdle = true;
  app_.emplace(window_, options_);
  startEmpty(dir_.file("p.json"));
  for (int i = 0; i < 5 && !app().idle(); ++i) app().frame();
  ASSERT_TRUE(app().idle());
  const int drawn = ImGui::GetFrameCount();
  app().frame();  // waits a moment for input, then draws nothing
  EXPECT_EQ(ImGui::GetFrameCount(), drawn);
  mouseMotion(Vec2(500, 300));
  app().frame();
  EXPECT_EQ(ImGui::GetFrameCount(), drawn + 1);
  for (int i = 0; i < 5 && !app().idle(); ++i) app().frame();
  ASSERT_TRUE(app().idle());
  app().sim().requestSteps(1);
  app().sim().waitIdle();
  const int before = ImGui::GetFrameCount();
  app().frame();
  EXPECT_EQ(ImGui::GetFrameCount(), before + 1) << "the new step is drawn";
}

TEST_F(AppTest, AFailedSaveSaysSoAndKeepsThePainting) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(650, 300), 5);
  const Particles before = water();
  EXPECT_FALSE(app().files().saveAs(dir_.file("no-such-folder/p.json")));
  EXPECT_FALSE(app().message().empty());
  EXPECT_TRUE(app().session().dirty);
  EXPECT_TRUE(test::sameBits(water(), before));
}

// The disk says no: each refusal is one message that says why, the painting
// stays open and unchanged, and after a failed save the app offers Save As.
TEST_F(AppTest, SavingIntoAReadOnlyFolderSaysWhyAndOffersSaveAs) {
  const test::SmallDisk readOnly(1 << 20, true);
  if (!readOnly.ok()) GTEST_SKIP() << readOnly.why();
  startEmpty(readOnly.file("p.wpaint"));
  drag(Vec2(450, 300), Vec2(650, 300), 5);
  const Particles before = water();
  key(SDLK_s, KMOD_LCTRL);
  frames(2);
  const std::string& m = app().message();
  EXPECT_EQ(m.find("The painting was not saved"), 0u) << m;
  EXPECT_NE(m.find(readOnly.path().string()), std::string::npos) << m;
  EXPECT_TRUE(m.find("read-only disk") != std::string::npos ||
              m.find("may not write") != std::string::npos)
      << m;
  EXPECT_TRUE(app().messageOffersSaveAs());
  EXPECT_TRUE(app().session().dirty);
  EXPECT_TRUE(test::sameBits(water(), before));
  EXPECT_TRUE(std::filesystem::is_empty(readOnly.path()));

  // The offer taken with Save As's own shortcut: the browser, then a folder that can take it.
  key(SDLK_s, static_cast<Uint16>(KMOD_LCTRL | KMOD_LSHIFT));
  frames(2);
  EXPECT_TRUE(app().message().empty());
  ASSERT_TRUE(app().files().browsing());
  EXPECT_EQ(app().files().browser().purpose(), FileBrowser::Purpose::Save);
  app().files().fileChosen(FileBrowser::Purpose::Save, dir_.file("p.wpaint"));
  frame();
  EXPECT_FALSE(app().session().dirty);
  Document saved;
  std::string error;
  ASSERT_TRUE(loadDocument(dir_.file("p.wpaint"), saved, error)) << error;
  EXPECT_TRUE(test::sameBits(saved.painting.water, before));
}

TEST_F(AppTest, SavingToAFullDiskSaysSoAndKeepsTheOldFile) {
  const test::SmallDisk disk(32 * 1024);
  if (!disk.ok()) GTEST_SKIP() << disk.why();
  const std::string file = disk.file("p.wpaint");
  Document small;
  small.painting.water = test::makeWater({{500, 300, 0}, {503, 300, 0}});
  std::string error;
  ASSERT_TRUE(saveDocument(file, small, error)) << error;
  const std::string old = test::readText(file);
  app().start(file);
  app().view() = ViewSettings{};
  frames(2);
  // More water than the disk has room for (about 48 bytes a particle in the file).
  app().brush().radius = 40;
  for (int i = 0; i < 5; ++i) drag(Vec2(450, 150 + 100 * i), Vec2(950, 150 + 100 * i), 10);
  const Particles before = water();
  ASSERT_GT(before.size() * 48, 32u * 1024);
  key(SDLK_s, KMOD_LCTRL);
  frames(2);
  EXPECT_NE(app().message().find("the disk is full"), std::string::npos) << app().message();
  EXPECT_TRUE(app().messageOffersSaveAs());
  EXPECT_TRUE(app().session().dirty);
  EXPECT_TRUE(test::sameBits(water(), before));
  EXPECT_EQ(test::readText(file), old) << "the old painting, byte for byte";
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(disk.path())) ++entries;
  EXPECT_EQ(entries, 1u) << "no temporary file is left";
}

TEST_F(AppTest, APaintingsFileDeletedOrReplacedWhileOpenIsToldOnce) {
  const std::string file = dir_.file("p.wpaint");
  startEmpty(file);
  drag(Vec2(450, 300), Vec2(650, 300), 5);
  key(SDLK_s, KMOD_LCTRL);
  frame();
  ASSERT_FALSE(app().session().dirty);
  const Particles before = water();
  // The app looks at its file every second.
  const auto frameUntilMessage = [this](int tries = 300) {
    for (int i = 0; i < tries && app().message().empty(); ++i) {
      frame();
      SDL_Delay(10);
    }
    return !app().message().empty();
  };

  std::filesystem::remove(file);
  ASSERT_TRUE(frameUntilMessage());
  EXPECT_NE(app().message().find("p.wpaint was deleted"), std::string::npos) << app().message();
  EXPECT_TRUE(app().session().dirty) << "the painting is no longer in a file";
  EXPECT_TRUE(test::sameBits(water(), before));
  app().dismissMessage();
  EXPECT_FALSE(frameUntilMessage(120)) << "told once: " << app().message();
  key(SDLK_s, KMOD_LCTRL);  // written again
  frame();
  EXPECT_FALSE(app().session().dirty);
  Document saved;
  std::string error;
  ASSERT_TRUE(loadDocument(file, saved, error)) << error;
  EXPECT_TRUE(test::sameBits(saved.painting.water, before));

  // Another program writes another painting in its place.
  Document other;
  other.painting.water = test::makeWater({{10, 10, 0}});
  ASSERT_TRUE(saveDocument(file, other, error)) << error;
  ASSERT_TRUE(frameUntilMessage());
  EXPECT_NE(app().message().find("p.wpaint was changed on disk"), std::string::npos)
      << app().message();
  EXPECT_TRUE(app().messageOffersSaveAs());
  EXPECT_TRUE(app().session().dirty);
  EXPECT_TRUE(test::sameBits(water(), before));
  app().dismissMessage();
  EXPECT_FALSE(frameUntilMessage(120)) << "told once: " << app().message();
}

TEST_F(AppTest, AnAutosaveFolderThatCannotBeWrittenIsToldOnce) {
  const test::SmallDisk readOnly(1 << 20, true);
  if (!readOnly.ok()) GTEST_SKIP() << readOnly.why();
  app_.reset();
  options_.recoveryFolder = readOnly.path().string();
  app_.emplace(window_, options_);
  startEmpty(dir_.file("p.wpaint"));
  const auto frameUntilMessage = [this] {
    for (int i = 0; i < 200 && app().message().empty(); ++i) {
      frame();
      SDL_Delay(10);
      app().autosaver().flush();
    }
    return !app().message().empty();
  };
  drag(Vec2(450, 300), Vec2(650, 300), 5);  // autosaved shortly after
  const Particles painted = water();
  ASSERT_TRUE(frameUntilMessage());
  EXPECT_EQ(app().message().find("Autosave is not working"), 0u) << app().message();
  EXPECT_NE(app().message().find(readOnly.path().string()), std::string::npos) << app().message();
  EXPECT_TRUE(test::sameBits(water(), painted));
  app().dismissMessage();
  drag(Vec2(450, 400), Vec2(650, 400), 5);
  EXPECT_FALSE(frameUntilMessage()) << "told once: " << app().message();
  key(SDLK_s, KMOD_LCTRL);  // saving by hand still works
  frame();
  EXPECT_FALSE(app().session().dirty);
  EXPECT_TRUE(std::filesystem::exists(dir_.file("p.wpaint")));
}

TEST_F(AppTest, ATimeLapseThatRunsOutOfSpaceSaysSoAndLeavesNothing) {
  const test::SmallDisk disk(1 << 20);
  if (!disk.ok()) GTEST_SKIP() << disk.why();
  // A disk with 16 KiB left.
  test::writeText(disk.file("filler"), std::string((1 << 20) - 16 * 1024, 'x'));
  startEmpty(dir_.file("p.wpaint"));
  drag(Vec2(450, 300), Vec2(750, 300), 10);
  app().sim().requestSteps(40);
  app().sim().waitIdle();
  const Particles before = water();
  ASSERT_TRUE(app().startVideoExport(disk.file("film.mp4")));
  for (int i = 0; i < 2000 && app().exportingVideo(); ++i) frame();
  EXPECT_FALSE(app().exportingVideo());
  EXPECT_EQ(app().message().find("The time-lapse was not exported"), 0u) << app().message();
  EXPECT_NE(app().message().find("the disk is full"), std::string::npos) << app().message();
  EXPECT_TRUE(test::sameBits(water(), before));
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(disk.path()))
    names.insert(e.path().filename().string());
  EXPECT_EQ(names, std::set<std::string>{"filler"});
}

TEST_F(AppTest, TheMethodPanelRefusesInvalidParametersWithTheReason) {
  startEmpty(dir_.file("p.json"));
  const Params before = app().sim().current()->params;
  // d2 above d1 breaks d1 > d2.
  EXPECT_FALSE(app().editMethod(MethodField::SecondActionDistance, 20));
  EXPECT_NE(app().method().error().find("d1 > d2"), std::string::npos) << app().method().error();
  EXPECT_TRUE(app().method().highlighted(MethodField::FirstActionDistance));
  EXPECT_TRUE(app().method().highlighted(MethodField::SecondActionDistance));
  EXPECT_FALSE(app().method().highlighted(MethodField::Stiffness));
  frames(2);  // the panel draws the refusal; nothing is applied
  EXPECT_EQ(app().sim().current()->params.secondActionDistance, before.secondActionDistance);

  // k·Δt² > 0.5 is refused too.
  EXPECT_TRUE(app().editMethod(MethodField::SecondActionDistance, before.secondActionDistance + 1));
  EXPECT_FALSE(app().editMethod(MethodField::Stiffness, 100));
  EXPECT_NE(app().method().error().find("k*dt^2"), std::string::npos) << app().method().error();
  EXPECT_EQ(app().sim().current()->params.stiffness, before.stiffness);

  // Valid again: applied live, one undo step.
  EXPECT_TRUE(app().editMethod(MethodField::Stiffness, 20));
  EXPECT_TRUE(app().method().error().empty());
  EXPECT_EQ(app().sim().current()->params.stiffness, 20);
  EXPECT_EQ(app().sim().current()->params.secondActionDistance, before.secondActionDistance + 1);
  key(SDLK_z, KMOD_LCTRL);
  frame();
  EXPECT_EQ(app().sim().current()->params.stiffness, before.stiffness);
}

// A stroke released over a panel left ImGui's mouse there, and the next press on
// open canvas, coming in the same frame as the move to it, was taken for the panel's.
TEST_F(AppTest, AStrokeReleasedOverAPanelDoesNotLoseTheNext) {
  startEmpty(dir_.file("p.json"));
  const ImVec2 overBrushPanel(100, 60);
  const Vec2 panelPoint(overBrushPanel.x, overBrushPanel.y);  // canvas = screen at zoom 1
  mouseButton(SDL_MOUSEBUTTONDOWN, Vec2(600, 400));
  frame(ImVec2(600, 400), true);
  mouseMotion(panelPoint);
  frame(overBrushPanel, true);
  mouseButton(SDL_MOUSEBUTTONUP, panelPoint);
  frame(overBrushPanel, false);
  frames(2, overBrushPanel);
  app().sim().waitIdle();
  ASSERT_TRUE(ImGui::GetIO().WantCaptureMouse) << "ImGui's mouse rests over the panel";
  const std::size_t painted = water().size();
  EXPECT_GT(painted, 0u) << "the first stroke painted";
  EXPECT_EQ(app().session().undo.undoCount(), 1u);

  // What a user does next: move onto open canvas and press at once (one frame), paint.
  mouseMotion(Vec2(700, 500));
  mouseButton(SDL_MOUSEBUTTONDOWN, Vec2(700, 500));
  frame();
  for (int i = 1; i <= 5; ++i) {
    mouseMotion(Vec2(700 + 20 * i, 500));
    frame();
  }
  mouseButton(SDL_MOUSEBUTTONUP, Vec2(800, 500));
  frame();
  app().sim().waitIdle();
  EXPECT_GT(water().size(), painted) << "the second stroke painted too";
  EXPECT_EQ(app().session().undo.undoCount(), 2u) << "and is an undo step of its own";

  // A press over the panel still belongs to the panel.
  const std::size_t before = water().size();
  mouseButton(SDL_MOUSEBUTTONDOWN, panelPoint);
  frame(overBrushPanel, true);
  mouseButton(SDL_MOUSEBUTTONUP, panelPoint);
  frame(overBrushPanel, false);
  app().sim().waitIdle();
  EXPECT_EQ(water().size(), before);
  EXPECT_EQ(app().session().undo.undoCount(), 2u);
}

// Every pointer path. A stroke that starts on open canvas paints, and
// is one undo step, wherever the button comes up: over the menu bar, over a panel, outside
// the window (SDL holds the pointer while a button is down, so the release still comes).
// And the stroke after each paints too.
TEST_F(AppTest, AStrokeEndsWhereverTheButtonComesUp) {
  startEmpty(dir_.file("p.json"));
  const Vec2 ends[] = {{700, 8}, {100, 60}, {700, -40}, {1400, 400}, {-30, 300}};
  std::size_t strokes = 0;
  for (const Vec2& end : ends) {
    const double y = 150 + 110.0 * strokes + (strokes >= 3 ? 60 : 0);  // not at y 450
    const std::size_t before = water().size();
    pressAndMove(Vec2(500, y), Vec2(800, y), 5);
    mouseMotion(end);
    frame();
    mouseButton(SDL_MOUSEBUTTONUP, end);
    frame();
    ++strokes;
    EXPECT_GT(water().size(), before) << "the stroke released at " << end.transpose();
    EXPECT_EQ(app().session().undo.undoCount(), strokes) << "released at " << end.transpose();
    EXPECT_GT(waterNear(Vec2(500, y), Vec2(800, y)), 0u);
  }
  expectTheNextStrokePaints(strokes + 1);
}

// The pointer leaves the window mid-stroke and comes back with the button still down: one
// stroke, painted before and after.
TEST_F(AppTest, ThePointerLeavingMidStrokeAndComingBackPaintsOn) {
  startEmpty(dir_.file("p.json"));
  leaveAndComeBack(SDL_BUTTON_LMASK);
  mouseButton(SDL_MOUSEBUTTONUP, Vec2(790, 400));
  frame();
  EXPECT_GT(waterNear(Vec2(500, 300), Vec2(600, 300)), 0u);
  EXPECT_GT(waterNear(Vec2(700, 400), Vec2(790, 400)), 0u) << "painted after coming back";
  EXPECT_EQ(app().session().undo.undoCount(), 1u) << "one stroke";
}

// The button came up outside the window where the app never saw it (another program held
// the pointer): the next move, without the button, ends the stroke; hovering paints
// nothing, and the next press is a stroke and an undo step of its own.
TEST_F(AppTest, AReleaseTheAppNeverSawEndsTheStroke) {
  startEmpty(dir_.file("p.json"));
  leaveAndComeBack(0);
  EXPECT_EQ(waterNear(Vec2(680, 400), Vec2(800, 400)), 0u) << "hovering paints nothing";
  EXPECT_EQ(app().session().undo.undoCount(), 1u);
  expectTheNextStrokePaints(2);
}

// Another window takes the focus mid-stroke: the mouse's and every finger's stroke end
// there, keep what they painted, and paint nothing more until a new press.
TEST_F(AppTest, LosingTheFocusMidStrokeEndsIt) {
  startEmpty(dir_.file("p.json"));
  strokeWithMouseAndFinger(4);
  windowEvent(SDL_WINDOWEVENT_FOCUS_LOST);
  frame();
  windowEvent(SDL_WINDOWEVENT_FOCUS_GAINED);  // back before the button comes up
  moveOnAndExpectNoPaint(4, "on");
  EXPECT_EQ(app().session().undo.undoCount(), 1u);
  expectTheNextStrokePaints(2);
}

// A press over a panel belongs to the panel, however far the drag then goes onto the
// canvas: by the mouse or by a finger.
TEST_F(AppTest, APressOverAPanelDraggedOntoTheCanvasPaintsNothing) {
  startEmpty(dir_.file("p.json"));
  const ImVec2 overBrushPanel(100, 60);
  const Vec2 start(overBrushPanel.x, overBrushPanel.y);
  frames(2, overBrushPanel);
  mouseMotion(start, 0, 0);
  mouseButton(SDL_MOUSEBUTTONDOWN, start);
  frame(overBrushPanel, true);
  for (int i = 1; i <= 6; ++i) {
    const Vec2 p = start + (Vec2(800, 400) - start) * (i / 6.0);
    mouseMotion(p);
    frame(ImVec2(static_cast<float>(p.x()), static_cast<float>(p.y())), true);
  }
  mouseButton(SDL_MOUSEBUTTONUP, Vec2(800, 400));
  frame(ImVec2(800, 400), false);
  finger(SDL_FINGERDOWN, 5, start);
  frame();
  for (int i = 1; i <= 6; ++i) {
    finger(SDL_FINGERMOTION, 5, start + (Vec2(800, 600) - start) * (i / 6.0));
    frame();
  }
  finger(SDL_FINGERUP, 5, Vec2(800, 600));
  frame();
  EXPECT_EQ(water().size(), 0u);
  EXPECT_EQ(app().session().undo.undoCount(), 0u);
}

// Two strokes quick enough to come within one frame, while the simulation plays: two
// strokes, two undo steps, and undoing the second leaves all of the first (its last
// samples were still waiting for the next step when the second began).
TEST_F(AppTest, TwoStrokesWithinOneFrameAreTwoUndoSteps) {
  startEmpty(dir_.file("p.json"));
  app().sim().setStepsPerSecond(2);  // slow: samples wait long for their step
  app().sim().setPlaying(true);
  const Vec2 a0(500, 300), a1(800, 300), b0(500, 500), b1(800, 500);
  mouseMotion(a0, 0, 0);
  mouseButton(SDL_MOUSEBUTTONDOWN, a0);
  mouseMotion(a1);
  mouseButton(SDL_MOUSEBUTTONUP, a1);
  mouseMotion(b0, 0, 0);
  mouseButton(SDL_MOUSEBUTTONDOWN, b0);
  mouseMotion(b1);
  mouseButton(SDL_MOUSEBUTTONUP, b1);
  frame();
  app().sim().setPlaying(false);  // and what is still waiting goes in at once
  app().sim().waitIdle();
  const std::size_t first = waterNear(a0, a1), second = waterNear(b0, b1);
  EXPECT_GT(first, 0u);
  EXPECT_GT(second, 0u);
  EXPECT_EQ(first + second, water().size());
  EXPECT_EQ(app().session().undo.undoCount(), 2u);
  key(SDLK_z, KMOD_LCTRL);
  frame();
  EXPECT_EQ(water().size(), first) << "undo took the second stroke, and only it";
  EXPECT_EQ(waterNear(a0, a1), first);
}

// Fingers: each ends its own stroke wherever it lifts, over a panel too, while another
// paints on; the painting's stroke (one undo step) lasts until the last finger lifts.
TEST_F(AppTest, AFingerLiftedOverAPanelLeavesTheOthersPainting) {
  startEmpty(dir_.file("p.json"));
  finger(SDL_FINGERDOWN, 1, Vec2(500, 300));
  finger(SDL_FINGERDOWN, 2, Vec2(500, 600));
  frame();
  finger(SDL_FINGERMOTION, 1, Vec2(600, 300));
  finger(SDL_FINGERMOTION, 2, Vec2(600, 600));
  frame();
  finger(SDL_FINGERMOTION, 1, Vec2(100, 60));  // onto the Brush panel, and lifted there
  frame();
  finger(SDL_FINGERUP, 1, Vec2(100, 60));
  frame();
  for (int i = 1; i <= 4; ++i) {
    finger(SDL_FINGERMOTION, 2, Vec2(600 + 50 * i, 600));
    frame();
  }
  finger(SDL_FINGERUP, 2, Vec2(800, 600));
  frame();
  EXPECT_GT(waterNear(Vec2(500, 300), Vec2(600, 300)), 0u);
  EXPECT_GT(waterNear(Vec2(650, 600), Vec2(800, 600)), 0u) << "the other finger painted on";
  EXPECT_EQ(app().session().undo.undoCount(), 1u);
  finger(SDL_FINGERDOWN, 3, Vec2(500, 450));
  frame();
  finger(SDL_FINGERMOTION, 3, Vec2(700, 450));
  frame();
  finger(SDL_FINGERUP, 3, Vec2(700, 450));
  frame();
  EXPECT_GT(waterNear(Vec2(500, 450), Vec2(700, 450)), 0u) << "the next touch paints";
  EXPECT_EQ(app().session().undo.undoCount(), 2u);
}

// A dialog that opens mid-stroke (here Ctrl+O, which first asks about unsaved changes)
// takes the pointer: the stroke ends with what it painted and paints nothing under the
// dialog; once the dialog is answered, the next stroke paints.
TEST_F(AppTest, ADialogOpenedMidStrokeEndsTheStroke) {
  startEmpty(dir_.file("p.json"));
  strokeWithMouseAndFinger(6);
  key(SDLK_o, KMOD_LCTRL);
  frame();
  ASSERT_TRUE(app().files().askingUnsaved());
  moveOnAndExpectNoPaint(6, "under the dialog");
  EXPECT_EQ(app().session().undo.undoCount(), 1u);
  key(SDLK_ESCAPE, 0);  // Escape is Cancel, however quickly it is pressed and released
  frames(2);
  EXPECT_FALSE(app().files().askingUnsaved());
  expectTheNextStrokePaints(2);
}

TEST_F(AppTest, TheCohesionChoiceIsOneUndoStepAndIsSaved) {
  startEmpty(dir_.file("p.json"));
  EXPECT_EQ(app().sim().current()->params.cohesion, Cohesion::SecondActionDistance)
      << "a new painting has the default cohesion";
  const std::size_t undos = app().session().undo.undoCount();
  EXPECT_TRUE(app().editCohesion(Cohesion::Unbounded));
  frames(2);
  EXPECT_EQ(app().sim().current()->params.cohesion, Cohesion::Unbounded);
  EXPECT_EQ(app().session().undo.undoCount(), undos + 1);
  EXPECT_TRUE(app().session().dirty);
  key(SDLK_z, KMOD_LCTRL);
  frame();
  EXPECT_EQ(app().sim().current()->params.cohesion, Cohesion::SecondActionDistance);
  key(SDLK_y, KMOD_LCTRL);
  frame();
  EXPECT_EQ(app().sim().current()->params.cohesion, Cohesion::Unbounded);
  ASSERT_TRUE(app().files().saveAs(dir_.file("p.json")));
  Document saved;
  std::string error;
  ASSERT_TRUE(loadDocument(dir_.file("p.json"), saved, error)) << error;
  EXPECT_EQ(saved.painting.params.cohesion, Cohesion::Unbounded);
}

TEST_F(AppTest, TheSimulationRunsOnItsOwnThreadWhileTheUserPaints) {
  startEmpty(dir_.file("p.json"));
  app().sim().setStepsPerSecond(200);
  key(SDLK_SPACE, 0);  // play
  frame();
  ASSERT_TRUE(app().sim().playing());
  const Vec2 a(450, 400), b(850, 400);
  mouseButton(SDL_MOUSEBUTTONDOWN, a);
  frame();
  for (int i = 1; i <= 20; ++i) {
    mouseMotion(a + (b - a) * (i / 20.0));
    frame();
  }
  mouseButton(SDL_MOUSEBUTTONUP, b);
  frame();
  // Frames go on while the thread steps; wait (bounded) for it to have stepped a few times.
  for (int i = 0; i < 2000 && app().sim().current()->step < 10; ++i) frame();
  EXPECT_GE(app().sim().current()->step, 10u);
  EXPECT_GT(app().sim().current()->water.size(), 50u);
  key(SDLK_SPACE, 0);  // pause
  frame();
  EXPECT_FALSE(app().sim().playing());
  const Particles paused = water();
  key(SDLK_z, KMOD_LCTRL);
  frame();
  EXPECT_EQ(water().size(), 0u);
  key(SDLK_y, KMOD_LCTRL);
  frame();
  EXPECT_TRUE(test::sameBits(water(), paused));
}

// The painting's history leads exactly to what is on screen: replaying it from
// its start gives the live water bit for bit, its parameters and its step.
void expectReplayGivesTheLiveState(const SimThread& sim, const std::string& when) {
  PaintingHistory history;
  const std::shared_ptr<const SimState> live = sim.current(history);
  ASSERT_EQ(checkHistory(history), "") << when;
  Replay replay(history);
  replay.runToEnd();
  EXPECT_TRUE(test::sameBits(replay.water(), live->water)) << when;
  EXPECT_TRUE(samePartition(replay.water().region, live->water.region)) << when;
  EXPECT_EQ(replay.params(), live->params) << when;
  EXPECT_EQ(replay.step(), live->step) << when;
}

// Found by the soak (tests/soak): after an undo the water flowed on for some steps, then a
// redo and an undo again. The redo's undo step kept no events, so that undo cut the
// history back to a length whose last events were the redone stroke's, and the painting
// could no longer be saved ("step N is out of order").
TEST_F(AppTest, UndoStepsRedoUndoKeepsTheHistoryWhole) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(650, 300), 5);
  app().sim().requestSteps(5);
  drag(Vec2(450, 400), Vec2(650, 400), 5);
  app().sim().requestSteps(5);
  key(SDLK_z, KMOD_LCTRL);
  frame();
  app().sim().requestSteps(7);  // the water flows on from the undone state
  app().sim().waitIdle();
  const Particles flowed = water();
  key(SDLK_y, KMOD_LCTRL);
  frame();
  app().sim().waitIdle();
  expectReplayGivesTheLiveState(app().sim(), "after undo, steps and redo");
  key(SDLK_z, KMOD_LCTRL);
  frame();
  app().sim().waitIdle();
  EXPECT_TRUE(test::sameBits(water(), flowed)) << "back to where it had flowed";
  expectReplayGivesTheLiveState(app().sim(), "after undo, steps, redo and undo");
  key(SDLK_y, KMOD_LCTRL);
  frame();
  app().sim().waitIdle();
  expectReplayGivesTheLiveState(app().sim(), "and redo again");
  ASSERT_TRUE(app().files().saveAs(dir_.file("p.json"))) << app().message();
}

TEST_F(AppTest, AHistoryMadeInTheAppReplaysToWhatIsOnScreen) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(750, 300), 10);  // paint while paused: edits, no time
  app().sim().requestSteps(3);
  app().brush().tool = Tool::Push;
  drag(Vec2(600, 250), Vec2(600, 350), 6);  // held: acts in the steps while it is down
  app().sim().requestSteps(2);
  ASSERT_TRUE(app().editMethod(MethodField::SecondActionDistance, 7));
  ASSERT_TRUE(app().editCohesion(Cohesion::Unbounded));
  app().sim().requestSteps(4);
  ASSERT_TRUE(app().startImport(std::string(WATERPAINT_ASSETS) + "/contour-circles.png"));
  ASSERT_TRUE(app().applyImport());
  app().sim().requestSteps(2);
  app().brush().tool = Tool::Erase;
  drag(Vec2(500, 300), Vec2(560, 300), 3);
  app().sim().waitIdle();
  expectReplayGivesTheLiveState(app().sim(), "after strokes, steps, parameters and an import");

  for (int i = 0; i < 3; ++i) {
    key(SDLK_z, KMOD_LCTRL);
    frame();
  }
  app().sim().waitIdle();
  expectReplayGivesTheLiveState(app().sim(), "after three undos");
  key(SDLK_y, KMOD_LCTRL);
  frame();
  app().sim().waitIdle();
  expectReplayGivesTheLiveState(app().sim(), "after a redo");
  app().brush().tool = Tool::Paint;
  drag(Vec2(450, 500), Vec2(750, 520), 8);  // a new stroke drops what could be redone
  app().sim().requestSteps(3);
  app().sim().waitIdle();
  expectReplayGivesTheLiveState(app().sim(), "after a stroke following the undos");

  // Saved and read back, the file's history replays to the file's water.
  ASSERT_TRUE(app().files().saveAs(dir_.file("p.json")));
  Document saved;
  std::string error;
  ASSERT_TRUE(loadDocument(dir_.file("p.json"), saved, error)) << error;
  Replay replay(saved.history);
  replay.runToEnd();
  EXPECT_TRUE(test::sameBits(replay.water(), saved.painting.water));
  EXPECT_TRUE(samePartition(replay.water().region, saved.painting.water.region));
  EXPECT_EQ(replay.params(), saved.painting.params);
}

TEST_F(AppTest, AHistoryMadeWhilePlayingReplaysExactly) {
  startEmpty(dir_.file("p.json"));
  app().sim().setStepsPerSecond(300);
  key(SDLK_SPACE, 0);  // play
  frame();
  ASSERT_TRUE(app().sim().playing());
  const auto stroke = [&](Tool tool, const Vec2& a, const Vec2& b) {
    app().brush().tool = tool;
    mouseButton(SDL_MOUSEBUTTONDOWN, a);
    frame();
    for (int i = 1; i <= 12; ++i) {
      mouseMotion(a + (b - a) * (i / 12.0));
      frame();
      SDL_Delay(2);  // steps happen during the stroke
    }
    mouseButton(SDL_MOUSEBUTTONUP, b);
    frame();
  };
  stroke(Tool::Paint, Vec2(450, 400), Vec2(850, 400));
  stroke(Tool::Paint, Vec2(450, 430), Vec2(850, 430));
  ASSERT_TRUE(app().editMethod(MethodField::Stiffness, 12));  // while steps run
  stroke(Tool::Push, Vec2(650, 350), Vec2(650, 480));
  key(SDLK_z, KMOD_LCTRL);  // undo while playing
  frame();
  stroke(Tool::Erase, Vec2(500, 400), Vec2(540, 430));
  key(SDLK_z, KMOD_LCTRL);
  frame();
  key(SDLK_y, KMOD_LCTRL);
  frame();
  for (int i = 0; i < 2000 && app().sim().current()->step < 40; ++i) frame();
  key(SDLK_SPACE, 0);  // pause
  frame();
  app().sim().waitIdle();
  ASSERT_GE(app().sim().current()->step, 40u);
  expectReplayGivesTheLiveState(app().sim(), "after playing");
}

TEST_F(AppTest, SavedReopenedAndPaintedOnTheHistoryStillReplays) {
  const std::string file = dir_.file("p.json");
  startEmpty(file);
  drag(Vec2(450, 300), Vec2(750, 300), 10);
  app().sim().requestSteps(5);
  ASSERT_TRUE(app().files().saveAs(file));
  app().files().request(FileCommands::Command::Open, file);
  frames(2);
  drag(Vec2(450, 500), Vec2(750, 500), 10);
  app().sim().requestSteps(5);
  key(SDLK_z, KMOD_LCTRL);  // undo reaches back to what was opened, no further
  frame();
  key(SDLK_z, KMOD_LCTRL);
  frame();
  drag(Vec2(450, 600), Vec2(750, 600), 10);
  app().sim().requestSteps(3);
  app().sim().waitIdle();
  expectReplayGivesTheLiveState(app().sim(), "after reopening and painting on");
  ASSERT_TRUE(app().files().saveAs(file));
  Document saved;
  std::string error;
  ASSERT_TRUE(loadDocument(file, saved, error)) << error;
  EXPECT_EQ(saved.history.start.water.size(), 0u) << "the history still starts empty";
  Replay replay(saved.history);
  replay.runToEnd();
  EXPECT_TRUE(test::sameBits(replay.water(), saved.painting.water));
}

TEST_F(AppTest, FileReplayPlaysTheHistoryAndLeavingShowsThePaintingAsItWas) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(750, 300), 10);
  app().sim().requestSteps(30);
  drag(Vec2(450, 400), Vec2(750, 400), 10);
  app().sim().requestSteps(30);
  app().sim().waitIdle();
  const std::shared_ptr<const SimState> painting = app().sim().current();
  app().startReplay();
  ASSERT_NE(app().replayPlayer(), nullptr);
  ReplayPlayer& r = *app().replayPlayer();
  EXPECT_EQ(r.water().size(), 0u) << "from the start: the empty sheet";
  r.speed = 50;
  for (int i = 0; i < 500 && r.moving(); ++i) frame();
  EXPECT_EQ(r.tick(), r.totalTicks());
  EXPECT_TRUE(test::sameBits(r.water(), painting->water)) << "played to the end: the painting";
  r.seek(r.totalTicks() / 2);
  frames(3);
  EXPECT_LT(r.water().size(), painting->water.size()) << "halfway: the second stroke not yet";
  r.seek(0);
  frame();
  EXPECT_EQ(r.water().size(), 0u);
  drag(Vec2(450, 500), Vec2(750, 500), 5);  // a stroke during the replay paints nothing
  key(SDLK_ESCAPE, 0);
  frame();
  EXPECT_EQ(app().replayPlayer(), nullptr);
  EXPECT_EQ(app().sim().current(), painting) << "the painting as it was";
}

TEST_F(AppTest, TheTimeLapseExportsBehindAProgressBarAndCancelLeavesNothing) {
  startEmpty(dir_.file("p.json"));
  drag(Vec2(450, 300), Vec2(750, 300), 10);
  app().sim().requestSteps(40);
  app().sim().waitIdle();
  ASSERT_TRUE(app().startVideoExport(dir_.file("cancelled.mp4")));
  frame();
  EXPECT_TRUE(app().exportingVideo());
  app().cancelVideoExport();
  frame();
  EXPECT_FALSE(std::filesystem::exists(dir_.file("cancelled.mp4")));
  for (const auto& entry : std::filesystem::directory_iterator(dir_.path()))
    EXPECT_EQ(entry.path().filename().string().find("partial"), std::string::npos);

  ASSERT_TRUE(app().startVideoExport(dir_.file("t.mp4")));
  for (int i = 0; i < 2000 && app().exportingVideo(); ++i) frame();
  EXPECT_FALSE(app().exportingVideo());
  EXPECT_NE(app().message().find("t.mp4"), std::string::npos) << app().message();
  const test::CommandResult probe = test::runCommand(
      "ffprobe -v error -select_streams v:0 -show_entries stream=codec_name,width,height -of "
      "default=nw=1 " +
          dir_.file("t.mp4"),
      dir_);
  EXPECT_NE(probe.out.find("codec_name=h264"), std::string::npos) << probe.out << probe.err;
  EXPECT_NE(probe.out.find("width=1280"), std::string::npos) << probe.out;
}

TEST_F(AppTest, ReflowingUnderAnotherD2GivesANewPaintingAndLeavesTheFile) {
  const std::string file = dir_.file("p.json");
  startEmpty(file);
  drag(Vec2(450, 300), Vec2(750, 300), 10);
  app().sim().requestSteps(40);
  ASSERT_TRUE(app().files().saveAs(file));
  const std::string saved = test::readText(file);
  const Particles before = water();
  ASSERT_TRUE(app().editMethod(MethodField::FirstActionDistance, 16));
  ASSERT_TRUE(app().editMethod(MethodField::SecondActionDistance, 10));
  app().reflow();
  frame();
  ASSERT_TRUE(app().files().askingUnsaved()) << "the parameter change is not saved yet";
  app().files().answerUnsaved(UnsavedAnswer::Discard);
  for (int i = 0; i < 500 && app().busy(); ++i) frame();
  frames(2);
  EXPECT_TRUE(app().session().path.empty()) << "a new, untitled painting";
  EXPECT_EQ(test::readText(file), saved) << "the old file stays as it was";
  EXPECT_EQ(app().sim().current()->params.secondActionDistance, 10);
  EXPECT_EQ(water().size(), before.size());
  EXPECT_FALSE(test::sameBits(water(), before)) << "the same drops, flowed otherwise";
  PaintingHistory history;
  app().sim().current(history);
  EXPECT_EQ(history.start.params.secondActionDistance, 10);
  expectReplayGivesTheLiveState(app().sim(), "after the re-flow");
}

// ---- inks -------------------------------------------------------------------------------

// The same pigment, bit for bit.
bool samePigment(const Pigment& a, const Pigment& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}

// The particles from `from` on carry `ink`, bit for bit; and there are some.
void expectInk(const Particles& w, std::size_t from, const Pigment& ink, const std::string& what) {
  ASSERT_GT(w.size(), from) << what << ": painted nothing";
  for (std::size_t i = from; i < w.size(); ++i)
    ASSERT_TRUE(samePigment(w.pigment[i], ink))
        << what << ": particle " << i << " carries " << w.pigment[i].transpose() << ", not "
        << ink.transpose();
}

// The tool bar's colour well, clicked as a user would: a click in its picker's square
// chooses a colour, and a stroke lays water of that ink (inkOfColour of it); the colour is
// then in the palette, clear water is always there, and a swatch's click chooses its colour.
TEST_F(AppTest, AColourChosenInTheToolBarIsTheInkOfTheStroke) {
  startEmpty(dir_.file("p.json"));
  ASSERT_EQ(app().brush().ink, kClearWater) << "a new painting paints clear water";
  const ScreenRect well = app().toolButton(ToolButton::Ink);
  ASSERT_GT(well.width(), 20);
  click(centreOf(well));
  frame();
  ASSERT_FALSE(ImGui::GetCurrentContext()->OpenPopupStack.empty()) << "the pop-up opened";
  const ScreenRect square = app().inkSquare();
  ASSERT_GT(square.width(), 100);
  ASSERT_EQ(app().inkSwatches().size(), 1u) << "clear water, and nothing used yet";
  // Red's hue (white has none: ImGui starts at 0), saturation 0.8 and value 0.7.
  click(ImVec2(static_cast<float>(square.x0 + 0.8 * square.width()),
               static_cast<float>(square.y0 + 0.3 * square.height())));
  const Rgb chosen = app().brush().ink;
  EXPECT_GT(chosen.r, chosen.g + 0.3f) << hexColour(chosen);
  EXPECT_NEAR(chosen.g, chosen.b, 0.02f) << hexColour(chosen);
  key(SDLK_ESCAPE, 0);
  frame();
  EXPECT_TRUE(ImGui::GetCurrentContext()->OpenPopupStack.empty()) << "Escape closed it";
  EXPECT_EQ(water().size(), 0u) << "the clicks painted nothing";
  EXPECT_EQ(app().brush().ink, chosen);

  drag(Vec2(450, 300), Vec2(750, 300), 10);
  const Pigment ink = inkOfColour(chosen);
  expectInk(water(), 0, ink, "the stroke");
  for (int c = 0; c < 3; ++c) EXPECT_GT(ink[c], 0.0) << "no channel full: inkOfColour's bits";
  ASSERT_EQ(app().palette().recent().size(), 1u);
  EXPECT_EQ(app().palette().recent().front(), chosen) << "painted with: used";
  const std::size_t first = water().size();

  // Clear water from the pop-up: clear water's pigment, +0 bit for bit.
  click(centreOf(well));
  frame();
  ASSERT_EQ(app().inkSwatches().size(), 2u) << "clear water and the colour used";
  click(centreOf(app().inkSwatches()[0]));
  EXPECT_EQ(app().brush().ink, kClearWater);
  key(SDLK_ESCAPE, 0);
  frame();
  drag(Vec2(450, 500), Vec2(750, 500), 10);
  expectInk(water(), first, Pigment::Zero(), "clear water");
  EXPECT_EQ(app().palette().recent().size(), 1u) << "clear water is not listed: always there";
  const std::size_t second = water().size();

  // The colour used, again from its swatch: the same bits.
  click(centreOf(well));
  frame();
  ASSERT_EQ(app().inkSwatches().size(), 2u);
  click(centreOf(app().inkSwatches()[1]));
  EXPECT_EQ(app().brush().ink, chosen);
  key(SDLK_ESCAPE, 0);
  frame();
  app().brush().tool = Tool::Dropper;  // the dropper lays it too
  mouseButton(SDL_MOUSEBUTTONDOWN, Vec2(600, 650));
  frame();
  mouseButton(SDL_MOUSEBUTTONUP, Vec2(600, 650));
  frame();
  expectInk(water(), second, ink, "the drop");
  EXPECT_EQ(app().session().undo.undoCount(), 3u) << "three strokes, no step for a click";
}

// The palette: the colours painted with, the last first, each once, at most eight; clear
// water never listed.
TEST(InkPalette, TheLastColoursUsedFirstEachOnce) {
  InkPalette palette;
  palette.use(kClearWater);
  EXPECT_TRUE(palette.recent().empty());
  for (int i = 0; i < 10; ++i) palette.use(Rgb{static_cast<float>(i) / 16, 0.5f, 0.5f});
  ASSERT_EQ(palette.recent().size(), InkPalette::kMaxColours);
  EXPECT_EQ(palette.recent().front(), (Rgb{9.0f / 16, 0.5f, 0.5f}));
  EXPECT_EQ(palette.recent().back(), (Rgb{2.0f / 16, 0.5f, 0.5f})) << "the oldest dropped";
  palette.use(Rgb{0.5f, 0.5f, 0.5f});
  EXPECT_EQ(palette.recent().front(), (Rgb{0.5f, 0.5f, 0.5f}));
  EXPECT_EQ(palette.recent().size(), InkPalette::kMaxColours) << "moved up, not added twice";
  EXPECT_EQ(palette.recent()[1], (Rgb{9.0f / 16, 0.5f, 0.5f}));
}

// The picker: Alt+click on an inked drop takes its colour into the brush and paints
// nothing; over no water nothing changes; I does the same under the pointer. The water
// painted then carries the picked colour's ink, and the painting saved and reopened has
// the same pigments bit for bit.
TEST_F(AppTest, ThePickerTakesTheColourOfADropAndThePaintingKeepsIt) {
  const std::string file = dir_.file("inked.wpaint");
  const Pigment drop(0.3, 1.2, 0.05);  // a blue-green ink
  Document d;
  d.painting.water = test::makeWater({{600, 400, 0}, {604, 400, 0}, {600, 404, 0}, {604, 404, 0}});
  for (Pigment& p : d.painting.water.pigment) p = drop;
  std::string error;
  ASSERT_TRUE(saveDocument(file, d, error)) << error;
  app().start(file);
  app().view() = ViewSettings{};
  frames(2);
  ASSERT_EQ(app().brush().ink, kClearWater);
  auto altClick = [&](const Vec2& at) {
    keyEvent(SDL_KEYDOWN, SDLK_LALT, KMOD_LALT);
    frame();
    SDL_SetModState(KMOD_LALT);
    mouseMotion(at, 0, 0);
    mouseButton(SDL_MOUSEBUTTONDOWN, at);
    frame();
    mouseButton(SDL_MOUSEBUTTONUP, at);
    frame();
    SDL_SetModState(KMOD_NONE);
    keyEvent(SDL_KEYUP, SDLK_LALT);
    frames(2);
  };
  altClick(Vec2(900, 600));  // no water there
  EXPECT_EQ(app().brush().ink, kClearWater) << "over no water nothing changes";
  altClick(Vec2(602, 402));
  const Rgb picked = app().brush().ink;
  const std::optional<Pigment> mean = meanPigmentNear(water(), Vec2(602, 402), 3 * 2.0);
  ASSERT_TRUE(mean);
  EXPECT_EQ(picked, colourOfInk(*mean)) << "the mean of the drop's four particles";
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(inkOfColour(picked)[c], drop[c], 1e-6) << "the drop's ink, to a float's rounding";
  EXPECT_EQ(water().size(), 4u) << "Alt+click paints nothing";
  EXPECT_EQ(app().session().undo.undoCount(), 0u) << "nor is it an undo step";
  EXPECT_FALSE(app().session().dirty);

  // I, with the pointer over the drop.
  app().brush().ink = kClearWater;
  mouseMotion(Vec2(601, 401), 0, 0);
  frame();
  holdKey(SDLK_i);
  EXPECT_EQ(app().brush().ink, picked) << "I picks under the pointer";

  drag(Vec2(450, 250), Vec2(750, 250), 10);
  const Particles painted = water();
  expectInk(painted, 4, inkOfColour(picked), "the stroke");
  for (std::size_t i = 4; i < painted.size(); ++i)
    for (int c = 0; c < 3; ++c)
      ASSERT_NEAR(painted.pigment[i][c], drop[c], 1e-6) << "the drop's ink, to a float's rounding";

  key(SDLK_s, KMOD_LCTRL);  // the real Save, to the file it came from
  frame();
  ASSERT_FALSE(app().session().dirty) << app().message();
  Document saved;
  ASSERT_TRUE(loadDocument(file, saved, error)) << error;
  EXPECT_TRUE(test::sameBits(saved.painting.water, painted));
  EXPECT_EQ(saved.brush.ink, picked) << "the brush's colour is the painting's";
  // Reopened in the app.
  app().brush().ink = kClearWater;
  app().files().request(FileCommands::Command::Open, file);
  for (int i = 0; i < 100 && app().busy(); ++i) frame();
  frames(2);
  EXPECT_TRUE(test::sameBits(water(), painted));
  EXPECT_EQ(water().region, saved.painting.water.region);
  EXPECT_EQ(app().brush().ink, picked);
}

// Undo of a stroke takes its colour with it; the Inks panel's Dry now dries everything
// into the stain, one undo step, which gives the water back bit for bit (positions,
// regions, pigment, stain); redo dries it again; and the history replays all of it, the
// app's replay showing the inks.
TEST_F(AppTest, UndoTakesAStrokesColourAndUndoOfDryNowGivesTheWaterBack) {
  startEmpty(dir_.file("p.json"));
  const Rgb red{0.8f, 0.2f, 0.1f}, blue{0.1f, 0.3f, 0.9f};
  app().brush().ink = red;
  drag(Vec2(450, 300), Vec2(750, 300), 10);
  app().sim().requestSteps(3);
  const Particles afterRed = water();
  app().brush().ink = blue;
  drag(Vec2(450, 500), Vec2(750, 500), 10);
  expectInk(water(), afterRed.size(), inkOfColour(blue), "the blue stroke");
  key(SDLK_z, KMOD_LCTRL);
  frame();
  EXPECT_TRUE(test::sameBits(water(), afterRed)) << "the blue stroke undone";
  for (const Pigment& p : water().pigment)
    ASSERT_TRUE(samePigment(p, inkOfColour(red))) << "no blue left";
  key(SDLK_y, KMOD_LCTRL);
  frame();
  app().sim().requestSteps(2);
  const Particles wet = water();
  const std::size_t undos = app().session().undo.undoCount();

  click(centreOf(app().workspace().headerRect(PanelId::Inks)));  // unfold the Inks panel
  ASSERT_TRUE(app().workspace().layout()[PanelId::Inks].open);
  const ScreenRect button = app().inksPanel().dryNowButton;
  ASSERT_GT(button.width(), 0);
  click(centreOf(button));
  const Particles dried = water();
  EXPECT_TRUE(dried.empty()) << "all of it dried";
  EXPECT_EQ(dried.stain.size(), wet.size()) << "every particle inked: a dot each";
  EXPECT_EQ(app().session().undo.undoCount(), undos + 1) << "Dry now is one undo step";

  key(SDLK_z, KMOD_LCTRL);
  frame();
  EXPECT_TRUE(test::sameBits(water(), wet)) << "undo gives the water back bit for bit";
  EXPECT_EQ(water().region, wet.region);
  EXPECT_EQ(water().stain.dryingSteps, wet.stain.dryingSteps);
  key(SDLK_y, KMOD_LCTRL);
  frame();
  EXPECT_TRUE(test::sameBits(water(), dried)) << "redo dries again";
  expectReplayGivesTheLiveState(app().sim(), "after Dry now, undone and redone");

  // File > Replay: the water it shows carries the inks before it dries, the stain after.
  app().startReplay();
  ASSERT_NE(app().replayPlayer(), nullptr);
  ReplayPlayer& r = *app().replayPlayer();
  r.playing = false;
  auto show = [&](std::uint64_t t) {
    r.seek(t);
    for (int i = 0; i < 1000 && r.moving(); ++i) r.update(0, 1000);
  };
  bool inked = false;
  for (std::uint64_t t = 0; t <= r.totalTicks() && !inked; ++t) {
    show(t);
    inked = anyPigment(r.water());
  }
  EXPECT_TRUE(inked) << "the replay's water carries the strokes' inks";
  show(r.totalTicks());
  frame();
  EXPECT_TRUE(test::sameBits(r.water(), dried)) << "and ends dried, with the stain";
  key(SDLK_ESCAPE, 0);
  frame();
  EXPECT_EQ(app().replayPlayer(), nullptr);
}

// The Inks panel's sliders set the parameters' bleed and drying as the Method panel's
// fields do: each drag one undo step, a Params event of the history, saved in the file.
// The card's tilt through the real event loop: the View panel's tilt card dragged tilts the
// card, a big drop runs downhill while a small one holds on, Level stops it, and undo
// takes the run back; Ctrl+arrows tilt it by steps.
TEST_F(AppTest, TheTiltCardMakesABigDropRunLevelStopsItAndUndoTakesTheRunBack) {
  startEmpty(dir_.file("p.json"));
  key(SDLK_4, 0);
  for (int i = 0; i < 6; ++i) key(SDLK_RIGHTBRACKET, 0);  // radius 35.8: about 250 particles
  frame();
  auto lay = [&](const Vec2& at, double seconds) {
    holdButton(at, seconds);
    app().sim().waitIdle();
  };
  lay(Vec2(600, 300), kDropGrowSeconds + 0.3);
  const std::size_t big = water().size();
  ASSERT_GT(big, 200u);
  for (int i = 0; i < 6; ++i) key(SDLK_LEFTBRACKET, 0);
  frame();
  lay(Vec2(800, 300), 0.15);
  const std::size_t small = water().size() - big;  // the brush's disc holds 28 at most
  ASSERT_GT(small, 0u);
  ASSERT_LT(static_cast<double>(small), runningSize(Params{.tilt = 20}));
  app().sim().requestSteps(20);  // both settle
  app().sim().waitIdle();
  auto centre = [&](bool ofBig) -> Vec2 {  // a Vec2, not an expression on a local
    Vec2 c = Vec2::Zero();
    const Particles& w = water();
    for (std::size_t i = ofBig ? 0 : big; i < (ofBig ? big : w.size()); ++i) c += w.position[i];
    return c / static_cast<double>(ofBig ? big : small);
  };
  const Vec2 bigAt = centre(true), smallAt = centre(false);
  const Particles before = water();

  // The other panels folded, as a user makes room, and the View panel unfolded.
  for (const PanelId id :
       {PanelId::Method, PanelId::Inks, PanelId::Simulation, PanelId::Render, PanelId::Stats}) {
    if (app().workspace().layout()[id].open) click(centreOf(app().workspace().headerRect(id)));
  }
  click(centreOf(app().workspace().headerRect(PanelId::View)));
  ASSERT_TRUE(app().workspace().layout()[PanelId::View].open);
  frames(2);
  const ScreenRect card = app().tiltControl().card;
  ASSERT_GT(card.width(), 40);
  ASSERT_LT(card.y1, app().screen().height) << "on screen";
  // Dragged from the card's middle half way to its bottom edge: 30° or so, downhill +y.
  const ImVec2 middle = centreOf(card);
  const std::size_t undos = app().session().undo.undoCount();
  frames(2, middle);
  frame(middle, true);
  for (int i = 1; i <= 5; ++i)
    frame(ImVec2(middle.x, middle.y + static_cast<float>(card.height() * 0.25 * i / 5)), true);
  frame(ImVec2(middle.x, middle.y + static_cast<float>(card.height() * 0.25)), false);
  frames(2);
  const Params tilted = app().sim().current()->params;
  EXPECT_GT(tilted.tilt, 20);
  EXPECT_LT(tilted.tilt, 40);
  EXPECT_NEAR(tilted.tiltDirection, 90, 1);
  EXPECT_EQ(app().session().undo.undoCount(), undos + 1) << "one drag, one undo step";

  app().sim().requestSteps(100);
  app().sim().waitIdle();
  EXPECT_GT(centre(true).y() - bigAt.y(), 30) << "the big drop ran downhill";
  EXPECT_LT((centre(false) - smallAt).norm(), 0.5) << "the small one held on";

  click(centreOf(app().tiltControl().level));
  EXPECT_EQ(app().sim().current()->params.tilt, 0.0);
  const double stopped = centre(true).y();
  app().sim().requestSteps(60);
  app().sim().waitIdle();
  EXPECT_LT(std::abs(centre(true).y() - stopped), 3) << "level: it stops";

  key(SDLK_z, KMOD_LCTRL);  // the level
  frame();
  key(SDLK_z, KMOD_LCTRL);  // the tilt, and the run with it
  frame();
  app().sim().waitIdle();
  EXPECT_EQ(app().sim().current()->params.tilt, 0.0);
  EXPECT_TRUE(test::sameBits(water(), before)) << "undo takes the run back";

  key(SDLK_RIGHT, KMOD_LCTRL);
  key(SDLK_RIGHT, KMOD_LCTRL);
  frame();
  EXPECT_EQ(app().sim().current()->params.tilt, 2 * kTiltKeyStep);
  EXPECT_EQ(app().sim().current()->params.tiltDirection, 0);
  key(SDLK_l, KMOD_LCTRL);
  frame();
  EXPECT_EQ(app().sim().current()->params.tilt, 0.0);
}

TEST_F(AppTest, BleedAndDryingSetInTheInksPanelAreInTheHistoryAndTheFile) {
  startEmpty(dir_.file("p.json"));
  app().brush().ink = Rgb{0.2f, 0.4f, 0.8f};
  drag(Vec2(450, 300), Vec2(750, 300), 10);
  click(centreOf(app().workspace().headerRect(PanelId::Inks)));
  ASSERT_TRUE(app().workspace().layout()[PanelId::Inks].open);
  const std::size_t undos = app().session().undo.undoCount();
  auto at = [](const ScreenRect& r, double share) {
    return ImVec2(static_cast<float>(r.x0 + share * r.width()),
                  static_cast<float>((r.y0 + r.y1) * 0.5));
  };
  ASSERT_GT(app().inksPanel().bleed.width(), 50);
  click(at(app().inksPanel().bleed, 0.6));
  const double bleed = app().sim().current()->params.bleed;
  EXPECT_GT(bleed, 0.3 * kBleedRange.hi);
  EXPECT_LT(bleed, 0.9 * kBleedRange.hi);
  click(at(app().inksPanel().drying, 0.5));
  const double drying = app().sim().current()->params.drying;
  EXPECT_GT(drying, 0.2 * kDryingRange.hi);
  EXPECT_LT(drying, 0.8 * kDryingRange.hi);
  EXPECT_EQ(app().sim().current()->params.bleed, bleed);
  EXPECT_EQ(app().session().undo.undoCount(), undos + 2) << "one undo step each";
  EXPECT_TRUE(app().session().dirty);

  PaintingHistory history;
  app().sim().current(history);
  ASSERT_GE(history.events.size(), 2u);
  const HistoryEvent& last = history.events.back();
  ASSERT_EQ(last.kind, HistoryEventKind::Params);
  EXPECT_EQ(last.params.bleed, bleed);
  EXPECT_EQ(last.params.drying, drying);
  EXPECT_EQ(history.events[history.events.size() - 2].kind, HistoryEventKind::Params);
  EXPECT_EQ(history.events[history.events.size() - 2].params.drying, 0.0);

  key(SDLK_z, KMOD_LCTRL);
  frame();
  EXPECT_EQ(app().sim().current()->params.drying, 0.0) << "undone as the method's are";
  EXPECT_EQ(app().sim().current()->params.bleed, bleed);
  key(SDLK_y, KMOD_LCTRL);
  frame();
  EXPECT_EQ(app().sim().current()->params.drying, drying);

  // The Method panel's Reset to defaults leaves the inks' rates as they are.
  Params applied;
  MethodEdit method;
  method.follow(app().sim().current()->params);
  ASSERT_TRUE(method.resetToDefaults(applied));
  EXPECT_EQ(applied.bleed, bleed);
  EXPECT_EQ(applied.drying, drying);

  app().sim().requestSteps(5);  // they act: the water bleeds and dries
  app().sim().waitIdle();
  expectReplayGivesTheLiveState(app().sim(), "after bleed and drying were set");
  ASSERT_TRUE(app().files().saveAs(dir_.file("p.json"))) << app().message();
  Document saved;
  std::string error;
  ASSERT_TRUE(loadDocument(dir_.file("p.json"), saved, error)) << error;
  EXPECT_EQ(saved.painting.params.bleed, bleed);
  EXPECT_EQ(saved.painting.params.drying, drying);
  ASSERT_FALSE(saved.history.events.empty());
  std::size_t paramEvents = 0;
  for (const HistoryEvent& e : saved.history.events)
    paramEvents += e.kind == HistoryEventKind::Params;
  EXPECT_EQ(paramEvents, 2u);
  Replay replay(saved.history);
  replay.runToEnd();
  EXPECT_TRUE(test::sameBits(replay.water(), saved.painting.water));
  EXPECT_EQ(replay.params(), saved.painting.params);
}

TEST_F(AppTest, RadiusByBracketsAndWheel) {
  startEmpty(dir_.file("p.json"));
  const double r = app().brush().radius;
  key(SDLK_RIGHTBRACKET, 0);
  frame();
  EXPECT_GT(app().brush().radius, r);
  key(SDLK_LEFTBRACKET, 0);
  key(SDLK_LEFTBRACKET, 0);
  frame();
  EXPECT_LT(app().brush().radius, r);

  // The wheel over open canvas: each notch away from the user makes the brush 1.1 times
  // larger, each towards the user 1.1 times smaller; a touchpad's fraction of a notch, that
  // fraction's power of 1.1. Several in one frame all count.
  const Vec2 canvas(640, 400);
  const double w = app().brush().radius;
  wheel(canvas, 1);
  frame();
  EXPECT_DOUBLE_EQ(app().brush().radius, w * 1.1) << "one notch up";
  wheel(canvas, -1);
  frame();
  EXPECT_DOUBLE_EQ(app().brush().radius, w) << "one notch down";
  wheel(canvas, -1);
  wheel(canvas, -1);
  frame();
  EXPECT_DOUBLE_EQ(app().brush().radius, w / 1.1 / 1.1) << "two notches down in one frame";
  wheel(canvas, 2);
  frame();
  EXPECT_DOUBLE_EQ(app().brush().radius, w) << "a turn of two notches up";
  wheel(canvas, 0, 0.5f);
  frame();
  EXPECT_DOUBLE_EQ(app().brush().radius, w * std::sqrt(1.1)) << "half a notch on a touchpad";

  // Clamped to the brush's range (model/document.h, the Brush panel's slider range), and
  // the wheel works on from there.
  constexpr double kMin = 1.0, kMax = 400.0;
  static_assert(kMin == kMinBrushRadius && kMax == kMaxBrushRadius);
  for (int i = 0; i < 80; ++i) wheel(canvas, 1);  // 1.1^80 times: far past the largest
  frame();
  EXPECT_EQ(app().brush().radius, kMax);
  wheel(canvas, -1);
  frame();
  EXPECT_DOUBLE_EQ(app().brush().radius, kMax / 1.1);
  for (int i = 0; i < 100; ++i) wheel(canvas, -1);  // 1.1^-100 times: far past the smallest
  frame();
  EXPECT_EQ(app().brush().radius, kMin);
  wheel(canvas, 1);
  frame();
  EXPECT_DOUBLE_EQ(app().brush().radius, kMin * 1.1);
}

// ---- the command line -------------------------------------------------------------------

TEST(AppArgs, ShadingAndTheFileAreReadInAnyOrder) {
  std::string error;
  auto args = parseAppArgs({}, error);
  ASSERT_TRUE(args) << error;
  EXPECT_EQ(args->shading, ShadingChoice::Auto);
  EXPECT_TRUE(args->file.empty());
  EXPECT_FALSE(args->help);
  args = parseAppArgs({"--shading", "cpu", "p.json"}, error);
  ASSERT_TRUE(args) << error;
  EXPECT_EQ(args->shading, ShadingChoice::Cpu);
  EXPECT_EQ(args->file, "p.json");
  args = parseAppArgs({"p.json", "--shading", "gpu"}, error);
  ASSERT_TRUE(args) << error;
  EXPECT_EQ(args->shading, ShadingChoice::Gpu);
  EXPECT_EQ(args->file, "p.json");
  args = parseAppArgs({"--shading", "auto"}, error);
  ASSERT_TRUE(args) << error;
  EXPECT_EQ(args->shading, ShadingChoice::Auto);
  for (const char* help : {"-h", "--help"}) {
    args = parseAppArgs({help}, error);
    ASSERT_TRUE(args) << error;
    EXPECT_TRUE(args->help);
  }
  EXPECT_NE(std::string(kAppUsage).find("--shading auto|cpu|gpu"), std::string::npos);
  args = parseAppArgs({"--ui-scale", "1.5", "p.json"}, error);
  ASSERT_TRUE(args) << error;
  EXPECT_EQ(args->uiScale, 1.5f);
  args = parseAppArgs({"--ui-scale", "auto"}, error);
  ASSERT_TRUE(args) << error;
  EXPECT_FALSE(args->uiScale);
}

TEST(AppArgs, ABadShadingAnUnknownOptionOrASecondFileIsRefusedSayingWhy) {
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{"--shading", "bogus"}, "--shading must be one of auto, cpu, gpu, not 'bogus'"},
      {{"--shading"}, "--shading needs a value: auto, cpu or gpu"},
      {{"--shading", "cpu", "--shading", "gpu"}, "--shading given twice"},
      {{"--bogus"}, "unknown option --bogus"},
      {{"a.json", "b.json"}, "unexpected argument b.json (one FILE at most)"},
      {{"--ui-scale"}, "--ui-scale needs a value: auto, or a number from 0.5 to 4"},
      {{"--ui-scale", "9"}, "--ui-scale 9: give auto, or a number from 0.5 to 4"},
      {{"--ui-scale", "2x"}, "--ui-scale 2x: give auto, or a number from 0.5 to 4"},
      {{"--ui-scale", "2", "--ui-scale", "1"}, "--ui-scale given twice"},
  };
  for (const auto& [args, message] : cases) {
    std::string error;
    EXPECT_FALSE(parseAppArgs(args, error)) << message;
    EXPECT_EQ(error, message);
  }
}

// The real program: wrong usage is one line on stderr and exit 2, before any window opens
// (`timeout` ends it should it open one after all); --help names the flag.
TEST(AppArgs, TheProgramExitsTwoOnABadShadingAndItsHelpNamesTheFlag) {
  TempDir dir;
  const std::string app = std::string("SDL_VIDEODRIVER=offscreen timeout 20 ") + WATERPAINT_APP;
  const test::CommandResult bad = test::runCommand(app + " --shading bogus", dir);
  EXPECT_EQ(bad.exitCode, 2) << bad.err;
  EXPECT_EQ(bad.err,
            "waterpaint: --shading must be one of auto, cpu, gpu, not 'bogus' (waterpaint --help "
            "for usage)\n");
  EXPECT_EQ(test::runCommand(app + " --no-such-flag", dir).exitCode, 2);
  const test::CommandResult help = test::runCommand(app + " --help", dir);
  EXPECT_EQ(help.exitCode, 0) << help.err;
  EXPECT_EQ(help.out, kAppUsage);
  // --version: the project's version and where the assets are (a build tree: the
  // source tree's), and no window.
  const test::CommandResult version = test::runCommand(app + " --version", dir);
  EXPECT_EQ(version.exitCode, 0) << version.err;
  EXPECT_EQ(version.out, "waterpaint " WATERPAINT_VERSION "\nassets: " +
                             std::filesystem::path(WATERPAINT_ASSETS).lexically_normal().string() +
                             "\n");
  EXPECT_EQ(test::runCommand(app + " --version --shading bogus", dir).exitCode, 2);
}

}  // namespace
}  // namespace wp
