#include "app/app.h"

#include "app/help.h"
#include "app/termination.h"

#include "io/painting_file.h"
#include "io/picture.h"
#include "render/gl.h"
#include "render/render_image.h"
#include "replay/reflow.h"
#include "sim/stepper.h"

#include <backends/imgui_impl_sdl.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace wp {
namespace fs = std::filesystem;

std::string assetsFolder() {
  std::vector<fs::path> candidates;
  if (char* base = SDL_GetBasePath()) {
    candidates.push_back(fs::path(base) / "assets");
    candidates.push_back(fs::path(base) / ".." / "share" / "waterpaint" / "assets");
    SDL_free(base);
  }
  candidates.push_back(fs::path(WATERPAINT_SOURCE_ASSETS));
  for (const fs::path& p : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(p / "demo.json", ec)) return p.lexically_normal().string();
  }
  return {};
}

std::string defaultPaintingPath() {
  const std::string folder = assetsFolder();
  return (fs::path(folder.empty() ? std::string(WATERPAINT_SOURCE_ASSETS) : folder) / "demo.json")
      .string();
}

App::App(Window& window, const AppOptions& options)
    : window_(window),
      sim_(std::make_unique<SimThread>(
          Painting{}, PaintingHistory{}, options.stepper, options.playing,
          options.threads > 0 ? options.threads : std::max(1u, hardwareThreads() - 1))),
      video_(options.shading),
      prompts_(options.recoveryFolder.empty() ? recoveryFolder() : options.recoveryFolder),
      pacer_(options.waitWhenIdle),
      settings_(options.settingsFile),
      workspace_(window.uiScale().scale) {
  sim_->setStepsPerSecond(options.stepsPerSecond);
  const std::string& folder = prompts_.recoveryFolder();
  autosave_ = std::make_unique<Autosaver>(RecoveryFile(folder));
  recent_ = std::make_unique<RecentFiles>((fs::path(folder) / "recent.txt").string());
  files_ = std::make_unique<FileCommands>(
      session_, *sim_, *autosave_, jobs_, options.backgroundFileBytes,
      FileCommands::Hooks{
          .message = [this](const std::string& text) { showMessage(text); },
          .saveFailed = [this](const std::string& text) { showMessage(text, true); },
          .loaded = [this] { loadIntoSim(); },
          .fitView = [this] { fitView(); },
          .quit = [this] { running_ = false; },
          .reflow = [this] { startReflow(); },
          .importPicture = [this](const std::string& file) { startImport(file); },
          .exportPng = [this](const std::string& file, double scale) { exportPng(file, scale); },
          .exportVideo = [this](const std::string& file) { startVideoExport(file); },
          .opened = [this] { opened(); },
          .locatedPicture = [this](const std::string& file) { usePicture(file); },
      });
  workspace_.setLayout(settings_.load());
  autosave_->setInterval(static_cast<Uint64>(std::max(0.1, options.autosaveSeconds) * 1000),
                         SDL_GetTicks64());
  renderer_ = std::make_unique<WaterRenderer>(loadShaderSources(), options.shading);
  // A shader that does not build leaves plain discs on screen; the user should know why.
  if (!renderer_->shaderLog().empty())
    showMessage("The water is drawn as plain discs: " + renderer_->shaderLog());
}

App::~App() = default;

void App::fitView() {
  fitToWindow(view(), screen(), freeArea(), session_.document.painting.canvas);
}

void App::keepLayout() {
  // Written once the user lets go (a column's resize is many frames of change).
  if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) return;
  settings_.keep(workspace_.layout());
}

ScreenSize App::screen() const {
  int w = 0, h = 0;
  window_.size(w, h);
  return ScreenSize{static_cast<double>(std::max(w, 1)), static_cast<double>(std::max(h, 1))};
}

void App::start(const std::string& file) {
  std::string error;
  if (file.empty()) {
    const std::string demo = defaultPaintingPath();
    if (session_.open(demo, error)) {
      session_.path.clear();  // the demo stays as it is: Save asks where to put the copy
      opened();
    } else {
      session_.reset();
      showMessage(error);
    }
  } else if (isPicture(file)) {
    // A picture given on the command line is imported as contours into a new painting, as
    // one dropped on the window is.
    session_.reset();
    fitView();
    startImport(file);
  } else {
    std::error_code ec;
    if (!fs::exists(file, ec)) {
      session_.resetAs(file);
      fitView();
    } else {
      session_.reset();
      files_->perform(FileCommands::Command::Open, file);  // a big one behind a progress bar
    }
  }
  loadIntoSim();
  // A painting a crashed or killed Waterpaint left behind is offered back, and, started
  // without a painting, the last one worked on (drawModals).
  prompts_.find(file.empty() && !recent_->files().empty() ? recent_->files().front() : "");
}

void App::opened() {
  // A painting saved with a view of its own is shown so; one without (the demo, a painting
  // written by a script) is fitted into the free area.
  const ViewSettings unviewed;
  if (view().zoom == unviewed.zoom && view().centerX == unviewed.centerX &&
      view().centerY == unviewed.centerY)
    fitView();
  underlay_.check();
}

void App::answerMissingPicture(PictureAnswer answer) {
  if (underlay_.answerMissing(answer)) files_->browseToLocatePicture();
}

bool App::embedPicture() {
  std::string error;
  if (underlay_.embed(error)) return true;
  if (!error.empty()) showMessage("The picture was not embedded. " + error);
  return false;
}

void App::answerOfferedLast(bool open) {
  if (prompts_.offeredLast().empty()) return;
  const std::string file = prompts_.offeredLast();
  prompts_.dropOfferedLast();
  if (open) openRecent(file);
}

void App::answerRestore(bool restore) {
  if (!prompts_.recovery()) return;
  if (restore) {
    Document d;
    RecoveryInfo info;
    std::string error;
    if (loadRecovery(prompts_.recovery()->path, d, info, error)) {
      session_.adopt(std::move(d), info.originalPath, false);  // not in its file yet
      loadIntoSim();
      // Ours now: written to this process's recovery file before the old one goes.
      autosave_->save(session_.document, session_.path);
      autosave_->flush();
      // Restored, but not all of it shows (a missing underlay picture): the user should know.
      if (!info.warning.empty()) showMessage(info.warning);
    } else {
      showMessage("The painting could not be restored. " + error);
      return;  // the recovery file stays for another try
    }
  }
  prompts_.dropRecoveries();
}

bool App::exportPng(const std::string& file, double scale) {
  if (!sim_->playing()) sim_->waitIdle();
  const Document d = underlay_.withoutHidden(session_.withLive(*sim_));
  const Canvas& c = d.painting.canvas;
  const int w = std::max(1, static_cast<int>(std::lround(c.width * scale)));
  const int h = std::max(1, static_cast<int>(std::lround(c.height * scale)));
  std::string error;
  const bool ok = renderToPng(*renderer_, d, w, h, file, error);
  if (!ok) showMessage("The picture was not exported. " + error);
  return ok;
}

Document App::shownDocument(const SimState& state, double pixelsPerPoint) const {
  // The renderer's zoom is in framebuffer pixels, the app's in window points (high DPI).
  // The settings only: the water comes from the simulation's states.
  Document shown;
  shown.painting.canvas = session_.document.painting.canvas;
  shown.painting.params = state.params;
  shown.sheet = session_.document.sheet;
  shown.render = session_.document.render;
  shown.view = session_.document.view;
  shown.view.zoom *= pixelsPerPoint;
  if (import_.active() && import_.keepAsUnderlay && import_.preview().scale > 0) {
    // The picture under its preview, where Apply will keep it.
    shown.sheet.underlay = import_.path();
    shown.sheet.underlayScale = import_.preview().scale;
    shown.sheet.underlayX = import_.preview().offset.x();
    shown.sheet.underlayY = import_.preview().offset.y();
  }
  return underlay_.withoutHidden(std::move(shown));
}

bool App::startImport(const std::string& file) {
  std::string error;
  if (!import_.begin(file, session_.document.painting.canvas, error)) {
    showMessage("The picture cannot be imported. " + error);
    return false;
  }
  return true;
}

bool App::applyImport() {
  if (!import_.active() || import_.preview().particleCount() == 0) return false;
  recordHistory();  // one undo step: the water before the import
  sim_->addWater(seedWater(import_.preview()));
  if (import_.keepAsUnderlay) {
    SheetSettings& sheet = session_.document.sheet;
    // Relative to the painting when it lies in the painting's folder (they move together),
    // and carried inside it besides, so that the painting sent alone shows it (a picture
    // that cannot be carried, not PNG or JPEG, stays linked).
    sheet.underlay = underlayPathFor(session_.path, import_.path());
    PictureRef picture;
    std::string unused;
    sheet.picture =
        readEmbeddablePicture(import_.path(), picture, unused) ? std::move(picture) : PictureRef{};
    sheet.underlayScale = import_.preview().scale;  // exactly under the seeded particles
    sheet.underlayX = import_.preview().offset.x();
    sheet.underlayY = import_.preview().offset.y();
  }
  session_.dirty = true;
  autosave_->soon();  // as after a stroke
  import_.cancel();
  return true;
}

void App::keepPaintingSafe() {
  if (terminationRequested() && !terminating_) return keepAndQuit();
  const Uint64 now = SDL_GetTicks64();
  if (autosave_->due(now, session_.dirty)) autosave_->save(session_.withLive(*sim_), session_.path);
  if (const std::string failed = autosave_->newFailure(); !failed.empty())
    showMessage("Autosave is not working: " + failed +
                ". Your painting is safe while Waterpaint runs, but a crash would lose what is "
                "not saved: save it yourself (Ctrl+S).");
  // Not while a save of ours may be renaming over it.
  if (jobs_.busy() || !autosave_->fileCheckDue(now)) return;
  if (session_.fileChangedOnDisk()) tellFileChanged();
}

void App::tellFileChanged() {
  // The painting on screen is as the user left it; it now differs from its file.
  const std::string name = fs::path(session_.path).filename().string();
  session_.dirty = true;
  autosave_->soon();  // kept in the recovery file soon
  if (!session_.stamp.exists) {
    showMessage(name +
                " was deleted or moved away by another program. The painting is still "
                "open here, as it was: save it (Ctrl+S) to write the file again.");
  } else {
    showMessage(name +
                    " was changed on disk by another program. The painting open here is "
                    "as you left it: Save writes it over that file, Save As keeps both.",
                true);
  }
}

// A signal to end (termination.h): the painting, with the stroke under way, goes to the
// recovery file, written now, and the app quits without asking; the next start offers it
// back. Nothing unsaved leaves nothing to recover. If the recovery file cannot be written,
// the app asks about the unsaved changes as a Quit does, and stays open until answered.
void App::keepAndQuit() {
  terminating_ = true;
  endAllStrokes();
  sim_->waitForSamples();
  if (!session_.dirty) {
    autosave_->discard();
    running_ = false;
    return;
  }
  autosave_->save(session_.withLive(*sim_), session_.path);
  autosave_->flush();
  if (autosave_->lastError().empty()) {
    running_ = false;
    return;
  }
  std::fprintf(stderr, "waterpaint: asked to quit, but the painting could not be kept: %s\n",
               autosave_->lastError().c_str());
  files_->request(FileCommands::Command::Quit);
}

void App::loadIntoSim() {
  canvas_.endAll(*sim_, false);
  sim_->reset(session_.document.painting, historyOf(session_.document));
  renderer_->setDocumentFolder(session_.folder());
}

void App::answerMessage(bool saveAs) {
  if (message_.answer(saveAs)) files_->browseToSaveAs();
}

// ---- replay, time-lapse, re-flow ------------------------------------------------------

void App::startReplay() {
  if (replay_.active() || busy() || video_.running()) return;
  endAllStrokes();
  replay_.start(*sim_);
}

void App::leaveReplay() {
  replay_.leave(*sim_);
}

bool App::startVideoExport(const std::string& file) {
  if (video_.running()) return false;
  endAllStrokes();
  if (!sim_->playing()) sim_->waitIdle();
  TimeLapseOptions options;
  if (replay_.active()) options.speed = replay_.player()->speed;  // as the replay plays
  std::string error;
  if (!video_.start(underlay_.withoutHidden(session_.withLive(*sim_)), session_.folder(), file,
                    options, error)) {
    showMessage("The time-lapse was not exported. " + error);
    return false;
  }
  return true;
}

void App::startReflow() {
  if (!sim_->playing()) sim_->waitIdle();
  auto reflowed = std::make_shared<Document>(session_.withLive(*sim_));
  const Params now = reflowed->painting.params;
  const double expected = static_cast<double>(reflowed->painting.step) * sim_->msPerStep() / 1e3;
  jobs_.start(
      "Re-flowing the painting", expected, [reflowed, now, this]() -> std::function<void()> {
        std::string error;
        if (!wp::reflow(
                *reflowed, [&](const Params&) { return now; }, error))
          return [this, error] { showMessage("The painting was not re-flowed: " + error); };
        return [this, reflowed] {
          leaveReplay();
          session_.adopt(std::move(*reflowed), "", false);  // new and untitled: Save asks where
          autosave_->discard();
          loadIntoSim();
        };
      });
}

void App::openRecent(const std::string& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    recent_->remove(file);
    showMessage(file + " is no longer there (moved or deleted), so it was taken off Open Recent.");
    return;
  }
  files_->request(FileCommands::Command::Open, file);
}

void App::recordHistory() {
  // The state before this change, with every sample handed over so far in it: a stroke
  // that ended just before may still have samples waiting for the next step, and undoing
  // this change must not take them too.
  if (sim_->playing()) {
    sim_->waitForSamples();
  } else {
    sim_->waitIdle();
  }
  session_.undo.record(sim_->snapshot());
  session_.dirty = true;
}

void App::undo() {
  if (canvas_.strokeActive() || replay_.active() || !session_.undo.nextUndo()) return;
  if (!sim_->playing()) sim_->waitIdle();
  // What is undone goes to the redo list with its events of the history, to put back.
  Snapshot restore;
  session_.undo.undo(sim_->snapshot(session_.undo.nextUndo()->sharedLength()), restore);
  sim_->restore(restore);
  session_.dirty = true;
}

void App::redo() {
  if (canvas_.strokeActive() || replay_.active()) return;
  if (!sim_->playing()) sim_->waitIdle();
  const Snapshot* next = session_.undo.nextRedo();
  Snapshot restore;
  if (next && session_.undo.redo(sim_->snapshot(next->sharedLength()), restore)) {
    sim_->restore(restore);
    session_.dirty = true;
  }
}

void App::applyParams(const Params& params) {
  // One undo step per drag of a field: the first change records, the rest follow it.
  if (!paramEditOpen_) recordHistory();
  paramEditOpen_ = true;
  sim_->setParams(params);
  session_.dirty = true;
}

bool App::tiltBy(const Vec2& step) {
  if (replay_.active()) return false;
  const Params& live = sim_->current()->params;
  const Params tilted = withTiltVector(live, tiltVector(live) + step);
  return tilted != live && applyOneEdit(tilted);
}

bool App::level() {
  if (replay_.active() || sim_->current()->params.tilt == 0) return false;
  deviceTilt_.follow = false;
  return applyOneEdit(withTiltVector(sim_->current()->params, Vec2::Zero()));
}

void App::followDeviceTilt() {
  const std::shared_ptr<const SimState> live = sim_->current();
  bool first = false;
  const std::optional<Vec2> tilt = deviceTilt_.followed(live->params, replay_.active(), first);
  if (!tilt) return;
  if (first) recordHistory();  // one undo step, from when the user turned it on
  sim_->setParams(withTiltVector(live->params, *tilt));
  session_.dirty = true;
}

bool App::editMethod(MethodField field, double value) {
  Params applied;
  return method_.set(field, value, applied) && applyOneEdit(applied);
}

bool App::editCohesion(Cohesion cohesion) {
  Params applied;
  return method_.setCohesion(cohesion, applied) && applyOneEdit(applied);
}

bool App::applyOneEdit(const Params& params) {
  applyParams(params);
  paramEditOpen_ = false;  // the next edit is an undo step of its own
  return true;
}

// ---- input ----------------------------------------------------------------------------

void App::processEvents() {
  pacer_.takeEvents([this](const SDL_Event& e) { handleEvent(e); });
}

void App::handleEvent(const SDL_Event& e) {
  ImGui_ImplSDL2_ProcessEvent(&e);
  const ImGuiIO& io = ImGui::GetIO();
  CanvasTarget target = canvasTarget();
  if (canvas_.handle(e, target)) autosave_->soon();  // the mouse and the fingers
  switch (e.type) {
    case SDL_QUIT: files_->request(FileCommands::Command::Quit); break;
    case SDL_WINDOWEVENT:
      if (e.window.event == SDL_WINDOWEVENT_CLOSE &&
          e.window.windowID == SDL_GetWindowID(window_.sdl())) {
        files_->request(FileCommands::Command::Quit);
      }
      break;
    case SDL_DROPFILE: {
      const std::string file = e.drop.file ? e.drop.file : "";
      SDL_free(e.drop.file);
      // A picture dropped on the window is imported as contours; anything else is opened.
      if (!file.empty() && isPicture(file)) {
        startImport(file);
      } else if (!file.empty()) {
        files_->request(FileCommands::Command::Open, file);
      }
      break;
    }
    case SDL_KEYDOWN:
      if (!io.WantTextInput && !modalOpen_) handleKey(e.key);
      // Save As's shortcut answers a failed save's offer of it.
      if (modalOpen_ && messageOffersSaveAs() && e.key.keysym.sym == SDLK_s &&
          ctrlDown(e.key.keysym.mod) && (e.key.keysym.mod & KMOD_SHIFT) != 0)
        answerMessage(true);
      break;
    default: break;
  }
}

CanvasTarget App::canvasTarget() {
  return CanvasTarget{view(),
                      screen(),
                      brush(),
                      *sim_,
                      drawn_.panels,
                      modalOpen_,
                      replay_.active(),
                      [this] {
                        recordHistory();
                        // Paint and the Dropper lay the brush's colour: it is "used" now.
                        if (brushModeOf(brush().tool) == BrushMode::Paint)
                          palette_.use(brush().ink);
                      },
                      [this](const Vec2& at) { pickInk(at); }};
}

bool App::pickInk(const Vec2& canvasPoint) {
  // The water shown: the replay's while it plays, else the simulation's latest.
  const std::shared_ptr<const SimState> live = sim_->current();
  const ReplayPlayer* replay = replay_.player();
  const Particles& water = replay ? replay->water() : live->water;
  const Params& params = replay ? replay->params() : live->params;
  const std::optional<Rgb> picked = wp::pickInk(water, canvasPoint, params.particleRadius);
  if (!picked) return false;
  brush().ink = *picked;
  return true;
}

bool App::dryNow() {
  if (replay_.active() || busy()) return false;
  endAllStrokes();
  if (sim_->current()->water.empty()) return false;
  recordHistory();  // one undo step: the water before it dried
  sim_->dryAll();
  autosave_->soon();  // as after a stroke
  return true;
}

void App::handleKey(const SDL_KeyboardEvent& key) {
  const bool ctrl = ctrlDown(key.keysym.mod);
  const bool shift = (key.keysym.mod & KMOD_SHIFT) != 0;
  if (const std::optional<KeyCommand> command = commandForKey(key.keysym.sym, ctrl, shift))
    run(*command);
}

void App::run(KeyCommand command) {
  switch (command) {
    case KeyCommand::New: files_->request(FileCommands::Command::New); break;
    case KeyCommand::Open: files_->browseToOpen(); break;
    case KeyCommand::Save: files_->save(); break;
    case KeyCommand::SaveAs: files_->browseToSaveAs(); break;
    case KeyCommand::Undo: undo(); break;
    case KeyCommand::Redo: redo(); break;
    case KeyCommand::FitView: fitView(); break;
    case KeyCommand::PlayPause:
      if (ReplayPlayer* replay = replay_.player()) {
        replay->playing = !replay->playing;
      } else {
        sim_->setPlaying(!sim_->playing());
      }
      break;
    case KeyCommand::LeaveReplay: leaveReplay(); break;
    case KeyCommand::SmallerBrush: scaleBrushRadius(brush(), 1.0 / 1.2); break;
    case KeyCommand::LargerBrush: scaleBrushRadius(brush(), 1.2); break;
    case KeyCommand::Help: helpOpen_ = !helpOpen_; break;
    case KeyCommand::TogglePanels: panelsShown_ = !panelsShown_; break;
    case KeyCommand::Paint: brush().tool = Tool::Paint; break;
    case KeyCommand::Push: brush().tool = Tool::Push; break;
    case KeyCommand::Erase: brush().tool = Tool::Erase; break;
    case KeyCommand::Dropper: brush().tool = Tool::Dropper; break;
    case KeyCommand::Needle: brush().tool = Tool::Needle; break;
    case KeyCommand::TiltLeft: tiltBy(Vec2(-kTiltKeyStep, 0)); break;
    case KeyCommand::TiltRight: tiltBy(Vec2(kTiltKeyStep, 0)); break;
    case KeyCommand::TiltUp: tiltBy(Vec2(0, -kTiltKeyStep)); break;
    case KeyCommand::TiltDown: tiltBy(Vec2(0, kTiltKeyStep)); break;
    case KeyCommand::Level: level(); break;
    case KeyCommand::PickInk:
      // The water under the pointer, when the pointer is over open canvas.
      if (const std::optional<Vec2> at = canvas_.hover();
          at && !CanvasInput::takenByPanels(*at, drawn_.panels, modalOpen_))
        pickInk(screenToCanvas(view(), screen(), *at));
      break;
  }
}

void App::endAllStrokes() {
  if (canvas_.endAll(*sim_)) autosave_->soon();
}

// ---- frame ----------------------------------------------------------------------------

bool App::nothingMoves(const SimState* newest) const {
  return !pacer_.hadEvents() && !busy() && !video_.running() && !replay_.moving() &&
         pacer_.showing(newest);
}

bool App::nothingToDraw() const {
  return pacer_.waited() && nothingMoves(sim_->current().get());
}

void App::beginFrame() {
  window_.newFrame();
}

void App::endFrame() {
  const double ms = pacer_.tick();
  // The time-lapse's next frames: GL work of its own, before this frame's drawing.
  if (const std::optional<std::string> ended = video_.work()) showMessage(*ended);
  if (ReplayPlayer* replay = replay_.player()) replay->update(ms / 1000.0);
  ImGui::NewFrame();
  buildUi();
  ImGui::Render();
  const SimFrame f = drawWater();
  window_.present();
  keepPaintingSafe();
  pacer_.shown(f.current, !sim_->playing() && !canvas_.strokeActive() &&
                              !ImGui::IsAnyItemActive() && nothingMoves(f.current.get()));
  // Opened, or saved under a name (either changes the title: its name, or its unsaved
  // mark): the painting goes to the front of Open Recent, once it is on disk.
  if (window_.setTitle(session_.title())) recent_->note(session_.path);
}

SimFrame App::drawWater() {
  int fbw = 0, fbh = 0;
  window_.framebufferSize(fbw, fbh);
  const double pixelsPerPoint = fbw / screen().width;
  glViewport(0, 0, fbw, fbh);
  SimFrame f = sim_->frame();
  Document shown = shownDocument(*f.current, pixelsPerPoint);
  if (const ReplayPlayer* replay = replay_.player()) {
    shown.painting.params = replay->params();
    renderer_->draw(replay->water(), replay->water(), 1.0f, shown, fbw, fbh);
  } else {
    const bool blend = f.previous->generation == f.current->generation;
    renderer_->draw(blend ? f.previous->water : f.current->water, f.current->water,
                    static_cast<float>(f.blend), shown, fbw, fbh);
  }
  return f;
}

void App::buildUi() {
  drawn_ = Drawn{};
  followDeviceTilt();
  if (panelsShown_) {  // Tab: the painting alone; what a task opens (import, replay) stays
    drawMenu();
    drawToolBar();
    drawPanels();
  }
  keepLayout();
  drawImport();
  drawHelpWindow(&helpOpen_, [this] { drawn_.panels.note(); });
  drawReplay();
  jobs_.draw();
  video_.draw();
  drawModals();
  const std::optional<Vec2> hover = canvas_.hover();
  const bool hoverOnCanvas =
      hover && !CanvasInput::takenByPanels(*hover, drawn_.panels, modalOpen_);
  if (const auto drop = canvas_.dropPreview()) {
    // The dropper held: the size the drop will have, growing while it is held.
    drawDropPreview(canvasToScreen(view(), screen(), drop->center), drop->radius * view().zoom);
  } else if (hoverOnCanvas) {
    drawBrushOutline(brush(), view(), *hover);
  }
  if (panelsShown_) drawSymmetryGuides(brush().symmetry, view(), screen());
  modalOpen_ = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
  // A popup or modal opened mid-stroke (a shortcut, a finished job) takes the pointer: the
  // stroke ends with what it painted, rather than painting on under the dialog.
  if (modalOpen_) endAllStrokes();
  if (!ImGui::IsAnyItemActive()) paramEditOpen_ = false;
}

void App::drawMenu() {
  const MenuChoice choice =
      drawMenuBar(MenuState{recent_->files(), workspace_, sim_->current()->historyLength > 0,
                            replay_.active(), session_.undo.undoCount(), session_.undo.redoCount(),
                            !sim_->current()->water.empty()},
                  drawn_.panels);
  switch (choice.command) {
    case MenuCommand::None: break;
    case MenuCommand::New: run(KeyCommand::New); break;
    case MenuCommand::Open: run(KeyCommand::Open); break;
    case MenuCommand::OpenRecent: openRecent(choice.file); break;
    case MenuCommand::Save: run(KeyCommand::Save); break;
    case MenuCommand::SaveAs: run(KeyCommand::SaveAs); break;
    case MenuCommand::ExportPng: files_->browseToExportPng(1.0); break;
    case MenuCommand::ExportPngTwice: files_->browseToExportPng(2.0); break;
    case MenuCommand::Import: files_->browseToImport(); break;
    case MenuCommand::ToggleReplay:
      if (replay_.active()) {
        leaveReplay();
      } else {
        startReplay();
      }
      break;
    case MenuCommand::ExportTimeLapse: files_->browseToExportVideo(); break;
    case MenuCommand::Quit: files_->request(FileCommands::Command::Quit); break;
    case MenuCommand::Undo: run(KeyCommand::Undo); break;
    case MenuCommand::Redo: run(KeyCommand::Redo); break;
    case MenuCommand::DryNow: dryNow(); break;
    case MenuCommand::Help: showHelp(); break;
    case MenuCommand::HidePanels: panelsShown_ = false; break;
  }
}

void App::drawToolBar() {
  const ToolBarChoice choice = wp::drawToolBar(
      brush(),
      ToolBarState{sim_->playing(), replay_.active(), session_.undo.undoCount(),
                   session_.undo.redoCount(), session_.document.painting.canvas, palette_.recent()},
      static_cast<float>(workspace_.menuBarHeight()), static_cast<float>(screen().width),
      static_cast<float>(workspace_.toolBarHeight()), drawn_.panels);
  drawn_.toolBar = choice.drawn;
  if (choice.togglePlay) sim_->setPlaying(!sim_->playing());
  if (choice.undo) undo();
  if (choice.redo) redo();
}

void App::drawPanels() {
  const ScreenSize s = screen();
  const std::shared_ptr<const SimState> live = sim_->current();
  const bool replaying = replay_.active();
  workspace_.drawColumns(s, drawn_.panels, [&](PanelId id) {
    switch (id) {
      case PanelId::Method: {
        const MethodChoice method = drawMethodWindow(method_, *live, replaying);
        if (method.apply) applyParams(method.params);
        if (method.reflow) reflow();
        break;
      }
      case PanelId::Inks: {
        drawn_.inks = drawInksPanel(*live, replaying);
        if (drawn_.inks.apply) applyParams(drawn_.inks.params);
        if (drawn_.inks.dryNow) dryNow();
        break;
      }
      case PanelId::Simulation: drawSimulationPanel(*sim_, replaying); break;
      case PanelId::View:
        drawViewPanel(view(), s, freeArea(), session_.document.painting.canvas,
                      canvas_.fingersNavigate(), canvas_.pressureScales());
        ImGui::Separator();
        drawn_.tilt =
            drawTiltControl(live->params, replaying, deviceTilt_.present(), deviceTilt_.follow);
        if (drawn_.tilt.apply) applyParams(drawn_.tilt.params);
        break;
      case PanelId::Render:
        switch (drawRenderWindow(session_.document.sheet, session_.document.render, view(),
                                 session_.path)) {
          case PictureChoice::Embed: embedPicture(); break;
          case PictureChoice::Link: linkPicture(); break;
          case PictureChoice::None: break;
        }
        break;
      case PanelId::Stats:
        drawStatsPanel(Stats{live->water.size(), live->regions, live->step, sim_->msPerStep(),
                             idle() && pacer_.waitsWhenIdle(), pacer_.frameMs(),
                             session_.undo.undoCount(), renderer_->shading(),
                             renderer_->glRenderer()});
        break;
    }
  });
}

void App::drawImport() {
  if (!import_.active()) return;
  const ImportChoice choice = drawImportPanel(import_, freeArea(), drawn_.panels);
  if (choice == ImportChoice::Apply) applyImport();
  if (choice == ImportChoice::Cancel) import_.cancel();
  if (import_.active()) {
    drawImportPreview(import_, view(), screen(), session_.document.painting.params.particleRadius);
  }
}

void App::drawReplay() {
  if (!replay_.active()) return;
  const ReplayChoice choice = drawReplayPanel(*replay_.player(), freeArea(), drawn_.panels);
  if (choice.leave) leaveReplay();
  if (choice.exportTimeLapse) files_->browseToExportVideo();
}

void App::drawModals() {
  files_->drawUnsavedQuestion();

  prompts_.draw(files_->askingUnsaved(), [this](StartupPrompts::Answer answer) {
    using A = StartupPrompts::Answer;
    if (answer == A::Restore || answer == A::Discard) answerRestore(answer == A::Restore);
    if (answer == A::OpenLast || answer == A::NotNow) answerOfferedLast(answer == A::OpenLast);
  });

  underlay_.draw(!files_->askingUnsaved(),
                 [this](PictureAnswer answer) { answerMissingPicture(answer); });
  message_.draw([this](bool saveAs) { answerMessage(saveAs); });

  files_->drawBrowser();
}

}  // namespace wp
