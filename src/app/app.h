// The painting app: one window, the simulation thread, the mouse and fingers on the canvas
// (canvas_input.h), the panels (panels.h), the file commands (file_commands.h) and history.
// App wires, it does not do: it holds one of each unit (docs/architecture.md lists them)
// and its frame calls them in turn, so that each concept is found in its own file. All of
// it but main() is a library, so that tests drive the very same code with synthetic SDL
// events (tests/test_app.cpp).
#pragma once

#include "app/autosave.h"
#include "app/background_job.h"
#include "app/canvas_input.h"
#include "app/contour_import.h"
#include "app/document_session.h"
#include "app/file_browser.h"
#include "app/file_commands.h"
#include "app/frame_pacer.h"
#include "app/inks.h"
#include "app/message_dialog.h"
#include "app/method_panel.h"
#include "app/panels.h"
#include "app/recent_files.h"
#include "app/replay_mode.h"
#include "app/shortcuts.h"
#include "app/sim_thread.h"
#include "app/startup_prompts.h"
#include "app/tilt_control.h"
#include "app/tool_bar.h"
#include "app/underlay_questions.h"
#include "app/video_export.h"
#include "app/view.h"
#include "app/window.h"
#include "app/workspace.h"
#include "render/water_renderer.h"
#include "replay/replay_player.h"
#include "replay/time_lapse.h"

#include <SDL.h>
#include <imgui.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wp {

struct AppOptions {
  StepperKind stepper = StepperKind::Fast;
  // The stepper's threads; 0: every core but one, which is left to the frame.
  unsigned threads = 0;
  bool playing = true;
  double stepsPerSecond = 20;
  std::string recoveryFolder;   // where autosaves go; empty: recoveryFolder() (src/io/recovery.h)
  double autosaveSeconds = 30;  // the fixed interval; a finished stroke saves sooner
  // Files larger than this open, and paintings whose file would be, save in the background
  // behind a progress bar; smaller ones take no longer than a moment.
  std::uint64_t backgroundFileBytes = 16u << 20;
  // When nothing moves and nothing is asked (paused, no stroke, no job, no events for a few
  // frames), wait for input instead of drawing the same picture again at full speed.
  bool waitWhenIdle = true;
  // The renderer's backend (waterpaint --shading), for the window and the exports alike.
  ShadingChoice shading = ShadingChoice::Auto;
  // The app's settings (the panels' layout, workspace.h); empty: defaultSettingsPath().
  std::string settingsFile;
};

// The app's assets (the demo painting, the contour pictures): assets/ next to the program,
// else share/waterpaint/assets/ beside its bin/ (an installed copy), else the source tree's
// assets/ (a build tree). Empty when none holds demo.json.
std::string assetsFolder();
// The painting that shows off the method, opened when the app starts without a file:
// demo.json in assetsFolder().
std::string defaultPaintingPath();

class App {
 public:
  App(Window& window, const AppOptions& options = {});
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  // `file`: the painting to open; when it does not exist yet, a new painting to be saved
  // there. Empty: the default painting, untitled (so Save asks where).
  void start(const std::string& file);
  bool running() const { return running_; }

  // One frame, in three parts so a test can set ImGui's mouse between the backends' new
  // frame and ImGui::NewFrame(): ImGui 1.86 reads the mouse from SDL only while the window
  // has focus, and motion pushed with SDL_PushEvent does not move it.
  void processEvents();
  void beginFrame();
  void endFrame();
  // Idle and woken by nothing (the wait ran out, no new state): the picture on screen is
  // still right, so it is not drawn again.
  void frame() {
    processEvents();
    if (nothingToDraw()) {
      keepPaintingSafe();
      return;
    }
    beginFrame();
    endFrame();
  }
  void handleEvent(const SDL_Event& event);

  // The file commands (New, Open, Save, Save As, Quit, the browser, the unsaved-changes
  // question): files(). Those that would drop unsaved changes ask first.
  FileCommands& files() { return *files_; }
  // File > Open Recent: opens `file` (asking first about unsaved changes); one that is no
  // longer there says so and leaves the list.
  void openRecent(const std::string& file);
  // Started without a painting, the last one opened or saved is offered ("Welcome back"):
  // its path while the question is up, else empty; open: as File > Open Recent.
  const std::string& offeredLast() const { return prompts_.offeredLast(); }
  void answerOfferedLast(bool open);
  // A painting opened without its underlay picture: what is missing and where it was looked
  // for, while the question "Picture missing" is up (else empty); the answers are
  // PictureAnswer's (underlay_questions.h).
  using PictureAnswer = wp::PictureAnswer;
  const std::string& missingPicture() const { return underlay_.missing(); }
  void answerMissingPicture(PictureAnswer answer);
  // As the painting's underlay, from now on.
  void usePicture(const std::string& file) { underlay_.use(file); }
  // The Render panel's Embed the picture (the linked file's bytes into the painting; false
  // with a message when it cannot be read or carried) and Link to the file (back to the
  // file sheet.underlay names). Both are changes to save.
  bool embedPicture();
  void linkPicture() { underlay_.link(); }
  // A painting opened whose picture lies outside its folder (underlayOutsideFolder): the
  // picture's path while the question "Picture from elsewhere" is up, else empty. Until
  // the user answers Show it, the picture is neither drawn nor exported (Not now: for as
  // long as this painting is open; the painting keeps naming it).
  std::string outsidePicture() const { return underlay_.outside(); }
  void answerOutsidePicture(bool show) { underlay_.answerOutside(show); }
  const RecentFiles& recentFiles() const { return *recent_; }
  void undo();
  void redo();
  void showHelp() { helpOpen_ = true; }  // Help > Shortcuts, tools and parameters (F1)
  bool helpShown() const { return helpOpen_; }
  // Tab: the panels, the tool bar and the menu bar hidden (the painting alone), or shown.
  bool panelsShown() const { return panelsShown_; }
  // The docked panels, where they are and which are folded (saved in the settings file
  // whenever it changes), and the area they leave for the canvas.
  Workspace& workspace() { return workspace_; }
  ScreenRect freeArea() const { return workspace_.freeArea(screen(), panelsShown_); }
  // Where the tool bar drew `button` last frame (nothing while the panels are hidden).
  ScreenRect toolButton(ToolButton button) const { return drawn_.toolBar.button(button); }
  // The ink's pop-up, while open: where its swatches were drawn last frame (clear water
  // first, then the palette's colours) and the picker's square (ToolBarRects).
  const std::vector<ScreenRect>& inkSwatches() const { return drawn_.toolBar.swatches; }
  ScreenRect inkSquare() const { return drawn_.toolBar.inkSquare; }
  // The colours last painted with (a stroke of Paint or the Dropper notes its colour).
  const InkPalette& palette() const { return palette_; }
  // The picker (Alt+click, I): the brush's ink becomes the colour of the water shown within
  // a few particle radii of `canvasPoint` (inks.h). False, and nothing changes, over no water.
  bool pickInk(const Vec2& canvasPoint);
  // The Inks panel's and Edit's Dry now: all the water dried at once (SimThread::dryAll),
  // one undo step. False when there is no water, or during the replay.
  bool dryNow();
  // Where the Inks panel drew its sliders and its button last frame (nothing while folded).
  const InksChoice& inksPanel() const { return drawn_.inks; }
  // The card's tilt (tilt_control.h): by `step` degrees along the canvas's x and y (Ctrl+
  // arrows), or laid flat (Level, Ctrl+L); one undo step each. False during the replay or
  // when nothing changes.
  bool tiltBy(const Vec2& step);
  bool level();
  // Where the View panel drew the tilt's card and Level last frame (nothing while folded).
  const TiltChoice& tiltControl() const { return drawn_.tilt; }
  // View > Fit to window (Ctrl+0), and the first view of a painting: the whole canvas in the free
  // area.
  void fitView();
  // The Method panel's edit of one field: applied (one undo step per drag) when valid.
  bool editMethod(MethodField field, double value);
  // As a click on the Method panel's cohesion choice: one undo step.
  bool editCohesion(Cohesion cohesion);

  SimThread& sim() { return *sim_; }
  DocumentSession& session() { return session_; }
  const MethodEdit& method() const { return method_; }
  BrushSettings& brush() { return session_.document.brush; }
  ViewSettings& view() { return session_.document.view; }
  ScreenSize screen() const;
  // The message shown in the app's message box (why a file did not open or save); empty
  // when none is shown.
  const std::string& message() const { return message_.text(); }
  void dismissMessage() { message_.dismiss(); }
  // A failed save's message offers Save As (its button; answerMessage(true) does the same).
  bool messageOffersSaveAs() const { return message_.offersSaveAs(); }
  void answerMessage(bool saveAs);
  // Nothing has moved or been asked for a few frames: the next processEvents() waits for
  // input (up to a tenth of a second) when AppOptions::waitWhenIdle is set (frame_pacer.h).
  bool idle() const { return pacer_.idle(); }
  // After a crash, a kill or a signal to quit (termination.h): the recovery files left
  // behind, newest first, and the question whether to restore the newest one (asked at start).
  bool askingRestore() const { return prompts_.recovery() != nullptr; }
  // A big open or save running in the background (the progress bar is up).
  bool busy() const { return jobs_.busy(); }
  void answerRestore(bool restore);
  Autosaver& autosaver() { return *autosave_; }
  // Importing a contour picture: a preview of its particles over the canvas, whose options
  // the Import panel edits, then Apply adds them (one undo step).
  bool startImport(const std::string& picture);
  // Writes the painting as drawn now, the whole canvas at `scale` pixels per canvas unit,
  // through the same renderer as the window (and waterpaint-cli render).
  bool exportPng(const std::string& file, double scale);
  bool applyImport();
  ContourImport& contourImport() { return import_; }
  // What the window draws for `state`: the painting's settings, and while an import is
  // previewed with "keep the picture under the water", its picture as the underlay.
  Document shownDocument(const SimState& state, double pixelsPerPoint = 1) const;
  // File > Replay: the painting's history plays in the window (ReplayPlayer); the painting
  // waits, paused, and is shown again as it was on leaving.
  void startReplay();
  void leaveReplay();
  ReplayPlayer* replayPlayer() { return replay_.player(); }
  // File > Export time-lapse: the whole history as a video (MP4, WebP or GIF by the name's
  // extension) at the canvas size, drawn frame by frame behind a progress bar that can be
  // cancelled; a cancelled or failed export leaves no file.
  bool startVideoExport(const std::string& file);
  bool exportingVideo() const { return video_.running(); }
  void cancelVideoExport() { video_.cancel(); }
  // The Method panel's re-flow: the whole history replayed under the parameters now in
  // effect, as a new, untitled painting (asking first about unsaved changes); the old file
  // is left as it is.
  void reflow() { files_->request(FileCommands::Command::Reflow); }

  // The window's renderer (its backend: shading()).
  const WaterRenderer& renderer() const { return *renderer_; }

  // The View panel's "fingers pan and pinch": fingers navigate instead of painting.
  bool& fingersNavigate() { return canvas_.fingersNavigate(); }
  // The View panel's "pressure scales": what a touch's pressure changes.
  PressureScales& pressureScales() { return canvas_.pressureScales(); }
  // Where the last mouse stroke ended (Shift+click draws a straight stroke from there).
  const std::optional<Vec2>& lastStrokeEnd() const { return canvas_.lastStrokeEnd(); }

 private:
  bool nothingToDraw() const;  // idle, woken by nothing, no new state (frame())
  // No event this frame, no job, time-lapse or moving replay, and `newest` already shown.
  bool nothingMoves(const SimState* newest) const;
  void loadIntoSim();
  void showMessage(const std::string& text, bool offerSaveAs = false) {
    message_.show(text, offerSaveAs);
  }
  // Each frame: the autosave when due, and the user told when the autosave cannot write or
  // another program replaced or deleted the painting's file (looked at every second).
  void keepPaintingSafe();
  void tellFileChanged();  // another program changed or deleted the painting's file
  void keepAndQuit();      // a signal to end: the painting in the recovery file (termination.h)
  void startReflow();

  void handleKey(const SDL_KeyboardEvent& key);  // through the shortcuts' table
  void run(KeyCommand command);                  // a shortcut, or the menu item of the same command
  CanvasTarget canvasTarget();                   // what the canvas's input acts on, now
  void endAllStrokes();
  void applyParams(const Params& params);
  void followDeviceTilt();  // each frame: the accelerometer's tilt, while the user asks
  bool applyOneEdit(const Params& params);  // applyParams as an undo step of its own; true
  void recordHistory();
  void opened();  // a painting just opened: its first view, its picture checked

  SimFrame drawWater();  // this frame's water, into the window's framebuffer
  void buildUi();
  void drawMenu();
  void drawToolBar();
  void keepLayout();  // writes the settings file when the layout changed
  void drawPanels();
  void drawImport();
  void drawReplay();
  void drawModals();

  // Where the UI drew last frame, cleared as each frame is built: a press over a panel is
  // the panel's, not the canvas's, and the tests click what the bars and panels drew.
  struct Drawn {
    PanelRects panels;  // every panel
    ToolBarRects toolBar;
    InksChoice inks;  // the Inks panel's sliders and button (nothing while folded)
    TiltChoice tilt;  // the View panel's tilt card and Level (nothing while folded)
  };

  Window& window_;
  DocumentSession session_;
  std::unique_ptr<SimThread> sim_;
  CanvasInput canvas_;  // the mouse and the fingers on the canvas
  MethodEdit method_;
  std::unique_ptr<WaterRenderer> renderer_;
  std::unique_ptr<Autosaver> autosave_;  // the recovery file, and when to write it
  BackgroundJob jobs_;                   // opening, saving, re-flowing: one at a time
  std::unique_ptr<FileCommands> files_;  // after the session, the simulation, the autosaver, jobs_
  ContourImport import_;
  ReplayMode replay_;
  VideoExport video_;
  StartupPrompts prompts_;  // the recovery offered and the last painting, at start
  UnderlayQuestions underlay_{session_};
  MessageDialog message_;
  DeviceTilt deviceTilt_;
  FramePacer pacer_;
  SettingsFile settings_;  // the panels' layout, kept between runs
  Workspace workspace_;
  Drawn drawn_;
  InkPalette palette_;  // the app's, not the painting's: the colours of this session
  std::unique_ptr<RecentFiles> recent_;  // in the recovery folder

  bool running_ = true;
  bool terminating_ = false;  // keepAndQuit ran
  bool paramEditOpen_ = false;
  bool modalOpen_ = false;
  bool helpOpen_ = false;
  bool panelsShown_ = true;
};

}  // namespace wp
