// `keyanim view`: a GLFW window (GL 3.3 core through glad), Dear ImGui
// controls and command console, and the same scene drawn headless (EGL) for
// --screenshot. The viewer is a host of the plugin API (viewer_host.h): its
// scene is a SceneHost that the console's commands change.
#include "keyanim/viewer/viewer_app.h"

#include <glad/gl.h>
// glad first: GLFW must not pull in the system GL header.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "frame_image.h"
#include "keyanim/anim/ten_parameters.h"
#include "keyanim/base/file_util.h"
#include "keyanim/exporter/rig_import.h"
#include "keyanim/gl/gl_context.h"
#include "keyanim/rig/build_pieces.h"
#include "keyanim/video/frame_source.h"
#include "keyanim/video/silhouettes.h"
#include "scene_renderer.h"
#include "segmentation_inset.h"
#include "viewer_ui.h"

namespace keyanim {
namespace {

using gl::DisplayMode;
using viewer::Console;
using viewer::ConsoleLine;
using viewer::PlayState;
using viewer::ViewerHost;
using viewer::ViewerScene;
namespace fs = std::filesystem;

Result<DisplayMode> ParseMode(const std::string& m) {
  if (m == "skinned" || m == "mesh") return DisplayMode::kSkinned;
  if (m == "pieces") return DisplayMode::kPieces;
  if (m == "ellipsoids") return DisplayMode::kEllipsoids;
  if (m == "skeleton") return DisplayMode::kSkeleton;
  return InvalidArgument("--mode '" + m + "': expected skinned, pieces, ellipsoids or skeleton");
}

Status ParseViewSize(const std::string& text, int* w, int* h) {
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", w, &x, h, &extra) != 3 || (x != 'x' && x != 'X') ||
      *w < 16 || *h < 16 || *w > 8192 || *h > 8192)
    return InvalidArgument("--size '" + text + "': expected WxH, e.g. 1280x720");
  return Status::Ok();
}

// Reads every frame of a video or image folder up front (clips are short:
// 120 frames of 320x180 are 20 MB), so scrubbing is instant.
Result<std::vector<Image>> ReadAllFrames(const std::string& path) {
  KEYANIM_ASSIGN_OR_RETURN(auto source, FrameSource::Open(path));
  std::vector<Image> frames;
  Image im;
  while (true) {
    KEYANIM_ASSIGN_OR_RETURN(bool more, source->Next(&im));
    if (!more) break;
    frames.push_back(im);
  }
  return frames;
}

bool IsParamsFile(const std::string& path) {
  const std::string suffix = ".params.json";
  return path.size() >= suffix.size() &&
         path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Result<std::string> ResolveRig(const ViewerOptions& o, const TenParameters& t) {
  if (!o.rig.empty()) return o.rig;
  if (t.rig_path.empty()) return InvalidArgument(o.file + ": records no rig; pass --rig RIG");
  std::error_code ec;
  if (fs::exists(t.rig_path, ec)) return t.rig_path;
  const fs::path beside = fs::path(o.file).parent_path() / t.rig_path;
  if (fs::exists(beside, ec)) return beside.string();
  return NotFound(o.file + ": its rig '" + t.rig_path + "' is not found; pass --rig RIG");
}

Status LoadTenParameters(const ViewerOptions& o, ViewerScene& s) {
  viewer::TenParameterScene& t = s.ten;
  KEYANIM_ASSIGN_OR_RETURN(t.params, ReadTenParameters(o.file));
  KEYANIM_ASSIGN_OR_RETURN(std::string rig_path, ResolveRig(o, t.params));
  KEYANIM_ASSIGN_OR_RETURN(Rig rig, ImportRig(rig_path));
  TenParameterRigOptions to;
  to.rig_size = rig.Size();
  KEYANIM_ASSIGN_OR_RETURN(t.rig,
                           MakeTenParameterRig(t.params, rig.skeleton, BaseName(rig_path), to));
  t.edited = t.params.params;
  s.host->SwapRig(std::make_unique<Rig>(std::move(rig)));
  t.rig_version = s.host->rig_version();
  t.active = true;
  return Status::Ok();
}

// A silhouettes folder (`keyanim silhouettes --out DIR`, or a run folder)
// holds silhouettes.json, whose "source" is the video, and silhouettes/:
// shown unless --video / --silhouettes say otherwise. Its masks/ feed the
// overlay. Silent when DIR holds no record: a params file may stand alone.
void SilhouetteFolderDefaults(const ViewerOptions& o, const fs::path& dir, ViewerScene& s) {
  std::error_code ec;
  if (!fs::exists(dir / "silhouettes.json", ec)) return;
  Result<Silhouettes> sil = ReadSilhouettes(dir.string());
  if (!sil.ok()) return;
  s.silhouettes_dir = dir.string();
  s.silhouettes = sil->images;
  if (o.video.empty() && fs::exists(sil->source, ec)) {
    Result<std::vector<Image>> frames = ReadAllFrames(sil->source);
    if (frames.ok()) s.video = std::move(*frames);
  }
}

// --silhouettes DIR: the folder of `keyanim silhouettes` (DIR/silhouettes.json),
// else a folder of images; a silhouettes/ folder inside one of the former
// still finds the masks beside it.
Status LoadSilhouettes(const ViewerOptions& o, ViewerScene& s) {
  const fs::path dir(o.silhouettes);
  std::error_code ec;
  if (fs::exists(dir / "silhouettes.json", ec)) {
    KEYANIM_RETURN_IF_ERROR(ReadSilhouettes(dir.string()).status());
    SilhouetteFolderDefaults(o, dir, s);
    return Status::Ok();
  }
  KEYANIM_ASSIGN_OR_RETURN(s.silhouettes, ReadAllFrames(o.silhouettes));
  const fs::path parent = dir.lexically_normal().parent_path();
  if (dir.lexically_normal().filename() == "silhouettes" &&
      fs::exists(parent / "silhouettes.json", ec))
    s.silhouettes_dir = parent.string();
  return Status::Ok();
}

Status LoadRigFile(const std::string& path, ViewerScene& s) {
  KEYANIM_ASSIGN_OR_RETURN(Rig rig, ImportRig(path));
  std::error_code ec;
  const fs::path keys = fs::path(path).parent_path() / "keys.json";
  if (fs::exists(keys, ec)) {
    Result<std::vector<int>> k = ReadKeyFramesJson(keys.string());
    if (k.ok()) s.file_keys = *k;
  }
  s.host->SwapRig(std::make_unique<Rig>(std::move(rig)));
  return Status::Ok();
}

// The initial scene: FILE (a params file on its rig, or a rig) or --rig; an
// --animation of the rig becomes the scene's animation (as kaLoadRig -a).
Status LoadScene(const ViewerOptions& o, ViewerScene& s) {
  if (IsParamsFile(o.file)) {
    KEYANIM_RETURN_IF_ERROR(LoadTenParameters(o, s));
    SilhouetteFolderDefaults(o, fs::path(o.file).parent_path(), s);
  } else if (!o.file.empty() || !o.rig.empty()) {
    KEYANIM_RETURN_IF_ERROR(LoadRigFile(o.file.empty() ? o.rig : o.file, s));
  }
  const Rig* rig = s.host->GetRig();
  if (!o.animation.empty() && !(s.ten.active && o.animation == "10 parameters")) {
    const Clip* clip = rig != nullptr ? rig->FindClip(o.animation) : nullptr;
    if (clip == nullptr)
      return NotFound((o.file.empty() ? o.rig : o.file) + ": no animation '" + o.animation + "'");
    s.host->SetAnimation(*clip);
  }
  if (!o.video.empty()) {
    KEYANIM_ASSIGN_OR_RETURN(s.video, ReadAllFrames(o.video));
  }
  if (!o.silhouettes.empty()) KEYANIM_RETURN_IF_ERROR(LoadSilhouettes(o, s));
  if (o.mask_overlay) KEYANIM_RETURN_IF_ERROR(viewer::SetMaskOverlay(s, true));
  return Status::Ok();
}

// --exec lines, then --script, in the viewer's host; their output is also
// printed (the error is the caller's to print).
Status RunStartupCommands(const ViewerOptions& o, Console& console) {
  const size_t first = console.lines().size();
  Status status = Status::Ok();
  for (const std::string& line : o.exec) {
    status = console.Submit(line);
    if (!status.ok()) break;
  }
  if (status.ok() && !o.script.empty()) status = console.RunScriptFile(o.script);
  if (!o.quiet) {
    for (size_t i = first; i < console.lines().size(); ++i) {
      const ConsoleLine& line = console.lines()[i];
      if (line.kind == ConsoleLine::Kind::kResult || line.kind == ConsoleLine::Kind::kInfo)
        std::printf("%s\n", line.text.c_str());
      if (line.kind == ConsoleLine::Kind::kWarning)
        std::fprintf(stderr, "warning: %s\n", line.text.c_str());
    }
    std::fflush(stdout);
  }
  return status;
}

// The GPU side of the host's rig, rebuilt whenever a command replaces it.
struct RigView {
  uint64_t version = ~uint64_t{0};
  RigPieces pieces;
  std::unique_ptr<gl::SceneRenderer> renderer;
};

// Returns true when the rig changed (the caller re-frames the camera).
Result<bool> SyncRigView(const ViewerHost& host, RigView& view) {
  if (view.version == host.rig_version()) return false;
  view.version = host.rig_version();
  view.renderer.reset();
  view.pieces = RigPieces();
  const Rig* rig = host.GetRig();
  if (rig == nullptr) return true;
  if (!rig->meshes.empty()) {
    auto pieces = BuildRigPieces(*rig);
    if (pieces.ok()) view.pieces = std::move(*pieces);
  }
  auto renderer = std::make_unique<gl::SceneRenderer>();
  KEYANIM_RETURN_IF_ERROR(renderer->Init(*rig, view.pieces));
  view.renderer = std::move(renderer);
  return true;
}

// The current source's pose; a failing source (a node without a model)
// draws the rest pose and says why once in the console.
std::vector<Transform> CurrentPose(ViewerScene& s, PlayState& p) {
  Result<std::vector<Transform>> pose =
      viewer::EvaluateSource(*s.host, s.ten, viewer::CurrentSource(p), viewer::CurrentFrame(s, p));
  if (pose.ok()) {
    p.last_pose_error.clear();
    return std::move(*pose);
  }
  if (pose.status().message() != p.last_pose_error) {
    p.last_pose_error = pose.status().message();
    s.console->AddLine(ConsoleLine::Kind::kError, "error: playback: " + p.last_pose_error);
  }
  return s.host->GetRig()->skeleton.rest_local;
}

Status NoRig() {
  return FailedPrecondition(
      "view: no rig to draw (give FILE or --rig, or load one: --exec \"kaLoadRig FILE\")");
}

Status HeadlessScreenshot(const ViewerOptions& o, ViewerScene& s, PlayState& p, int w, int h) {
  const Rig* rig = s.host->GetRig();
  if (rig == nullptr) return NoRig();
  viewer::UpdateSources(s, p);
  KEYANIM_ASSIGN_OR_RETURN(
      const std::vector<Transform> pose,
      viewer::EvaluateSource(*s.host, s.ten, viewer::CurrentSource(p), viewer::CurrentFrame(s, p)));
  KEYANIM_ASSIGN_OR_RETURN(auto context, CreateHeadlessGlContext());
  GLuint fbo = 0, rb[2] = {0, 0};
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(2, rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  Image im;
  Status status = Status::Ok();
  {
    RigView view;
    Result<bool> synced = SyncRigView(*s.host, view);
    status = synced.status();
    if (status.ok()) {
      view.renderer->Draw(pose, gl::OrbitCamera::Side(*rig, w, h), static_cast<DisplayMode>(p.mode),
                          w, h, true);
      const int frame = viewer::CurrentFrame(s, p);
      std::vector<Image> insets = viewer::VideoInset(s, frame, w / 4);
      if (!s.silhouettes.empty())
        insets.push_back(s.silhouettes[std::min<size_t>(frame, s.silhouettes.size() - 1)]);
      gl::DrawInsets(insets, w, h);
      glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
      im = gl::ReadFramebuffer(w, h);
    }
  }
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(2, rb);
  KEYANIM_RETURN_IF_ERROR(status);
  return WriteImage(o.screenshot, im);
}

// One frame of the window: UI, then the rig as the UI's commands left it.
void DrawFrame(ViewerScene& s, PlayState& p, RigView& view, bool ui, int fw, int fh,
               GLuint tex[3]) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  viewer::UpdateSources(s, p);
  viewer::HandleInput(s, p, fw, fh);
  if (ui) {
    viewer::Panel(s, p, fw, fh, tex);
    viewer::ConsoleWindow(s, p, fw, fh);
  }
  ImGui::Render();
  // The console may have replaced the rig: never draw with a stale renderer.
  viewer::UpdateSources(s, p);
  Result<bool> changed = SyncRigView(*s.host, view);
  if (!changed.ok()) {
    s.console->AddLine(ConsoleLine::Kind::kError, "error: " + changed.status().message());
  } else if (*changed && s.host->GetRig() != nullptr) {
    p.camera = gl::OrbitCamera::Side(*s.host->GetRig(), fw, fh);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (view.renderer) {
    view.renderer->Draw(CurrentPose(s, p), p.camera, static_cast<DisplayMode>(p.mode), fw, fh,
                        p.grid);
  } else {
    glViewport(0, 0, fw, fh);
    glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

Status WindowLoop(GLFWwindow* win, const ViewerOptions& o, ViewerScene& s, PlayState& p) {
  GLuint tex[3];
  glGenTextures(3, tex);
  Status status = Status::Ok();
  {
    RigView view;
    const bool shot = !o.screenshot.empty();
    // The UI's windows settle their size over a few frames: a screenshot
    // with the UI is taken on the fourth.
    const int shot_frame = o.ui ? 4 : 1;
    double last = glfwGetTime();
    for (int n = 1; status.ok() && !glfwWindowShouldClose(win); ++n) {
      glfwPollEvents();
      const double now = glfwGetTime();
      viewer::UpdateSources(s, p);
      viewer::AdvanceTime(s, p, now - last);
      last = now;
      int fw = 0, fh = 0;
      glfwGetFramebufferSize(win, &fw, &fh);
      DrawFrame(s, p, view, !shot || o.ui, fw, fh, tex);
      if (shot && n >= shot_frame) {
        if (s.host->GetRig() == nullptr) status = NoRig();
        if (status.ok()) status = WriteImage(o.screenshot, gl::ReadFramebuffer(fw, fh));
        break;
      }
      glfwSwapBuffers(win);
      if (o.exit_after_frames > 0 && n >= o.exit_after_frames) break;
    }
  }
  glDeleteTextures(3, tex);
  return status;
}

Status RunWindow(const ViewerOptions& o, ViewerScene& s, PlayState& p, int w, int h) {
  glfwSetErrorCallback([](int, const char*) {});
  if (!glfwInit())
    return FailedPrecondition("view: cannot open a window (no display? set DISPLAY)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GL_TRUE);
  const std::string title = "keyanim view" + (o.file.empty() ? "" : " - " + o.file);
  GLFWwindow* win = glfwCreateWindow(w, h, title.c_str(), nullptr, nullptr);
  if (!win) {
    glfwTerminate();
    return FailedPrecondition("view: cannot create an OpenGL 3.3 core window");
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
  Status status = Status::Ok();
  if (!gladLoadGL(glfwGetProcAddress)) status = FailedPrecondition("view: cannot load OpenGL");
  if (status.ok()) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui_ImplGlfw_InitForOpenGL(win, true);
    ImGui_ImplOpenGL3_Init("#version 330");
    status = WindowLoop(win, o, s, p);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  glfwDestroyWindow(win);
  glfwTerminate();
  return status;
}

// `view` typed into the viewer's own console would open a second window on
// the same thread: refused.
bool viewer_running = false;

}  // namespace

Status RunViewer(const ViewerOptions& o) {
  if (viewer_running) return FailedPrecondition("view: the viewer is already running");
  int w = 0, h = 0;
  KEYANIM_RETURN_IF_ERROR(ParseViewSize(o.size, &w, &h));
  KEYANIM_ASSIGN_OR_RETURN(DisplayMode mode, ParseMode(o.mode));
  ViewerHost host(o.registry);
  host.SetQuiet(true);  // no terminal progress bars under the window
  Console console(o.registry, host);
  host.SetMessageSink([&console](plugin::MessageLevel level, const std::string& text) {
    const ConsoleLine::Kind kind = level == plugin::MessageLevel::kError ? ConsoleLine::Kind::kError
                                   : level == plugin::MessageLevel::kWarning
                                       ? ConsoleLine::Kind::kWarning
                                       : ConsoleLine::Kind::kInfo;
    console.AddLine(kind, text);
  });
  ViewerScene s;
  s.host = &host;
  s.console = &console;
  console.AddWord("masks",
                  "masks [on|off]: the mask overlay and confidence on the video inset (also M)",
                  [&s](const std::string& args) { return viewer::MasksWord(s, args); });
  KEYANIM_RETURN_IF_ERROR(LoadScene(o, s));
  host.SetCurrentTime(o.frame);
  viewer_running = true;
  Status status = RunStartupCommands(o, console);
  PlayState p;
  p.mode = static_cast<int>(mode);
  if (!o.screenshot.empty()) p.playing = false;
  if (status.ok()) {
    if (!o.screenshot.empty() && !o.screenshot_window) {
      status = HeadlessScreenshot(o, s, p, w, h);
    } else {
      status = RunWindow(o, s, p, w, h);
    }
  }
  viewer_running = false;
  return status;
}

}  // namespace keyanim
