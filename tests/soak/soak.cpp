// waterpaint-soak: the painting app driven through a long day of work, and until it is killed
// (how they judge and how to run them: docs/reliability.md).
//
// How it drives the app: this program runs the real App
// (src/app/app.h) in a real SDL window, SDL's x11 driver under Xvfb (scripts/soak and
// scripts/kill-test run it under `xvfb-run -a -s "-screen 0 1600x1000x24"`), with the loop of
// src/app/main.cpp split as tests/test_app.cpp splits it (processEvents, beginFrame,
// endFrame), and works in it as a user would:
// - synthetic SDL events pushed with SDL_PushEvent through that loop: mouse down, motion and
//   up for strokes (the middle button to pan), the wheel (with Ctrl held to zoom), keys for
//   the shortcuts (Ctrl+Z, Ctrl+Y, Ctrl+Shift+Z, Ctrl+S, Ctrl+Shift+S, Ctrl+N, Ctrl+O, Ctrl+0,
//   1 to 5, [ and ], Space, Escape), and files dropped on the window (open, import);
// - ImGui's mouse put where SDL's pointer is, every frame, between the backends' new frame
//   and ImGui::NewFrame() (ImGui 1.86's SDL backend does not follow pushed motion),
//   so that clicks on the tool bar and on the dialogs' buttons (Restore, OK) are real clicks;
// - the App's public commands where a user goes through the file browser or a panel:
//   fileChosen and saveAs as the browser's OK, the Import panel's options and Apply, File >
//   Replay and the Replay panel's speed, its time-lapse export, the Method panel's fields
//   (editMethod) and its re-flow, the answers to the unsaved-changes question.
// Nothing of the app is replaced or mocked. Autosave keeps its normal timing (30 s, and half a
// second after a stroke); only the recovery folder and the settings file are the work
// folder's own (AppOptions), never the user's.
//
// waterpaint-soak soak --minutes M --work DIR --report CSV [--seed N] [--cap PARTICLES]
//                      [--keep-going]
//   Mixed work in a seeded random order for M minutes; every 10 s a row of figures into CSV;
//   at the end a summary and the verdict (judge()): exit 1 with one line saying why on an
//   error message or question the soak did not provoke, resident memory that grew beyond
//   what the undo history explains, or frame times that climbed. A crash is seen by the
//   wrapper (scripts/soak) as an exit by a signal. With --keep-going a failure of the app is
//   noted and the soak goes on with a new painting, so that the run gives its full figures
//   and every failure; it still fails at the end.
// waterpaint-soak work --work DIR --journal FILE [--seed N] [--first PHASE [--first-after S]]
//                      [--exit-after-start]
//   Works on DIR/painting.wpaint until it is killed (scripts/kill-test), appending a line per
//   event to FILE, written and fsync'ed before it goes on: strokes begun and completed (once
//   the simulation has taken the stroke's last sample into the painting's history), saves,
//   time-lapse exports to DIR/film.mp4, re-flows. At start it takes a recovery offer with a
//   click on Restore and journals how many strokes the painting it then holds has, and which
//   temporary files it found. PHASE (painting, saving, exporting, reflow) is what it does
//   after its first strokes (after S seconds of strokes).
//
// Strokes are counted in a painting's history (countStrokes): each stroke's samples carry the
// brush's radius, and the work mode gives every stroke a radius other than the stroke before
// it, so the strokes are the runs of equal radius among the history's brush samples.
#include "app/app.h"
#include "app/method_panel.h"
#include "app/undo_history.h"
#include "app/view.h"
#include "sim/history.h"
#include "support/sdl_events.h"

#include <SDL.h>
#include <fcntl.h>
#include <imgui.h>
#include <imgui_internal.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace wp {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The memory rule (Soak::judge): its baseline, and the shortest run it judges.
constexpr double kMemoryBaseline = 300;    // seconds
constexpr double kMemoryJudgedFrom = 600;  // seconds

constexpr const char* kUsage =
    "usage:\n"
    "  waterpaint-soak soak --minutes M --work DIR --report CSV [--seed N] [--cap PARTICLES]\n"
    "                       [--keep-going]\n"
    "  waterpaint-soak work --work DIR --journal FILE [--seed N] "
    "[--first painting|saving|exporting|reflow [--first-after S]] [--exit-after-start]\n"
    "Runs the app in a real window (under xvfb-run): docs/reliability.md.\n";

// Why the soak stops: one line.
struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string mode;
  double minutes = 30;
  std::string work, report, journal, first;
  double firstAfter = 0;  // work: seconds of strokes before `first`
  unsigned seed = 1;
  std::size_t cap = 20000;  // soak: a fresh painting past this many particles
  bool exitAfterStart = false;
  bool keepGoing = false;  // soak: note a failure and go on (a new painting), judge at the end
};

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Resident memory of this process, in KiB (VmRSS in /proc/self/status).
long residentKiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
  }
  return -1;
}

// What the app's heap holds in use, in MiB: blocks handed out by malloc, in every arena.
double heapInUseMiB() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd) / (1 << 20);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fixed(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

// Names the app gives its temporary files: NAME.tmp-XXXXXX and .NAME.tmp-PID-XXXXXX (the
// atomic writes, src/io/atomic_file.cpp), .NAME.partial-XXXXXX (a video being written).
bool isTemporary(const std::string& name) {
  return name.find(".tmp-") != std::string::npos || name.find(".partial-") != std::string::npos;
}

std::vector<std::string> temporariesIn(const std::vector<std::string>& folders) {
  std::vector<std::string> found;
  for (const std::string& folder : folders) {
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      if (isTemporary(it->path().filename().string())) found.push_back(it->path().string());
    }
  }
  return found;
}

// The strokes in a history: the runs of equal radius among its brush samples (the work mode
// changes the radius from one stroke to the next), and the last sample's radius.
struct StrokeCount {
  std::size_t strokes = 0;
  double lastRadius = 0;
};

StrokeCount countStrokes(const PaintingHistory& history) {
  StrokeCount c;
  for (const HistoryEvent& e : history.events) {
    if (e.kind != HistoryEventKind::Step && e.kind != HistoryEventKind::Edit) continue;
    for (const BrushSample& b : e.brushes) {
      if (c.strokes == 0 || b.radius != c.lastRadius) ++c.strokes;
      c.lastRadius = b.radius;
    }
  }
  return c;
}

// One line per event, on disk before the driver goes on: a kill a moment later cannot lose it.
class Journal {
 public:
  explicit Journal(const std::string& path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Failure("cannot open the journal " + path + ": " + std::strerror(errno));
  }
  ~Journal() { ::close(fd_); }
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  void line(const std::string& text) {
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                        std::chrono::system_clock::now().time_since_epoch())
                        .count();
    const std::string out = std::to_string(ms) + " " + text + "\n";
    if (::write(fd_, out.data(), out.size()) != static_cast<ssize_t>(out.size()) ||
        ::fsync(fd_) != 0)
      throw Failure("cannot write the journal");
  }

 private:
  int fd_ = -1;
};

// What one 10-second window of the soak saw.
struct Row {
  double seconds = 0;
  double residentMiB = 0;
  double heapMiB = 0;  // heapInUseMiB()
  double frameMedianMs = 0, frameMaxMs = 0;
  std::size_t frames = 0;               // ordinary frames (below), of which the median and max
  std::size_t framesAll = 0;            // every frame of the window
  double meanParticles = 0;             // over the ordinary frames (the painting shown)
  std::size_t particles = 0;            // at the row's end
  std::size_t undoSteps = 0;            // UndoHistory::undoCount
  double undoMiB = 0, peakUndoMiB = 0;  // UndoHistory::bytes, and its largest so far
  std::size_t historyEvents = 0;
  double load = 0;  // the machine's 1-minute load average (/proc/loadavg): others' work too
};

// The app, its window and the driver's hands: events, ImGui's mouse, frames.
class Driver {
 public:
  Driver(Window& window, App& app, unsigned seed) : window_(window), app_(app), rng_(seed) {}

  App& app() { return app_; }
  std::mt19937& rng() { return rng_; }
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int between(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  bool chance(double p) { return uniform(0, 1) < p; }

  // Called after every frame with its wall time and whether the app had been idle before it
  // (so the frame may have waited for input: not a drawing time).
  std::function<void(double ms, bool idleBefore)> onFrame;
  // Called after every frame, to look at messages and questions.
  std::function<void()> watch;

  // One turn of the app's loop (src/app/main.cpp), with ImGui's mouse where SDL's pointer is.
  void frame() {
    const bool idleBefore = app_.idle();
    const Clock::time_point start = Clock::now();
    app_.processEvents();
    app_.beginFrame();
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = mouse_;
    for (int b = 0; b < 3; ++b) io.MouseDown[b] = down_[b];
    app_.endFrame();
    const double ms = 1000 * secondsSince(start);
    if (onFrame) onFrame(ms, idleBefore);
    if (watch) watch();
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i) frame();
  }
  void framesFor(double seconds) {
    const Clock::time_point start = Clock::now();
    while (secondsSince(start) < seconds) frame();
  }
  // Frames until `done` or `seconds` have passed; whether it was done.
  bool framesUntil(const std::function<bool()>& done, double seconds) {
    const Clock::time_point start = Clock::now();
    while (!done()) {
      if (secondsSince(start) > seconds) return false;
      frame();
    }
    return true;
  }

  // ---- SDL events, in screen points (SDL's window units) ----
  void push(SDL_Event e) {
    if (SDL_PushEvent(&e) != 1) throw Failure(std::string("SDL_PushEvent: ") + SDL_GetError());
  }
  Uint32 windowId() const { return SDL_GetWindowID(window_.sdl()); }
  void moveMouse(const Vec2& s, Uint32 buttons) {
    const SDL_Event e = events::mouseMotion(windowId(), s, buttons, 0, &pointer_);
    push(e);
    pointer_ = s;
    mouse_ = ImVec2(static_cast<float>(e.motion.x), static_cast<float>(e.motion.y));
  }
  void button(Uint32 type, Uint8 which, const Vec2& s) {
    push(events::mouseButton(windowId(), type, s, which));
    const int index = which == SDL_BUTTON_LEFT ? 0 : which == SDL_BUTTON_RIGHT ? 1 : 2;
    down_[index] = type == SDL_MOUSEBUTTONDOWN;
  }
  void keyEvent(Uint32 type, SDL_Keycode sym, Uint16 mod) {
    push(events::key(windowId(), type, sym, mod));
  }
  // A key pressed and let go, seen in the next frame (the app holds the release back a frame).
  void key(SDL_Keycode sym, Uint16 mod = 0) {
    keyEvent(SDL_KEYDOWN, sym, mod);
    keyEvent(SDL_KEYUP, sym, mod);
    frame();
  }
  // A key held for a frame: ImGui reads the keys once a frame (Escape in a dialog).
  void holdKey(SDL_Keycode sym) {
    keyEvent(SDL_KEYDOWN, sym, 0);
    frame();
    keyEvent(SDL_KEYUP, sym, 0);
    frames(2);
  }
  void wheel(const Vec2& s, int notches) {
    moveMouse(s, 0);
    push(events::wheel(windowId(), s, notches, static_cast<float>(notches)));
    frame();
  }
  // A file dropped on the window: a picture is imported, anything else opened.
  void dropFile(const std::string& file) {
    push(events::dropFile(windowId(), file));
    frame();
  }
  // A click at screen point `at` as SDL and ImGui both see it: there first, then the button
  // down for a frame and up.
  void click(const ImVec2& at) {
    const Vec2 s(at.x, at.y);
    moveMouse(s, 0);
    frames(2);
    button(SDL_MOUSEBUTTONDOWN, SDL_BUTTON_LEFT, s);
    frame();
    button(SDL_MOUSEBUTTONUP, SDL_BUTTON_LEFT, s);
    frame();
    frames(2);
  }
  void clickRect(const ScreenRect& r) {
    click(ImVec2(static_cast<float>((r.x0 + r.x1) / 2), static_cast<float>((r.y0 + r.y1) / 2)));
  }
  // The first button of the last row of the dialog `title` (Restore, OK): true when the
  // dialog is up to be clicked.
  bool clickFirstButtonOf(const char* title) {
    ImGuiWindow* w = ImGui::FindWindowByName(title);
    if (!w || !w->Active) return false;
    const ImGuiStyle& style = ImGui::GetStyle();
    const float x = w->Pos.x + style.WindowPadding.x + ImGui::GetFontSize();
    const float y = w->Pos.y + w->Size.y - style.WindowPadding.y - ImGui::GetFrameHeight() * 0.5f;
    click(ImVec2(x, y));
    return true;
  }

  // ---- where to paint ----
  // The part of the canvas on screen that no panel covers, a little inside.
  ScreenRect paintArea() {
    const ScreenRect free = app_.freeArea();
    const Canvas& c = app_.session().document.painting.canvas;
    const Vec2 a = canvasToScreen(app_.view(), app_.screen(), Vec2(0, 0));
    const Vec2 b = canvasToScreen(app_.view(), app_.screen(), Vec2(c.width, c.height));
    ScreenRect r{std::max(free.x0, std::min(a.x(), b.x())) + 12,
                 std::max(free.y0, std::min(a.y(), b.y())) + 12,
                 std::min(free.x1, std::max(a.x(), b.x())) - 12,
                 std::min(free.y1, std::max(a.y(), b.y())) - 12};
    return r;
  }
  // The paint area, after Ctrl+0 when the view shows too little of the canvas.
  ScreenRect usableArea() {
    ScreenRect r = paintArea();
    if (r.width() < 200 || r.height() < 150) {
      key(SDLK_0, KMOD_LCTRL);
      frame();
      r = paintArea();
    }
    return r;
  }
  Vec2 randomPoint(const ScreenRect& r) { return Vec2(uniform(r.x0, r.x1), uniform(r.y0, r.y1)); }
  // A hand's path: `moves` steps of about `step` points, turning a little each time, kept
  // inside `r`.
  std::vector<Vec2> path(const ScreenRect& r, int moves, double step) {
    std::vector<Vec2> points{randomPoint(r)};
    double angle = uniform(0, 2 * kPi);
    for (int i = 0; i < moves; ++i) {
      angle += std::normal_distribution<double>(0, 0.35)(rng_);
      Vec2 next = points.back() + step * Vec2(std::cos(angle), std::sin(angle));
      if (next.x() < r.x0 || next.x() > r.x1) angle = kPi - angle;
      if (next.y() < r.y0 || next.y() > r.y1) angle = -angle;
      next = Vec2(std::clamp(next.x(), r.x0, r.x1), std::clamp(next.y(), r.y0, r.y1));
      points.push_back(next);
    }
    return points;
  }
  // A left-button stroke along `points`, a frame for each move (Shift held at the press:
  // a straight line from where the last stroke ended).
  void stroke(const std::vector<Vec2>& points, bool shift = false) {
    moveMouse(points.front(), 0);
    frame();
    if (shift) SDL_SetModState(KMOD_LSHIFT);
    button(SDL_MOUSEBUTTONDOWN, SDL_BUTTON_LEFT, points.front());
    frame();
    if (shift) SDL_SetModState(KMOD_NONE);
    for (std::size_t i = 1; i < points.size(); ++i) {
      moveMouse(points[i], SDL_BUTTON_LMASK);
      frame();
    }
    button(SDL_MOUSEBUTTONUP, SDL_BUTTON_LEFT, points.back());
    frame();
  }
  // The left button held still at `at` for `seconds` (the dropper).
  void hold(const Vec2& at, double seconds) {
    moveMouse(at, 0);
    frame();
    button(SDL_MOUSEBUTTONDOWN, SDL_BUTTON_LEFT, at);
    framesFor(seconds);
    button(SDL_MOUSEBUTTONUP, SDL_BUTTON_LEFT, at);
    frame();
  }
  // The middle button dragged along `points` (panning).
  void pan(const std::vector<Vec2>& points) {
    moveMouse(points.front(), 0);
    frame();
    button(SDL_MOUSEBUTTONDOWN, SDL_BUTTON_MIDDLE, points.front());
    frame();
    for (std::size_t i = 1; i < points.size(); ++i) {
      moveMouse(points[i], SDL_BUTTON_MMASK);
      frame();
    }
    button(SDL_MOUSEBUTTONUP, SDL_BUTTON_MIDDLE, points.back());
    frame();
  }
  // Every button held let go (after a failure mid-stroke).
  void releaseButtons() {
    const Uint8 which[3] = {SDL_BUTTON_LEFT, SDL_BUTTON_RIGHT, SDL_BUTTON_MIDDLE};
    for (int b = 0; b < 3; ++b) {
      if (down_[b]) button(SDL_MOUSEBUTTONUP, which[b], pointer_);
    }
    frame();
  }
  // Mouse away from the canvas's middle, over nothing in particular.
  void restMouse() {
    moveMouse(Vec2(5, app_.screen().height - 5), 0);
    frame();
  }

 private:
  Window& window_;
  App& app_;
  std::mt19937 rng_;
  ImVec2 mouse_ = ImVec2(-FLT_MAX, -FLT_MAX);  // ImGui's "no mouse" until the first move
  Vec2 pointer_ = Vec2(0, 0);
  bool down_[3] = {false, false, false};
};

std::size_t particlesOf(App& app) {
  return app.sim().current()->water.size();
}

// ======================================= the soak ==========================================

class Soak {
 public:
  Soak(Driver& d, const Options& o) : d_(d), app_(d.app()), o_(o) {}

  int run();

 private:
  // ---- figures ----
  void onFrame(double ms, bool idleBefore);
  void writeRow();
  void watch();
  [[noreturn]] void fail(const std::string& why) { throw Failure(why); }
  void count(const std::string& action) { ++counts_[action]; }
  void doing(const std::string& what);
  double elapsed() const { return secondsSince(start_); }

  // ---- actions ----
  void action();
  void strokeAction(bool dropper);
  void chooseTool(Tool tool);
  void brushSize(bool big);
  void undoBurst();
  void redoBurst();
  void save();
  void saveAs();
  void open();
  void openFile(const std::string& file);
  void answerUnsavedIfAsked();
  void importPicture();
  void replay();
  void exportTimeLapse();
  void editParameters();
  void zoomAndPan();
  void togglePlay();
  void dryNow();
  void freshPainting();
  void quit();
  void recover();
  void waitWhileBusy(const char* what);
  void dismissExpectedMessage(const std::string& prefix);

  std::string judge(std::vector<std::string>& summary);

  Driver& d_;
  App& app_;
  const Options& o_;
  Clock::time_point start_ = Clock::now();
  std::ofstream report_;
  std::map<std::string, std::size_t> counts_;
  std::vector<Row> rows_;
  // The current window's frames.
  std::vector<double> windowMs_;
  double windowMax_ = 0, windowParticles_ = 0;
  std::size_t windowAll_ = 0;
  double nextRow_ = 10;
  std::size_t peakUndo_ = 0;
  std::optional<std::string> expected_;  // the prefix of a message the soak asked for
  bool expectUnsaved_ = false;
  std::vector<std::string> saved_;  // paintings the soak saved (for opening again)
  std::map<std::string, std::size_t> savedParticles_;
  std::string demoCopy_;
  std::size_t maxHistory_ = 6000;  // a fresh painting past this many history events
  int saveAsIndex_ = 0, filmIndex_ = 0, untitledIndex_ = 0;
  double lastExport_ = -1, lastReplay_ = -1, lastImport_ = -1, lastOpen_ = -1,
         lastSaveAs_ = -1;  // when each was last done; -1: not yet
  double exportSeconds_ = 0;
  std::vector<std::string> recent_;    // doing()
  std::vector<std::string> failures_;  // with --keep-going, every one; else the one
};

void Soak::onFrame(double ms, bool idleBefore) {
  ++windowAll_;
  // Ordinary frames: drawn at once (not after waiting for input), the painting itself on
  // screen (no replay), no export or background job doing its own work in the frame.
  const bool ordinary =
      !idleBefore && !app_.replayPlayer() && !app_.exportingVideo() && !app_.busy();
  if (ordinary) {
    windowMs_.push_back(ms);
    windowMax_ = std::max(windowMax_, ms);
    windowParticles_ += static_cast<double>(particlesOf(app_));
  }
  peakUndo_ = std::max(peakUndo_, app_.session().undo.bytes());
  if (elapsed() >= nextRow_) writeRow();
}

void Soak::writeRow() {
  Row r;
  r.seconds = elapsed();
  // Freed pages given back first: glibc keeps the pages of freed blocks, one arena per
  // thread that ever allocated, and a time-lapse on a worker thread leaves tens of MiB
  // resident that it no longer uses; what stays resident is what the app holds (CI's
  // 2-minute soak of 89774fc failed on 31 MiB of such pages; docs/reliability.md).
  malloc_trim(0);
  r.residentMiB = static_cast<double>(residentKiB()) / 1024.0;
  r.heapMiB = heapInUseMiB();
  r.frames = windowMs_.size();
  r.framesAll = windowAll_;
  r.frameMedianMs = median(windowMs_);
  r.frameMaxMs = windowMax_;
  r.meanParticles = r.frames ? windowParticles_ / static_cast<double>(r.frames) : 0;
  const auto live = app_.sim().current();
  r.particles = live->water.size();
  r.historyEvents = live->historyLength;
  r.undoSteps = app_.session().undo.undoCount();
  r.undoMiB = static_cast<double>(app_.session().undo.bytes()) / (1 << 20);
  r.peakUndoMiB = static_cast<double>(peakUndo_) / (1 << 20);
  std::ifstream("/proc/loadavg") >> r.load;
  rows_.push_back(r);
  report_ << fixed(r.seconds, 1) << ',' << fixed(r.residentMiB, 1) << ',' << fixed(r.heapMiB, 1)
          << ',' << fixed(r.frameMedianMs, 2) << ',' << fixed(r.frameMaxMs, 2) << ',' << r.frames
          << ',' << r.framesAll << ',' << r.particles << ',' << fixed(r.meanParticles, 0) << ','
          << r.undoSteps << ',' << fixed(r.undoMiB, 2) << ',' << fixed(r.peakUndoMiB, 2) << ','
          << r.historyEvents << ',' << fixed(r.load, 2) << '\n'
          << std::flush;
  windowMs_.clear();
  windowMax_ = 0;
  windowParticles_ = 0;
  windowAll_ = 0;
  nextRow_ += 10;
}

// An error message or a question that the soak did not ask for fails it; questions that are
// the app's ordinary care are answered as a user would and counted.
void Soak::watch() {
  const std::string& message = app_.message();
  if (!message.empty() && !(expected_ && message.rfind(*expected_, 0) == 0))
    fail("the app showed a message the soak did not provoke: \"" + message + "\"");
  if (!app_.missingPicture().empty())
    fail("the app asked about a missing picture: \"" + app_.missingPicture() + "\"");
  if (app_.askingRestore()) fail("the app offered to restore a painting in a fresh folder");
  if (app_.files().askingUnsaved() && !expectUnsaved_)
    fail("the app asked about unsaved changes where no command had asked for it");
  if (!app_.outsidePicture().empty()) {
    count("question: picture from elsewhere (answered Show it)");
    app_.answerOutsidePicture(true);
  }
  if (!app_.offeredLast().empty()) {
    count("question: welcome back (answered Not now)");
    app_.answerOfferedLast(false);
  }
}

void Soak::waitWhileBusy(const char* what) {
  if (!d_.framesUntil([&] { return !app_.busy(); }, 120))
    fail(std::string(what) + " still ran after 2 minutes");
}

void Soak::dismissExpectedMessage(const std::string& prefix) {
  if (app_.message().rfind(prefix, 0) != 0)
    fail("expected the message \"" + prefix + "...\", got \"" + app_.message() + "\"");
  d_.frames(2);                         // the message box is up
  d_.clickFirstButtonOf("Waterpaint");  // its OK
  if (!app_.message().empty()) {
    count("message box: OK missed, dismissed by the command");
    app_.dismissMessage();
    d_.frames(2);
  }
  expected_.reset();
}

void Soak::chooseTool(Tool tool) {
  // The key, or a click on the tool bar's button.
  const ToolButton button = static_cast<ToolButton>(static_cast<int>(tool));
  if (d_.chance(0.3) && app_.toolButton(button).width() > 0) {
    d_.clickRect(app_.toolButton(button));
  } else {
    d_.key(static_cast<SDL_Keycode>(SDLK_1 + static_cast<int>(tool)));
  }
  if (app_.brush().tool != tool) fail(std::string("the tool did not change to ") + toolName(tool));
}

// [ and ] or the wheel over the canvas until the brush is small (3 to 12) or big (30 to 90).
void Soak::brushSize(bool big) {
  const double lo = big ? 30 : 3, hi = big ? 90 : 12;
  const ScreenRect area = d_.usableArea();
  for (int i = 0; i < 40; ++i) {
    const double r = app_.brush().radius;
    if (r >= lo && r <= hi) return;
    const bool grow = r < lo;
    if (d_.chance(0.5)) {
      d_.key(grow ? SDLK_RIGHTBRACKET : SDLK_LEFTBRACKET);
    } else {
      d_.wheel(d_.randomPoint(area), grow ? 2 : -2);
    }
  }
  fail("the brush did not reach the size asked for");
}

void Soak::strokeAction(bool dropper) {
  Tool tool = Tool::Dropper;
  if (!dropper) {
    const double pick = d_.uniform(0, 1);
    tool = pick < 0.38  ? Tool::Paint
           : pick < 0.6 ? Tool::Push
           : pick < 0.8 ? Tool::Needle
                        : Tool::Erase;
  }
  if (app_.brush().tool != tool) chooseTool(tool);
  brushSize(tool == Tool::Erase ? d_.chance(0.6) : d_.chance(0.3));
  const bool symmetric = d_.chance(0.2);
  if (symmetric) {
    Symmetry& s = app_.brush().symmetry;  // the tool bar's symmetry popup
    const Canvas& c = app_.session().document.painting.canvas;
    s.center = Vec2(c.width / 2, c.height / 2);
    if (d_.chance(0.5)) {
      s.kind = Symmetry::Kind::Mirror;
      s.axes = static_cast<Symmetry::Axes>(d_.between(0, 2));
    } else {
      s.kind = Symmetry::Kind::Radial;
      s.folds = d_.between(kMinSymmetryFolds, 8);
      s.mirror = d_.chance(0.3);
    }
    count("strokes with symmetry");
  }
  if ((tool == Tool::Paint || tool == Tool::Dropper) && d_.chance(0.4)) {
    // An ink: a colour of the palette (the tool bar's pop-up offers them), or a new one.
    const std::vector<Rgb>& used = app_.palette().recent();
    app_.brush().ink =
        !used.empty() && d_.chance(0.5)
            ? used[static_cast<std::size_t>(d_.between(0, static_cast<int>(used.size()) - 1))]
            : Rgb{static_cast<float>(d_.uniform(0, 1)), static_cast<float>(d_.uniform(0, 1)),
                  static_cast<float>(d_.uniform(0, 1))};
    count("strokes in a colour");
  } else if (d_.chance(0.3)) {
    app_.brush().ink = kClearWater;
  }
  const bool beads = (tool == Tool::Paint || tool == Tool::Dropper) && d_.chance(0.12);
  if (beads) {
    app_.brush().beadSpacing = app_.brush().radius * d_.uniform(2.2, 4);
    count("beaded lines");
  }
  const ScreenRect area = d_.usableArea();
  const Snapshot* before = app_.session().undo.nextUndo();
  if (tool == Tool::Dropper && !beads) {
    d_.hold(d_.randomPoint(area), d_.uniform(0.2, 1.6));
  } else {
    const bool shift = app_.lastStrokeEnd() && d_.chance(0.05);
    if (shift) count("Shift+click lines");
    d_.stroke(d_.path(area, d_.between(4, 36), d_.uniform(4, 22)), shift);
  }
  if (app_.session().undo.nextUndo() == before) fail("a stroke on open canvas was not taken");
  // The tools as the tool bar names them.
  static const char* kLabels[] = {"Paint", "Push", "Erase", "Dropper", "Needle"};
  count(std::string("strokes: ") + kLabels[static_cast<int>(tool)] +
        (app_.brush().radius >= 30 ? " (big)" : " (small)"));
  app_.brush().symmetry = Symmetry{};
  app_.brush().beadSpacing = 0;
}

void Soak::undoBurst() {
  const int n = d_.between(1, 12);
  for (int i = 0; i < n; ++i) {
    const ScreenRect undo = app_.toolButton(ToolButton::Undo);
    if (d_.chance(0.2) && undo.width() > 0) {
      d_.clickRect(undo);
    } else {
      d_.key(SDLK_z, KMOD_LCTRL);
    }
    count("undo");
  }
  count("undo bursts");
}

void Soak::redoBurst() {
  const int n = d_.between(1, 10);
  for (int i = 0; i < n; ++i) {
    const ScreenRect redo = app_.toolButton(ToolButton::Redo);
    const double pick = d_.uniform(0, 1);
    if (pick < 0.2 && redo.width() > 0) {
      d_.clickRect(redo);
    } else if (pick < 0.6) {
      d_.key(SDLK_y, KMOD_LCTRL);
    } else {
      d_.key(SDLK_z, KMOD_LCTRL | KMOD_LSHIFT);
    }
    count("redo");
  }
  count("redo bursts");
}

void Soak::save() {
  d_.restMouse();
  if (app_.session().path.empty()) {
    // Never saved: Ctrl+S asks where (the browser), and its OK saves there.
    d_.key(SDLK_s, KMOD_LCTRL);
    d_.frame();
    if (!app_.files().browsing()) fail("Ctrl+S on an untitled painting did not ask where to save");
    const std::string file =
        (fs::path(o_.work) / ("untitled-" + std::to_string(untitledIndex_++ % 4) + ".wpaint"))
            .string();
    app_.files().fileChosen(FileBrowser::Purpose::Save, file);
    d_.holdKey(SDLK_ESCAPE);  // the browser, whose OK was not pressed, goes
  } else {
    d_.key(SDLK_s, KMOD_LCTRL);
  }
  waitWhileBusy("a save");
  if (app_.session().dirty) fail("Ctrl+S left the painting with unsaved changes");
  const std::string& path = app_.session().path;
  if (std::find(saved_.begin(), saved_.end(), path) == saved_.end() && path != demoCopy_)
    saved_.push_back(path);
  savedParticles_[path] = particlesOf(app_);
  count("save (Ctrl+S)");
}

void Soak::saveAs() {
  d_.restMouse();
  d_.key(SDLK_s, KMOD_LCTRL | KMOD_LSHIFT);
  d_.frame();
  if (!app_.files().browsing()) fail("Ctrl+Shift+S did not open the browser");
  const std::string file =
      (fs::path(o_.work) / ("saved-" + std::to_string(saveAsIndex_++ % 6) + ".wpaint")).string();
  app_.files().fileChosen(FileBrowser::Purpose::Save, file);
  d_.holdKey(SDLK_ESCAPE);
  waitWhileBusy("a Save As");
  if (app_.session().path != file || app_.session().dirty) fail("Save As did not save " + file);
  if (std::find(saved_.begin(), saved_.end(), file) == saved_.end()) saved_.push_back(file);
  savedParticles_[file] = particlesOf(app_);
  lastSaveAs_ = elapsed();
  count("save as (Ctrl+Shift+S)");
}

// The unsaved-changes question, answered: Save where the painting has a file, else Don't save.
void Soak::answerUnsavedIfAsked() {
  if (!app_.files().askingUnsaved()) return;
  d_.frame();  // the question is up
  if (!app_.session().path.empty() && d_.chance(0.5)) {
    app_.files().answerUnsaved(UnsavedAnswer::Save);
    count("unsaved question: Save");
  } else {
    app_.files().answerUnsaved(UnsavedAnswer::Discard);
    count("unsaved question: Don't save");
  }
  d_.frame();
}

void Soak::openFile(const std::string& file) {
  d_.restMouse();
  expectUnsaved_ = true;
  if (d_.chance(0.5)) {
    d_.dropFile(file);  // dropped on the window
    count("open (dropped)");
  } else {
    d_.key(SDLK_o, KMOD_LCTRL);
    answerUnsavedIfAsked();  // asked before the browser opens
    d_.frame();
    if (!app_.files().browsing()) fail("Ctrl+O did not open the browser");
    app_.files().fileChosen(FileBrowser::Purpose::Open, file);  // as the browser's OK does
    d_.frame();
    // "Don't save" before the browser leaves the changes unsaved, so the open asks again.
    if (app_.files().askingUnsaved()) count("unsaved question asked again after the browser");
    count("open (Ctrl+O)");
  }
  answerUnsavedIfAsked();
  waitWhileBusy("an open");
  expectUnsaved_ = false;
  if (app_.files().browsing()) d_.holdKey(SDLK_ESCAPE);
  if (app_.session().path != file) fail("opening " + file + " did not open it");
  lastOpen_ = elapsed();
}

void Soak::open() {
  std::vector<std::string> choices{demoCopy_};
  for (const std::string& f : saved_) {
    if (f != app_.session().path && savedParticles_[f] < o_.cap * 3 / 4) choices.push_back(f);
  }
  openFile(choices[static_cast<std::size_t>(d_.between(0, static_cast<int>(choices.size()) - 1))]);
}

void Soak::importPicture() {
  static const char* kPictures[] = {"contour-circles.png", "contour-fish.png", "contour-flower.png",
                                    "contour-house.png", "contour-spiral.png"};
  const std::string picture = (fs::path(assetsFolder()) / kPictures[d_.between(0, 4)]).string();
  d_.restMouse();
  d_.dropFile(picture);  // a picture dropped on the window: its import opens
  if (!app_.contourImport().active()) fail("dropping " + picture + " did not start its import");
  app_.contourImport().options.spacing = d_.uniform(4.5, 8);  // the Import panel's spacing
  app_.contourImport().update();
  d_.frames(d_.between(3, 10));
  if (d_.chance(0.15)) {
    app_.contourImport().cancel();  // its Cancel
    count("import (cancelled)");
  } else {
    const std::size_t before = particlesOf(app_);
    if (!app_.applyImport()) fail("Apply did not import " + picture);
    app_.sim().waitForSamples();
    d_.frame();
    if (particlesOf(app_) <= before) fail("the import of " + picture + " added no water");
    count("import (applied)");
  }
  lastImport_ = elapsed();
}

void Soak::replay() {
  app_.startReplay();  // File > Replay
  d_.frame();
  ReplayPlayer* r = app_.replayPlayer();
  if (!r) fail("File > Replay did not start the replay");
  r->speed = d_.uniform(2, 20);
  d_.framesFor(d_.uniform(1.5, 4));
  if (d_.chance(0.4) && r->totalTicks() > 0) {
    r->seek(static_cast<std::uint64_t>(d_.uniform(0, 1) * static_cast<double>(r->totalTicks())));
    d_.framesFor(0.5);
  }
  if (d_.chance(0.3)) {
    d_.key(SDLK_SPACE);  // paused
    d_.framesFor(0.3);
  }
  d_.holdKey(SDLK_ESCAPE);  // leaves it
  if (app_.replayPlayer()) fail("Escape did not leave the replay");
  lastReplay_ = elapsed();
  count("replay");
}

void Soak::exportTimeLapse() {
  app_.startReplay();
  d_.frame();
  ReplayPlayer* r = app_.replayPlayer();
  if (!r) fail("File > Replay did not start the replay");
  r->speed = 50;  // the Replay panel's speed: a short film
  const std::string film =
      (fs::path(o_.work) / ("film-" + std::to_string(filmIndex_++ % 3) + ".mp4")).string();
  expected_ = "The time-lapse is in ";
  const Clock::time_point start = Clock::now();
  if (!app_.startVideoExport(film))
    fail("the time-lapse export to " + film + " did not start: " + app_.message());
  if (!d_.framesUntil([&] { return !app_.exportingVideo(); }, 300)) {
    app_.cancelVideoExport();
    fail("the time-lapse export ran for more than 5 minutes");
  }
  const double seconds = secondsSince(start);
  dismissExpectedMessage("The time-lapse is in ");
  std::error_code ec;
  if (fs::file_size(film, ec) == 0 || ec) fail("the time-lapse left no film at " + film);
  d_.holdKey(SDLK_ESCAPE);
  if (app_.replayPlayer()) app_.leaveReplay();
  lastExport_ = elapsed();
  count("time-lapse export");
  exportSeconds_ += seconds;
}

void Soak::editParameters() {
  struct Range {
    MethodField field;
    double lo, hi;
    double Params::*member;
  };
  static const Range kRanges[] = {
      {MethodField::Stiffness, 6, 16, &Params::stiffness},
      {MethodField::Interval, 0.06, 0.12, &Params::interval},
      {MethodField::FirstActionDistance, 10, 14, &Params::firstActionDistance},
      {MethodField::SecondRestDistance, 2.5, 3.5, &Params::secondRestDistance},
  };
  const Range& f = kRanges[d_.between(0, 3)];
  const double from = app_.sim().current()->params.*f.member;
  const double to = d_.uniform(f.lo, f.hi);
  const int steps = d_.between(2, 6);  // a drag: the field passes through a few values
  for (int i = 1; i <= steps; ++i) {
    app_.editMethod(f.field, from + (to - from) * i / steps);
    d_.frame();
  }
  count(std::string("parameter drags: ") + methodFieldName(f.field));
}

void Soak::zoomAndPan() {
  const ScreenRect area = d_.usableArea();
  // Ctrl held: the wheel zooms about the pointer.
  d_.keyEvent(SDL_KEYDOWN, SDLK_LCTRL, KMOD_LCTRL);
  SDL_SetModState(KMOD_LCTRL);
  const int notches = d_.between(1, 3) * (d_.chance(0.5) ? 1 : -1);
  for (int i = 0; i < std::abs(notches); ++i) d_.wheel(d_.randomPoint(area), notches > 0 ? 1 : -1);
  SDL_SetModState(KMOD_NONE);
  d_.keyEvent(SDL_KEYUP, SDLK_LCTRL, 0);
  d_.frame();
  d_.pan(d_.path(d_.paintArea(), d_.between(3, 12), d_.uniform(5, 20)));
  const double zoom = app_.view().zoom;
  if (d_.chance(0.5) || zoom < 0.5 || zoom > 3) {
    d_.key(SDLK_0, KMOD_LCTRL);  // Fit to window
    count("fit to window (Ctrl+0)");
  }
  count("zoom and pan");
}

// Edit > Dry now: all the water into the stain, one undo step; mostly undone at once, so
// that the soak goes on with water.
void Soak::dryNow() {
  const std::size_t undos = app_.session().undo.undoCount();
  if (!app_.dryNow()) {
    count("dry now (no water)");
    return;
  }
  if (app_.session().undo.undoCount() != undos + 1) fail("Dry now was not one undo step");
  if (!app_.sim().current()->water.empty()) fail("Dry now left water");
  d_.framesFor(d_.uniform(0.2, 1));
  if (d_.chance(0.8)) {
    d_.key(SDLK_z, KMOD_LCTRL);
    count("dry now, undone");
  } else {
    count("dry now, kept");
  }
}

void Soak::togglePlay() {
  const ScreenRect play = app_.toolButton(ToolButton::Play);
  const bool was = app_.sim().playing();
  if (d_.chance(0.3) && play.width() > 0) {
    d_.clickRect(play);
  } else {
    d_.key(SDLK_SPACE);
  }
  if (app_.sim().playing() == was) fail("Space (or Play) did not toggle the simulation");
  count(was ? "pause" : "play");
}

// The painting is past the soak's bounds: New, the demo painting, or an earlier small one.
void Soak::freshPainting() {
  const double pick = d_.uniform(0, 1);
  if (pick < 0.4) {
    d_.restMouse();
    expectUnsaved_ = true;
    d_.key(SDLK_n, KMOD_LCTRL);
    answerUnsavedIfAsked();
    waitWhileBusy("a save");
    expectUnsaved_ = false;
    if (particlesOf(app_) != 0) fail("Ctrl+N did not start an empty painting");
    count("fresh painting: New (Ctrl+N)");
  } else {
    open();
    count("fresh painting: opened");
  }
}

// File > Quit at the end: asked about unsaved changes (Don't save), the app stops, and a
// clean exit leaves no recovery file.
void Soak::quit() {
  doing("quit");
  d_.restMouse();
  expectUnsaved_ = true;
  app_.files().request(FileCommands::Command::Quit);
  d_.frame();
  if (app_.files().askingUnsaved()) app_.files().answerUnsaved(UnsavedAnswer::Discard);
  if (!d_.framesUntil([&] { return !app_.running(); }, 10)) fail("Quit did not stop the app");
  expectUnsaved_ = false;
  if (fs::exists(app_.autosaver().path()))
    fail("a clean quit left the recovery file " + app_.autosaver().path());
  count("quit (File > Quit)");
}

// After a failure (--keep-going): whatever was under way is put down (buttons up, message,
// question, browser, replay, export, import), and a new painting is started, its changes
// not saved (a painting whose history broke stays unsaveable, and would fail every save).
void Soak::recover() {
  d_.watch = nullptr;
  expected_.reset();
  d_.releaseButtons();
  SDL_SetModState(KMOD_NONE);
  d_.framesUntil([&] { return !app_.busy(); }, 120);
  if (app_.exportingVideo()) app_.cancelVideoExport();
  if (app_.replayPlayer()) app_.leaveReplay();
  if (app_.contourImport().active()) app_.contourImport().cancel();
  if (app_.files().askingUnsaved()) app_.files().answerUnsaved(UnsavedAnswer::Cancel);
  app_.dismissMessage();
  d_.frames(2);
  if (app_.files().browsing()) d_.holdKey(SDLK_ESCAPE);
  app_.files().request(FileCommands::Command::New);
  d_.frame();
  if (app_.files().askingUnsaved()) app_.files().answerUnsaved(UnsavedAnswer::Discard);
  d_.framesUntil([&] { return !app_.busy(); }, 120);
  app_.dismissMessage();
  d_.frames(3);
  expectUnsaved_ = false;
  count("recoveries after a failure (--keep-going)");
  d_.watch = [this] { watch(); };
}

void Soak::action() {
  const std::size_t particles = particlesOf(app_);
  if (particles > o_.cap || app_.sim().current()->historyLength > maxHistory_) {
    // Mostly a fresh painting; sometimes big erasing strokes bring the water down instead.
    if (particles > o_.cap && d_.chance(0.3)) {
      doing("erase strokes (bounding the water)");
      chooseTool(Tool::Erase);
      brushSize(true);
      for (int i = 0; i < 4; ++i) {
        d_.stroke(d_.path(d_.usableArea(), d_.between(20, 40), d_.uniform(15, 30)));
        count("strokes: erase (bringing the water down)");
      }
    } else {
      doing("fresh painting");
      freshPainting();
    }
    return;
  }
  const double t = elapsed(), total = o_.minutes * 60;
  struct Named {
    const char* name;
    double weight;
    std::function<void()> run;
  };
  auto now = [&](const Named& a) {
    doing(a.name);
    a.run();
  };
  // What must come now and then, however the dice fall: each of these once within the first
  // eighth of the run and the first 4 minutes (before the memory's baseline, judge()), then
  // every 3 minutes (the time-lapse every 6), or every half run when that is shorter.
  struct Due {
    const char* name;
    double first;  // of the run
    double every;  // seconds
    double last;
    std::function<void()> run;
  };
  const double every = std::min(180.0, 0.5 * total);
  const Due due[] = {
      {"import", 0.03, every, lastImport_, [&] { importPicture(); }},
      {"replay", 0.05, every, lastReplay_, [&] { replay(); }},
      {"open", 0.08, every, lastOpen_, [&] { open(); }},
      {"save as", 0.10, every, lastSaveAs_, [&] { saveAs(); }},
      {"time-lapse export", 0.12, std::min(360.0, 0.5 * total), lastExport_,
       [&] { exportTimeLapse(); }},
  };
  for (const Due& d : due) {
    if (d.last < 0 ? t > d.first * std::min(total, 2000.0) : t - d.last > d.every)
      return now({d.name, 0, d.run});
  }
  // A paused simulation is played again soon: the soak is mostly of running water.
  if (!app_.sim().playing() && d_.chance(0.3)) return now({"play", 0, [&] { togglePlay(); }});
  const std::vector<Named> actions = {
      {"stroke", 40, [&] { strokeAction(false); }},
      {"dropper", 5, [&] { strokeAction(true); }},
      {"undo burst", 7, [&] { undoBurst(); }},
      {"redo burst", 5, [&] { redoBurst(); }},
      {"save", 5, [&] { save(); }},
      {"save as", 2, [&] { saveAs(); }},
      {"open", 2, [&] { open(); }},
      {"import", 3, [&] { importPicture(); }},
      {"replay", 2, [&] { replay(); }},
      {"time-lapse export", 0.5, [&] { exportTimeLapse(); }},
      {"parameter drag", 5, [&] { editParameters(); }},
      {"zoom and pan", 5, [&] { zoomAndPan(); }},
      {"brush size", 4,
       [&] {
         brushSize(d_.chance(0.3));
         count("brush size ([ ] and wheel)");
       }},
      {"play or pause", 3, [&] { togglePlay(); }},
      {"dry now", 0.5, [&] { dryNow(); }},
      {"pause", 3,
       [&] {
         d_.framesFor(d_.uniform(0.3, 2));
         count("pauses (nothing done)");
       }},
  };
  double sum = 0;
  for (const Named& a : actions) sum += a.weight;
  double pick = d_.uniform(0, sum);
  for (const Named& a : actions) {
    if ((pick -= a.weight) <= 0) return now(a);
  }
  now(actions.front());
}

// The last actions, printed when the soak fails.
void Soak::doing(const std::string& what) {
  recent_.push_back(fixed(elapsed(), 1) + " s: " + what + " (" + std::to_string(particlesOf(app_)) +
                    " particles, " + std::to_string(app_.sim().current()->historyLength) +
                    " history events)");
  if (recent_.size() > 12) recent_.erase(recent_.begin());
}

int Soak::run() {
  fs::create_directories(o_.work);
  report_.open(o_.report);
  if (!report_) throw Failure("cannot write " + o_.report);
  report_ << "elapsed_s,rss_mib,heap_mib,frame_median_ms,frame_max_ms,frames,frames_all,particles,"
             "mean_particles,undo_steps,undo_mib,peak_undo_mib,history_events,load1\n";
  demoCopy_ = (fs::path(o_.work) / "demo.wpaint").string();
  fs::copy_file(defaultPaintingPath(), demoCopy_, fs::copy_options::overwrite_existing);

  d_.onFrame = [this](double ms, bool idle) { onFrame(ms, idle); };
  d_.watch = [this] { watch(); };
  std::string failure;  // the first
  try {
    app_.start("");  // as from the desktop: the demo painting, untitled
    d_.frames(3);
    while (elapsed() < o_.minutes * 60) {
      try {
        action();
        if (!app_.running()) fail("the app stopped running");
      } catch (const Failure& f) {
        if (!o_.keepGoing || !app_.running()) throw;
        // --keep-going: noted with what led to it, then on with a new painting.
        failures_.push_back(fixed(elapsed(), 1) + " s: " + f.what());
        std::fprintf(stderr, "waterpaint-soak: failure at %s\n  after:\n",
                     failures_.back().c_str());
        for (const std::string& line : recent_) std::fprintf(stderr, "    %s\n", line.c_str());
        recover();
      }
    }
    writeRow();  // the last, part window
    quit();
  } catch (const Failure& f) {
    failures_.push_back(fixed(elapsed(), 1) + " s: " + f.what());
  }
  if (!failures_.empty()) failure = failures_.front().substr(failures_.front().find(": ") + 2);
  d_.onFrame = nullptr;
  d_.watch = nullptr;

  std::vector<std::string> summary;
  std::string verdict = judge(summary);
  if (!failure.empty()) {
    verdict = failure + (failures_.size() > 1
                             ? " (and " + std::to_string(failures_.size() - 1) + " more failures)"
                             : std::string());
  }
  std::printf("waterpaint-soak: %.1f minutes, seed %u, %zu rows in %s\n", elapsed() / 60, o_.seed,
              rows_.size(), o_.report.c_str());
  for (const std::string& line : summary) std::printf("  %s\n", line.c_str());
  std::printf("  actions:\n");
  for (const auto& [what, n] : counts_) std::printf("    %-48s %zu\n", what.c_str(), n);
  if (exportSeconds_ > 0) std::printf("  time-lapse exports took %.1f s in all\n", exportSeconds_);
  if (!failures_.empty()) {
    std::printf("  failures (%zu):\n", failures_.size());
    for (const std::string& line : failures_) std::printf("    %s\n", line.c_str());
    std::printf("  the last actions:\n");
    for (const std::string& line : recent_) std::printf("    %s\n", line.c_str());
  }
  if (!verdict.empty()) {
    std::printf("waterpaint-soak: FAIL: %s\n", verdict.c_str());
    std::fflush(stdout);
    return 1;
  }
  std::printf("waterpaint-soak: PASS\n");
  return 0;
}

// The verdict on the figures; empty when they pass. `summary` gets the lines that say how.
//
// Memory: resident memory at the end may exceed that at the baseline (5 minutes; every kind
// of action has been done once by then) by at most 10 % of it, plus whatever the undo
// history's peak size grew by between the two (UndoHistory::bytes; its cap: 100 steps or
// 1 GiB, src/app/undo_history.h). The painting itself is bounded (a fresh one past --cap
// particles or 6,000 history events), so nothing else has a reason to grow. A run shorter
// than kMemoryJudgedFrom has its memory reported, not judged: the app is still warming up
// (llvmpipe compiling shader variants, caches filling): the trimmed resident memory of
// 2-minute soaks still rose 5 to 9 MiB a minute in their second minute, at a fixed painting
// size, where the (untrimmed) memory of a 30-minute soak, from 5 minutes on, fell by half a
// MiB a minute.
//
// Frame time: each 10-second window's median of ordinary frames (drawn at once, the painting
// on screen: no replay, export or background job in the frame) is divided by what a straight
// line fitted to all windows (median against the window's mean particle count, never
// falling) predicts for its particle count; the median of these ratios in the last quarter of
// the run may be at most 1.5 times that in the second quarter. Frame times that climb at the
// same particle counts fail; a quarter that painted bigger water does not.
std::string Soak::judge(std::vector<std::string>& summary) {
  if (rows_.size() < 4) return "too short to judge (fewer than 4 rows of figures)";
  const double total = rows_.back().seconds;
  auto rowAt = [&](double seconds) -> const Row& {
    const Row* best = &rows_.front();
    for (const Row& r : rows_) {
      if (std::abs(r.seconds - seconds) < std::abs(best->seconds - seconds)) best = &r;
    }
    return *best;
  };
  std::string verdict;

  // Memory.
  std::string line = "resident memory (MiB):";
  for (double minute : {1.0, 5.0, 15.0, 30.0}) {
    if (minute * 60 > total + 5) continue;
    const Row& r = rowAt(minute * 60);
    line += " " + fixed(minute, 0) + " min " + fixed(r.residentMiB, 1) + ";";
  }
  line += " end " + fixed(rows_.back().residentMiB, 1);
  double peak = 0;
  for (const Row& r : rows_) peak = std::max(peak, r.residentMiB);
  line += "; peak " + fixed(peak, 1);
  summary.push_back(line);
  if (total < kMemoryJudgedFrom) {
    summary.push_back("memory rule: not judged in a run under " + fixed(kMemoryJudgedFrom / 60, 0) +
                      " minutes (the app is still warming up)");
  } else {
    const Row& base = rowAt(kMemoryBaseline);
    const Row& end = rows_.back();
    const double undoGrowth = std::max(0.0, end.peakUndoMiB - base.peakUndoMiB);
    const double allowed = 0.10 * base.residentMiB + undoGrowth;
    const double grown = end.residentMiB - base.residentMiB;
    summary.push_back("memory rule: from " + fixed(base.seconds, 0) + " s (" +
                      fixed(base.residentMiB, 1) + " MiB) to the end (" +
                      fixed(end.residentMiB, 1) + " MiB) it grew " + fixed(grown, 1) +
                      " MiB; allowed 10 % (" + fixed(0.10 * base.residentMiB, 1) +
                      ") + the undo history's peak growth (" + fixed(undoGrowth, 1) +
                      ") = " + fixed(allowed, 1) + " MiB");
    if (grown > allowed)
      verdict = "resident memory grew " + fixed(grown, 1) + " MiB from " + fixed(base.seconds, 0) +
                " s to the end, more than the " + fixed(allowed, 1) + " MiB allowed";
  }

  // Frame time, per quarter, raw and as a share of what the particle count predicts.
  std::vector<const Row*> windows;
  for (const Row& r : rows_) {
    if (r.frames >= 5) windows.push_back(&r);
  }
  double meanP = 0, meanMs = 0;
  for (const Row* r : windows) {
    meanP += r->meanParticles / static_cast<double>(windows.size());
    meanMs += r->frameMedianMs / static_cast<double>(windows.size());
  }
  double covariance = 0, variance = 0;
  for (const Row* r : windows) {
    covariance += (r->meanParticles - meanP) * (r->frameMedianMs - meanMs);
    variance += (r->meanParticles - meanP) * (r->meanParticles - meanP);
  }
  // Frame time against particles: a straight line, never falling (more water never draws
  // faster), fitted to every window of the run.
  const double slope = variance > 0 ? std::max(0.0, covariance / variance) : 0.0;
  const double intercept = meanMs - slope * meanP;
  auto predicted = [&](double particles) {
    return std::max(0.25 * meanMs, intercept + slope * particles);
  };
  std::vector<double> raw[4], relative[4];
  for (const Row* r : windows) {
    const int q = std::clamp(static_cast<int>(4 * (r->seconds - 5) / total), 0, 3);
    raw[q].push_back(r->frameMedianMs);
    relative[q].push_back(r->frameMedianMs / predicted(r->meanParticles));
  }
  line = "frame time, median of the windows' medians per quarter (ms):";
  for (int q = 0; q < 4; ++q)
    line += " Q" + std::to_string(q + 1) + " " + fixed(median(raw[q]), 1) + " (" +
            std::to_string(raw[q].size()) + " windows);";
  summary.push_back(line);
  summary.push_back("frame time against particles, fitted: " + fixed(intercept, 1) + " ms + " +
                    fixed(slope * 1000, 2) + " ms per 1000 particles");
  if (relative[1].size() < 2 || relative[3].size() < 2) {
    if (verdict.empty()) verdict = "too few windows in the second or last quarter to judge";
  } else {
    const double q2 = median(relative[1]), q4 = median(relative[3]);
    summary.push_back(
        "frame-time rule: the windows' medians over the fit's, median per quarter:"
        " Q2 " +
        fixed(q2, 2) + ", Q4 " + fixed(q4, 2) + "; Q4/Q2 " + fixed(q4 / q2, 2) + " (at most 1.50)");
    if (q4 > 1.5 * q2 && verdict.empty())
      verdict = "the frame time climbed: the last quarter's windows took " + fixed(q4 / q2, 2) +
                " times the second quarter's, at the same particle counts";
  }
  double maxFrame = 0;
  for (const Row& r : rows_) maxFrame = std::max(maxFrame, r.frameMaxMs);
  summary.push_back("longest ordinary frame: " + fixed(maxFrame, 0) + " ms");
  return verdict;
}

// ===================================== the work mode =======================================

class Work {
 public:
  Work(Driver& d, const Options& o, Journal& j) : d_(d), app_(d.app()), o_(o), j_(j) {}
  int run();

 private:
  void watch();
  void stroke(bool grow);
  void save();
  void exportFilm();
  void reflow();
  void playBriefly();
  void pauseBetweenStrokes() { d_.framesFor(d_.uniform(0.25, 0.9)); }
  std::string n() const { return "n=" + std::to_string(strokes_); }

  Driver& d_;
  App& app_;
  const Options& o_;
  Journal& j_;
  std::string painting_, film_, recovery_;
  std::size_t strokes_ = 0;
  double lastRadius_ = 0;
  bool expectFilmMessage_ = false;
  // Water enough that a save and an export take a noticeable time, and no more.
  static constexpr std::size_t kLow = 35000, kHigh = 55000;
};

void Work::watch() {
  const std::string& message = app_.message();
  if (!message.empty() && !(expectFilmMessage_ && message.rfind("The time-lapse is in ", 0) == 0)) {
    std::string flat = message;
    std::replace(flat.begin(), flat.end(), '\n', ' ');
    j_.line("error message=\"" + flat + "\"");
    app_.dismissMessage();
  }
  if (!app_.missingPicture().empty()) {
    j_.line("error question=\"" + app_.missingPicture() + "\"");
    app_.answerMissingPicture(App::PictureAnswer::Keep);
  }
  if (!app_.outsidePicture().empty()) app_.answerOutsidePicture(true);
  if (!app_.offeredLast().empty()) app_.answerOfferedLast(false);
}

// One stroke, with a radius other than the stroke before it (countStrokes). `grow`: a big
// paint stroke, to bring the water up to kLow.
void Work::stroke(bool grow) {
  const std::size_t particles = particlesOf(app_);
  Tool tool = Tool::Paint;
  bool big = grow;
  if (particles > kHigh) {
    tool = Tool::Erase;
    big = true;
  } else if (!grow) {
    const double pick = d_.uniform(0, 1);
    tool = pick < 0.35   ? Tool::Paint
           : pick < 0.6  ? Tool::Push
           : pick < 0.85 ? Tool::Needle
                         : Tool::Erase;
  }
  if (app_.brush().tool != tool) d_.key(static_cast<SDL_Keycode>(SDLK_1 + static_cast<int>(tool)));
  const double radii[2] = {big ? 30.0 : 10.0, big ? 36.0 : 12.0};
  app_.brush().radius = radii[0] == lastRadius_ ? radii[1] : radii[0];  // the tool bar's field
  const ScreenRect area = d_.usableArea();
  const Snapshot* before = app_.session().undo.nextUndo();
  const auto points = d_.path(area, big ? d_.between(25, 45) : d_.between(8, 20),
                              big ? d_.uniform(18, 28) : d_.uniform(6, 14));
  j_.line("stroke-begin n=" + std::to_string(strokes_ + 1) + " tool=" + toolName(tool));
  d_.stroke(points);
  app_.sim().waitForSamples();  // the stroke's last sample is in the painting's history
  if (app_.session().undo.nextUndo() == before) {
    j_.line("error stroke-not-taken n=" + std::to_string(strokes_ + 1));
    return;
  }
  ++strokes_;
  lastRadius_ = app_.brush().radius;
  j_.line("stroke-done " + n() + " particles=" + std::to_string(particlesOf(app_)));
}

void Work::save() {
  d_.restMouse();
  j_.line("saving " + n());
  const Clock::time_point start = Clock::now();
  if (app_.session().path.empty()) {
    app_.files().saveAs(painting_);  // untitled (a re-flow): Save As, the browser's OK on this file
  } else {
    d_.key(SDLK_s, KMOD_LCTRL);
  }
  d_.framesUntil([&] { return !app_.busy(); }, 300);
  if (app_.session().dirty || app_.session().path != painting_) {
    j_.line("error save-not-done " + n());
    return;
  }
  j_.line("saved " + n() + " ms=" + fixed(1000 * secondsSince(start), 0) +
          " bytes=" + std::to_string(fs::file_size(painting_)));
}

void Work::exportFilm() {
  d_.restMouse();
  j_.line("exporting " + n());
  const Clock::time_point start = Clock::now();
  app_.startReplay();  // File > Replay, at its top speed: a film of a few seconds
  d_.frame();
  if (ReplayPlayer* r = app_.replayPlayer()) r->speed = 50;
  expectFilmMessage_ = true;
  if (!app_.startVideoExport(film_)) {
    j_.line("error export-not-started " + n());
  } else {
    d_.framesUntil([&] { return !app_.exportingVideo(); }, 600);
    d_.frames(2);
    if (app_.message().rfind("The time-lapse is in ", 0) == 0) {
      const std::string said = app_.message();  // "... (N frames)."
      d_.clickFirstButtonOf("Waterpaint");      // OK
      if (!app_.message().empty()) app_.dismissMessage();
      const std::size_t open = said.rfind('(');
      const std::string frames = open == std::string::npos ? "?" : said.substr(open + 1);
      j_.line("exported " + n() + " ms=" + fixed(1000 * secondsSince(start), 0) +
              " frames=" + frames.substr(0, frames.find(' ')));
    } else {
      j_.line("error export-not-finished " + n());
    }
  }
  expectFilmMessage_ = false;
  d_.holdKey(SDLK_ESCAPE);  // out of the replay
  if (app_.replayPlayer()) app_.leaveReplay();
}

// The Method panel: a parameter changed, then Re-flow, which asks about the unsaved change
// (Don't save: the strokes were saved just before) and replays the whole history under it.
void Work::reflow() {
  if (app_.session().dirty) save();
  d_.restMouse();
  j_.line("reflow-start " + n());
  const Clock::time_point start = Clock::now();
  app_.editMethod(MethodField::Stiffness, d_.uniform(8, 12));
  d_.frame();
  app_.reflow();
  d_.frame();
  if (app_.files().askingUnsaved()) app_.files().answerUnsaved(UnsavedAnswer::Discard);
  d_.framesUntil([&] { return !app_.busy(); }, 600);
  d_.frames(2);
  j_.line("reflow-done " + n() + " ms=" + fixed(1000 * secondsSince(start), 0));
  save();  // the re-flowed painting is untitled: Save As over the painting's file
}

// The simulation runs for a moment (Space, then Space again), as between strokes a painter
// watches the water settle; otherwise the work is on still water, which keeps the history's
// steps, and so a re-flow's replay, within a few seconds.
void Work::playBriefly() {
  d_.key(SDLK_SPACE);
  d_.framesFor(d_.uniform(0.5, 1.5));
  d_.key(SDLK_SPACE);
}

int Work::run() {
  painting_ = (fs::path(o_.work) / "painting.wpaint").string();
  film_ = (fs::path(o_.work) / "film.mp4").string();
  recovery_ = (fs::path(o_.work) / "recovery").string();
  d_.watch = [this] { watch(); };

  app_.start(painting_);  // the painting's file, or a new painting that will be saved there
  d_.frames(3);
  const bool offered = app_.askingRestore();
  bool clicked = false;
  if (offered) {
    d_.frames(2);
    clicked = d_.clickFirstButtonOf("Restore painting") && !app_.askingRestore();
    if (!clicked) app_.answerRestore(true);  // the click missed: as the button does
    d_.frames(2);
  }
  app_.autosaver().flush();
  PaintingHistory history;
  app_.sim().current(history);
  const StrokeCount count = countStrokes(history);
  strokes_ = count.strokes;
  lastRadius_ = count.lastRadius;
  std::string temporaries;
  for (const std::string& t : temporariesIn({o_.work, recovery_})) temporaries += t + ";";
  j_.line("started offered=" + std::to_string(offered) + " clicked=" + std::to_string(clicked) +
          " strokes=" + std::to_string(strokes_) +
          " particles=" + std::to_string(particlesOf(app_)) + " path=" + app_.session().path +
          " dirty=" + std::to_string(app_.session().dirty) + " temporaries=" + temporaries);
  if (o_.exitAfterStart) {
    std::fflush(stdout);
    std::_Exit(0);  // as abruptly as a kill: the next start is not this test's business
  }
  if (app_.sim().playing()) d_.key(SDLK_SPACE);  // still water (playBriefly)

  // A new painting: big strokes until there is water enough, then its first save. (A
  // restored one is not saved at once: its unsaved strokes stay the recovery's to keep.)
  if (particlesOf(app_) < kLow) {
    while (particlesOf(app_) < kLow) {
      stroke(true);
      if (strokes_ % 4 == 0) playBriefly();
    }
    save();
  }

  std::string next = o_.first.empty() ? "painting" : o_.first;
  const Clock::time_point working = Clock::now();
  for (bool firstTurn = true;; firstTurn = false) {
    const int n = d_.between(1, 3);
    for (int i = 0; i < n || (firstTurn && secondsSince(working) < o_.firstAfter); ++i) {
      pauseBetweenStrokes();
      stroke(false);
    }
    if (d_.chance(0.25)) playBriefly();
    if (next == "saving") {
      save();
    } else if (next == "exporting") {
      exportFilm();
    } else if (next == "reflow") {
      reflow();
    }
    const double pick = d_.uniform(0, 1);
    next = pick < 0.45 ? "saving" : pick < 0.55 ? "exporting" : pick < 0.62 ? "reflow" : "painting";
  }
}

bool parse(int argc, char** argv, Options& o, std::string& error) {
  if (argc < 2) return false;
  o.mode = argv[1];
  if (o.mode != "soak" && o.mode != "work") {
    error = "unknown mode " + o.mode;
    return false;
  }
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw Failure(a + " needs a value");
      return argv[++i];
    };
    if (a == "--minutes") {
      o.minutes = std::stod(value());
    } else if (a == "--work") {
      o.work = value();
    } else if (a == "--report") {
      o.report = value();
    } else if (a == "--journal") {
      o.journal = value();
    } else if (a == "--seed") {
      o.seed = static_cast<unsigned>(std::stoul(value()));
    } else if (a == "--cap") {
      o.cap = std::stoul(value());
    } else if (a == "--first") {
      o.first = value();
    } else if (a == "--first-after") {
      o.firstAfter = std::stod(value());
    } else if (a == "--keep-going") {
      o.keepGoing = true;
    } else if (a == "--exit-after-start") {
      o.exitAfterStart = true;
    } else {
      error = "unknown option " + a;
      return false;
    }
  }
  if (o.work.empty()) error = "--work DIR is needed";
  if (o.mode == "soak" && o.report.empty()) error = "--report CSV is needed";
  if (o.mode == "work" && o.journal.empty()) error = "--journal FILE is needed";
  return error.empty();
}

int run(int argc, char** argv) {
  Options o;
  std::string error;
  if (!parse(argc, argv, o, error)) {
    if (!error.empty()) std::fprintf(stderr, "waterpaint-soak: %s\n", error.c_str());
    std::fputs(kUsage, stderr);
    return 2;
  }
  fs::create_directories(o.work);
  std::optional<Journal> journal;
  if (o.mode == "work") {
    journal.emplace(o.journal);
    journal->line("start pid=" + std::to_string(::getpid()));
  }
  Window window;
  if (!window.open("Waterpaint", 1280, 800, error)) {
    std::printf("waterpaint-soak: FAIL: no window: %s\n", error.c_str());
    return 1;
  }
  AppOptions options;  // as main.cpp's, but for the two folders of the user's own
  options.recoveryFolder = (fs::path(o.work) / "recovery").string();
  options.settingsFile = (fs::path(o.work) / "settings.json").string();
  int rc = 0;
  {
    App app(window, options);
    Driver driver(window, app, o.seed);
    if (o.mode == "soak") {
      Soak soak(driver, o);
      rc = soak.run();
    } else {
      Work work(driver, o, *journal);
      rc = work.run();
    }
  }
  window.close();
  return rc;
}

}  // namespace
}  // namespace wp

int main(int argc, char** argv) {
  try {
    return wp::run(argc, argv);
  } catch (const std::exception& e) {
    std::printf("waterpaint-soak: FAIL: %s\n", e.what());
    return 1;
  }
}
